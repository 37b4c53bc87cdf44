"""Dump reading through MDAnalysis and the snapshot plot, on a small dump written here."""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from riemannsph import plots  # noqa: E402


def test_read_dump_and_jet_tip(tmp_path):
    f = tmp_path / "d.dump"
    with open(f, "w") as fp:
        for step, ytip in ((0, 0.1), (10, 0.3)):
            fp.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff pp\n"
                     "-1 1\n-2 1\n-0.5 0.5\nITEM: ATOMS id type x y z c_st[1]\n"
                     f"2 1 0.5 {ytip} 0 200.0\n1 1 -0.2 -1.5 0 100.0\n3 2 0.9 0.9 0 0.0\n")
    frames = plots.read_dump(f)
    assert len(frames) == 2
    assert np.allclose(frames[1]["x"][:, 1], [-1.5, 0.3, 0.9])           # sorted by id, box origin kept
    assert np.allclose(frames[1]["x"][:, 0], [-0.2, 0.5, 0.9])
    assert np.allclose(frames[0]["c_st[1]"], [100.0, 200.0, 0.0])
    tip = plots.jet_tip(frames)
    assert np.allclose(tip[:, 2], [0.1, 0.3])                             # the type-2 atom is ignored
    plots.pressure_snapshot(frames[1], tmp_path / "s.png", centre=(0.5, 0.5), half=0.5)
    assert (tmp_path / "s.png").stat().st_size > 1000


def test_read_dump_with_refinement(tmp_path):
    # the atom count changes between frames (fix rsph/apr) and passive particles are dropped
    f = tmp_path / "d.dump"
    with open(f, "w") as fp:
        for step, rows in ((0, ["1 1 0 0 0 5.0 0", "2 1 0.5 0 0 6.0 1"]),
                           (10, ["1 1 0 0 0 5.0 0", "2 1 0.5 0 0 6.0 1", "3 4 0.4 0 0 7.0 0"])):
            fp.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(rows)}\nITEM: BOX BOUNDS ff ff pp\n"
                     "-1 1\n-1 1\n-0.5 0.5\nITEM: ATOMS id type x y z c_st[1] i_rsph_apr\n" + "\n".join(rows) + "\n")
    frames = plots.read_dump(f, columns=("c_st[1]", "i_rsph_apr"))
    assert [fr["frame"] for fr in frames] == [0, 1]
    assert np.allclose(frames[0]["c_st[1]"], [5.0])                       # id 2 is passive
    assert np.allclose(frames[1]["c_st[1]"], [5.0, 7.0])
    assert np.allclose(frames[1]["x"][:, 0], [0.0, 0.4])


def test_plate_coords_follow_the_plate(tmp_path):
    # a plate of two particles along a 30 deg face, then moved by (0.4, -0.1); a fluid particle
    # placed 0.3 along the face and 0.05 below it in the moved frame
    a = np.radians(30.0)
    t, n = np.array([np.cos(a), np.sin(a)]), np.array([np.sin(a), -np.cos(a)])
    edge = np.array([1.0, 0.2])
    plate = np.array([edge + 0.1 * t - 0.02 * n, edge + 0.2 * t - 0.02 * n])
    d = np.array([0.4, -0.1])
    fluid = edge + d + 0.3 * t + 0.05 * n
    xyz = lambda p: np.column_stack([p, np.zeros(len(p))])
    first = dict(x=xyz(plate), type=np.array([3, 3]))
    later = dict(x=xyz(np.vstack([plate + d, fluid])), type=np.array([3, 3, 1]))
    s, h, disp = plots.plate_coords(later, first, edge, t, n)
    assert np.allclose(disp, d)
    assert np.allclose([s[2], h[2]], [0.3, 0.05])
    assert np.allclose(h[:2], -0.02)
    later["c_st[1]"] = np.array([0.0, 0.0, 2.0])
    plots.plate_face_panels([(later, s, h, 0.3, "one panel")], tmp_path / "f.png", half_s=0.1, depth=0.1)
    assert (tmp_path / "f.png").stat().st_size > 1000
