"""fix rsph/body and fix rsph/probe: probe values, force output, bad input."""
import numpy as np
import pytest

import conftest
from conftest import open_lammps

BASE = """
units si
dimension 2
boundary p f p
atom_style rsph
atom_modify map array
lattice sq 0.01 origin 0.5 0.5 0
region box block 0 40 -20 20 -0.5 0.5
create_box 2 box
region water block 0 40 -15 0 -0.5 0.5
region plate block 10 30 0 4 -0.5 0.5
region floor block 0 40 -19 -15 -0.5 0.5
create_atoms 1 region water
create_atoms 2 region plate
create_atoms 2 region floor
group water type 1
group plate region plate
set group all sph/rho 1001
set group all volume 1e-4
pair_style rsph
pair_coeff * * 0.01
neighbor 0.003 bin
neigh_modify exclude type 2 2
fix int all rsph/integrate eos 1 1000 20 7 0 wall 2
"""
PROBE = ("fix pr all rsph/probe body body edge 0.1 0.0 0 tangent 1 0 0 normal 0 -1 0 length 0.2 "
         "probes 3 0.05 0.1 0.15 {opt} file {file}")


def p_eos(rho):
    return 1000 * 20.0**2 / 7 * ((rho / 1000) ** 7 - 1)


def test_probe_reads_a_uniform_pressure(tmp_path):
    L = open_lammps()
    L.commands_string(BASE + "fix body plate rsph/body vel 0 0 0\n"
                      + PROBE.format(opt="diameter 0.03 every 2", file=tmp_path / "p.dat") + "\nrun 0\n")
    vals = [L.extract_fix("pr", 0, 1, k) for k in range(3)]
    L.close()
    np.testing.assert_allclose(vals, p_eos(1001.0), rtol=1e-12)
    d = np.loadtxt(tmp_path / "p.dat")
    assert d.ndim == 1 and d.shape[0] == 1 + 3 + 3         # time, 3 points, 3 sensors


def test_body_force_and_filtered_probe(tmp_path):
    L = open_lammps()
    base = BASE.replace("set group all sph/rho 1001", "set group all sph/rho 1000")
    L.commands_string(base + "fix body plate rsph/body vel 0 -0.5 0\n"
                      + PROBE.format(opt="filter 2000", file=tmp_path / "p.dat") + "\nrun 5\n")
    fy = L.extract_fix("body", 0, 1, 1)
    y = np.array(L.numpy.extract_atom("x")[:L.extract_global("nlocal"), 1])
    t = np.array(L.numpy.extract_atom("type")[:L.extract_global("nlocal")])
    time = L.extract_global("atime")
    L.close()
    # a flat impact: before the edges relieve it (t < half-width / c0 = 5 ms) the face
    # carries about the water-hammer pressure rho c0 U = 10 kPa over 0.2 m
    assert 0.5 * 2000.0 < fy < 1.5 * 2000.0, fy
    d = np.loadtxt(tmp_path / "p.dat")
    assert d.shape[1] == 1 + 3 + 3
    assert d[-1, 0] == pytest.approx(time)
    # trailing moving average over 0.5 ms: the mean of the samples inside the window
    win = d[d[:, 0] >= d[-1, 0] - 1 / 2000.0]
    np.testing.assert_allclose(d[-1, 4:7], win[:, 1:4].mean(axis=0), rtol=1e-6)
    # the plate moved down by 0.5 m/s * time, the probes with it (they read the fluid below)
    plate_top = y[(t == 2) & (y > -0.1)].max()
    assert plate_top == pytest.approx(0.035 - 0.5 * time, abs=1e-9)


def error_of(extra):
    return conftest.error_of(extra, BASE)


def test_probe_not_on_the_face(tmp_path):
    msg = error_of("fix body plate rsph/body vel 0 0 0\n" + PROBE.replace("0.15", "0.25").format(
        opt="", file=tmp_path / "p.dat"))
    assert "is not on the body's face" in msg


def test_missing_velocity_variable():
    msg = error_of("fix body plate rsph/body vel 0 v_nope 0\nrun 0\n")
    assert "velocity variable v_nope does not exist" in msg


def test_sampling_rate_above_step_rate(tmp_path):
    msg = error_of("fix body plate rsph/body vel 0 0 0\n"
                   + PROBE.format(opt="rate 1e9", file=tmp_path / "p.dat") + "\nrun 0\n")
    assert "above the step rate" in msg


def test_scene_refuses_a_body_outside_the_box():
    from riemannsph.scenes import PlateScene
    with pytest.raises(ValueError, match="outside the tank"):
        PlateScene(edge_x=2.0, width=2.0).check_geometry()


def test_small_sensor_warns(tmp_path, capfd):
    L = open_lammps(screen=True)
    L.commands_string(BASE + "fix body plate rsph/body vel 0 0 0\n"
                      + PROBE.format(opt="diameter 0.005", file=tmp_path / "p.dat") + "\nrun 0\n")
    L.close()
    assert "smaller than the particle spacing" in capfd.readouterr().out


def test_body_of_fluid_atoms_is_refused():
    msg = error_of("fix body water rsph/body vel 0 0 0\nrun 0\n")
    assert "non-wall type" in msg
