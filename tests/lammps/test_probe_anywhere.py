"""fix rsph/probe anywhere: rows of probes, free points in the fluid, the fix's group, and the
wall pressure p* of pair rsph (per wall particle in compute rsph/atom, at face points in the
probe file) against the force of fix rsph/body."""
import subprocess

import numpy as np
import pytest

from conftest import LMP, PLUGIN, child_env, error_of, open_lammps
from test_body_probe import BASE, p_eos
from test_wall_faces import tank_commands

from riemannsph import probes

RHO, G = 1000.0, 9.81
PLATE_PROBE = "fix {id} all rsph/probe body body edge 0.1 0.0 0 tangent 1 0 0 normal 0 -1 0 length 0.2 "

# a 3D plate (type 2, a body at rest) 4 x 3 x 4 spacings on still water, its face y = 0 from
# x = 0.02 to 0.06 and z = 0.02 to 0.06; a probe fix 'pr' on that face takes PROBES3D + its probes
PLATE3D = """
units si
dimension 3
boundary p f p
atom_style rsph
atom_modify map array
lattice sc 0.01 origin 0.5 0.5 0.5
region box block 0 8 -5 5 0 8
create_box 2 box
region water block 0 8 -4 0 0 8
region plate block 2 6 0 3 2 6
create_atoms 1 region water
create_atoms 2 region plate
group plate region plate
set group all sph/rho 1001
set group all volume 1e-6
pair_style rsph
pair_coeff * * 0.01
neighbor 0.003 bin
neigh_modify exclude type 2 2
fix int all rsph/integrate eos 1 1000 20 7 0 wall 2
fix body plate rsph/body vel 0 0 0
"""
PROBES3D = "fix pr all rsph/probe body body edge 0.02 0 0.04 tangent 1 0 0 normal 0 -1 0 length 0.04 width 0.04 "


def floor_tank(dx=0.025, H=0.5, W=0.5, c0=30.0, probes=""):
    """A still water column H x W on a floor that is a body (type 3, fix body, at rest; it also
    runs under the side walls, type 2), its face at y = 0; the floor's force is f_body[2]."""
    return f"""
units si
dimension 2
boundary f f p
atom_style rsph
atom_modify map array
region box block {-5*dx} {W+5*dx} {-5*dx} {1.5*H} -0.5 0.5 units box
create_box 3 box
lattice sq {dx} origin 0.5 0.5 0.0
region water block 0 {W} 0 {H} INF INF units box
region lw block {-4*dx} 0 0 {1.2*H} INF INF units box
region rw block {W} {W+4*dx} 0 {1.2*H} INF INF units box
region fl block {-4*dx} {W+4*dx} {-4*dx} 0 INF INF units box
create_atoms 1 region water
create_atoms 2 region lw
create_atoms 2 region rw
create_atoms 3 region fl
group water type 1
group floor type 3
variable rhoh atom {RHO}*(1+7*{G}*({H}-y)/({c0}^2))^(1/7)
set group water sph/rho v_rhoh
set type 2 sph/rho {RHO}
set type 3 sph/rho {RHO}
set group all volume {dx*dx}
pair_style rsph
pair_coeff * * {dx}
neighbor {0.5*dx} bin
neigh_modify delay 0 every 1 check yes exclude type 2 2 exclude type 2 3 exclude type 3 3
fix int all rsph/integrate eos 1 {RHO} {c0} 7 0 wall 2*3 gravity 0 -{G} 0
fix body floor rsph/body vel 0 0 0
{probes}
"""


def face_integrals(path, length):
    """(t, integral of the fluid pressure, integral of p*) over a probe row 0..length (trapezoid)."""
    c = probes.read_probe_columns(path)
    s = np.linspace(0.0, length, c["p"].shape[1])
    return c["t"], np.trapezoid(c["p"], s, axis=1), np.trapezoid(c["pstar"], s, axis=1)


