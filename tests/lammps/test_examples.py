"""The validated examples at reduced size: they fail if the physics breaks."""
from riemannsph.runner import load_example as load


def test_hydrostatic_coarse(tmp_path):
    # H/dx = 20 for 3 sqrt(H/g): same checks as the example (floor pressure 1%, speed 1%, walls)
    assert load("hydrostatic").main(["--nx", "20", "--tend", "3", "--out", str(tmp_path), "--report", ""]) == 0


def test_dambreak_front_against_martin_moyce(tmp_path):
    assert load("dambreak").main(["--nx", "25", "--out", str(tmp_path), "--report", ""]) == 0
