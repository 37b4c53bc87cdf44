"""fix rsph/probe pbody: the normal stress the body feels, from the forces of the step's first
force evaluation on the wall particles under the face (the forces fix rsph/body sums), at face
points (the probe file) and per atom (f_ID); its face integral against fix rsph/body's force."""
import math

import numpy as np
import pytest

from conftest import error_of, open_lammps
from test_body_probe import BASE, p_eos
from test_probe_anywhere import PLATE3D, PLATE_PROBE, PROBES3D, floor_tank, run_entering_plate

from riemannsph import probes
from riemannsph.scenes import PlateScene

RHO, G = 1000.0, 9.81


def row_integral(path, block, length):
    """(t, trapezoid integral of a block over a probe row 0..length)"""
    c = probes.read_probe_columns(path)
    s = np.linspace(0.0, length, c[block].shape[1])
    return c["t"], np.trapezoid(c[block], s, axis=1)


class RowPlate(PlateScene):
    """PlateScene with a second probe fix: a row every dx/4 along the whole face, with pbody."""
    def probe_commands(self, edge, t, n_fluid, probes, opt, pfile):
        return (super().probe_commands(edge, t, n_fluid, probes, opt, pfile) + "\n"
                f"fix row all rsph/probe body body edge {edge[0]} {edge[1]} 0 tangent {t[0]} {t[1]} 0 "
                f"normal {n_fluid[0]} {n_fluid[1]} 0 length {self.L} probes row 0 {self.L} "
                f"{self.dx / 4} pbody yes file {pfile.parent / 'row.dat'}")


def test_pbody_integral_is_the_force_of_the_entering_plate(tmp_path):
    """The 4 degree plate entering at 6 m/s at CI size (dx = 0.02 m), to the end of the entry:
    at every step the trapezoid integral of pbody over the face is fix rsph/body's force along
    the face's normal, to the 8 digits of the file (the window's weights of each wall particle
    integrate to 1 over the face, and its kinks lie on the row's points); the issue asks 2%.
    The fluid pressure's integral is not: its impulse is 1.68 times the body's (measured)."""
    sc = RowPlate(dx=0.02, width=2.0, depth=1.0, probes=[0.1, 0.3], out=str(tmp_path), force_every=1,
                  progress=False)
    r = sc.run()
    assert r["finite"] and r["inside"] == 0
    F = np.loadtxt(tmp_path / "force.dat")
    a = math.radians(sc.alpha)
    Fn = -F[:, 1] * math.sin(a) + F[:, 2] * math.cos(a)      # into the plate
    t, ib = row_integral(tmp_path / "row.dat", "pbody", sc.L)
    _, ip = row_integral(tmp_path / "row.dat", "p", sc.L)
    assert len(t) == len(F) > 100 and np.array_equal(t, F[:, 0])
    assert Fn.max() > 2e5                                     # N/m: the impact load
    np.testing.assert_allclose(ib, Fn, rtol=0, atol=1e-7 * Fn.max())
    impulse = np.trapezoid(Fn, t)
    assert abs(np.trapezoid(ib, t) / impulse - 1) < 0.02
    assert np.trapezoid(ip, t) / impulse > 1.3                # the fluid pressure overshoots
    c = probes.read_probe_columns(tmp_path / "row.dat")
    assert sorted(k for k in c if k not in ("t", "names")) == ["p", "pbody"]
    assert c["pbody"][1:].max() > 4e5                         # the load is spread, not lost


def test_pbody_of_a_still_tank_floor(tmp_path):
    """A still water column H = 0.5 m on a floor that is a body, the face along the whole floor
    (under the side walls too). The integral of pbody is the floor's force at every step. Away
    from the side walls by a kernel radius and the window, at the start, where the column is
    hydrostatic on the lattice, pbody is uniform (1e-6; every column sees the same particles)
    and rho g H within 0.1% (measured 0.06% low: the
    column's weight sum m g / W is 0.27% above rho0 g H, its compressibility, rho0 g H^2/(2 c0^2)
    per H); over 400 steps it breathes acoustically by rho0 g H / c0^2 = 0.55% at c0 = 30 m/s,
    so within 1%; the mean of the last 100 steps is the column's weight within 0.1%."""
    dx, W, H = 0.025, 0.5, 0.5
    f = tmp_path / "p.dat"
    Lf = W + 8 * dx
    cmd = floor_tank(dx=dx, W=W, H=H, probes=(
        f"fix pr all rsph/probe body body edge {-4 * dx} 0 0 tangent 1 0 0 normal 0 1 0 length {Lf} "
        f"probes row 0 {Lf} {dx / 4} pbody yes file {f}\n"
        f'fix fb all print 1 "$(f_body[2]:%.12g)" file {tmp_path / "fb.dat"} screen no'))
    L = open_lammps()
    L.commands_string(cmd + "run 400\n")
    n = L.extract_global("nlocal")
    m = np.array(L.numpy.extract_atom("rmass")[:n])
    water = np.array(L.numpy.extract_atom("type")[:n]) == 1
    weight = m[water].sum() * G / W
    L.close()
    t, ib = row_integral(f, "pbody", Lf)
    F = -np.loadtxt(tmp_path / "fb.dat")
    assert len(t) == len(F) == 401
    np.testing.assert_allclose(ib, F, rtol=0, atol=1e-7 * F.max())
    c = probes.read_probe_columns(f)
    s = np.linspace(0.0, Lf, c["pbody"].shape[1]) - 4 * dx
    inner = c["pbody"][:, (s > 6 * dx) & (s < W - 6 * dx)]
    assert inner[0].max() / inner[0].min() - 1 < 1e-6
    P0 = RHO * G * H
    assert abs(inner[0].mean() / P0 - 1) < 1e-3
    assert np.abs(inner / P0 - 1).max() < 0.01
    assert abs(inner[-100:].mean() / weight - 1) < 1e-3


