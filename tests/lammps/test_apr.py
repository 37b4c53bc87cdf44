"""fix rsph/apr: splitting keeps mass and momentum, the refinement follows a moving box
and derefines behind it, np 2 equals np 1, restart continues identically, bad input."""
import numpy as np
import pytest
from conftest import error_of, run_dambreak_lmp, state

from riemannsph import open_lammps


def tank(L, nx=10, vbox=0.0, boxes=((0.3, 0.7, 0.2, 0.6),), c0=40.0, extra="", apr_extra="", ride=None,
         angle=None):
    """A tank 1 m x 1 m of still water (level 0 spacing 1/nx) with len(boxes) nested levels
    (turned by angle degrees about z when given)."""
    dx = 1.0 / nx
    nl = len(boxes)
    types = [1] + [3 + k for k in range(nl)]
    coeffs = "\n".join(f"pair_coeff {t} {t} {dx / 2**k}\npair_coeff 2 {t} {dx / 2**k}" for k, t in
                       enumerate(types))
    eos = " ".join(f"eos {t} 1000 {c0} 7 0" for t in types)
    move = f"body {ride}" if ride else f"vel {vbox} 0 0"
    turn = "" if angle is None else f"angle {angle} "
    bx = " ".join(f"box {k + 1} {' '.join(map(str, b))} {turn}{move}" for k, b in enumerate(boxes))
    L.commands_string(f"""
units si
dimension 2
boundary f f p
atom_style rsph
atom_modify map array
region box block {-5 * dx} {1 + 5 * dx} {-5 * dx} 1.3 -0.5 0.5 units box
create_box {2 + nl} box
lattice sq {dx} origin 0.5 0.5 0
region water block 0 1 0 1 INF INF units box
region outer block {-4 * dx} {1 + 4 * dx} {-4 * dx} 1 INF INF units box
region inner block 0 1 0 INF INF INF units box side out
region walls intersect 2 outer inner
create_atoms 1 region water
create_atoms 2 region walls
variable rhoh atom 1000*(1+7*9.81*(1-y)/({c0}^2))^(1/7)
set type 1 sph/rho v_rhoh
set type 2 sph/rho 1000
set group all volume {dx * dx}
pair_style rsph
pair_coeff * * {dx}
{coeffs}
neighbor {0.25 * dx / 2**nl} multi
comm_modify mode multi
neigh_modify delay 0 every 1 check yes exclude type 2 2
fix int all rsph/integrate {eos} wall 2 gravity 0 -9.81 0
{extra}
fix apr all rsph/apr types {' '.join(map(str, types))} every 5 {bx} {apr_extra}
""")
    return types


def apr_vector(L, nl):
    return [L.extract_fix("apr", 0, 1, k) for k in range(2 + 2 * (nl + 1))]


def test_split_keeps_mass_and_momentum(lmp):
    # box edges on the level-0 cell edges: every mother inside has its 4 daughters inside
    types = tank(lmp, boxes=((0.3, 0.7, 0.2, 0.6),), extra="group w type 1\nvelocity w set 0.3 -0.1 0 units box")
    lmp.command("group fluid type 1 3")
    s0 = state(lmp)
    mass0 = np.sum((s0["rho"] * s0["vol"])[s0["type"] == 1])    # m = rho V is set at setup
    lmp.command("run 0")
    v = apr_vector(lmp, 1)
    # 0.4 x 0.4 m at dx = 0.1: 16 mothers inside, and the buffer ring (1.5 coarse kernel
    # radii less a fine spacing) reaches the whole tank here: every level-0 particle splits
    s = state(lmp)
    lvl1 = s["type"] == types[1]
    assert v[0] == lvl1.sum() == 4 * np.sum(s["type"] == 1)
    assert v[4] == 64                               # active daughters: 4 x 16 in the box
    # active particles carry the mass and momentum of the unrefined tank
    flag = np.array(lmp.numpy.extract_atom("i_rsph_apr")[:lmp.extract_global("nlocal")])[np.argsort(
        lmp.numpy.extract_atom("id")[:lmp.extract_global("nlocal")])]
    act = (flag & 1) == 0
    fl = np.isin(s["type"], types)
    assert np.isclose(lmp.extract_fix("int", 0, 1, 0), mass0, rtol=1e-13)
    assert np.isclose(np.sum((s["m"] * s["v"][:, 0])[act & fl]), 0.3 * mass0, rtol=1e-13)
    # daughters: a quarter of the mother's volume, her density and velocity
    np.testing.assert_allclose(s["vol"][lvl1], 0.01 / 4, rtol=1e-14)
    np.testing.assert_allclose(s["v"][lvl1][:, 0], 0.3, rtol=1e-14)


