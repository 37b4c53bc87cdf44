"""fix rsph/shift: it regularises a disordered particle set, keeps mass and
momentum, and never pushes particles out through a free surface."""
import numpy as np

from conftest import open_lammps, periodic_box, state


def disorder(L):
    n = L.extract_global("nlocal")
    lam = L.numpy.extract_compute("st", 1, 2)[:n, 1]
    return float(np.mean(np.abs(1.0 - lam)))


def run_box(shift):
    L = open_lammps()
    periodic_box(L, n=16, jitter=0.25, vel=1.0)
    L.command("compute st all rsph/atom")
    if shift:
        L.command("fix shift all rsph/shift")
    L.command("run 0")
    d0 = disorder(L)
    L.command("run 300")
    d1 = disorder(L)
    s = state(L)
    L.close()
    return d0, d1, s


def test_shifting_regularises_the_particles():
    d0, d_plain, _ = run_box(False)
    d0s, d_shift, _ = run_box(True)
    assert d0 == d0s
    assert d_shift < 0.5 * d_plain, (d0, d_plain, d_shift)


SLAB = """
units si
dimension 2
boundary p f p
atom_style rsph
atom_modify map array
lattice sq 0.01 origin 0.5 0.5 0
region box block 0 30 -5 30 -0.5 0.5
create_box 1 box
region slab block 0 30 0 15 -0.5 0.5
create_atoms 1 region slab
displace_atoms all random 0.002 0.002 0 7 units box
variable vx atom 1.0*sin(2*PI*y/0.15)
variable vy atom 0.5*sin(2*PI*x/0.3)*cos(PI*y/0.15)
velocity all set v_vx v_vy NULL
set group all sph/rho 1000
set group all volume 1e-4
pair_style rsph
pair_coeff * * 0.01
neighbor 0.003 bin
fix int all rsph/integrate eos 1 1000 20 7 0
compute st all rsph/atom
"""


def surface_rise(shift):
    L = open_lammps()
    L.commands_string(SLAB)
    if shift:
        L.command("fix shift all rsph/shift")
    L.command("run 0")
    y0 = state(L)["x"][:, 1]
    L.command("run 200")
    s = state(L)
    L.close()
    return y0, s


def test_shifting_keeps_the_free_surface():
    y0, plain = surface_rise(False)
    _, shifted = surface_rise(True)
    # the same material surface: particles do not leave through the top or bottom
    top_plain, top_shift = plain["x"][:, 1].max(), shifted["x"][:, 1].max()
    bot_plain, bot_shift = plain["x"][:, 1].min(), shifted["x"][:, 1].min()
    assert abs(top_shift - top_plain) < 0.2 * 0.01, (top_plain, top_shift)
    assert abs(bot_shift - bot_plain) < 0.2 * 0.01, (bot_plain, bot_shift)
    # and the shift was active in the bulk
    assert np.abs(shifted["x"][:, 1] - plain["x"][:, 1]).max() > 1e-4    # y: x wraps around


def test_uref_overrides_mach_in_either_order():
    def run(args):
        L = open_lammps()
        periodic_box(L, n=12, jitter=0.25, vel=1.0)
        L.command(f"fix shift all rsph/shift {args}")
        L.command("run 40")
        s = state(L)
        L.close()
        return s
    a, b, m = run("uref 0.5 mach 0.3"), run("mach 0.3 uref 0.5"), run("mach 0.3")
    assert np.array_equal(a["x"], b["x"])
    assert np.abs(a["x"] - m["x"]).max() > 1e-9      # and uref does change the shift
