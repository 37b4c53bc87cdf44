"""Speed of a refined run: the 10 deg ditching scene at 5 levels (examples/ditching, dx_min =
3.125 mm), a few hundred steps from a start this script writes once (out/bench/refined/start,
kept; delete it after a change of the scene or of the restart format), on 1 and 2 ranks.

Reported per case: particle-steps/s per core, the share of LAMMPS's timers (Pair, Neigh, Comm,
Modify) and the neighbour-list builds per step, for the scene's settings ("today") and for
each variant given (--variant 'name: extra run.py arguments').

    python bench/refined.py [--steps 300] [--np 1 2] [--repeat 2] [--variant "skin1: --skin 1.0"]

Each case is the fastest of --repeat runs (the machine is shared: noise only slows a run down).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from riemannsph.scenes import newest_restart  # noqa: E402
from riemannsph.scenes.record import restart_step  # noqa: E402

RUN = ROOT / "examples" / "ditching" / "run.py"
SCENE = ["--alpha", "10", "--levels", "5"]
START_T = 0.0025          # s: the trailing edge in and the root a few cm along the face


def ditching(args, nprocs, log):
    cmd = [sys.executable, str(RUN)] + SCENE + args + ["--report", os.devnull]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe"] + cmd
    env = dict(os.environ, RSPH_PROGRESS="0")
    with open(log, "w") as f:
        subprocess.run(cmd, check=True, stdout=f, stderr=subprocess.STDOUT, env=env, timeout=3600)


def thermo_time(log_text, step):
    """simulated time and dt at a thermo step of a log"""
    for line in log_text.splitlines():
        f = line.split()
        if len(f) >= 4 and f[0] == str(step):
            try:
                return float(f[1]), float(f[3])
            except ValueError:
                pass
    raise RuntimeError(f"step {step} not in the log's thermo output")


def last_loop(text):
    loop = re.findall(r"Loop time of ([\d.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)[-1]
    share = {}
    for name in ("Pair", "Neigh", "Comm", "Modify"):
        share[name] = float(re.findall(rf"^{name}\s*\|.*\|\s*([\d.]+)\s*$", text, re.M)[-1]) / 100
    builds = int(re.findall(r"Neighbor list builds = (\d+)", text)[-1])
    nprocs, steps, natoms = int(loop[1]), int(loop[2]), int(loop[3])
    return dict(loop_s=float(loop[0]), nprocs=nprocs, steps=steps, natoms=natoms,
                particle_steps_per_s_per_core=natoms * steps / float(loop[0]) / nprocs,
                builds_per_step=builds / steps, share=share)


def start(out):
    if not any((out / n).is_file() for n in ("restart.a", "restart.b")):
        print(f"writing the start ({START_T * 1e3:g} ms of the 10 deg, 5-level ditching run; once) in {out}",
              flush=True)
        ditching(["--tend", str(START_T), "--restart-every", "400", "--out", str(out)], 1, out.parent / "start.txt")
    rs = newest_restart(out)
    return rs, restart_step(rs)


def timed(start_dir, restart, step, steps, nprocs, extra):
    with tempfile.TemporaryDirectory() as d:
        run = Path(d) / "run"
        shutil.copytree(start_dir, run)
        t0, dt = thermo_time((run / "log.lammps").read_text(), step)
        ditching(["--out", str(run), "--resume", str(run / Path(restart).name),
                  "--tend", f"{t0 + steps * dt:.10g}"] + extra, nprocs, Path(d) / "out.txt")
        return last_loop((run / "log.lammps").read_text())


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--np", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--variant", action="append", default=[],
                    help="'name: run.py arguments' run beside the scene's own settings")
    ap.add_argument("--out", default=str(ROOT / "out" / "bench" / "refined"))
    a = ap.parse_args(argv)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    restart, step = start(out / "start")
    cases = [("today", [])] + [(v.split(":", 1)[0].strip(), v.split(":", 1)[1].split()) for v in a.variant]
    res = {"scene": "examples/ditching/run.py " + " ".join(SCENE), "start_step": step, "steps": a.steps, "cases": {}}
    print("| settings | ranks | particles | particle-steps/s per core | Pair | Neigh | Comm | Modify | list builds per step |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, extra in cases:
        for n in a.np:
            r = min((timed(out / "start", restart, step, a.steps, n, extra) for _ in range(a.repeat)),
                    key=lambda q: q["loop_s"])
            res["cases"][f"{name}/np{n}"] = dict(r, args=" ".join(extra))
            s = r["share"]
            print(f"| {name} | {n} | {r['natoms']} | {r['particle_steps_per_s_per_core']:.3g} | {100 * s['Pair']:.0f}% | "
                  f"{100 * s['Neigh']:.0f}% | {100 * s['Comm']:.0f}% | {100 * s['Modify']:.0f}% | {r['builds_per_step']:.2f} |",
                  flush=True)
    (out / "refined.json").write_text(json.dumps(res, indent=1))
    print(f"written {out / 'refined.json'}")


if __name__ == "__main__":
    sys.exit(main())