def test_row_is_the_listed_probes(tmp_path):
    """'probes row s0 s1 ds' gives the probes s0, s0+ds, ..., s1: the same record, column for
    column, as listing them; several rows and 'probes' keywords add up in order."""
    L = open_lammps()
    L.commands_string(BASE.replace("set group all sph/rho 1001", "set group all sph/rho 1000")
                      + "fix body plate rsph/body vel 0 -0.5 0\n"
                      + PLATE_PROBE.format(id="a") + f"probes 3 0.05 0.1 0.15 file {tmp_path / 'a.dat'}\n"
                      + PLATE_PROBE.format(id="b") + f"probes row 0.05 0.15 0.05 file {tmp_path / 'b.dat'}\n"
                      + PLATE_PROBE.format(id="c") + "probes row 0 0.04 0.02 row 0.1 0.2 0.05 probes 1 0.12 "
                      + f"file {tmp_path / 'c.dat'}\nrun 4\n")
    L.close()
    a, b = np.loadtxt(tmp_path / "a.dat"), np.loadtxt(tmp_path / "b.dat")
    assert a.shape == (5, 4) and np.abs(a[-1, 1:]).min() > 100.0    # wet: the plate pushed in
    np.testing.assert_array_equal(a, b)
    head = probes.read_probe_columns(tmp_path / "c.dat")
    assert head["names"] == ["0", "0.02", "0.04", "0.1", "0.15", "0.2", "0.12"]
    np.testing.assert_array_equal(head["p"][:, 4], b[:, 3])    # s = 0.15 in both


def test_row_in_3d_takes_its_offset(tmp_path):
    """In 3D a row is 'row s0 s1 ds w': the probes at (s, w) for s = s0, s0+ds, ... ."""
    f = tmp_path / "p.dat"
    L = open_lammps()
    L.commands_string(f"""
{PLATE3D}{PROBES3D}&
    probes row 0.01 0.03 0.01 0.005 probes 1 0.02 -0.01 file {f}
run 0
""")
    L.close()
    c = probes.read_probe_columns(f)
    assert c["names"] == ["(0.01,0.005)", "(0.02,0.005)", "(0.03,0.005)", "(0.02,-0.01)"]
    np.testing.assert_allclose(c["p"][0], p_eos(1001.0), rtol=1e-7)    # all under the plate (%.8g)


def test_free_points_read_the_hydrostatic_pressure(tmp_path):
    """Free points in a still tank read rho g d at depth d. At the start (rho set from the EOS
    of p = rho0 g (H - y)) the Shepard sum of that linear field is exact at lattice points and
    within 1e-4 of rho g dx off them (the kernel's first moment on the lattice). After 200 steps
    the column has settled under its own compressibility, rho0 g H / c0^2 = 0.55% at c0 = 30 m/s,
    and rings acoustically by about 1% of rho g dx: within 1% of rho0 g d."""
    H, dx = 0.5, 0.025
    pts = [(0.25, 0.4), (0.25, 0.25), (0.25, 0.1), (0.1234, 0.3187)]
    f = tmp_path / "pt.dat"
    cmd = (f"fix pt all rsph/probe points {len(pts)} " + " ".join(f"{x} {y}" for x, y in pts)
           + f" file {f}")
    expect = RHO * G * (H - np.array([y for _, y in pts]))
    L = open_lammps()
    L.commands_string(tank_commands(dx=dx, H=H, probes=cmd) + "run 0\n")
    first = np.array([L.extract_fix("pt", 0, 1, k) for k in range(len(pts))])
    L.command("run 200")
    L.close()
    np.testing.assert_allclose(first[:3], expect[:3], rtol=1e-12)
    assert abs(first[3] - expect[3]) < 1e-4 * RHO * G * dx
    c = probes.read_probe_columns(f)
    assert c["names"][3] == "(0.1234,0.3187)" and c["p"].shape == (202, 4)    # a row at each setup
    p = c["p"][-20:].mean(axis=0)
    assert np.all(np.abs(p / expect - 1) < 0.01), p / expect


