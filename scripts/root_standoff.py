"""How far the spray root of a wedge run stands off the face: for each frame of a WedgeScene run
made with snapshots (the right face, half model), the largest fluid pressure within 3 dx of the
face, where it is along the face, and the distance from the face of the fluid particle nearest to
it (within 3 dx along the face), in spacings (0.5 at rest).

    python scripts/root_standoff.py OUT --beta 20 --dx 0.001 [--V 1] [--from 0.3 --to 0.75]

OUT holds snap.dump (columns id type x y z c_st[1]) and log.lammps of the run.
"""
import argparse
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from riemannsph.dump import frames, step_time  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--beta", type=float, required=True)
    ap.add_argument("--dx", type=float, required=True)
    ap.add_argument("--V", type=float, default=1.0)
    ap.add_argument("--from", dest="t0", type=float, default=0.3, help="first frame (fraction of the run)")
    ap.add_argument("--to", dest="t1", type=float, default=0.75)
    a = ap.parse_args(argv)
    out = Path(a.out)
    b = math.radians(a.beta)
    along, into = np.array([math.cos(b), math.sin(b)]), np.array([-math.sin(b), math.cos(b)])
    st, tt = step_time(out / "log.lammps")
    data = [(s, d) for s, d in frames(out / "snap.dump")]
    t_end = np.interp(data[-1][0], st, tt)
    print(f"{'t/t_end':>7} {'s_peak mm':>9} {'C_p':>6} {'stand-off/dx':>12}")
    for s, d in data:
        t = np.interp(s, st, tt)
        if not a.t0 * t_end <= t <= a.t1 * t_end:
            continue
        fl = d[d[:, 1] == 1]
        r = fl[:, 2:4] - np.array([0.0, 0.5 * a.dx - a.V * t])    # from the keel
        sa, h = r @ along, r @ into                                 # h < 0: in the water
        near = (h > -3 * a.dx) & (h < 0.5 * a.dx) & (sa > 0)
        if not near.any():
            continue
        i = np.argmax(np.where(near, fl[:, 5], -np.inf))
        win = near & (np.abs(sa - sa[i]) < 3 * a.dx)
        print(f"{t / t_end:7.3f} {sa[i] * 1e3:9.2f} {fl[i, 5] / (0.5 * 1000 * a.V ** 2):6.1f} {-h[win].max() / a.dx:12.2f}")


if __name__ == "__main__":
    main()
