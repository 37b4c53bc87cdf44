"""mpirun -np 2 gives the serial particle states to 1e-10 after 500 dam-break
steps; newton off gives the newton-on states."""
import numpy as np
from conftest import run_dambreak, run_dambreak_lmp, state


def read_dump(path):
    d = np.loadtxt(path, skiprows=9)
    return d[np.argsort(d[:, 0])]


def run_lmp(nprocs, out):
    run_dambreak_lmp(nprocs, out, {"nx": 25, "nrun": 500})
    return read_dump(out / "final_25.dump")


def compare(a, b, rtol):
    assert np.array_equal(a[:, 0], b[:, 0])
    # columns: id x y vx vy rho p lambda; compare x, v against their scales, rho relative
    x_scale, v_scale = 1.0, np.abs(a[:, 3:5]).max()
    assert np.abs(b[:, 1:3] - a[:, 1:3]).max() <= rtol * x_scale
    assert np.abs(b[:, 3:5] - a[:, 3:5]).max() <= rtol * v_scale
    assert np.abs(b[:, 5] / a[:, 5] - 1).max() <= rtol


def test_mpi_np2_equals_serial(tmp_path):
    serial = run_lmp(1, tmp_path / "np1")
    mpi = run_lmp(2, tmp_path / "np2")
    # the flow really developed: the front moved by several particle spacings
    assert serial[:, 1].max() > 1.2
    compare(serial, mpi, 1e-10)


def test_newton_off_equals_newton_on(tmp_path):
    runs = []
    for newton in ("on", "off"):
        L = run_dambreak({"nx": 10, "nrun": 200, "out": tmp_path}, pre=[f"newton {newton}"])
        assert L.extract_setting("newton_pair") == (1 if newton == "on" else 0)
        runs.append(state(L))
        L.close()
    a, b = runs
    for k in ("x", "v", "rho", "vol", "m"):
        np.testing.assert_allclose(b[k], a[k], rtol=1e-10, atol=1e-12, err_msg=k)