def test_free_points_move_with_the_body(tmp_path):
    """A free point of 'body BODY' rides with the body: after the plate has been pushed 0.5 m/s
    into the water for 10 steps, it reads what a fixed point placed where it has moved to
    reads, not what the fixed point at its start reads."""
    f = tmp_path / "pt.dat"
    L = open_lammps()
    L.commands_string(BASE.replace("set group all sph/rho 1001", "set group all sph/rho 1000")
                      + "fix body plate rsph/body vel 0 -0.5 0\n"
                      + f"fix pb all rsph/probe body body points 1 0.2 -0.01 file {f}\n"
                      + f"fix pf all rsph/probe points 1 0.2 -0.01 file {tmp_path / 'f.dat'}\n"
                      + "run 10\n")
    time = L.extract_global("atime")
    L.command(f"fix pm all rsph/probe points 1 0.2 {-0.01 - 0.5 * time:.17g} file {tmp_path / 'm.dat'}")
    L.command("run 0")
    moving, fixed, there = (L.extract_fix(k, 0, 1, 0) for k in ("pb", "pf", "pm"))
    L.close()
    assert "free points moving with body body" in open(f).readline()
    assert 0.5 * time > 0.003                              # the plate moved a third of a spacing
    assert moving == pytest.approx(there, rel=1e-9)
    assert moving != pytest.approx(fixed, rel=1e-6), (moving, fixed)


def test_group_is_honoured(tmp_path):
    """Only the fluid particles of the fix's group enter the Shepard sum: with the water above
    y = -0.1 at rho 1002, a point whose kernel reaches both reads p(1001) from the group below
    and more from 'all'; a group without the walls reads no p*."""
    L = open_lammps()
    L.commands_string(BASE + """
region top block INF INF -10 0 INF INF
set region top sph/rho 1002
group top region top
group deep subtract water top
fix body plate rsph/body vel 0 0 0
""" + f"fix a all rsph/probe points 1 0.2 -0.12 file {tmp_path / 'a.dat'}\n"
        f"fix d deep rsph/probe points 1 0.2 -0.12 file {tmp_path / 'd.dat'}\n"
        + PLATE_PROBE.format(id="w") + f"probes 1 0.1 pstar yes file {tmp_path / 'w.dat'}\n"
        + PLATE_PROBE.format(id="n").replace(" all ", " water ")
        + f"probes 1 0.1 pstar yes file {tmp_path / 'n.dat'}\nrun 0\n")
    a, d = L.extract_fix("a", 0, 1, 0), L.extract_fix("d", 0, 1, 0)
    pw, pn = L.extract_fix("w", 0, 1, 1), L.extract_fix("n", 0, 1, 1)
    L.close()
    assert d == pytest.approx(p_eos(1001.0), rel=1e-12)
    assert p_eos(1001.0) < a < p_eos(1002.0)
    assert pw == pytest.approx(p_eos(1002.0), rel=1e-12) and pn == 0.0


def test_pstar_of_a_uniform_state(tmp_path):
    """At rest in a uniform state without gravity the wall Riemann problem returns the fluid's
    pressure: every wall particle that meets fluid carries p*_w = p (compute rsph/atom column
    4), the dry ones 0, the fluid particles 0 in that column; the probe's p* reads p."""
    f = tmp_path / "p.dat"
    L = open_lammps()
    L.commands_string(BASE + "fix body plate rsph/body vel 0 0 0\ncompute st all rsph/atom\n"
                      + PLATE_PROBE.format(id="pr") + f"probes row 0 0.2 0.05 pstar yes file {f}\nrun 0\n")
    n = L.extract_global("nlocal")
    col = np.array(L.numpy.extract_compute("st", 1, 2)[:n, 3])
    typ = np.array(L.numpy.extract_atom("type")[:n])
    y = np.array(L.numpy.extract_atom("x")[:n, 1])
    vec = [L.extract_fix("pr", 0, 1, k) for k in range(10)]    # 5 sensor values, then 5 p*
    L.close()
    wall = typ == 2
    np.testing.assert_allclose(col[wall & (col != 0)], p_eos(1001.0), rtol=1e-12)
    # wet: the rows of the plate and of the floor nearer the water than a kernel radius
    # (4 spacings; the rows at 4 spacings meet it at W = 0 or not at all, by round-off)
    assert np.all(col[wall & (y < 0.03) & (y > -0.18)] != 0.0)
    assert np.all(col[~wall] == 0.0)
    c = probes.read_probe_columns(f)
    assert sorted(k for k in c if k not in ("t", "names")) == ["p", "pstar"]
    np.testing.assert_allclose(c["pstar"][0], p_eos(1001.0), rtol=1e-7)    # (%.8g)
    np.testing.assert_allclose(vec, p_eos(1001.0), rtol=1e-12)


