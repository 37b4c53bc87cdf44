"""examples/dambreak_wall/run.py's water-level measures on synthetic gauge records with known
answers: the wave reflected from the wall is found where it passes its level, and the error
before it leaves out what comes after."""
import importlib.util
from pathlib import Path

import numpy as np

RUN = Path(__file__).resolve().parents[2] / "examples" / "dambreak_wall" / "run.py"
spec = importlib.util.spec_from_file_location("dambreak_wall_run_levels", RUN)
dbw = importlib.util.module_from_spec(spec)
spec.loader.exec_module(dbw)


def test_return_time_finds_the_reflected_wave_not_the_first_front():
    T = np.linspace(0.0, 8.0, 8001)
    h = np.where(T > 1.0, 0.6, 0.0)              # the first front passes 0.45 at T = 1 (ignored)
    h = np.where(T > 4.0, 0.2, h)                 # the layer
    h = np.where(T > 5.9, 0.2 + (T - 5.9), h)     # the reflected wave: 0.45 at T = 6.15
    assert abs(dbw.return_time(T, h, 0.45) - 6.15) < 2e-3
    assert np.isnan(dbw.return_time(T, np.full_like(T, 0.2), 0.45))


def test_levels_before_the_return_leave_out_the_reflected_wave():
    T = np.linspace(0.0, 7.5, 7501)
    he = np.full_like(T, 0.25)
    exp_h = {k: (T, he) for k in range(1, 5)}
    hs = np.where(T < 5.0, 0.275, 0.8)            # 10% high, then a wave the experiment has later
    gauges = np.column_stack([T] + [0.3 * hs] * 4)
    whole = dbw.level_error(gauges, exp_h)
    before = dbw.level_error(gauges, exp_h, win=[(0.0, 4.9)] * 4)
    assert all(abs(e - 0.10) < 1e-9 for e in before)
    assert all(e > 0.5 for e in whole)
