"""The validated examples at reduced size: they fail if the physics breaks."""
import pytest

from riemannsph.runner import load_example as load


def test_hydrostatic_coarse(tmp_path):
    # H/dx = 20 for 3 sqrt(H/g): same checks as the example (floor pressure 1%, speed 1%, walls)
    assert load("hydrostatic").main(["--nx", "20", "--tend", "3", "--out", str(tmp_path), "--report", ""]) == 0


def test_dambreak_front_against_martin_moyce(tmp_path):
    assert load("dambreak").main(["--nx", "25", "--out", str(tmp_path), "--report", ""]) == 0


def test_refined_hydrostatic_tank(tmp_path):
    # 3 nested static levels, 2 sqrt(H/g): floor pressure 1%, speeds 1% of sqrt(gH) at the interfaces
    assert load("apr_hydrostatic").main(["--tend", "2", "--out", str(tmp_path), "--report", ""]) == 0


def test_refinement_box_translating_through_still_water(tmp_path):
    # 40 m/s, c0 = 1480 m/s: no spurious flow, no pressure noise, the active mass is kept
    assert load("apr_hydrostatic/translate").main(["--travel", "1.0", "--out", str(tmp_path),
                                                   "--report", ""]) == 0


def test_refined_dambreak_front_matches_the_fine_uniform_run(tmp_path):
    assert load("dambreak/apr").main(["--out", str(tmp_path), "--report", ""]) == 0


def test_ditching_run_too_short_for_the_root_says_so(tmp_path, capsys):
    # 110 steps at 50 mm, probes 0.1 m apart: the root peaks at one probe from 0.15 m on (0.2 m). The run ends with
    # its record and a warning that names the fix, not a traceback; U_P is left unmeasured (nan)
    import json
    import math
    assert load("ditching").main(["--levels", "1", "--tend", "0.0055", "--ds", "0.1", "--out", str(tmp_path),
                                  "--report", ""]) == 0
    out = capsys.readouterr().out
    assert "U_P needs 3" in out and "--tend" in out
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert math.isnan(summary["U_P"]) and summary["s_last"] == 0.2    # the one probe reached
    assert summary["cp_last"] == pytest.approx(summary["peaks"][1] / (0.5 * 1000 * (40 ** 2 + 1.5 ** 2)))
    # the point values beside the sensor averages: a 3.8 mm sensor within one 50 mm spacing reads close
    # to its centre's point value (to 1e-4 here), and peaks at the same step
    assert summary["sensor"] == 0.0038 and summary["point"]["peak_times"] == summary["peak_times"]
    assert summary["point"]["peaks"] == pytest.approx(summary["peaks"], rel=1e-3)
    assert summary["point"]["peaks"] != summary["peaks"] and math.isnan(summary["point"]["U_P"][0])
    assert (tmp_path / "probes.dat").exists() and (tmp_path / "ditching.png").exists()
    # progress in the log: the percentage of t_end (thermo every 100 steps; fix halt ends the run
    # between two rows)
    lines = (tmp_path / "log.lammps").read_text().splitlines()
    head = max(i for i, ln in enumerate(lines) if "v_percent" in ln.split())
    col = lines[head].split().index("v_percent")
    rows = [ln.split() for ln in lines[head + 1:]]
    rows = [r for r in rows[:next(i for i, r in enumerate(rows) if r and r[0] == "Loop")]
            if r and r[0].isdigit()]      # not the halt fix's message
    tcol = lines[head].split().index("Time")
    assert [int(r[0]) for r in rows] == [0, 100]
    for r in rows:
        assert float(r[col]) == pytest.approx(100 * float(r[tcol]) / 0.0055, rel=1e-6, abs=1e-9)
    assert 85.0 < float(rows[-1][col]) < 100.0


def test_ditching_refuses_a_plate_outside_the_tank(capsys):
    # --behind places the trailing edge that far from the left wall: it must leave the plate in the tank
    with pytest.raises(SystemExit):
        load("ditching").main(["--behind", "19.5", "--report", ""])
    assert "--behind 19.5 must leave the plate inside the tank" in capsys.readouterr().err
