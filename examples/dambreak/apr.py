"""2D dam break with one refinement level in a box along the floor (fix rsph/apr):
the surge front of the refined run (a/dx = 25 outside the box, 50 inside) is checked
against the uniform run at the fine spacing (a/dx = 50): mean |Z_apr - Z_50|/Z_50 for
T <= 3 within 2%. Prints the particle counts, run times and the active-mass balance
(refinement is not conservative where the flow crosses a level interface)."""
import argparse
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "python"))
sys.path.insert(0, str(HERE))
from riemannsph.checks import Check, finish  # noqa: E402
from riemannsph.plots import save_figure  # noqa: E402
from run import TMAX, simulate  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--nx", type=int, default=25, help="a/dx outside the refinement box")
    ap.add_argument("--out", default=str(ROOT / "out" / "dambreak_apr"))
    ap.add_argument("--report", default=str(ROOT / "out" / "examples.json"))
    a = ap.parse_args(argv)
    out = Path(a.out)
    ref = simulate(2 * a.nx, out / "uniform")
    apr = simulate(a.nx, out / "apr", apr=1)
    Zr = np.interp(apr["T"], ref["T"], ref["Z"])
    sel = (apr["T"] > 0.3) & (apr["T"] <= TMAX)
    err = float(np.mean(np.abs(apr["Z"][sel] - Zr[sel]) / Zr[sel]))
    drift = abs(apr["mass"] / apr["mass0"] - 1)
    note = (f"uniform a/dx={2 * a.nx}: {ref['natoms']} particles, {ref['wall']:.1f} s; refined: "
            f"{apr['natoms']} particles (incl. passive), {apr['wall']:.1f} s")
    common = dict(wall_s=apr["wall"], particles=apr["natoms"], steps=apr["steps"])
    checks = [
        Check("dambreak_apr", f"front vs uniform a/dx={2 * a.nx}, T<=3", err, 0.0, 0.02, "max", **common,
              note=note),
        Check("dambreak_apr", "active mass drift (relative)", drift, 0.0, 0.01, "max", **common,
              note="flow through a level interface: not exactly conservative"),
    ]
    for c in checks:
        print(c.line(), flush=True)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(ref["T"], ref["Z"], "k-", label=f"uniform a/dx = {2 * a.nx}")
    ax.plot(apr["T"], apr["Z"], "r--", label=f"a/dx = {a.nx} + 1 level along the floor")
    ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
    ax.set_ylabel("Z = x_front / a")
    ax.set_xlim(0, TMAX)
    ax.legend()
    save_figure(fig, out / "dambreak_apr.png")
    return finish(checks, a.report)


if __name__ == "__main__":
    sys.exit(main())