def test_pbody_per_atom_and_depth(tmp_path):
    """Per atom (f_ID): the wall particles of the face carry -f.n / dx_w of the setup's force
    evaluation (run 0: the forces LAMMPS's Python module returns), every other atom 0 (the
    fluid, and the floor: a wall, but not of the body); their sum times dx_w is the integral of
    pbody. With 'depth 0.02' only the two rows nearest the face count (the plate is 4 deep), and
    the face integral is the sum over those; on the full depth it is fix rsph/body's force."""
    L = open_lammps()
    L.commands_string(BASE.replace("set group all sph/rho 1001", "set group all sph/rho 1000")
                      + "fix body plate rsph/body vel 0 -0.5 0\n"
                      + PLATE_PROBE.format(id="a") + f"probes row 0 0.2 0.0025 pbody yes file {tmp_path / 'a.dat'}\n"
                      + PLATE_PROBE.format(id="d") + "probes row 0 0.2 0.0025 pbody yes depth 0.02 "
                      + f"file {tmp_path / 'd.dat'}\nrun 6\nrun 0\n")
    n = L.extract_global("nlocal")
    fa, fd = (np.array(L.numpy.extract_fix(k, 1, 1)[:n]) for k in ("a", "d"))
    f = np.array(L.numpy.extract_atom("f")[:n, :2])
    x = np.array(L.numpy.extract_atom("x")[:n, :2])
    plate = (x[:, 1] > -0.05) & (np.array(L.numpy.extract_atom("type")[:n]) == 2)    # not the floor
    fy = L.extract_fix("body", 0, 1, 1)
    L.close()
    dx = 0.01
    assert fy > 1000.0 and np.count_nonzero(fa) == 80                     # 20 columns x 4 rows
    np.testing.assert_allclose(fa[plate], f[plate, 1] / dx, rtol=1e-14)
    assert np.all(fa[~plate] == 0.0)
    assert fa.sum() * dx == pytest.approx(fy, rel=1e-12)
    shallow = plate & (x[:, 1] - x[plate, 1].min() < 0.015)                 # the rows at y0, y0+dx
    assert np.count_nonzero(shallow) == 40
    np.testing.assert_allclose(fd[shallow], fa[shallow], rtol=0)
    assert np.all(fd[~shallow] == 0.0)
    for name, total in (("a", fy), ("d", fd.sum() * dx)):
        t, ib = row_integral(tmp_path / f"{name}.dat", "pbody", 0.2)
        assert ib[-1] == pytest.approx(total, rel=1e-7)
    assert fd.sum() * dx < 0.99 * fy            # the deeper rows carry force too


def test_pbody_on_a_3d_face(tmp_path):
    """3D: a square window in s and w, folded back at the face's four edges; a grid of rows over
    the whole face integrates (trapezoid in s, then w) to fix rsph/body's force along the
    normal. In the uniform state at rest without gravity, under water reaching past the plate on
    every side, pbody is p(1001) all over the face within 1e-3 (measured 6e-4: the wall
    Riemann problem returns p, and the kernel's sums over the lattice)."""
    f = tmp_path / "p.dat"
    rows = " ".join(f"row 0 0.04 0.0025 {w:.6g}" for w in np.linspace(-0.02, 0.02, 17))
    L = open_lammps()
    L.commands_string(f"""
{PLATE3D}{PROBES3D}&
    probes {rows} pbody yes file {f}
run 0
""")
    fy = L.extract_fix("body", 0, 1, 1)
    L.close()
    c = probes.read_probe_columns(f)
    pb = c["pbody"][0].reshape(17, 17)               # [w, s]
    g = np.linspace(0.0, 0.04, 17)
    assert np.trapezoid(np.trapezoid(pb, g, axis=1), g) == pytest.approx(fy, rel=1e-7)
    np.testing.assert_allclose(pb, p_eos(1001.0), rtol=1e-3)