def test_pstar_integral_is_the_floor_force(tmp_path):
    """The integral of p* along the face of a still tank's floor (a row every dx/4, trapezoid)
    is the floor's force (fix rsph/body) within 2% at every step (measured 0.5%); the fluid
    pressure's integral is 4% low (the one-sided Shepard mean sits about a spacing above the
    face)."""
    f = tmp_path / "p.dat"
    W, dx = 0.5, 0.025
    cmd = floor_tank(dx=dx, W=W, probes=f"fix pr all rsph/probe body body edge 0 0 0 tangent 1 0 0 "
                     f"normal 0 1 0 length {W} probes row 0 {W} {dx / 4} pstar yes file {f}\n"
                     f'fix fb all print 1 "$(f_body[2]:%.12g)" file {tmp_path / "fb.dat"} screen no')
    L = open_lammps()
    L.commands_string(cmd + "run 100\n")
    L.close()
    t, ip, ips = face_integrals(f, W)
    F = -np.loadtxt(tmp_path / "fb.dat")                 # the water pushes the floor down
    assert len(F) == len(t) == 101 and F.min() > 0.99 * RHO * G * 0.5 * W
    assert np.abs(ips / F - 1).max() < 0.02, np.abs(ips / F - 1).max()
    assert np.all(ip / F < 0.97)


def test_pstar_integral_is_the_plate_force_at_impact(tmp_path):
    """A flat plate pushed into still water at 0.5 m/s (c0 = 20 m/s): after 5 steps, before the
    plate's edges relieve it, the integral of p* over the face is the plate's force within 2%
    (measured 0.7%), while that of the fluid pressure is 12% low: p* carries the acoustic term
    Z (u_k - u_w) of the water that still lags behind the plate."""
    f = tmp_path / "p.dat"
    L = open_lammps()
    L.commands_string(BASE.replace("set group all sph/rho 1001", "set group all sph/rho 1000")
                      + "fix body plate rsph/body vel 0 -0.5 0\n"
                      + PLATE_PROBE.format(id="pr") + f"probes row 0 0.2 0.0025 pstar yes file {f}\nrun 5\n")
    fy = L.extract_fix("body", 0, 1, 1)
    L.close()
    t, ip, ips = face_integrals(f, 0.2)
    assert fy > 1000.0
    assert abs(ips[-1] / fy - 1) < 0.02, ips[-1] / fy
    assert ip[-1] / fy < 0.95, ip[-1] / fy


