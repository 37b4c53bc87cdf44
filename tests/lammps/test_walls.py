"""Walls: a piston (wall particles moving at U into still water) raises the
pressure behind the acoustic front to the water-hammer value rho0 c0 U; pulled
back, it pulls the water after it unless pair rsph separation lets go."""
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import open_lammps

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from riemannsph.scenes import piston_tube_commands, piston_tube_fixes  # noqa: E402


def piston_tube(lmp, U, dx=0.01, c0=20.0, pair="", restart=None):
    """A 1 m tube of still water between two walls; the left wall (the piston) moves at U.
    Runs until the acoustic front is half way down the tube; returns x, type, p, v, time and
    the water's total volume.
    restart: a file to write the set-up to and read it back from (pair settings included)."""
    fixes = piston_tube_fixes(U, dx, c0)
    lmp.commands_string(piston_tube_commands(dx, pair=pair))
    lmp.commands_string(fixes)
    if restart:                        # a fresh instance (clear would drop the plugin's styles)
        lmp.command(f"write_restart {restart}")
        lmp.close()                    # (one instance with the plugin at a time)
        lmp = open_lammps()
        lmp.commands_string(f"read_restart {restart}\nneighbor {0.3*dx} bin\n"
                            f"neigh_modify exclude type 2 2\n{fixes}")
    t_end = 0.5 * 1.0 / c0             # the front is half way down the tube
    dt = lmp.extract_global("dt")
    lmp.command(f"run {int(t_end / dt)}")
    n = lmp.extract_global("nlocal")
    x = np.array(lmp.numpy.extract_atom("x")[:n, 0])
    t = np.array(lmp.numpy.extract_atom("type")[:n])
    p = np.array(lmp.numpy.extract_compute("st", 1, 2)[:n, 0])   # a copy: lmp may be closed below
    v = np.array(lmp.numpy.extract_atom("v")[:n, 0])
    time = lmp.extract_global("atime")
    volume = np.array(lmp.numpy.extract_atom("vfrac")[:n])[t == 1].sum()
    if restart:
        lmp.close()
    return x, t, p, v, time, volume


# wallstate muscl (the default): the normal velocity at a uniformly moving wall has no gradient to
# reconstruct, so the hammer is the same as with the particle state; a wrong sign or distance in the
# reconstruction would spoil it
@pytest.mark.parametrize("pair", ["", "wallstate particle"])
def test_piston_water_hammer(lmp, pair):
    U, c0 = 0.2, 20.0
    x, t, p, v, time, _ = piston_tube(lmp, U, c0=c0, pair=pair)
    water = t == 1
    xp = U * time                      # piston face
    front = c0 * time
    behind = water & (x > xp + 0.1) & (x < front - 0.1)
    ahead = water & (x > front + 0.1)
    p_hammer = 1000 * c0 * U
    assert behind.sum() > 100
    # exact piston shock of the stiffened EOS: u = sqrt((p - p0)(rho - rho0)/(rho rho0)) = U
    eos = lambda r: 1000 * c0**2 / 7 * ((r / 1000) ** 7 - 1)  # noqa: E731
    lo, hi = 1000.0, 1100.0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if np.sqrt(eos(mid) * (mid - 1000) / (mid * 1000)) < U else (lo, mid)
    p_exact = eos(lo)
    assert 1.015 < p_exact / p_hammer < 1.025        # (gamma+1)/4 U/c0 = 2% above acoustics
    assert abs(p[behind].mean() / p_exact - 1) < 0.005, p[behind].mean() / p_exact
    assert p[behind].std() < 0.01 * p_exact
    assert abs(v[behind].mean() / U - 1) < 0.03
    assert np.abs(p[ahead]).max() < 0.05 * p_hammer     # still water ahead of the front
    assert x[water].min() > xp                         # nothing through the moving wall


@pytest.mark.parametrize("pair, holds, restart", [("", True, False), ("separation 1.0e4", True, False),
                                                  ("separation 0", False, False),
                                                  ("separation 1000", False, False),
                                                  ("separation 1000", False, True),
                                                  ("separation 1.0e4", True, True)])
