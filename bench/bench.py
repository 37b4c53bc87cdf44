"""Cost of pair rsph against LAMMPS's own pair sph/taitwater (+ fix sph) on the
same particles with the same cutoff (hence the same neighbour count), run in
one command so that machine noise hits both alike.

Reported per case: particle-steps/s, force evaluations/s, pair interactions/s
(half-list pairs inside the cutoff per second), neighbours per particle,
memory per particle (LAMMPS's count, which includes pair rsph's own arrays), and the cost ratio rsph/taitwater per pair interaction
(per force evaluation: the default RK2 step makes 2 of them, RK4 4) and per time step.

    python bench.py [--np 1] [--steps2d 200] [--steps3d 60] [--out out/bench.json]
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LMP = os.environ.get("RSPH_LMP", "lmp")
PLUGIN = os.environ.get("RSPH_PLUGIN", str(ROOT / "build" / "riemannsphplugin.so"))

COMMON = """
units si
dimension {dim}
boundary p p p
atom_modify map array
lattice {lat} {dx}
region box block 0 {n} 0 {n} {zr}
create_box 1 box
create_atoms 1 box
{massline}
displace_atoms all random {jit} {jit} {jitz} 4321 units box
variable vx atom 0.5*sin(2*PI*y/{L})
variable vy atom 0.5*cos(2*PI*x/{L})
velocity all set v_vx v_vy NULL
set group all sph/rho 1000
neighbor {skin} bin
neigh_modify delay 0 every 1 check yes
thermo {steps}
"""

RSPH = """
plugin load {plugin}
atom_style rsph
""" + COMMON + """
set group all volume {vol}
pair_style rsph support {support}
pair_coeff * * {dx}
fix int all rsph/integrate eos 1 1000 {c0} 7 0 {scheme}
fix shift all rsph/shift
run 0
run {steps}
"""

TAIT = """
atom_style sph
""" + COMMON + """
pair_style sph/taitwater
pair_coeff * * 1000 {c0} 0.01 {cut}
fix sph all sph
timestep {dt}
run 0
run {steps}
"""


def parse_log(text):
    loop = re.findall(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)[-1]
    pair = re.findall(r"^Pair\s*\|\s*([\d.eE+-]+)\s*\|\s*([\d.eE+-]+)", text, re.M)[-1]
    neigh = re.findall(r"Total # of neighbors = (\d+)", text)[-1]
    mem = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = [\d.]+ \| ([\d.]+) \|", text)[-1]
    return dict(loop=float(loop[0]), nprocs=int(loop[1]), steps=int(loop[2]), natoms=int(loop[3]),
                pair=float(pair[1]), half_neighbours=int(neigh), mem_mb_per_rank=float(mem))


def run(script, nprocs):
    with tempfile.TemporaryDirectory() as d:
        inp, log = Path(d) / "in.bench", Path(d) / "log.bench"
        inp.write_text(script)
        cmd = [LMP, "-in", str(inp), "-log", str(log), "-screen", "none", "-nocite"]
        if nprocs > 1:
            cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe"] + cmd
        subprocess.run(cmd, check=True, timeout=1800)
        return parse_log(log.read_text())


def best(script, nprocs, repeat):
    """Fastest of 'repeat' runs: the machine is shared, noise only ever slows a run down."""
    runs = [run(script, nprocs) for _ in range(repeat)]
    return min(runs, key=lambda r: r["loop"])


def case(dim, n, steps, nprocs, scheme, repeat):
    dx = 0.01
    support = 4.0 if dim == 2 else 3.0
    cut = support * dx
    c0 = 20.0
    p = dict(dim=dim, lat="sq" if dim == 2 else "sc", dx=dx, n=n, L=n * dx,
             zr="-0.5 0.5" if dim == 2 else f"0 {n}", jit=0.1 * dx, jitz=0.1 * dx if dim == 3 else 0,
             skin=0.3 * dx, steps=steps, plugin=PLUGIN, vol=dx ** dim, support=support, c0=c0,
             cut=cut, mass=1000 * dx ** dim, dt=0.375 * cut / c0 / 2,
             scheme=f"scheme {scheme}" if scheme else "")
    r = best(RSPH.format(massline="", **p), nprocs, repeat)
    t = best(TAIT.format(massline=f"mass 1 {p['mass']}", **p), nprocs, repeat)
    evals = {"rk4": 4, "rk2": 2, "euler": 1}[scheme or "rk2"]
    out = {}
    for name, res, ne in (("rsph", r, evals), ("taitwater", t, 1)):
        step_s = res["loop"] / res["steps"]
        out[name] = dict(
            natoms=res["natoms"], steps=res["steps"], evals_per_step=ne,
            particle_steps_per_s=res["natoms"] / step_s,
            particle_evals_per_s=res["natoms"] * ne / step_s,
            pair_interactions_per_s=res["half_neighbours"] * ne / step_s,
            neighbours_per_particle_full=2 * res["half_neighbours"] / res["natoms"],
            pair_fraction=res["pair"] / res["loop"],
            bytes_per_particle=res["mem_mb_per_rank"] * 1048576 * res["nprocs"] / res["natoms"])
    out["ratio_per_pair_interaction"] = (out["taitwater"]["pair_interactions_per_s"] /
                                         out["rsph"]["pair_interactions_per_s"])
    out["ratio_per_step"] = out["taitwater"]["particle_steps_per_s"] / out["rsph"]["particle_steps_per_s"]
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--n2d", type=int, default=120)
    ap.add_argument("--n3d", type=int, default=26)
    ap.add_argument("--steps2d", type=int, default=100)
    ap.add_argument("--steps3d", type=int, default=30)
    ap.add_argument("--scheme", default="rk2")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "out" / "bench.json"))
    a = ap.parse_args(argv)
    res = {"nprocs": a.np, "scheme": a.scheme,
           "2d": case(2, a.n2d, a.steps2d, a.np, a.scheme, a.repeat),
           "3d": case(3, a.n3d, a.steps3d, a.np, a.scheme, a.repeat)}
    print(f"pair rsph (scheme {a.scheme}, shifting on) against pair sph/taitwater + fix sph, "
          f"{a.np} rank(s), same particles and cutoff, best of {a.repeat} runs each")
    print("| case | style | particles | neighbours/particle | particle-steps/s | force evals/s (particles) |"
          " pair interactions/s | bytes/particle | Pair share |")
    print("|---|---|---|---|---|---|---|---|---|")
    for d in ("2d", "3d"):
        for s in ("rsph", "taitwater"):
            q = res[d][s]
            print(f"| {d} | {s} | {q['natoms']} | {q['neighbours_per_particle_full']:.1f} | "
                  f"{q['particle_steps_per_s']:.3g} | {q['particle_evals_per_s']:.3g} | "
                  f"{q['pair_interactions_per_s']:.3g} | {q['bytes_per_particle']:.0f} | {100*q['pair_fraction']:.0f}% |")
    for d in ("2d", "3d"):
        print(f"{d}: cost ratio rsph/taitwater per pair interaction (per force evaluation) = "
              f"{res[d]['ratio_per_pair_interaction']:.2f}  (issue 32: <= 1.5); per time step = "
              f"{res[d]['ratio_per_step']:.2f}  (<= 2.5)")
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(res, indent=1))
    print(f"written {a.out}")


if __name__ == "__main__":
    sys.exit(main())
