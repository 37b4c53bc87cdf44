#!/usr/bin/env python3
"""What the sensor's width does to a ditching run's peaks: the sensor averages against the point
values at the sensors' centres (fix rsph/probe writes both), probe by probe, and U_P from each.

    python scripts/sensor_width.py RUNDIR [RUNDIR ...] [--alpha 4] [--chord 1] [--after MS] [--plot FILE]

Per probe the root has passed: how late the sensor's peak comes after the point value's, and the
two peak C_p. Then U_P from each over the probes run.py's fit takes (root_so_far's rule), and over
the common probes. --after: only probes whose peak comes after this time (ms), e.g. a run resumed
with another --sensor, whose earlier record is of the old one.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from riemannsph import probes  # noqa: E402
from riemannsph.plots import save_figure  # noqa: E402
from root_so_far import root_so_far  # noqa: E402


def compare(rundir, alpha, chord, after, hold=2e-4):
    """Per-probe point and sensor peaks of one run, over the probes both have passed after 'after'"""
    path = Path(rundir) / "probes.dat"
    pt, sn = (root_so_far(path, alpha, hold, point=p, chord=chord) for p in (True, False))
    if np.array_equal(pt["cp"], sn["cp"]) and np.array_equal(pt["tp"], sn["tp"]):
        raise SystemExit(f"{rundir}: the file has no sensor columns (run with --sensor D > 0)")
    both = pt["use"] & sn["use"] & (pt["tp"] > after)
    fit = lambda r: probes.propagation_speed(r["s"][both], r["tp"][both]) if both.sum() >= 3 else (np.nan, np.nan)  # noqa: E731
    return dict(s=pt["s"][both], delay=(sn["tp"] - pt["tp"])[both], cp_point=pt["cp"][both],
                cp_sensor=sn["cp"][both], U_P_point=fit(pt), U_P_sensor=fit(sn), t_end=pt["t_end"])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--alpha", type=float, default=10.0, help="pitch (deg): sets the first-contact mask")
    ap.add_argument("--chord", type=float, default=1.0, help="the runs' --chord (m): the fits stop at 0.8 chord")
    ap.add_argument("--after", type=float, default=0.0, help="only peaks after this time (ms)")
    ap.add_argument("--plot", default=None, help="write the delays and peaks against s to this PNG")
    a = ap.parse_args(argv)
    res = {}
    for run in a.runs:
        r = res[run] = compare(run, a.alpha, a.chord, a.after * 1e-3)
        print(f"{run}: record to {r['t_end'] * 1e3:.3f} ms, {len(r['s'])} probes passed by both")
        print("   s [m]   sensor peak after the point's [us]   C_p point   C_p sensor")
        for s, d, cp, cs in zip(r["s"], r["delay"], r["cp_point"], r["cp_sensor"]):
            print(f"  {s:6.3f}  {d * 1e6:+10.1f}  {cp:20.2f}  {cs:10.2f}")
        (up, sd), (us, ss) = r["U_P_point"], r["U_P_sensor"]
        if np.isfinite(up):
            print(f"  U_P over {r['s'][0]:g}-{r['s'][-1]:g} m: point {up:.2f} +- {sd:.2f}, sensor {us:.2f} +- {ss:.2f} m/s "
                  f"({100 * (us / up - 1):+.1f}%)")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
        for k, (run, r) in enumerate(res.items()):
            c = f"C{k}"
            ax[0].plot(r["s"], r["delay"] * 1e6, "o-", color=c, label=Path(run).name)
            ax[1].plot(r["s"], r["cp_sensor"], "o-", color=c, label=f"{Path(run).name}: sensor")
            ax[1].plot(r["s"], r["cp_point"], "x--", color=c, lw=0.8, label=f"{Path(run).name}: point")
        ax[0].axhline(0.0, color="k", lw=0.5)
        ax[0].set_xlabel("s [m]")
        ax[0].set_ylabel("sensor peak after the point value's [us]")
        ax[1].set_xlabel("s [m]")
        ax[1].set_ylabel("peak C_p")
        for x in ax:
            x.legend(fontsize=7)
            x.grid(alpha=0.3)
        fig.suptitle(f"sensor averages against point values, {a.alpha:g} deg", fontsize=10)
        save_figure(fig, a.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
