"""The scheme's description (rsph_scheme.h): each style registers its part when it is made and
takes it back when it is deleted, one description per LAMMPS instance."""
import numpy as np
from conftest import open_lammps, periodic_box, state
from test_apr import tank
from test_body_probe import BASE


def sound_speed(L):
    L.command("compute st all rsph/atom")
    L.command("run 0")
    n = L.extract_global("nlocal")
    c = np.array(L.numpy.extract_compute("st", 1, 2)[:n, 2])
    L.command("uncompute st")
    return c


def test_each_instance_reads_its_own_eos():
    # at rho = rho0 the sound speed is c0: each instance reads the EOS of its own fix, not one
    # left by the instance before it (the runner loads the plugin into one instance at a time)
    for c0 in (20.0, 40.0):
        L = open_lammps()
        periodic_box(L, c0=c0)
        c = sound_speed(L)
        L.close()
        assert np.all(c == c0)


def transport_minus_v(L):
    n = L.extract_global("nlocal")
    return np.array(L.numpy.extract_atom("vest")[:n, :2]) - np.array(L.numpy.extract_atom("v")[:n, :2])


def test_unfix_shift_leaves_the_force_evaluation(lmp):
    # without walls a force evaluation (run 0) makes the transport velocity v plus the shift:
    # v itself once the shift is gone
    periodic_box(lmp, extra="\nfix shift all rsph/shift")
    lmp.command("run 5")
    lmp.command("run 0")
    assert np.abs(transport_minus_v(lmp)).max() > 1e-6
    lmp.command("unfix shift")
    lmp.command("run 5")
    lmp.command("run 0")
    assert np.all(transport_minus_v(lmp) == 0.0)


def test_unfix_body_and_apr_between_runs():
    # the pair style stops reading the deleted body and refinement: the runs go on, finite
    L = open_lammps()
    L.commands_string(BASE + "fix body plate rsph/body vel 0 -0.5 0\nrun 5\nunfix body\nrun 5\n")
    s = state(L)
    L.close()
    assert np.isfinite(s["x"]).all() and np.isfinite(s["rho"]).all()
    L = open_lammps()
    tank(L, nx=10, boxes=((0.3, 0.7, 0.2, 0.6),))
    L.command("run 10")
    assert L.extract_fix("apr", 0, 1, 0) > 0            # mothers were split
    L.command("unfix apr")
    L.command("run 10")
    s = state(L)
    L.close()
    assert np.isfinite(s["x"]).all() and np.isfinite(s["rho"]).all() and (s["rho"] > 0).all()
