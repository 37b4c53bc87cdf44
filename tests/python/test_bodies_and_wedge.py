"""Body particles on their own lattice, the wedge and tank scenes' geometry, the wedge theory,
the progress bar's thermo reader (no LAMMPS run)."""
import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from riemannsph import theory  # noqa: E402
from riemannsph.progress import parse_thermo  # noqa: E402
from riemannsph.scenes import TankScene, WedgeScene, polygon_particles, stl_particles  # noqa: E402


def nearest_gaps(p):
    from scipy.spatial import cKDTree
    d, _ = cKDTree(p).query(p, k=2)
    return d[:, 1]


def test_polygon_faces_lie_half_a_spacing_outside_their_rows_and_no_two_particles_crowd():
    dx, b = 0.01, math.radians(15)
    poly = [(0, 0), (0.5, 0.5 * math.tan(b)), (0.5, 0.3), (-0.5, 0.3), (-0.5, 0.5 * math.tan(b))]
    p = polygon_particles(poly, dx, layers=4)
    g = nearest_gaps(p)
    assert g.min() >= 0.6 * dx - 1e-12 and np.median(g) == pytest.approx(dx, rel=0.05)
    # the right face's outer row: at dx/2 from the face, rows every dx up to 4 layers
    t = np.array([math.cos(b), math.sin(b)])
    n_in = np.array([-math.sin(b), math.cos(b)])
    s, h = p @ t, p @ n_in
    on = (s > 0.05) & (s < 0.45) & (h < 4 * dx)
    assert np.allclose(np.sort(np.unique(np.round(h[on] / dx, 6))), [0.5, 1.5, 2.5, 3.5])
    from matplotlib.path import Path as MPath
    assert MPath(np.array(poly)).contains_points(p).all()


def test_polygon_refuses_edges_shorter_than_the_spacing():
    with pytest.raises(ValueError, match="shorter than the spacing"):
        polygon_particles([(0, 0), (1, 0), (1, 0.005)], 0.01)


