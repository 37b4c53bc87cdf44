"""Fixed walls: probes on a tank wall (no body), fix rsph/integrate's count of fluid particles
inside walls, and a dam break against a wall that must not leak at its corner."""
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import error_of

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
from riemannsph import run_input  # noqa: E402

WALL_INPUT = ROOT / "examples" / "dambreak_wall" / "in.dambreak_wall"


def tank_commands(dx=0.025, H=0.5, W=0.5, c0=30.0, probes="", extra_atoms=""):
    """A still water column H x W in a tank of 4-row walls (faces x = 0, x = W, y = 0)."""
    return f"""
units si
dimension 2
boundary f f p
atom_style rsph
atom_modify map array
region box block {-5*dx} {W+5*dx} {-5*dx} {1.5*H} -0.5 0.5 units box
create_box 2 box
lattice sq {dx} origin 0.5 0.5 0.0
region water block 0 {W} 0 {H} INF INF units box
region outer block {-4*dx} {W+4*dx} {-4*dx} {1.2*H} INF INF units box
region inner block 0 {W} 0 INF INF INF units box side out
region walls intersect 2 outer inner
create_atoms 1 region water
create_atoms 2 region walls
{extra_atoms}
group water type 1
group walls type 2
variable rhoh atom 1000*(1+7*9.81*({H}-y)/({c0}^2))^(1/7)
set group water sph/rho v_rhoh
set group walls sph/rho 1000
set group all volume {dx*dx}
pair_style rsph
pair_coeff * * {dx}
neighbor {0.5*dx} bin
neigh_modify delay 0 every 1 check yes exclude type 2 2
fix int all rsph/integrate eos 1 1000 {c0} 7 0 wall 2 gravity 0 -9.81 0 wallcheck 10
{probes}
"""


def tank(lmp, **kw):
    lmp.commands_string(tank_commands(**kw))


def test_probe_on_fixed_wall_reads_hydrostatic(lmp, tmp_path):
    """Probes on the right wall's face of a still tank read rho g (H - y): the face is half a
    spacing outside the wall's outer row, and no fix rsph/body is needed."""
    H, dx = 0.5, 0.025
    ys = [0.05, 0.15, 0.25, 0.35]
    f = tmp_path / "p.dat"
    tank(lmp, dx=dx, H=H, probes=f"fix pr all rsph/probe edge 0.5 0 0 tangent 0 1 0 normal -1 0 0 "
                                  f"length {H} probes 4 {' '.join(map(str, ys))} file {f}")
    lmp.command("run 200")
    rec = np.loadtxt(f)
    p = rec[-20:, 1:5].mean(axis=0)
    expect = 1000 * 9.81 * (H - np.array(ys))
    assert np.all(np.abs(p / expect - 1) < 0.03), p / expect
    assert "fixed wall face" in f.read_text().splitlines()[0]


@pytest.mark.parametrize("face, message", [
    ("edge 0.4 0 0 tangent 0 1 0 normal -1 0 0 length 0.5 probes 2 0.1 0.2", "probe 1 at (0.4, 0.1, 0) is not on"),
    ("edge 0.5 0.2 0 tangent 0 1 0 normal -1 0 0 length 2.0 probes 1 1.5", "outside the simulation box"),
])
def test_probe_off_every_wall_is_refused(face, message):
    """A probe face off every wall (a wrong edge) or outside the box stops the run at its
    first setup with an error that names the probe and says where the face lies."""
    err = error_of(tank_commands(probes=f"fix pr all rsph/probe {face} file /dev/null") + "run 0\n")
    assert message in err, err    # (the Python module keeps the first 100 characters)


def test_count_of_fluid_inside_walls(lmp):
    """A fluid particle put 0.4 spacings past the right wall's face (and one deep in the floor)
    is counted; the still tank alone counts none."""
    dx = 0.025
    tank(lmp, dx=dx, extra_atoms=f"create_atoms 1 single {0.5 + 0.4*dx} 0.3 0 units box\n"
                                 f"create_atoms 1 single 0.2 {-2.3*dx} 0 units box")
    lmp.command("run 10")
    assert lmp.extract_fix("int", 0, 1, 4) == 2


def test_count_zero_in_still_tank(lmp):
    tank(lmp)
    lmp.command("run 20")
    assert lmp.extract_fix("int", 0, 1, 4) == 0


def test_dambreak_against_wall_does_not_leak(tmp_path):
    """Lobovsky's dam break at CI size (H/dx = 40) through the impact, the run-up and the
    wave back (to t sqrt(g/H) = 8): fix rsph/integrate counts no fluid inside a wall at any
    check, and no fluid particle centre lies more than dx/4 past the floor or either side wall
    at the end (the scheme of 2026-12-18 had 30 there)."""
    H, hdx = 0.3, 40
    dx = H / hdx
    lmp = run_input(WALL_INPUT, {"Hdx": hdx, "tend": 8.0, "out": tmp_path})
    n = lmp.extract_global("nlocal")
    x = np.array(lmp.numpy.extract_atom("x")[:n])
    t = np.array(lmp.numpy.extract_atom("type")[:n])
    lmp.close()
    rec = np.loadtxt(tmp_path / "pastwalls.dat")
    assert len(rec) > 40 and rec[:, 1].max() == 0, rec[rec[:, 1] > 0][:5]
    fx, fy = x[t == 1, 0], x[t == 1, 1]
    L = round(1.61 / dx) * dx    # the input's tank: whole spacings, the right wall's face at L
    assert fx.min() > -0.25 * dx and fx.max() < L + 0.25 * dx and fy.min() > -0.25 * dx


def test_plateau_profile_reads_the_sensors_twice(tmp_path):
    """examples/dambreak_wall/plateau_profile.py: 12 sensors up the wall, read at 4.2 mm and again
    at 15 mm. At H/dx = 10 (dx = 30 mm) both windows are two spacings wide, so the two sets read
    the same; the water that has reached the wall presses on it more at the floor than higher up."""
    sys.path.insert(0, str(ROOT / "examples" / "dambreak_wall"))
    import plateau_profile as pp
    r = pp.run_profile(10, tmp_path / "p10", reuse=False, tend=5.5)    # 2 s
    assert len(r["pbody"]) == len(pp.HEIGHTS) == len(r["pbody_wide"]) == len(r["sensor"])
    np.testing.assert_allclose(r["pbody_wide"], r["pbody"], rtol=1e-12)
    assert r["pbody"][0] > 0.3 and r["pbody"][0] > 2 * r["pbody"][-1], r["pbody"]
    assert r["sensor"][0] > 0.3, r["sensor"]
