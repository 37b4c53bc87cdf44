"""Restart files and write_data/read_data round trips keep the particle state."""
import numpy as np

from conftest import open_lammps, run_dambreak, state

FIXES = """
neighbor 0.02 bin
neigh_modify delay 0 every 1 check yes exclude type 2 2
fix int all rsph/integrate eos 1 1000 $(10*sqrt(9.81*2)) 7 0 wall 2 gravity 0 -9.81 0
fix shift water rsph/shift
"""


def continued_from_restart(tmp_path, variables=None):
    """The dam break run 100 steps, a restart file written, 100 steps more (a); and the same 100
    steps from that file in a fresh instance (b)."""
    L = run_dambreak({"nx": 10, "nrun": 100, "out": tmp_path, **(variables or {})})
    L.command(f"write_restart {tmp_path}/db.restart")
    L.command("run 100")
    a = state(L)
    L.close()
    L = open_lammps()
    L.command(f"read_restart {tmp_path}/db.restart")
    L.commands_string(FIXES)
    L.command("run 100")
    b = state(L)
    L.close()
    return a, b


def test_restart_continues_identically(tmp_path):
    a, b = continued_from_restart(tmp_path)
    assert np.array_equal(a["id"], b["id"])
    for k in ("x", "v", "rho", "vol", "m"):
        np.testing.assert_allclose(b[k], a[k], rtol=1e-12, atol=1e-14, err_msg=k)


def test_data_file_round_trip(tmp_path):
    L = run_dambreak({"nx": 10, "nrun": 50, "out": tmp_path})
    L.command(f"write_data {tmp_path}/db.data pair ij")
    a = state(L)
    L.close()
    L = open_lammps()
    L.commands_string("units si\ndimension 2\nboundary f f p\natom_style rsph\n")
    L.command(f"read_data {tmp_path}/db.data")
    b = state(L)
    L.close()
    # write_data prints 16 significant digits: equal to the last printed digit
    for k in ("x", "v", "rho", "vol"):
        np.testing.assert_allclose(b[k], a[k], rtol=1e-15, atol=1e-18, err_msg=k)
    # the data file carries rho and V; the mass follows as m = rho V
    np.testing.assert_allclose(b["m"], a["m"], rtol=2e-15)


def test_restart_keeps_the_dissipation_limiter(tmp_path):
    from conftest import periodic_box
    fix = "fix int all rsph/integrate eos 1 1000 20 7 0"
    L = open_lammps()
    periodic_box(L)
    L.command("pair_style rsph dissipation limited")
    L.command("pair_coeff * * 0.01")
    L.command("run 50")
    L.command(f"write_restart {tmp_path}/p.restart")
    L.command("run 50")
    a = state(L)
    L.close()
    runs = {}
    for name, pair in (("restored", ""), ("acoustic", "pair_style rsph\npair_coeff * * 0.01")):
        L = open_lammps()
        L.command(f"read_restart {tmp_path}/p.restart")
        L.commands_string(pair + "\n" + fix)
        L.command("run 50")
        runs[name] = state(L)
        L.close()
    for k in ("x", "v", "rho", "vol", "m"):
        np.testing.assert_allclose(runs["restored"][k], a[k], rtol=1e-12, atol=1e-14, err_msg=k)
    # the flag matters here: the same restart run with the acoustic solver goes elsewhere
    assert np.abs(runs["acoustic"]["v"] - a["v"]).max() > 1e-6


def test_restart_keeps_the_wall_state(tmp_path):
    """pair rsph wallstate (here particle, not the default) rides in the restart file: the dam
    break continued from it follows the run that wrote it, and a run without the keyword does not (the water running
    along the floor has a normal velocity gradient at the wall, so the flag matters there)."""
    a, b = continued_from_restart(tmp_path, {"limiter": "minmod wallstate particle"})
    L = run_dambreak({"nx": 10, "nrun": 200, "out": tmp_path})
    c = state(L)
    L.close()
    for k in ("x", "v", "rho", "vol", "m"):
        np.testing.assert_allclose(b[k], a[k], rtol=1e-12, atol=1e-14, err_msg=k)
    assert np.abs(c["v"] - a["v"]).max() > 1e-6
