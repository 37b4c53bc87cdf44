"""Drive the dam break from Python: the plugin is loaded (and checked) by the
riemannsph runner, the run advances in chunks, and the particle fields are read
as numpy arrays on every rank; with mpi4py the ranks reduce them together.

    python drive.py
    mpirun -np 2 python drive.py
"""
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "python"))
from riemannsph import run_input  # noqa: E402


def main(nx=20, chunks=4, steps=50, out=None):
    try:
        from mpi4py import MPI
        comm = MPI.COMM_WORLD
    except ImportError:
        comm = None
    out = Path(out or HERE.parents[1] / "out" / "python_driver")
    if comm is None or comm.rank == 0:
        out.mkdir(parents=True, exist_ok=True)
    if comm is not None:
        comm.Barrier()
    lmp = run_input(HERE.parents[0] / "dambreak" / "in.dambreak",
                    {"nx": nx, "nrun": 1, "out": out}, comm=comm)
    history = []
    for _ in range(chunks):
        lmp.command(f"run {steps} pre no post no")
        n = lmp.extract_global("nlocal")
        x = lmp.numpy.extract_atom("x")[:n]
        m = lmp.numpy.extract_atom("rmass")[:n]
        t = lmp.numpy.extract_atom("type")[:n]
        fluid = t == 1
        local = np.array([m[fluid].sum(), x[fluid, 0].max(initial=-1e30), n])
        if comm is not None:
            tot = np.array([comm.allreduce(local[0]), comm.allreduce(local[1], op=MPI.MAX),
                            comm.allreduce(local[2])])
        else:
            tot = local
        history.append(dict(step=lmp.extract_global("ntimestep"), time=lmp.extract_global("atime"),
                            mass=tot[0], front=tot[1], natoms=int(tot[2]),
                            fix_mass=lmp.extract_fix("int", 0, 1, 0)))
        if comm is None or comm.rank == 0:
            h = history[-1]
            print(f"step {h['step']:5d}  front x = {h['front']:.4f} m  fluid mass = {h['mass']:.10g} kg"
                  f"  ({h['natoms']} particles on {1 if comm is None else comm.size} ranks)")
    natoms = lmp.get_natoms()
    lmp.close()
    return history, natoms


if __name__ == "__main__":
    main()
