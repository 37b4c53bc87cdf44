"""Vertical entry of a flat plate at 4 deg deadrise (seed section 3), at CI size.

L = 0.64 m, U = 6 m/s, c0 = 100 U; a row of point probes along the plate gives the
peak arrival times, hence U_P (linear fit), P_max at P12 (s = 0.236 m) and C_P.
Compared with the paper's Table 1 (SPH: 117 m/s, 70 bar, C_P 1.03; experiment:
104 m/s, 30 bar) and theory (Wagner U_P = 134.8 m/s, 91 bar; water hammer).

    python run.py [--dx 0.01] [--width 2] [--depth 1]

No adaptive refinement yet: at the CI spacing (10 mm, L/dx = 64) the pressure
peak is not resolved (P_max and C_P far below the paper), U_P is.
"""
import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "python"))
from riemannsph import plots, probes, theory  # noqa: E402
from riemannsph.checks import Check, finish  # noqa: E402
from riemannsph.runner import mpi_world  # noqa: E402
from riemannsph.scenes import PlateScene  # noqa: E402

P12 = 0.236
PAPER = {"U_P_sph": 117.0, "P_max_sph_bar": 70.0, "C_P_sph": 1.03, "U_P_exp": 104.0, "P_max_exp_bar": 30.0}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dx", type=float, default=0.01)
    ap.add_argument("--width", type=float, default=4.0)
    ap.add_argument("--depth", type=float, default=2.0)
    ap.add_argument("--c0", type=float, default=600.0)
    ap.add_argument("--symmetric", action="store_true", help="a vertical wall at the left edge (fig. 10)")
    ap.add_argument("--sensor", type=float, default=0.0, help="sensor diameter (m)")
    ap.add_argument("--levels", type=int, default=0,
                    help="refinement levels around the plate (fix rsph/apr); --dx is then the finest")
    ap.add_argument("--walldiv", default="mirror", choices=("mirror", "body"),
                    help="pair rsph walldiv: the plate in div v0 as the water's mirror image (default) "
                         "or with its own velocity (body: the runs before 2026-12-14)")
    ap.add_argument("--tend", type=float, default=0.0,
                    help="end time (s); 0: until the spray root has crossed the plate")
    ap.add_argument("--out", default=str(ROOT / "out" / "plate4deg"))
    ap.add_argument("--report", default=str(ROOT / "out" / "examples.json"))
    a = ap.parse_args(argv)
    out = Path(a.out).resolve()
    pos = [P12] + [round(s, 4) for s in np.arange(0.04, 0.62, 0.04)]
    comm = mpi_world()
    root = comm is None or comm.rank == 0
    sc = PlateScene(dx=a.dx, width=a.width, depth=a.depth, c0=a.c0, probes=pos, out=str(out),
                    left_wall=a.symmetric, sensor=a.sensor, filter_rate=1e5, snapshots=6, levels=a.levels,
                    walldiv=a.walldiv, t_end=a.tend)
    if root:
        print(f"      running the 4 deg plate{' (symmetric)' if a.symmetric else ''}, dx = {a.dx} m"
              f"{f' ({a.levels} levels of refinement)' if a.levels else ''} "
              f"(progress: tail -f {out / 'log.lammps'}, column v_percent: % of t_end)", flush=True)
    t0 = time.perf_counter()
    r = sc.run(comm=comm)
    wall = time.perf_counter() - t0
    if not root:
        return 0
    t, Pall = probes.read_probes(out / "probes.dat")
    n = len(pos)
    P = Pall[:, :n]                                   # point values
    Pf = Pall[:, -n:]                                 # trailing moving average to 100 kHz
    Ps = Pall[:, n:2 * n] if a.sensor > 0 else P      # sensor average
    tp, pk = probes.peak_times(t, P)
    row = np.array(pos[1:])
    # away from the plate ends, as the paper's Table 1
    keep = (row > 0.1) & (row < 0.55)
    up, sd = probes.propagation_speed(row[keep], tp[1:][keep])
    p12 = pk[0]
    p12_filtered = float(Pf[:, 0].max())
    p12_centred = float(probes.moving_average(t, P[:, 0], 1e5).max())
    p12_sensor = float(Ps[:, 0].max())
    ref_up = theory.wagner_up(6.0, 4.0) if a.symmetric else PAPER["U_P_sph"]
    cp = theory.cp_peak(np.mean(pk[1:][keep]), 1000.0, up)
    common = dict(wall_s=wall, particles=r["natoms"], steps=r["steps"])
    checks = [
        Check("plate4deg", "fluid particles > dx/4 inside the plate", r["inside"], 0, 0, "max",
              note=f"deepest fluid centre {r['max_penetration_dx']:.3f} dx past the face", **common),
        Check("plate4deg", f"U_P [m/s] (fit +- {sd:.1f})", up, ref_up, 0.10, "rel", **common),
    ]
    for c in checks:
        print(c.line(), flush=True)
    print(f"INFO  plate4deg      P_max at P12 = {p12/1e5:.1f} bar (paper SPH 70, experiment 30, Wagner "
          f"{theory.wagner_peak_pressure(1000, 6, 4)/1e5:.1f}, water hammer rho c0 U = "
          f"{theory.water_hammer(1000, a.c0, 6)/1e5:.1f}); C_P = {cp:.2f} (paper 1.03): the peak is "
          f"not resolved at L/dx = {0.64/a.dx:.0f}", flush=True)
    print(f"INFO  plate4deg      P12: raw {p12/1e5:.1f} bar, filtered to 100 kHz {p12_filtered/1e5:.1f} bar "
          f"(centred {p12_centred/1e5:.1f}), sensor {a.sensor*1e3:g} mm {p12_sensor/1e5:.1f} bar", flush=True)
    summary = dict(dx=a.dx, symmetric=a.symmetric, width=a.width, depth=a.depth, c0=a.c0, U_P=up, U_P_sd=sd,
                   P12_max=p12, P12_filtered=p12_filtered, P12_centred=p12_centred, P12_sensor=p12_sensor,
                   sensor=a.sensor, C_P=cp, walldiv=a.walldiv, wall=wall, nprocs=1 if comm is None else comm.size, **r)
    (out / "summary.json").write_text(json.dumps(summary, indent=1))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for k in range(1, P.shape[1], 2):
        ax[0].plot(t * 1e3, P[:, k] / 1e5, lw=0.8, label=f"s = {pos[k]:.2f} m")
    ax[0].plot(t * 1e3, P[:, 0] / 1e5, "k", lw=1.5, label="P12 (s = 0.236 m)")
    ax[0].axhline(theory.wagner_peak_pressure(1000, 6, 4) / 1e5, color="r", ls="--", label="Wagner 91 bar")
    ax[0].axhline(PAPER["P_max_sph_bar"], color="g", ls=":", label="paper SPH 70 bar")
    ax[0].set_xlabel("t [ms]")
    ax[0].set_ylabel("p [bar]")
    ax[0].legend(fontsize=7, ncol=2)
    ax[0].set_title(f"probe pressures, dx = {a.dx*1e3:g} mm")
    ax[1].plot(tp[1:] * 1e3, row, "o", label="peak arrival")
    tt = np.linspace(tp[1:][keep].min(), tp[1:][keep].max(), 10)
    b = np.polyfit(tp[1:][keep], row[keep], 1)
    ax[1].plot(tt * 1e3, np.polyval(b, tt), "-", label=f"fit U_P = {up:.1f} +- {sd:.1f} m/s")
    ax[1].set_xlabel("peak time [ms]")
    ax[1].set_ylabel("s along the plate [m]")
    ax[1].set_title("U_P: paper SPH 117, exp. 104, Wagner 134.8 m/s", fontsize=9)
    ax[1].legend()
    plots.save_figure(fig, out / "plate4deg.png")
    # pressure field around the spray root (largest pressure of a mid-run frame), read with MDAnalysis
    frames = plots.read_dump(out / "snap.dump", columns=("c_st[1]", "i_rsph_apr") if a.levels else ("c_st[1]",))
    mid = frames[len(frames) // 2]
    k = int(np.argmax(mid["c_st[1]"]))
    plots.pressure_snapshot(mid, out / "spray_root.png", centre=mid["x"][k, :2], half=12 * a.dx,
                            title=f"pressure near the spray root, frame {mid['frame']} of {len(frames)}, "
                                  f"dx = {a.dx*1e3:g} mm")
    tip = plots.jet_tip(frames)
    print(f"plot: {out / 'spray_root.png'}; jet tip height at the last frame {tip[-1, 2]*1e3:.1f} mm")
    return finish(checks, a.report)


if __name__ == "__main__":
    sys.exit(main())
