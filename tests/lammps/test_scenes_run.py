"""TankScene and WedgeScene runs at test size: what each scene builds behaves as the physics says."""
import numpy as np
import pytest

import conftest  # noqa: F401  (puts python/ on the path)
from riemannsph import theory
from riemannsph.scenes import TankScene, WedgeScene


def test_still_layer_probes_read_hydrostatic_pressure(tmp_path):
    h, g = 0.1, 9.81
    sc = TankScene(length=0.3, layer=h, dx=0.005, t_end=0.3, probes=[("left", 0.02), ("left", 0.05), ("floor", 0.15)],
                   out=str(tmp_path), progress=False)
    res = sc.run()
    assert res["inside_walls"] == 0 and res["finite"]
    t, p = sc.probe_record("left")
    late = t > 0.15
    for k, s in enumerate((0.02, 0.05)):
        assert np.mean(p[late, k]) == pytest.approx(1000 * g * (h - s), rel=0.03)
    # on the floor the probe's Shepard mean is one-sided across the hydrostatic gradient: it reads
    # the pressure about a spacing above the face (first order in dx), not less
    t, p = sc.probe_record("floor")
    assert 1000 * g * (h - 1.5 * sc.dx) < np.mean(p[t > 0.15, 0]) < 1000 * g * h * 1.005


def test_dam_break_column_reaches_the_far_wall_and_stays_out_of_the_walls(tmp_path):
    H = 0.2
    sc = TankScene(length=0.6, column=(0.2, H), dx=H / 12, t_end=0.45, probes=[("right", 0.01)],
                   out=str(tmp_path), progress=False)
    res = sc.run()
    assert res["inside_walls"] == 0 and res["finite"]
    t, p = sc.probe_record()
    # dry until the front arrives (about 0.4 m at ~2 sqrt(gH): t ~ 0.2-0.3 s), then loaded
    assert np.all(p[t < 0.12, 0] == 0.0)
    assert p[t > 0.35, 0].max() > 0.2 * 1000 * 9.81 * H


def test_sloshing_tank_loads_its_side_walls_in_opposition(tmp_path):
    sc = TankScene(length=0.5, layer=0.1, dx=0.01, t_end=1.0, motion=("0.02*2*PI*cos(2*PI*time)", "0"),
                   travel=0.03, probes=[("left", 0.05), ("right", 0.05)], out=str(tmp_path), progress=False)
    res = sc.run()
    assert res["inside_walls"] == 0 and res["finite"]
    t, pl = sc.probe_record("left")
    _, pr = sc.probe_record("right")
    dl, dr = pl[:, 0] - 490.5, pr[:, 0] - 490.5
    assert np.corrcoef(dl, dr)[0, 1] < -0.5          # when one side rises the other falls
    assert np.abs(dl).max() > 100                     # and the motion does load them


@pytest.mark.parametrize("half", [True, False])
def test_wedge_entry_force_grows_and_no_fluid_enters_the_wedge(tmp_path, half):
    # the scene's mechanics, not its Mach number: c0 = 6 c' (a tank and a run 8 times cheaper)
    sc = WedgeScene(beta=20.0, V=1.0, half_breadth=0.06, dx=0.003, half=half, c0=6 * theory.wagner_gamma(20.0),
                    out=str(tmp_path), progress=False)
    res = sc.run()
    assert res["inside"] == 0 and res["finite"]
    f = np.loadtxt(tmp_path / "force.dat", ndmin=2)
    t, F = f[:, 0], f[:, 2] * (2 if half else 1)
    # the force of a wedge at constant speed grows about linearly in time (Wagner, MLM)
    a, b = F[np.argmin(np.abs(t - 0.45 * sc.t_end))], F[np.argmin(np.abs(t - 0.9 * sc.t_end))]
    assert 1.4 < b / a < 2.6
    assert b > 0
