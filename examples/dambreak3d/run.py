"""3D dam break (coarse): runs, conserves mass to 1e-12, and its surge front stays
within 10% of the 2D run at the same a/dx and the same times T <= 3."""
import argparse
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "python"))
sys.path.insert(0, str(ROOT / "examples" / "dambreak"))
from riemannsph import run_input  # noqa: E402
from riemannsph.checks import Check, finish  # noqa: E402
import run as dambreak2d  # noqa: E402


def simulate3d(nx, out, tend=3.0):
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    log = out / f"log3d_{nx}.lammps"
    print(f"      running 3D dam break a/dx = {nx} (progress: tail -f {log})", flush=True)
    lmp = run_input(HERE / "in.dambreak3d", {"nx": nx, "tend": tend, "out": out}, log=str(log))
    wall = time.perf_counter() - t0
    natoms, steps = lmp.get_natoms(), lmp.extract_global("ntimestep")
    tfinal = lmp.extract_variable("T")
    lmp.close()
    T, Z, M = np.loadtxt(out / f"front3d_{nx}.dat", unpack=True)
    return dict(T=T, Z=Z, M=M, wall=wall, natoms=natoms, steps=steps, tfinal=tfinal)


def plot(r2, r3, nx, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.plot(r2["T"], r2["Z"], label=f"2D, a/dx = {nx}")
    ax.plot(r3["T"], r3["Z"], "--", label=f"3D channel, a/dx = {nx}")
    ref = dambreak2d.reference_points(3.0)
    ax.plot(ref[:, 0], ref[:, 1], "ko", mfc="none", label="Martin & Moyce")
    ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x_{front}/a$")
    ax.legend()
    ax.set_title("dam break: 3D against 2D")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--nx", type=int, default=12)
    ap.add_argument("--out", default=str(ROOT / "out" / "dambreak3d"))
    ap.add_argument("--report", default=str(ROOT / "out" / "examples.json"))
    args = ap.parse_args(argv)
    out = Path(args.out)
    r3 = simulate3d(args.nx, out)
    r2 = dambreak2d.simulate(args.nx, out / "2d")
    T = np.linspace(0.5, 3.0, 26)
    z3, z2 = np.interp(T, r3["T"], r3["Z"]), np.interp(T, r2["T"], r2["Z"])
    dev = float(np.max(np.abs(z3 - z2) / z2))
    mdrift = float(np.max(np.abs(r3["M"] - r3["M"][0])) / r3["M"][0])
    checks = [
        Check("dambreak3d", "max |Z3D-Z2D|/Z2D, T in [0.5,3]", dev, 0.0, 0.10, "max",
              r3["wall"], r3["natoms"], r3["steps"]),
        Check("dambreak3d", "relative mass drift", mdrift, 0.0, 1e-12, "max",
              r3["wall"], r3["natoms"], r3["steps"]),
        Check("dambreak3d", "reached T", float(r3["tfinal"]), 3.0, 0.05, "abs",
              r3["wall"], r3["natoms"], r3["steps"]),
    ]
    for c in checks:
        print(c.line(), flush=True)
    plot(r2, r3, args.nx, out / "dambreak3d_front.png")
    print(f"plot: {out / 'dambreak3d_front.png'}")
    return finish(checks, args.report)


if __name__ == "__main__":
    sys.exit(main())
