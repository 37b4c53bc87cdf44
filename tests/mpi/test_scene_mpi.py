"""Under 'mpirun -np 2': a plate scene built and run through mpi4py."""
import sys
from pathlib import Path

import numpy as np
from mpi4py import MPI

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
from riemannsph import probes  # noqa: E402
from riemannsph.scenes import PlateScene  # noqa: E402


def test_plate_scene_under_mpi(tmp_path_factory):
    comm = MPI.COMM_WORLD
    out = comm.bcast(str(tmp_path_factory.mktemp("plate")) if comm.rank == 0 else None)
    sc = PlateScene(dx=0.02, width=2.0, depth=1.0, probes=[0.1, 0.2, 0.3, 0.4, 0.5], out=out)
    r = sc.run(comm=comm)
    assert r["finite"] and r["inside"] == 0
    comm.Barrier()
    t, P = probes.read_probes(Path(out) / "probes.dat")
    assert P.shape[1] == 5 and np.isfinite(P).all()
    tp, pk = probes.peak_times(t, P)
    assert np.all(np.diff(tp[1:]) > 0)          # the peak travels along the plate
    assert pk.min() > 1e5                        # every probe got wet


def test_refined_plate_scene_under_mpi(tmp_path_factory):
    # two levels riding on the plate on 2 ranks: no fluid in the plate, the peak travels along
    # the plate, and the refinement followed it. 
    comm = MPI.COMM_WORLD
    out = comm.bcast(str(tmp_path_factory.mktemp("plate_apr")) if comm.rank == 0 else None)
    sc = PlateScene(dx=0.01, levels=2, width=2.0, depth=1.0, probes=[0.1, 0.2, 0.3, 0.4, 0.5], out=out,
                    balance=False)
    r = sc.run(comm=comm)
    assert r["finite"] and r["inside"] == 0
    assert r["apr"][0] > 0 and r["apr"][2 + 2 * 2] > 0     # daughters exist, level 2 is active
    comm.Barrier()
    t, P = probes.read_probes(Path(out) / "probes.dat")
    # leave out the acoustic transient of the first contact (t < 0.5 ms, before the spray root
    # reaches the first probe at 1.7 ms): at this coarse dx0 it can match the root's peak
    tp, pk = probes.peak_times(t, np.where(t[:, None] > 5e-4, P, 0.0))
    assert np.all(np.diff(tp[1:]) > 0)
    assert pk.min() > 1e5


def test_refined_plate_scene_balanced_equals_unbalanced(tmp_path_factory):
    # fix balance (recursive bisection, every 100 steps) with refinement riding on the plate:
    # the ranks hold even shares, and the probes read what the brick decomposition reads
    comm = MPI.COMM_WORLD
    res, sig = [], []
    for bal in (0, 100):
        out = comm.bcast(str(tmp_path_factory.mktemp(f"plate_apr_bal{bal}")) if comm.rank == 0 else None)
        sc = PlateScene(dx=0.01, levels=2, width=2.0, depth=1.0, probes=[0.1, 0.2, 0.3, 0.4, 0.5], out=out,
                        balance=bal)
        res.append(sc.run(comm=comm))
        comm.Barrier()
        sig.append(probes.read_probes(Path(out) / "probes.dat"))
    assert res[0]["steps"] == res[1]["steps"] and res[0]["natoms"] == res[1]["natoms"]
    assert res[1]["imbalance"] < 1.1 < res[0]["imbalance"]
    (t0, P0), (t1, P1) = sig
    assert np.array_equal(t0, t1)
    # the probe file holds 8 digits; the sums run in another order on the other decomposition
    assert np.abs(P1 - P0).max() < 1e-6 * np.abs(P0).max()
