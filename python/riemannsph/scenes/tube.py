"""A 2D tube of still water against a piston: the wall tests' scene (tests/lammps/test_walls.py)."""


def piston_tube_commands(dx=0.01, rows=10, length=1.0, gap=0.0, far_wall=True, pair=""):
    """Set-up of a 2D tube of still water along x, periodic across (rows particles), 'length' long,
    with a 4-row wall (type 2, group piston) at x < 0 and, with far_wall, another at the far end.
    The water's first row sits dx/2 + gap dx from the piston's face (gap 0: in contact). The fixes
    (a piston speed, the EOS) are piston_tube_fixes."""
    n = round(length / dx)
    far = f"region right block {n} {n + 4} 0 {rows} -0.5 0.5\ncreate_atoms 2 region right\n" if far_wall else ""
    return f"""
units si
dimension 2
boundary f p p
atom_style rsph
atom_modify map array
lattice sq {dx} origin 0.5 0.5 0
region box block -6 {n + 6} 0 {rows} -0.5 0.5
create_box 2 box
region water block 0 {n} 0 {rows} -0.5 0.5
region left block -4 0 0 {rows} -0.5 0.5
create_atoms 1 region water
create_atoms 2 region left
{far}group water type 1
group piston region left
{f"displace_atoms water move {gap * dx} 0 0 units box" if gap else ""}
set group all sph/rho 1000
set group all volume {dx*dx}
pair_style rsph {pair}
pair_coeff * * {dx}
neighbor {0.3*dx} bin
neigh_modify exclude type 2 2
"""


def piston_tube_fixes(U, dx=0.01, c0=20.0):
    """The piston moving at U (fix move, so a fixed time step), the EOS, compute st (rsph/atom)"""
    return f"""
timestep {0.3*4*dx/c0}
fix int all rsph/integrate eos 1 1000 {c0} 7 0 wall 2 dt fixed   # fix move forbids dt changes
fix mv piston move linear {U} 0 0 units box
compute st water rsph/atom
run 0
"""
