"""Run under 'mpirun -np 2': the Python driver with mpi4py, fields as numpy arrays
on each rank, reductions equal LAMMPS's own global sums."""
import sys
from pathlib import Path

import numpy as np
from mpi4py import MPI

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples" / "python_driver"))
import drive  # noqa: E402


def test_driver_under_mpi(tmp_path_factory):
    comm = MPI.COMM_WORLD
    out = comm.bcast(str(tmp_path_factory.mktemp("drv")) if comm.rank == 0 else None)
    hist, natoms = drive.main(nx=10, chunks=3, steps=30, out=out)
    assert comm.size == 2
    for h in hist:
        assert h["natoms"] == natoms                       # every particle on exactly one rank
        assert abs(h["mass"] - h["fix_mass"]) <= 1e-12 * h["mass"]
    assert abs(hist[-1]["mass"] - hist[0]["mass"]) <= 1e-12 * hist[0]["mass"]
    assert hist[-1]["front"] > hist[0]["front"]            # the flow moves
    assert np.isfinite([h["front"] for h in hist]).all()
