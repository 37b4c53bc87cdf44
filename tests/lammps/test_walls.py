"""Walls: a piston (wall particles moving at U into still water) raises the
pressure behind the acoustic front to the water-hammer value rho0 c0 U."""
import numpy as np


def test_piston_water_hammer(lmp):
    dx, U, c0 = 0.01, 0.2, 20.0
    lmp.commands_string(f"""
units si
dimension 2
boundary f p p
atom_style rsph
atom_modify map array
lattice sq {dx} origin 0.5 0.5 0
region box block -6 106 0 10 -0.5 0.5
create_box 2 box
region water block 0 100 0 10 -0.5 0.5
region left block -4 0 0 10 -0.5 0.5
region right block 100 104 0 10 -0.5 0.5
create_atoms 1 region water
create_atoms 2 region left
create_atoms 2 region right
group water type 1
group piston region left
set group all sph/rho 1000
set group all volume {dx*dx}
pair_style rsph
pair_coeff * * {dx}
neighbor {0.3*dx} bin
neigh_modify exclude type 2 2
timestep {0.3*4*dx/c0}
fix int all rsph/integrate eos 1 1000 {c0} 7 0 wall 2 dt fixed   # fix move forbids dt changes
fix mv piston move linear {U} 0 0 units box
compute st water rsph/atom
run 0
""")
    t_end = 0.5 * 1.0 / c0             # the front is half way down the tube
    dt = lmp.extract_global("dt")
    lmp.command(f"run {int(t_end / dt)}")
    n = lmp.extract_global("nlocal")
    x = np.array(lmp.numpy.extract_atom("x")[:n, 0])
    t = np.array(lmp.numpy.extract_atom("type")[:n])
    p = lmp.numpy.extract_compute("st", 1, 2)[:n, 0]
    v = np.array(lmp.numpy.extract_atom("v")[:n, 0])
    time = lmp.extract_global("atime")
    water = t == 1
    xp = U * time                      # piston face
    front = c0 * time
    behind = water & (x > xp + 0.1) & (x < front - 0.1)
    ahead = water & (x > front + 0.1)
    p_hammer = 1000 * c0 * U
    assert behind.sum() > 100
    # acoustic theory; the convex EOS adds about (gamma+1)/4 U/c0 = 2% at U/c0 = 0.01
    assert abs(p[behind].mean() / p_hammer - 1) < 0.05, p[behind].mean() / p_hammer
    assert abs(v[behind].mean() / U - 1) < 0.03
    assert np.abs(p[ahead]).max() < 0.05 * p_hammer     # still water ahead of the front
    assert x[water].min() > xp                         # nothing through the moving wall
