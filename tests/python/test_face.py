"""riemannsph.face on a synthetic 2D state with known answers: a plate as PlateScene lays it, a
water lattice whose first row sits a known distance below the face, a pressure peak at a known
place, and a sheet of water ahead of it moving at a known speed along the face."""
import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from riemannsph.face import face_profile  # noqa: E402
from riemannsph.theory import stiffened_pressure  # noqa: E402
from riemannsph.scenes import PlateScene  # noqa: E402


def synthetic_state(alpha=4.0, dx=0.01, first_row=1.2, root=0.6, jet=(25.0, 3), vp=(40.0, -1.5)):
    """plate particles from PlateScene; water rows at first_row, first_row + 1, ... dx below the
    face, wetted up to the root; jet = (speed along the face relative to the plate, particles)"""
    sc = PlateScene(alpha=alpha, dx=dx, L=1.0)
    plate, edge, t, n_out = sc.plate_particles()
    a = math.radians(alpha)
    xs, ts, vs, rhos = [plate], [np.full(len(plate), 3)], [np.tile(vp, (len(plate), 1))], [np.full(len(plate), 1000.0)]
    s = np.arange(0.5, root / dx) * dx
    for k in range(6):
        pts = edge + np.outer(s, t) + (first_row + k) * dx * n_out
        xs.append(pts)
        ts.append(np.full(len(s), 1))
        vs.append(np.tile([0.0, 0.0], (len(s), 1)))
        # the face pressure grows towards the root (the last particle of the first row holds the peak)
        p = np.where(k == 0, 1e5 * s / root, 0.0)
        rhos.append(1000.0 * (1 + 7 * p / (1000.0 * 1480.0 ** 2)) ** (1 / 7))
    sj = root + (np.arange(jet[1]) + 1) * dx
    xs.append(edge + np.outer(sj, t) + 0.7 * dx * n_out)
    ts.append(np.full(jet[1], 4))
    vs.append(np.tile(np.array(vp) + jet[0] * t, (jet[1], 1)))
    rhos.append(np.full(jet[1], 1000.0))
    return np.vstack(xs), np.vstack(vs), np.concatenate(rhos), np.concatenate(ts)


def test_face_profile_recovers_the_synthetic_state():
    dx = 0.01
    x, v, rho, typ = synthetic_state(dx=dx)
    prof = face_profile(x, v, rho, typ, 4.0, dx, u_p=38.0)
    assert prof["plate_v"] == pytest.approx([40.0, -1.5])
    # the peak is the first row's last particle, at s = root - dx/2
    assert prof["root_s"] == pytest.approx(0.6 - 0.5 * dx, abs=1e-9)
    assert prof["root_cp"] == pytest.approx(1e5 * (0.6 - 0.5 * dx) / 0.6 / 801125.0, rel=1e-6)
    assert [g for _, g in prof["gap"]] == pytest.approx([1.2] * len(prof["gap"]), abs=1e-9)
    assert len(prof["gap"]) == 6
    ah = prof["ahead"]
    assert ah["count"] == 3
    assert ah["u_max"] == pytest.approx(25.0) and ah["u_mean"] == pytest.approx(25.0)
    assert ah["front_dx"] == pytest.approx(3.5)
    assert prof["jet_theory"] == pytest.approx(40.0 + 76.0)


def test_face_profile_at_10_degrees_and_without_a_sheet():
    dx = 0.005
    x, v, rho, typ = synthetic_state(alpha=10.0, dx=dx, first_row=0.5, root=0.3, jet=(0.0, 0))
    prof = face_profile(x, v, rho, typ, 10.0, dx)
    assert prof["root_s"] == pytest.approx(0.3 - 0.5 * dx, abs=1e-9)
    assert [g for _, g in prof["gap"]] == pytest.approx([0.5] * 3, abs=1e-9)   # touching
    assert prof["ahead"] == {"count": 0}
    assert "jet_theory" not in prof


def test_stiffened_pressure():
    assert stiffened_pressure(1000.0, 1000.0, 1480.0) == 0.0
    rho = 1000.0 * (1 + 7 * 1e6 / (1000.0 * 1480.0 ** 2)) ** (1 / 7)
    assert stiffened_pressure(rho, 1000.0, 1480.0) == pytest.approx(1e6, rel=1e-12)


def test_face_profile_needs_the_plate():
    x, v, rho, typ = synthetic_state()
    with pytest.raises(ValueError, match="no plate"):
        face_profile(x[typ != 3], v[typ != 3], rho[typ != 3], typ[typ != 3], 4.0, 0.01)