def test_retreating_piston_pulls_or_separates(lmp, tmp_path, pair, holds, restart):
    """The piston retreats at U: the wall Riemann problem puts a tension of rho0 c0 U = 4000 Pa
    on the water (the star pressure is -rho0 c0 U whatever the water does), and the water
    follows the piston. With separation P >= 4000 Pa the wall still holds; below it the wall
    lets go at once: the water stays exactly at rest (no gravity) and a gap opens. The setting
    goes through a restart file."""
    U, c0 = 0.2, 20.0
    x, t, p, v, time, _ = piston_tube(lmp, -U, c0=c0, pair=pair,
                                   restart=tmp_path / "tube.restart" if restart else None)
    water = t == 1
    xp = -U * time                     # piston face
    near = water & (x < 0.3)           # behind the tension front at c0 t = 0.5 m
    tension = 1000 * c0 * U
    if holds:
        assert abs(-p[near].mean() / tension - 1) < 0.03, p[near].mean()
        assert abs(-v[near].mean() / U - 1) < 0.05, v[near].mean()
        assert x[water].min() - 0.005 < 0.8 * xp         # the water followed the piston (from 0.005)
    else:
        assert np.abs(v[water]).max() < 1e-9 * U
        assert np.abs(p[water]).max() < 1e-9 * tension
        assert x[water].min() == pytest.approx(0.005, abs=1e-12)   # it stayed where it was


def test_accelerating_tank_carries_its_acceleration(lmp):
    """A tank (fix rsph/body, v = a t) accelerating upwards at a = g: the water rests in the tank
    frame under g + a, so the floor pressure is rho (g + a) H; the wall condition continues the
    pressure into the wall with g - a_w."""
    g, a, H, dx = 9.81, 9.81, 1.0, 0.05
    c0 = 20 * (2 * g * H) ** 0.5
    lmp.commands_string(f"""
units si
dimension 2
boundary f f p
atom_style rsph
atom_modify map array
lattice sq {dx} origin 0.5 0.5 0
region box block -5 25 -5 40 -0.5 0.5
create_box 2 box
region water block 0 20 0 20 -0.5 0.5
region outer block -4 24 -4 24 -0.5 0.5
region inner block 0 20 0 INF INF INF side out
region walls intersect 2 outer inner
create_atoms 1 region water
create_atoms 2 region walls
group water type 1
group tank type 2
variable rhoh atom 1000*(1+7*{g + a}*({H}-y)/({c0}^2))^(1/7)
set group water sph/rho v_rhoh
set group tank sph/rho 1000
set group all volume {dx * dx}
pair_style rsph
pair_coeff * * {dx}
neighbor {0.3 * dx} bin
neigh_modify exclude type 2 2
variable vy equal {a}*time
fix int all rsph/integrate eos 1 1000 {c0} 7 0 wall 2 gravity 0 -{g} 0
fix tank tank rsph/body vel 0 v_vy 0
compute st water rsph/atom
run 0
""")
    lmp.command("run 150")
    vr, pf, sl, de = [], [], [], []
    for _ in range(20):                                 # average over the acoustic oscillation
        lmp.command("run 10")
        n = lmp.extract_global("nlocal")
        t = np.array(lmp.numpy.extract_atom("type")[:n])
        y = np.array(lmp.numpy.extract_atom("x")[:n, 1])
        vy = np.array(lmp.numpy.extract_atom("v")[:n, 1])
        p = lmp.numpy.extract_compute("st", 1, 2)[:n, 0]
        time = lmp.extract_global("atime")
        floor = 0.5 * a * time * time                   # the floor face moved with the tank
        w = t == 1
        bottom = w & (y - floor < dx)
        bulk = w & (y - floor > 3 * dx) & (y - floor < H - 3 * dx)
        fit = np.polyfit(y[bulk] - floor, p[bulk], 1)
        vr.append(np.mean(vy[w]) / (a * time))
        pf.append(np.mean(p[bottom] + 1000 * (g + a) * (y[bottom] - floor)) / (1000 * (g + a) * H))
        sl.append(-fit[0] / (1000 * (g + a)))
        de.append(np.mean(p[bottom] - np.polyval(fit, y[bottom] - floor)) / (1000 * (g + a) * H))
    vr, pf, sl, de = map(np.mean, (vr, pf, sl, de))
    # measured: floor 1.0017 with the wall acceleration in the wall condition, 1.021 without
    assert abs(vr - 1) < 0.005, vr                      # the water moves with the tank
    assert abs(pf - 1) < 0.01, pf                       # floor pressure rho (g + a) H
    assert abs(sl - 1) < 0.02, sl                       # hydrostatic gradient of g + a (1.011)
    assert abs(de) < 0.02, de                           # bottom row against the bulk fit (-0.0095)