def test_stl_body_rows_along_each_facet(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    path = tmp_path / "box.stl"
    trimesh.creation.box(extents=(0.2, 0.1, 0.08)).export(path)
    dx = 0.01
    p = stl_particles(path, dx, layers=2)
    assert len(p) > 100
    assert nearest_gaps(p).min() >= 0.6 * dx - 1e-9
    # the +x face: its rows at dx/2 and 3dx/2 inside, the sites on its own square lattice
    face = p[p[:, 0] > 0.1 - 2 * dx]
    depth = np.unique(np.round((0.1 - face[:, 0]) / dx, 6))
    assert list(depth[:2]) == [0.5, 1.5]
    assert (np.abs(p) <= np.array([0.1, 0.05, 0.04]) + 1e-12).all()


def test_stl_open_mesh_is_refused(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    m = trimesh.creation.box(extents=(0.2, 0.1, 0.08))
    m.update_faces(np.arange(len(m.faces) - 2))
    path = tmp_path / "open.stl"
    m.export(path)
    with pytest.raises(ValueError, match="not closed"):
        stl_particles(path, 0.01)


def test_mlm_force_closed_form_equals_its_pressure_integrated():
    for beta in (10.0, 20.0, 30.0):
        c = theory.wagner_half_width(1.0, 1.0, beta)
        q = 1 - np.logspace(-12, 0, 400001)[::-1]   # dense near the root, where the pressure peaks
        x = np.concatenate([np.linspace(0, 0.5, 2001), q[q > 0.5]]) * c
        cp = theory.mlm_wedge_cp(x, c, beta)
        F = 2 * np.trapezoid(0.5 * 1000.0 * cp, x)
        assert F == pytest.approx(theory.mlm_wedge_force(1000.0, 1.0, 1.0, beta), rel=2e-3)
        # below Wagner's force, more so at larger deadrise (Korobkin 2004)
        assert theory.mlm_wedge_force(1000, 1, 1, beta) < theory.wagner_wedge_force(1000, 1, 1, beta)
    r10 = theory.mlm_wedge_force(1, 1, 1, 10) / theory.wagner_wedge_force(1, 1, 1, 10)
    r30 = theory.mlm_wedge_force(1, 1, 1, 30) / theory.wagner_wedge_force(1, 1, 1, 30)
    assert r30 < r10 < 1


def test_wagner_wedge_matches_physics_md_table():
    # physics.md 4.1: C_p,max = pi^2/(4 tan^2 beta), F/(rho V^3 t) = pi^3/(4 tan^2 beta)
    assert theory.wagner_gamma(10.0) ** 2 == pytest.approx(79.36, abs=0.01)
    assert theory.wagner_wedge_force(1, 1, 1, 20.0) == pytest.approx(58.51, abs=0.01)
    assert theory.wagner_cp(0.0, 1.0, 20.0) == pytest.approx(2 * theory.wagner_gamma(20.0))


def test_wedge_tank_outlasts_the_acoustic_round_trip_and_refuses_a_shallow_one():
    for beta in (10.0, 20.0):
        sc = WedgeScene(beta=beta, V=2.0, half_breadth=0.1, dx=0.002)
        assert sc.acoustic_round_trip >= 1.2 * sc.t_end - 1e-12
        # from the keel to the side wall and back to the chine, after the end
        assert (sc.width - sc.half_breadth) / sc.c0 >= 1.2 * sc.t_end - 1e-12
        sc.check_geometry()
    sc = WedgeScene(beta=10.0, V=2.0, half_breadth=0.1, dx=0.002, depth=0.1)
    with pytest.raises(ValueError, match="reflected from its floor"):
        sc.check_geometry()


def test_half_wedge_reaches_the_symmetry_wall_and_whole_wedge_is_mirrored():
    half = WedgeScene(beta=20.0, half_breadth=0.1, dx=0.004)
    p = half.plate_particles()[0]
    assert half.x_left == 0.0 and -0.45 * half.dx < p[:, 0].min() < 0
    whole = WedgeScene(beta=20.0, half_breadth=0.1, dx=0.004, half=False)
    q = whole.plate_particles()[0]
    assert abs(q[:, 0].min() + q[:, 0].max()) < 1e-9 and len(q) > 1.8 * len(p)
    with pytest.raises(ValueError, match="symmetric"):
        WedgeScene(beta=20.0, beta_left=10.0, half=True)


def test_tank_scene_checks_its_input():
    with pytest.raises(ValueError, match="does not fit"):
        TankScene(length=1.0, column=(1.5, 0.3)).check()
    with pytest.raises(ValueError, match="not on the right wall"):
        TankScene(probes=[("right", 5.0)]).check()
    with pytest.raises(ValueError, match="the walls are"):
        TankScene(probes=[("lid", 0.1)]).check()
    with pytest.raises(ValueError, match="travel"):
        TankScene(motion=("0.1", "0")).check()


def test_progress_reads_time_and_step_from_thermo_lines():
    st = parse_thermo(["Step Time Dt CPU", "0 0 1e-5 0", "100 0.0012 1e-5 3.2",
                       "WARNING: something", "Loop time of 4 on 1 procs"], {})
    assert st["step"] == 100 and st["time"] == pytest.approx(0.0012)
    st = parse_thermo(["   Step          v_T            Dt   ", "  200   0.5   1e-4"], {})
    assert st["time"] == 0.5


def test_wagner_jet_thickness_is_the_inner_solution_for_a_wedge():
    # delta = pi V^2 c / (8 (dc/dt)^2) with c = c' t, dc/dt = c' = V pi / (2 tan beta)
    for beta in (10.0, 20.0, 30.0):
        V, t = 2.0, 0.01
        cdot = theory.wagner_gamma(beta) * V
        c = cdot * t
        assert theory.wagner_jet_thickness(c, beta) == pytest.approx(math.pi * V * V * c / (8 * cdot ** 2), rel=1e-12)
        assert theory.wagner_jet_thickness(theory.wagner_jet_cdx(beta), beta) == pytest.approx(1.0)
    assert theory.wagner_jet_cdx(20.0) == pytest.approx(47.4, abs=0.1)