def test_box_on_a_body_refines_at_the_first_setup(lmp):
    # fix rsph/apr refines in setup_pre_exchange, before fix rsph/body has set its reference
    # point: the box must sit where it was given (it once read an uninitialised displacement)
    tank(lmp, boxes=((0.3, 0.7, 0.2, 0.6),), ride="b",
         extra="group tw type 2\nfix b tw rsph/body vel 0 0 0")
    lmp.command("run 0")
    s = state(lmp)
    v = apr_vector(lmp, 1)
    assert v[0] == 4 * np.sum(s["type"] == 1) and v[4] == 64


def test_moving_box_refines_ahead_and_derefines_behind(lmp):
    tank(lmp, nx=20, vbox=10.0, boxes=((0.1, 0.3, 0.3, 0.5),), c0=100.0)
    lmp.command("run 0")
    m0 = lmp.extract_fix("int", 0, 1, 0)
    lmp.command("run 140")    # dt = 3.75e-4 s: the box moves by about 0.5 m
    t = lmp.extract_global("atime")
    assert t * 10.0 > 0.4
    s = state(lmp)
    fine = s["x"][s["type"] == 3]
    shift = 10.0 * t
    # no daughter is left behind the box, and the box is refined where it is now
    buffer = 1.5 * 4 * 0.05    # a coarse plus a fine kernel radius
    assert fine[:, 0].min() > 0.1 + shift - buffer
    inside = (fine[:, 0] > 0.1 + shift) & (fine[:, 0] < 0.3 + shift) & (fine[:, 1] > 0.3) & (fine[:, 1] < 0.5)
    assert inside.sum() == pytest.approx(64, abs=4)
    v = apr_vector(lmp, 1)
    assert v[1] > 0                                     # particles were deleted behind
    # moving through still water the active mass is kept, to the 1e-8 level of the fluxes
    # between active and passive particles (8.2e-9 with the walls of 2026-12-18, 1.33e-8 since
    # each wall particle is met along its own face: the box starts at the left wall)
    assert abs(lmp.extract_fix("int", 0, 1, 0) / m0 - 1) < 2e-8


def flags_by_id(L):
    n = L.extract_global("nlocal")
    return np.array(L.numpy.extract_atom("i_rsph_apr")[:n])[np.argsort(L.numpy.extract_atom("id")[:n])]


def box_axes(x, deg):
    """positions in the axes of a box turned by deg about z"""
    a = np.radians(deg)
    return np.column_stack([np.cos(a) * x[:, 0] + np.sin(a) * x[:, 1], -np.sin(a) * x[:, 0] + np.cos(a) * x[:, 1]])


def test_box_turned_90_degrees_is_the_axis_box_it_names(lmp):
    # in axes turned by 90 deg, x' = y and y' = -x: x' in [0.2, 0.6], y' in [-0.7, -0.3] is the
    # box x in [0.3, 0.7], y in [0.2, 0.6] of test_split_keeps_mass_and_momentum (a wrong sign
    # would put it outside the tank, with nothing refined)
    types = tank(lmp, boxes=((0.2, 0.6, -0.7, -0.3),), angle=90)
    lmp.command("run 0")
    s, v = state(lmp), apr_vector(lmp, 1)
    assert v[0] == np.sum(s["type"] == types[1]) == 4 * np.sum(s["type"] == 1)
    assert v[4] == 64


