"""atom_style rsph fields from Python, per-atom pressure, mass = rho V."""
import numpy as np

from conftest import periodic_box, state


def test_fields_are_numpy_views(lmp):
    periodic_box(lmp)
    lmp.command("compute st all rsph/atom")
    lmp.command("run 0")
    s = state(lmp)
    n = lmp.extract_global("nlocal")
    assert n == 144
    np.testing.assert_allclose(s["m"], s["rho"] * s["vol"], rtol=1e-15)
    np.testing.assert_allclose(s["vol"], 1e-4, rtol=1e-15)
    # zero copy: writing through numpy changes LAMMPS's state
    lmp.numpy.extract_atom("vfrac")[0] = 2e-4
    assert lmp.numpy.extract_atom("vfrac")[0] == 2e-4
    # compute rsph/atom: column 1 is the EOS pressure of rho, column 3 the sound speed
    lmp.numpy.extract_atom("rho")[:n] = np.linspace(990.0, 1010.0, n)
    lmp.command("run 0")
    rho = np.array(lmp.numpy.extract_atom("rho")[:n])
    st = lmp.numpy.extract_compute("st", 1, 2)
    p = 1000 * 20.0**2 / 7 * ((rho / 1000) ** 7 - 1)
    np.testing.assert_allclose(st[:, 0], p, rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(st[:, 2], 20.0 * (rho / 1000) ** 3, rtol=1e-12)


def test_lambda_is_one_inside_and_half_at_a_surface(lmp):
    # a periodic slab in x, free surface on top and bottom
    lmp.commands_string("""
units si
dimension 2
boundary p f p
atom_style rsph
lattice sq 0.01 origin 0.5 0.5 0
region box block 0 20 -5 25 -0.5 0.5
create_box 1 box
region slab block 0 20 0 20 -0.5 0.5
create_atoms 1 region slab
set group all sph/rho 1000
set group all volume 1e-4
pair_style rsph
pair_coeff * * 0.01
fix int all rsph/integrate eos 1 1000 20 7 0
compute st all rsph/atom
run 0
""")
    s = state(lmp)
    n = lmp.extract_global("nlocal")
    lam = lmp.numpy.extract_compute("st", 1, 2)[:n, 1]
    y = np.array(lmp.numpy.extract_atom("x")[:n, 1])
    inside = (y > 0.05) & (y < 0.15)
    assert np.all(np.abs(lam[inside] - 1.0) < 5e-3)
    top = y > 0.19
    assert np.all((lam[top] > 0.4) & (lam[top] < 0.6))
    assert s["x"].shape == (400, 3)
