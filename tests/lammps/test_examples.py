"""The validated examples at reduced size: they fail if the physics breaks."""
import importlib.util

from conftest import ROOT


def load(name):
    spec = importlib.util.spec_from_file_location(f"ex_{name}", ROOT / "examples" / name / "run.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_hydrostatic_coarse(tmp_path):
    # H/dx = 20 for 3 sqrt(H/g): same checks as the example (floor pressure 1%, speed 1%, walls)
    assert load("hydrostatic").main(["--nx", "20", "--tend", "3", "--out", str(tmp_path), "--report", ""]) == 0


def test_dambreak_front_against_martin_moyce(tmp_path):
    assert load("dambreak").main(["--nx", "25", "--out", str(tmp_path), "--report", ""]) == 0