def test_turned_box_refines_the_turned_region_and_keeps_the_mass(lmp):
    # a box 0.5 m x 0.2 m turned by 30 deg through the middle of the tank, moving at 1 m/s
    deg, lo, hi, vb = 30.0, np.array([0.35, -0.15]), np.array([0.85, 0.05]), 1.0
    types = tank(lmp, nx=20, boxes=((lo[0], hi[0], lo[1], hi[1]),), angle=deg, vbox=vb, c0=40.0)
    lmp.command("run 0")
    m0 = lmp.extract_fix("int", 0, 1, 0)
    n0 = np.sum(state(lmp)["type"] == 1)
    errs = []
    for k in range(30):
        lmp.command("run 5")        # fix rsph/apr updates every 5 steps
        t = lmp.extract_global("atime")
        s, flag = state(lmp), flags_by_id(lmp)
        xr = box_axes(s["x"][:, :2] - [vb * t, 0.0], deg)
        inbox = ((xr >= lo) & (xr < hi)).all(axis=1)
        fine, coarse, act = s["type"] == types[1], s["type"] == 1, (flag & 1) == 0
        assert (fine & inbox).sum() == pytest.approx(0.5 * 0.2 / 0.025 ** 2, abs=2)    # 160
        # the active particles tile the water once: fine ones inside the box, coarse ones outside.
        # fix rsph/apr decides in pre_exchange, before the step's last stage moves the particles:
        # one within a step's travel of an edge may be read here on the other side (seen: 6e-7 m)
        travel = 2 * np.abs(s["v"]).max() * lmp.extract_global("dt")
        edge = (np.abs(xr - lo) < travel).any(axis=1) | (np.abs(xr - hi) < travel).any(axis=1)
        assert edge.sum() <= 2, edge.sum()
        ok = ~edge
        assert (act[fine & ok] == inbox[fine & ok]).all() and (act[coarse & ok] != inbox[coarse & ok]).all()
        # no fine particle farther out than the buffer (a coarse and a fine kernel radius)
        grow = 4 * 0.05 + 4 * 0.025
        assert ((xr[fine] >= lo - grow) & (xr[fine] < hi + grow)).all()
        errs.append(lmp.extract_fix("int", 0, 1, 0) / m0 - 1)
    assert t * vb > 0.1                          # the box has moved on by two coarse spacings
    # The edges cut the lattice at 30 deg, so a mother and her 4 daughters cross them at
    # different instants: the active mass is off by whole daughters (a quarter of a coarse
    # particle, 1/(4 n0) of the tank) while they do, and by nothing else.
    md = 1.0 / (4 * n0)
    whole = np.round(np.array(errs) / md)
    np.testing.assert_allclose(errs, whole * md, atol=1e-5)   # measured: within 3e-6
    assert np.abs(whole).max() <= 12 and (whole == 0).sum() >= len(errs) // 3   # measured: 9; 14 of 30


def run_lmp(nprocs, out):
    run_dambreak_lmp(nprocs, out, {"nx": 12, "nrun": 700, "apr": 1})
    return np.loadtxt(out / "final_12.dump", skiprows=9)


def test_apr_mpi_np2_equals_serial(tmp_path):
    # atom IDs of daughters depend on the rank that created them: match by position
    a, b = run_lmp(1, tmp_path / "np1"), run_lmp(2, tmp_path / "np2")
    assert len(a) == len(b)
    xa, xb = a[:, 1:3], b[:, 1:3]
    near = np.empty(len(xa), dtype=int)
    for k in range(0, len(xa), 500):
        d = ((xa[k:k + 500, None, :] - xb[None, :, :]) ** 2).sum(-1)
        near[k:k + 500] = d.argmin(1)
    assert len(np.unique(near)) == len(xa)
    vscale = np.abs(a[:, 3:5]).max()
    assert vscale > 0.5            # the flow developed
    assert a[:, 1].max() > 3.5     # and crossed into the second rank's half of the 6 m tank
    assert np.abs(xb[near] - xa).max() < 1e-9
    assert np.abs(b[near, 3:5] - a[:, 3:5]).max() < 1e-9 * vscale
    assert np.abs(b[near, 5] / a[:, 5] - 1).max() < 1e-10