def test_pbody_sampled_at_a_rate(tmp_path):
    """With 'rate' and the adaptive time step, the rows of pbody are those of their own steps'
    force evaluation: each row's integral is the force fix rsph/body reports at that step."""
    f = tmp_path / "p.dat"
    L = open_lammps()
    L.commands_string(BASE.replace("set group all sph/rho 1001", "set group all sph/rho 1000")
                      + "fix body plate rsph/body vel 0 -0.5 0\n"
                      + PLATE_PROBE.format(id="pr") + f"probes row 0 0.2 0.0025 pbody yes rate 500 file {f}\n"
                      + f'fix fb all print 1 "$(time:%.10g) $(f_body[2]:%.12g)" file {tmp_path / "fb.dat"} screen no\n'
                      + "run 40\n")
    L.close()
    t, ib = row_integral(f, "pbody", 0.2)
    fb = np.loadtxt(tmp_path / "fb.dat")
    rows = [np.argmin(np.abs(fb[:, 0] - tk)) for tk in t[1:]]
    assert 5 < len(rows) < 40 and np.allclose(fb[rows, 0], t[1:], rtol=1e-9)
    assert np.ptp(fb[rows, 1]) > 0.05 * fb[rows, 1].max()          # the force changes between rows
    np.testing.assert_allclose(ib[1:], fb[rows, 1], rtol=1e-7)


def run_lmp(tmp_path, nprocs):
    """run_entering_plate (test_probe_anywhere) with pbody: pbody at 5 face points and the
    plate's per-atom values, written to 17 digits."""
    out = tmp_path / f"np{nprocs}"
    ks = (1, 11, 21, 31, 41)
    pr = " ".join(f"$(f_pr[{41 + k}]:%.17g)" for k in ks)
    w = run_entering_plate(out, nprocs, f"pbody yes file {out / 'p.dat'}",
                           f'fix pp all print 1 "{pr} $(f_body[2]:%.17g)" file {out / "pb.dat"} screen no\n',
                           "f_pr")
    return np.loadtxt(out / "pb.dat"), w


def test_pbody_on_two_ranks(tmp_path):
    """2 ranks, the cut through the plate: pbody at the face points and per atom equal the
    serial ones within 1e-10 (each rank sums its own wall particles, then one reduction)."""
    pb1, w1 = run_lmp(tmp_path, 1)
    pb2, w2 = run_lmp(tmp_path, 2)
    assert pb1.shape == (11, 6) and pb1[-1, :5].min() > 1000.0 and np.count_nonzero(w1[:, 2]) == 80
    np.testing.assert_allclose(pb2, pb1, rtol=1e-10)
    np.testing.assert_allclose(w2[:, :2], w1[:, :2], rtol=0, atol=1e-12)
    np.testing.assert_allclose(w2[:, 2], w1[:, 2], rtol=1e-10, atol=1e-10 * np.abs(w1[:, 2]).max())


@pytest.mark.parametrize("args, message", [
    ("points 1 0.2 -0.1 pbody yes file /dev/null", "the body's stress (pbody, depth) is read on a face"),
    ("edge 0.1 0.0 0 tangent 1 0 0 normal 0 -1 0 length 0.2 probes 1 0.1 depth 0.02 file /dev/null",
     "'depth' selects the wall particles of 'pbody yes'"),
    ("edge 0.1 0.0 0 tangent 1 0 0 normal 0 -1 0 length 0.2 probes 1 0.1 pbody yes depth 0 file /dev/null",
     "depth must be > 0"),
])
def test_bad_pbody_is_refused(args, message):
    err = error_of("fix body plate rsph/body vel 0 0 0\n" + f"fix p all rsph/probe {args}\n", BASE)
    assert message in err, err


@pytest.mark.parametrize("args, message", [
    ("body body edge 0.1 0.0 0 tangent 1 0 0 normal 0 -1 0 length 0.015 probes 1 0.01 pbody yes",
     "the pbody window 0.02 (the larger of the sensor diameter"),
    ("edge 0.1 0.0 0 tangent 1 0 0 normal 0 -1 0 length 0.2 probes 1 0.1 pbody yes",
     "pbody reads the forces on wall particles, but the group holds none"),
])
def test_pbody_needs_a_face_and_walls(args, message):
    group = "water" if "group holds none" in message else "all"
    err = error_of("fix body plate rsph/body vel 0 0 0\n"
                   + f"fix p {group} rsph/probe {args} file /dev/null\nrun 0\n", BASE)
    assert message in err, err