@pytest.mark.parametrize("U", [0.2, -0.2])
@pytest.mark.parametrize("pair, restart, tol", [("", False, 0.003), ("walldiv mirror", True, 0.003),
                                                ("wallstate particle", True, 0.003),
                                                ("walldiv body", False, None),
                                                ("walldiv body", True, None)])
def test_piston_sweeps_the_water_volume(lmp, tmp_path, U, pair, restart, tol):
    """The water's volume (the sum of the particle volumes, integrated from div v0) changes by the
    volume the piston sweeps, -U t H. With the wall in div v0 as the mirror image of the fluid
    particle (the default), it does to 0.06-0.12%; with the wall particle's own velocity
    (walldiv body) a wall compresses or pulls the first rows at half the rate and 2% of the swept
    volume goes missing. The setting goes through a restart file."""
    x, t, p, v, time, volume = piston_tube(lmp, U, pair=pair,
                                           restart=tmp_path / "tube.restart" if restart else None)
    swept = U * time * 0.1             # tube height H = 0.1 m
    err = (volume - (1.0 * 0.1 - swept)) / swept
    if tol is None:
        assert 0.01 < err < 0.04, err  # the earlier form: the body setting survives the restart
    else:
        assert abs(err) < tol, err


def test_a_wall_acts_on_water_one_spacing_before_it_reaches_it():
    """Contact in SPH is kernel overlap (scripts/wall_gap.py; doc/validation/ditching.md section 6, "The water on
    the face"). A wall at 4.3 m/s meeting still water in contact (first row dx/2 from its face)
    gives the water hammer at once; with the first row 1.5 dx from the face the wall compresses
    that row to about the water hammer within 12 steps, while it is still more than 1.4 dx away and
    moves at only a third of the wall's speed (measured: 1.12 rho0 c0 U, 0.30 U, 1.47 dx)."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))
    from wall_gap import approach
    (_, _, rows0), (_, _, rows) = approach(gap=0.0, steps=12)
    d, v, p = rows[0]
    assert abs(d - 0.5) < 0.01 and abs(v - 1) < 0.02 and abs(p - 1) < 0.02, rows
    (_, _, rows0), (_, _, rows) = approach(gap=1.0, steps=12)
    assert rows0[0][0] == pytest.approx(1.5)
    d, v, p = rows[0]
    assert d > 1.4 and v < 0.5 and p > 0.8, rows


def converging_water_push(pair, a=2.0, dx=0.01):
    """Still-pressure water (p = 0 everywhere) flowing onto a wall at rest with v_x = -a x: the
    x-force on the water at t = 0, per row of the first six and in all."""
    L = open_lammps()
    L.commands_string(piston_tube_commands(dx, far_wall=False, pair=pair))
    L.commands_string(f"variable vx atom -{a}*x\nvelocity water set v_vx NULL NULL")
    L.commands_string(piston_tube_fixes(0.0, dx))
    n = L.extract_global("nlocal")
    x = np.array(L.numpy.extract_atom("x")[:n, 0])
    t = np.array(L.numpy.extract_atom("type")[:n])
    f = np.array(L.numpy.extract_atom("f")[:n, 0])
    L.close()
    w = t == 1
    return np.array([f[w & (abs(x - (k + 0.5) * dx) < 0.1 * dx)].sum() for k in range(6)]), f[w].sum()


def test_wall_state_reconstructed_to_the_midpoint_pushes_less():
    """With p = 0 everywhere the exact force at t = 0 is nil. The wall's mirror Riemann problem
    with the particle's own normal velocity pushes each water particle within the kernel with
    rho c0 u_k (u_k = a x_k); with wallstate muscl the velocity is taken at the pair midpoint,
    which for the first row lies in the face or inside the wall (so no push), and half way for
    the next rows. Measured: 41% of the total push, the first row's within 18% (its remainder is
    the fluid pairs' part, the same in both). A reconstruction with the wrong sign or distance
    pushes harder than the particle state."""
    rows_p, total_p = converging_water_push("wallstate particle")
    rows_m, total_m = converging_water_push("")    # the default
    assert total_p > 0 and 0 < total_m < 0.5 * total_p, (total_m, total_p)
    assert abs(rows_m[0]) < 0.25 * abs(rows_p[0]), (rows_m, rows_p)
    # beyond the wall's kernel (rows 3-5) nothing changes
    np.testing.assert_allclose(rows_m[3:], rows_p[3:], rtol=1e-12, atol=1e-12)
