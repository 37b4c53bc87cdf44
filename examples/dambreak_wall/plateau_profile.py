#!/usr/bin/env python3
"""The plateau (mean over t sqrt(g/H) in [3, 5.5]) up the downstream wall: the fluid's pressure at the
face and the stress the wall feels (pbody), at 12 heights, each sensor 4.2 mm across and again
15 mm across (one window at every resolution), against the experiment's four sensors.

    python plateau_profile.py --hdx 40 80 160 --np 2     # runs what is not finished in --out, then the plot
    python plateau_profile.py --hdx 40 80 160 --reuse    # the table and plot from the finished runs

Outputs in out/dambreak_wall/profile/: profile.png, profile.json, rsph_N/ (probes.dat, probes_wide.dat).
"""
import argparse
import importlib.util
import json
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
# examples/dambreak_wall/run.py under a name of its own (other examples have a run.py too)
_spec = importlib.util.spec_from_file_location("dambreak_wall_run", HERE / "run.py")
dbw = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(dbw)
from riemannsph.probes import read_probe_columns  # noqa: E402

HEIGHTS = (0.003, 0.0075, 0.015, 0.0225, 0.03, 0.04, 0.05, 0.065, 0.08, 0.1, 0.13, 0.16)
WIDE = 0.015


def run_profile(hdx, out, nprocs=1, reuse=True, H=0.3, tend=8.0):
    """the 12 sensors at both widths (run unless reuse finds the run in out): plateaus per height"""
    dbw.launch(hdx, out, H, tend, nprocs, (("probe_y", " ".join(f"{y:g}" for y in HEIGHTS)), ("nprobe", len(HEIGHTS)),
                                          ("wide", WIDE), ("probeopt", "pbody yes pstar yes")), reuse, desc="profile")
    res = {"hdx": hdx}
    for f, tag in (("probes.dat", ""), ("probes_wide.dat", "_wide")):
        r = read_probe_columns(out / f)
        T = r["t"] * np.sqrt(dbw.G / H)
        for k in ("sensor", "pstar", "pbody"):
            res[k + tag] = [dbw.plateau(T, r[k][:, i]) / (dbw.RHO0 * dbw.G * H) for i in range(len(HEIGHTS))]
    return res


def plot(rows, exp_y, exp_p, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(13, 4.6), sharey=True)
    y = 1000 * np.array(HEIGHTS)
    panels = (("sensor", "fluid pressure at the face, 4.2 mm"), ("pbody", "stress the wall feels, 4.2 mm"),
              ("pbody_wide", "stress the wall feels, 15 mm"))
    for a, (key, title) in zip(ax, panels):
        for r in rows:
            a.plot(r[key], y, "o-", ms=3, label=f"H/dx = {r['hdx']} (R = {4000 * 0.3 / r['hdx']:.1f} mm)")
        a.plot(exp_p, 1000 * np.array(exp_y), "ks", mfc="none", ms=8, label="experiment (one event)")
        a.set(title=title, xlabel="plateau p / ρgH, t sqrt(g/H) in [3, 5.5]")
        a.grid(alpha=0.3)
    ax[0].set_ylabel("height above the floor [mm]")
    ax[0].set_yscale("log")
    ax[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--hdx", type=int, nargs="+", default=[40, 80])
    ap.add_argument("--np", type=int, default=1, help="ranks")
    ap.add_argument("--reuse", action="store_true", help="only read finished runs (none is started)")
    ap.add_argument("--out", default=str(dbw.ROOT / "out" / "dambreak_wall" / "profile"))
    a = ap.parse_args(argv)
    out = Path(a.out)
    rows = []
    for hdx in a.hdx:
        d = out / f"rsph_{hdx}"
        if a.reuse and not dbw.finished(d / "log.lammps"):
            print(f"      H/dx = {hdx}: no finished run in {d}", flush=True)
            continue
        rows.append(run_profile(hdx, d, a.np))
    exp = dbw.experiment()
    exp_p = [dbw.plateau(*exp["p"][k]) for k in range(1, 5)]
    print("height [mm]      " + " ".join(f"{1000 * y:6.1f}" for y in HEIGHTS))
    for key in ("sensor", "pbody", "pbody_wide", "pstar"):
        for r in rows:
            print(f"{key:10s} {r['hdx']:4d}  " + " ".join(f"{v:6.3f}" for v in r[key]))
    print("experiment at 3, 15, 30, 80 mm: " + ", ".join(f"{p:.3f}" for p in exp_p))
    (out / "profile.json").write_text(json.dumps(dict(heights=HEIGHTS, rows=rows, exp_y=dbw.SENSORS_Y, exp_p=exp_p), indent=1))
    plot(rows, dbw.SENSORS_Y, exp_p, out / "profile.png")
    print(f"plot: {out / 'profile.png'}")


if __name__ == "__main__":
    main()