def run_entering_plate(out, nprocs, probe, extra="", dump="", newton="on"):
    """The flat plate of test_body_probe pushed 0.5 m/s into the water for 10 steps, through the
    lmp binary on nprocs ranks side by side (the cut runs through the plate), with the probe row
    'pr' (0 to 0.2 m every 5 mm, then 'probe'), the commands 'extra' and a dump of the plate's x,
    y and 'dump'. Returns the dump's last frame by position (create_atoms numbers rank by rank)."""
    out.mkdir()
    (out / "in.plate").write_text(
        f"plugin load {PLUGIN}\nnewton {newton}\nprocessors * 1 1\n"
        + BASE.replace("set group all sph/rho 1001", "set group all sph/rho 1000")
        + "fix body plate rsph/body vel 0 -0.5 0\n"
        + PLATE_PROBE.format(id="pr") + f"probes row 0 0.2 0.005 {probe}\n" + extra
        + f"dump d plate custom 10 {out / 'plate.dump'} x y {dump}\n"
        + "dump_modify d format float %.17g\nrun 10\n")
    cmd = [LMP, "-in", str(out / "in.plate"), "-log", "none", "-screen", "none"]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe"] + cmd
    r = subprocess.run(cmd, cwd=out, timeout=600, env=child_env(), capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    d = (out / "plate.dump").read_text().split("ITEM: TIMESTEP\n")[-1].splitlines()
    w = np.array([list(map(float, x.split())) for x in d[8:]])
    key = np.round(w[:, :2] / 0.01).astype(int)      # lattice sites (the plate moved 0.4 dx)
    return w[np.lexsort((key[:, 0], key[:, 1]))]


def run_lmp(tmp_path, nprocs, newton="on"):
    """run_entering_plate with pstar: its wall particles lie above the water, so the pairs across
    the cut that a half list (newton on) keeps on the water's rank have the wall particle as the
    ghost. Returns the probe record and the plate's x, y, p*_w, S_w (compute rsph/atom 4, 5)."""
    out = tmp_path / f"np{nprocs}_{newton}"
    f = out / "p.dat"
    w = run_entering_plate(out, nprocs, f"pstar yes file {f}", "compute st all rsph/atom\n",
                           "c_st[4] c_st[5]", newton)
    return np.loadtxt(f), w


def test_pstar_on_two_ranks_and_newton_off(tmp_path):
    """The sums of ghost wall particles come back to their owners (newton on): on 2 ranks, and
    with newton off, the plate's p*_w and S_w and the probe record equal the serial newton-on
    ones to round-off."""
    rec1, w1 = run_lmp(tmp_path, 1)
    S = w1[:, 3]
    assert np.count_nonzero(S) >= 40 and w1[:, 2].max() > 5000.0    # wet, at impact pressures
    for nprocs, newton in ((2, "on"), (1, "off")):
        rec, w = run_lmp(tmp_path, nprocs, newton)
        np.testing.assert_allclose(w[:, :2], w1[:, :2], rtol=0, atol=1e-12)
        np.testing.assert_allclose(w[:, 3], S, rtol=0, atol=1e-12 * S.max())
        np.testing.assert_allclose(w[:, 2], w1[:, 2], rtol=1e-10, atol=1e-6)
        np.testing.assert_allclose(rec, rec1, rtol=1e-7, atol=1e-6)


@pytest.mark.parametrize("args, message", [
    ("probes row 0.1 0.05 0.01 file /dev/null", "needs s1 >= s0 and a step ds > 0"),
    ("probes row 0 0.1 0 file /dev/null", "needs s1 >= s0 and a step ds > 0"),
    ("file /dev/null probes row 0 0.1", "Illegal fix rsph/probe probes row s0 s1 ds command"),
])
def test_bad_rows_are_refused(args, message):
    err = error_of("fix body plate rsph/body vel 0 0 0\n" + PLATE_PROBE.format(id="p") + args + "\n", BASE)
    assert message in err, err


@pytest.mark.parametrize("args, message", [
    ("edge 0 0 0 points 1 0.2 -0.1", "'points' are free points in the fluid"),
    ("points 1 0.2 -0.1 diameter 0.01", "has no face to average a sensor over"),
    ("points 1 0.2 -0.1 pstar yes", "drop 'pstar' with 'points'"),
])
def test_bad_points_are_refused(args, message):
    err = error_of(f"fix p all rsph/probe {args} file /dev/null\n", BASE)
    assert message in err, err


def test_free_point_outside_the_box_is_refused():
    err = error_of("fix p all rsph/probe points 1 0.2 0.5 file /dev/null\nrun 0\n", BASE)
    assert "probe 1 at (0.2, 0.5, 0) is outside the simulation box" in err, err