def test_apr_restart_continues_identically(tmp_path):
    rs = tmp_path / "apr.restart"
    L = open_lammps()
    tank(L, nx=10, vbox=10.0, boxes=((0.1, 0.3, 0.3, 0.5),), c0=100.0)
    L.command("run 300")
    L.command(f"write_restart {rs}")
    L.command("run 300")
    ref = state(L)
    L.close()
    L = open_lammps()
    L.commands_string(f"""
read_restart {rs}
neighbor 0.00625 multi
comm_modify mode multi
neigh_modify delay 0 every 1 check yes exclude type 2 2
fix int all rsph/integrate eos 1 1000 100 7 0 eos 3 1000 100 7 0 wall 2 gravity 0 -9.81 0
fix apr all rsph/apr types 1 3 every 5 box 1 0.1 0.3 0.3 0.5 vel 10 0 0
run 300
""")
    got = state(L)
    L.close()
    assert np.array_equal(ref["id"], got["id"])
    for k in ("x", "v", "rho", "vol", "m"):
        np.testing.assert_allclose(got[k], ref[k], rtol=1e-12, atol=1e-14, err_msg=k)


BASE = """
units si
dimension 2
atom_style rsph
region box block 0 1 0 1 -0.5 0.5
create_box 4 box
pair_style rsph
pair_coeff * * 0.1
pair_coeff 3 3 0.05
fix int all rsph/integrate eos 1 1000 10 7 0 eos 3 1000 10 7 0 wall 2
"""


@pytest.mark.parametrize("cmd,word", [
    ("fix a all rsph/apr types 1 3", "boxes 1..1"),
    ("fix a all rsph/apr types 1 box 1 0 1 0 1", "at least 2"),
    ("fix a all rsph/apr types 1 3 box 1 0.5 0.2 0 1", "hi <= lo"),
    ("fix a all rsph/apr types 1 3 box 1 0 1 0 1 nonsense", "unknown keyword"),
    ("fix a all rsph/apr types 1 3 box 1 0 1 0 1 angle 120", "within [-90, 90]"),
    ("fix a all rsph/apr types 1 3 box 1 0 1 0 1 vel 1 0 0 vel 1 0 0", "one of vel and body"),
    ("fix a all rsph/apr types 1 9 box 1 0 1 0 1", "does not exist"),
    ("fix a all rsph/apr types 1 3 4 box 2 0 1 0 1", "box 1 is missing"),
])
def test_bad_apr_syntax(cmd, word):
    assert word in error_of(cmd, pre=BASE)


@pytest.mark.parametrize("cmd,word", [
    ("pair_coeff 3 3 0.03\nfix a all rsph/apr types 1 3 box 1 0 1 0 1", "half that of level"),
    ("fix a all rsph/apr types 1 2 box 1 0 1 0 1", "wall type"),
    ("pair_coeff 4 4 0.05\nfix a all rsph/apr types 1 4 box 1 0 1 0 1", "no EOS"),
    ("fix a all rsph/apr types 1 3 box 1 0 1 0 1 body nobody", "not a fix rsph/body"),
    # a box turned by 45 deg inside an axis-aligned one that holds it unturned, not turned
    ("pair_coeff 4 4 0.025\nfix int all rsph/integrate eos 1 1000 10 7 0 eos 3 1000 10 7 0 eos 4 1000 10 7 0 wall 2\n"
     "fix a all rsph/apr types 1 3 4 box 1 -1 2 -1 2 box 2 0 1 0 1 angle 45", "a corner of box 2"),
])
def test_bad_apr_setup(cmd, word):
    assert word in error_of(cmd + "\ncreate_atoms 1 single 0.5 0.5 0\nset group all volume 0.01\n"
                            "set group all sph/rho 1000\nrun 0", pre=BASE)

