"""A refinement region (3 levels, nested boxes) translating at 40 m/s through still water
(c0 = 1480 m/s, the ditching cases' sound speed). Reports what the moving refinement
leaves behind: spurious speeds of the active particles, pressure noise against the
hydrostatic field, and the balance of the active mass; checks that they stay bounded
(speed below 0.1% of the box speed, noise below 5% of rho0 g H, mass within 1e-6),
that the refinement follows the box (particles are split ahead and deleted behind), and
that no particle is lost through a wall."""
import argparse
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "python"))
from riemannsph import run_input  # noqa: E402
from riemannsph.checks import Check, finish  # noqa: E402
from riemannsph.plots import save_figure  # noqa: E402

RHO0, G, H, W = 1000.0, 9.81, 1.0, 4.0
C0 = 1480.0


def thermo_rows(log):
    rows, on = [], False
    for ln in open(log):
        w = ln.split()
        if w[:2] == ["Step", "v_t"]:
            on = True
            continue
        if on:
            try:
                rows.append([float(v) for v in w])
            except ValueError:
                on = False
    return np.array(rows)


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--nx", type=int, default=20, help="H/dx of level 0")
    ap.add_argument("--vbox", type=float, default=40.0)
    ap.add_argument("--travel", type=float, default=2.0, help="distance the boxes travel (m)")
    ap.add_argument("--out", default=str(ROOT / "out" / "apr_translate"))
    ap.add_argument("--report", default=str(ROOT / "out" / "examples.json"))
    a = ap.parse_args(argv)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    b1, b2 = (0.2, 1.0, 0.2, 0.8), (0.45, 0.75, 0.45, 0.55)
    tend = a.travel / a.vbox / np.sqrt(H / G)
    log = out / "log.lammps"
    print(f"      running a 3-level refinement box at {a.vbox:g} m/s through still water, H/dx0 = {a.nx} "
          f"(progress: tail -f {log})", flush=True)
    t0 = time.perf_counter()
    lmp = run_input(HERE / "in.apr_tank",
                    {"nx": a.nx, "tend": tend, "ncfl": C0 / np.sqrt(G * H), "out": out, "W": W, "vbox": a.vbox,
                     "b1": " ".join(map(str, b1)), "b2": " ".join(map(str, b2))}, log=str(log))
    wall = time.perf_counter() - t0
    natoms, steps = lmp.get_natoms(), lmp.extract_global("ntimestep")
    nsplit, ndel = lmp.numpy.extract_fix("apr", 0, 1, 0), lmp.numpy.extract_fix("apr", 0, 1, 1)
    lmp.close()
    th = thermo_rows(log)
    # columns: step t dt atoms mass split deleted active0 active1 active2 vmax pdevmax pdevmin cpu
    mass = th[:, 4]
    vmax = th[:, 10]
    pnoise = np.maximum(np.abs(th[:, 11]), np.abs(th[:, 12]))
    d = np.loadtxt(out / "apr_tank.dump", skiprows=9)
    x, y, flag = d[:, 2], d[:, 3], d[:, 7].astype(int)
    active = (flag & 1) == 0
    xb = b1[0] + a.travel   # box 1 now starts here
    common = dict(wall_s=wall, particles=natoms, steps=steps)
    scale_p = RHO0 * G * H
    checks = [
        Check("apr_translate", "max active speed / U_box", vmax.max() / a.vbox, 0.0, 1e-3, "max", **common,
              note=f"end: {vmax[-1] / a.vbox:.3g}"),
        Check("apr_translate", "max |p - p_hydro| / (rho0 g H), t > 0", pnoise[1:].max() / scale_p, 0.0, 0.05,
              "max", **common, note=f"= {pnoise[1:].max():.4g} Pa; t = 0: {pnoise[0]:.4g} Pa"),
        Check("apr_translate", "active mass drift (relative)", abs(mass[-1] / mass[0] - 1), 0.0, 1e-6, "max",
              **common, note="no flow: level changes at rest keep the mass"),
        Check("apr_translate", "split ahead and deleted behind", float(nsplit > 0 and ndel > 0), 1.0, 0.0,
              "abs", **common, note=f"{int(nsplit)} created, {int(ndel)} deleted"),
        Check("apr_translate", "level-2 particles left behind the box", float(np.sum(
            (d[:, 1] == 4) & (x < xb - 0.5))), 0, 0, "max", **common),
        Check("apr_translate", "active particles through a wall", int(np.sum(active & ((x < 0) | (x > W) |
                                                                                      (y < 0)))), 0, 0,
              "max", **common),
    ]
    for c in checks:
        print(c.line(), flush=True)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 1, figsize=(9, 7))
    t = th[:, 1] * np.sqrt(H / G)
    ax[0].plot(t * 1e3, vmax / a.vbox, label="max active speed / U_box")
    ax[0].plot(t * 1e3, pnoise / scale_p, label=r"max $|p-p_h|/(\rho_0 g H)$")
    ax[0].plot(t * 1e3, np.abs(mass / mass[0] - 1), label="|active mass drift|")
    ax[0].set_yscale("log")
    ax[0].set_xlabel("t (ms)")
    ax[0].legend()
    for typ, lab in ((1, "level 0"), (3, "level 1"), (4, "level 2")):
        s = active & (d[:, 1] == typ)
        ax[1].plot(x[s], y[s], ".", ms=1 if typ > 1 else 2, label=lab)
    ax[1].set_aspect("equal")
    ax[1].legend(loc="upper right", markerscale=5)
    ax[1].set_title(f"active particles after the boxes moved {a.travel:g} m at {a.vbox:g} m/s")
    save_figure(fig, out / "apr_translate.png")
    return finish(checks, a.report)


if __name__ == "__main__":
    sys.exit(main())
