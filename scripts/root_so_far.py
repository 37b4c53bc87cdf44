#!/usr/bin/env python3
"""Where the spray root of a ditching run has got to, from its probe file alone: for a run still
going (or stopped before run.py's analysis), the peaks it has passed, their C_p and wetting times,
the local speeds between them and U_P over the passed probes run.py's fit would take (0.15 m to P16).

    python scripts/root_so_far.py RUNDIR [--alpha 4] [--hold 0.2] [--point] [--chord 1]

RUNDIR is run.py's --out folder (probes.dat, and probes.segment.dat while a resumed run goes on).
The sensor averages are read, as run.py does (--point: the point values). A peak counts once the record has gone on --hold ms past it.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from riemannsph import probes, theory  # noqa: E402
from riemannsph.scenes import read_probe_record, record_probe_names  # noqa: E402

U, V, RHO = theory.DITCHING_U, theory.DITCHING_V, 1000.0


def probe_positions(path):
    """The positions along the plate from the probe file's '# probes (s): ...' header line (in a
    run dir's probes.dat, that of the record, i.e. of a resumed segment with more probes)."""
    if Path(path).name == "probes.dat":
        names = record_probe_names(Path(path).parent)
        if names:
            return np.array([float(x) for x in names])
    with open(path) as f:
        for line in f:
            if not line.startswith("#"):
                break
            if line.startswith("# probes (s):"):
                return np.array([float(x) for x in line.split(":", 1)[1].split()])
    raise SystemExit(f"{path}: no '# probes (s):' header line (not a ditching probe file)")


def root_so_far(path, alpha, hold, point=False, chord=1.0):
    """Rows (s, peak time, C_p, wetting time, passed) and the fit over the passed probes."""
    s = probe_positions(path)
    # probes.dat of a run dir: with the rows of a resumed run still going (probes.segment.dat)
    t, P = read_probe_record(Path(path).parent) if Path(path).name == "probes.dat" else probes.read_probes(path)
    n = len(s)
    if P.shape[1] not in (n, 2 * n):
        raise SystemExit(f"{path}: {P.shape[1]} columns for {n} probes (a 3D file? this reads one row)")
    P = P[:, :n] if point or P.shape[1] == n else P[:, n:2 * n]
    P = probes.after_first_contact(t, P, s, theory.DITCHING_U_P.get(alpha, dict(sph=20.0))["sph"])
    cp = theory.cp_ditching(P, RHO, U, V)
    tp, cpk = probes.peak_times(t, cp)
    tw = probes.wet_times(t, cp, 0.05)
    reached = probes.passed(t, tp, hold)
    done = reached & (cpk > 0.1)
    use = reached & probes.root_probes(s, cpk, chord=chord)   # the probes run.py's fit takes, passed
    fit = probes.propagation_speed(s[use], tp[use]) if use.sum() >= 3 else (np.nan, np.nan)
    return dict(t_end=float(t[-1]), s=s, tp=tp, cp=cpk, tw=tw, done=done, use=use, fit=fit)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("rundir")
    ap.add_argument("--alpha", type=float, default=10.0, help="pitch (deg): sets the first-contact mask")
    ap.add_argument("--hold", type=float, default=0.2, help="ms the record must go on past a peak")
    ap.add_argument("--point", action="store_true", help="the point values, not the sensor averages")
    ap.add_argument("--chord", type=float, default=1.0, help="the run's --chord (m): the fit stops at 0.8 chord")
    a = ap.parse_args(argv)
    path = Path(a.rundir) / "probes.dat"
    if not path.exists():
        raise SystemExit(f"{path}: no probe file")
    r = root_so_far(path, a.alpha, a.hold * 1e-3, a.point, a.chord)
    print(f"{path}: record to t = {r['t_end'] * 1e3:.3f} ms")
    print("   s [m]   peak [ms]   C_p   wetted [ms]")
    for k in range(len(r["s"])):
        if r["cp"][k] == 0.0:
            print(f"  {r['s'][k]:6.3f}          -      -          -   (dry)")
            continue
        mark = "" if r["done"][k] else "   (not passed yet)"
        print(f"  {r['s'][k]:6.3f}  {r['tp'][k] * 1e3:9.3f}  {r['cp'][k]:5.2f}  {r['tw'][k] * 1e3:9.3f}{mark}")
    s, tp = r["s"][r["use"]], r["tp"][r["use"]]
    if len(s) >= 2:
        print("  secants [m/s]: " + ", ".join(f"{s[k]:g}-{s[k + 1]:g} m {(s[k + 1] - s[k]) / (tp[k + 1] - tp[k]):.2f}"
                                             for k in range(len(s) - 1)))
    up, sd = r["fit"]
    if np.isfinite(up):
        ref = theory.DITCHING_U_P.get(a.alpha, {}).get("sph")
        vs = f" ({100 * (up / ref - 1):+.1f}% against the seed's {ref})" if ref else ""
        print(f"  U_P over {s[0]:g}-{s[-1]:g} m: {up:.2f} +- {sd:.2f} m/s{vs}; "
              f"(U+U_P)^2/(U^2+V^2) = {theory.cp_peak_ditching(U, V, up):.2f}")
    else:
        print(f"  U_P: {int(r['use'].sum())} passed probe(s) from 0.15 m on; a fit needs 3")
    return 0


if __name__ == "__main__":
    sys.exit(main())
