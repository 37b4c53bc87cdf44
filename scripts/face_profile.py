"""The water on the face of a 2D ditching run, from its restart file (riemannsph.face).

    python scripts/face_profile.py RUNDIR [RUNDIR ...]      # the newer of RUNDIR/restart.a, .b
    python scripts/face_profile.py RUNDIR --restart FILE

Reads alpha, dx_min, c0 and U_P from RUNDIR/summary.json (examples/ditching/run.py), prints
where the first fluid row sits below the face (dx/2: touching it), the face's C_p peak (the
spray root) and the sheet of water ahead of the root with its speed along the face relative to
the plate, against U + 2 U_P, the jet of a Wagner root; writes RUNDIR/face_profile.json."""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from riemannsph.face import face_profile  # noqa: E402
from riemannsph.runner import open_lammps  # noqa: E402
from riemannsph.scenes import newest_restart  # noqa: E402


def read_state(restart):
    lmp = open_lammps()
    lmp.command(f"read_restart {restart}")
    n = lmp.extract_global("nlocal")
    get = lambda name: np.array(lmp.numpy.extract_atom(name)[:n])  # noqa: E731
    state = dict(x=get("x"), v=get("v"), rho=get("rho"), type=get("type"),
                 step=int(lmp.extract_global("ntimestep")), time=float(lmp.extract_global("atime")))
    lmp.close()
    return state


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", type=Path)
    ap.add_argument("--restart", type=Path, help="this restart file (one run only)")
    a = ap.parse_args()
    if a.restart and len(a.runs) > 1:
        ap.error("--restart takes one run")
    for run in a.runs:
        c = json.loads((run / "summary.json").read_text())
        if c.get("dim", 2) != 2:
            raise SystemExit(f"{run}: face_profile is for 2D runs")
        restart = a.restart or newest_restart(run)
        st = read_state(restart)
        dx = c["dx_min"]
        prof = face_profile(st["x"], st["v"], st["rho"], st["type"], c["alpha"], dx, c0=c["c0"],
                            u_p=c["U_P"])
        prof.update(restart=str(restart), step=st["step"], time=st["time"])
        print(f"{run}: {c['alpha']:g} deg, {c['levels']} levels, step {st['step']}, t = {st['time'] * 1e3:.3f} ms")
        print(f"  root (face C_p max {prof['root_cp']:.2f}) at s = {prof['root_s']:.4f} m = "
              f"{prof['root_dx']:.0f} dx_min")
        print("  first fluid row below the face [dx_min] (0.5: touching):",
              ", ".join(f"{s:.2f} m {g:.2f}" for s, g in prof["gap"]))
        ah = prof["ahead"]
        if ah["count"]:
            print(f"  ahead of the root (within 3 dx_min of the face, 40 dx_min): {ah['count']} particles, "
                  f"front {ah['front_dx']:.0f} dx_min ahead, speed along the face relative to the plate "
                  f"max {ah['u_max']:.1f}, mean {ah['u_mean']:.1f} m/s (Wagner jet U + 2 U_P = "
                  f"{prof['jet_theory']:.1f})")
        else:
            print("  no water within 3 dx_min of the face ahead of the root")
        (run / "face_profile.json").write_text(json.dumps(prof, indent=1))


if __name__ == "__main__":
    main()
