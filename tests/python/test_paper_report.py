"""scripts/paper_report.py: the U_P fits it makes from a run's recorded peak times."""
import importlib.util
import json
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("paper_report", ROOT / "scripts" / "paper_report.py")
paper_report = importlib.util.module_from_spec(spec)
spec.loader.exec_module(paper_report)


def ditching_case(levels=6, u_sharp=22.0, u_late=12.0, s_change=0.25):
    """a 10 deg summary.json as examples/ditching/run.py writes it: the root runs at u_sharp, then
    (from s_change) the peak arrives at u_late; only two probes from 0.15 m are in the sharp phase"""
    s = np.round(np.arange(0.05, 0.301, 0.05), 2)
    t = np.where(s < s_change, s / u_sharp, s_change / u_sharp + (s - s_change) / u_late) + 1e-3
    sharp = [x for x in s if 0.15 <= x < s_change]
    return dict(dim=2, alpha=10.0, levels=levels, dx_min=0.1 / 2 ** levels, probes=s.tolist(),
                peak_times=t.tolist(), U_P=15.0, U_P_sd=1.0, cp_last=2.0, cp_pred=2.1, natoms=1000,
                nprocs=1, steps=100, wall=10.0,
                regimes=dict(sharp=dict(s=sharp, U_P=[float("nan")] * 2),
                             ahead=dict(s=[x for x in s if x >= s_change], U_P=[u_late, 0.0])))


def test_early_window_fit_is_exact_on_a_straight_line():
    c = ditching_case()
    assert abs(paper_report.up_window(c, 0.1, 0.2) - 22.0) < 1e-9
    assert np.isnan(paper_report.up_window(c, 0.1, 0.15))          # two probes: no fit


def test_sharp_root_reaches_back_to_0_1_m_when_too_few_probes():
    c = ditching_case()
    # run.py's fit from 0.15 m had only 2 sharp probes (nan): the report fits 0.1-0.2 m instead of
    # falling back to the whole-row fit (15 m/s here), which mixes the two regimes
    assert abs(paper_report.up_sharp(c) - 22.0) < 1e-9
    c["regimes"]["sharp"]["U_P"] = [21.0, 0.1]                      # run.py's own fit, where it has one
    assert paper_report.up_sharp(c) == 21.0
    c["regimes"]["ahead"]["s"] = []                                 # one regime only: the whole fit
    assert paper_report.up_sharp(c) == 15.0


def test_report_column_only_where_the_window_is_past_the_first_contact(tmp_path):
    for name, levels in (("dit10_6", 6), ("dit10_3", 3)):
        (tmp_path / name).mkdir()
        (tmp_path / name / "summary.json").write_text(json.dumps(ditching_case(levels)))
    assert paper_report.main([str(tmp_path)]) == 0
    rows = [r for r in (tmp_path / "report.md").read_text().splitlines() if r.startswith("| 2D")]
    cols = {r.split("|")[4].strip(): [x.strip() for x in r.split("|")] for r in rows}
    header = [x.strip() for x in (tmp_path / "report.md").read_text().splitlines()
              if x.startswith("| dim")][0].split("|")
    k = [x.strip() for x in header].index("U_P early (10 deg 0.1-0.2 m, 4 deg 0.15-0.2 m)")
    assert cols["6"][k] == "22.00"
    assert cols["3"][k] == "-"                                      # 0.1 m is 8 dx_min at 12.5 mm
    assert (tmp_path / "error_vs_runtime.png").stat().st_size > 1000
    assert (tmp_path / "error_vs_runtime_current.png").stat().st_size > 1000


def test_4_deg_early_window_takes_the_secant_of_its_two_end_probes():
    c = ditching_case(levels=7, u_sharp=38.0, s_change=1.0)
    c["alpha"] = 4.0
    # probes 0.05 m apart: only 0.15 and 0.2 m in the window, the secant speed between them
    assert abs(paper_report.up_early(c) - 38.0) < 1e-9
    assert np.isnan(paper_report.up_window(c, 0.15, 0.2))         # (a fit needs three)
    c["probes"] = [0.15, 0.175, 0.2]                               # a finer row: the fit
    c["peak_times"] = [1e-3 + x / 39.0 for x in c["probes"]]
    assert abs(paper_report.up_early(c) - 39.0) < 1e-9
    c["dx_min"] = 0.1 / 2 ** 4                                     # 0.15 m = 24 dx_min < 48: none
    assert np.isnan(paper_report.up_early(c))


def test_sensitivity_runs_are_named_and_kept_out_of_the_convergence_series():
    c = ditching_case()
    c.update(box=dict(margin=3.0, below=5.0, nest=3.0), separation=1e5, walldiv="mirror")
    assert paper_report.default_scheme(c)
    assert paper_report.setup_name(c) == "margin 3 R, 8 R below, nest 3, separation 1 bar, walldiv mirror"
    c.update(limiter="vanleer", shift_uref=40.0)
    assert not paper_report.default_scheme(c)
    assert paper_report.setup_name(c).endswith("walldiv mirror, limiter vanleer, shift uref 40 m/s")
    c.update(limiter="minmod", shift_uref=1.5)                       # what run.py records by default
    assert paper_report.default_scheme(c)
    c.update(wallstate="muscl")
    assert not paper_report.default_scheme(c)
    assert paper_report.setup_name(c).endswith("walldiv mirror, wallstate muscl")
    c.update(wallstate="particle")
    assert paper_report.default_scheme(c)
    c.update(c0=400.0)                                               # a softer water: a proxy run
    assert not paper_report.default_scheme(c)
    assert paper_report.setup_name(c).endswith("walldiv mirror, c0 400 m/s")
    c.update(c0=1480.0)
    assert paper_report.default_scheme(c)


def test_convergence_series_keeps_one_run_per_level_the_farthest_then_the_cheapest():
    a = ditching_case(levels=4)
    b = dict(a, nprocs=2, wall=4.0)               # the same case on 2 ranks: 8 core-s against 10
    far = dict(ditching_case(levels=4, s_change=9.0), s_last=0.5, wall=50.0)   # a longer sharp root
    #                                                   wins whatever it cost
    for c in (a, b):
        c["s_last"] = 0.3
    five = dict(ditching_case(levels=5), s_last=0.3)
    got = paper_report.one_per_level([a, five, b])
    assert [c["levels"] for c in got] == [4, 5] and got[0] is b
    assert paper_report.one_per_level([a, far, b])[0] is far


def test_convergence_series_ignores_probes_past_the_regime_change():
    # two 10 deg runs whose root changes regime at 0.25 m: the longer one costs more and its
    # sharp-root U_P uses the same probes, so the shorter one stands for the level
    short = dict(ditching_case(levels=5, s_change=0.25), wall=10.0)
    long = dict(ditching_case(levels=5, s_change=0.25), wall=20.0)
    short["s_last"], long["s_last"] = 0.3, 0.5
    assert paper_report.s_sharp(long) < long["s_last"]
    assert paper_report.one_per_level([long, short])[0] is short
    sharp_only = dict(ditching_case(levels=5, s_change=9.0), wall=30.0, s_last=0.5)   # no regime change
    assert paper_report.s_sharp(sharp_only) == 0.5
    assert paper_report.one_per_level([short, sharp_only])[0] is sharp_only


def test_late_phase_skips_the_change_and_a_run_with_it_stands_for_its_level():
    # 5 levels (dx_min 3.125 mm): the change at 0.45 m, its first two probes late by 2 ms; past
    # 32 dx_min (0.1 m) the peak runs at 24 m/s again
    s = np.round(np.arange(0.05, 0.701, 0.05), 2)
    t = np.where(s < 0.45, s / 22.0, 0.45 / 22.0 + (s - 0.45) / 24.0) + 1e-3
    t[(s >= 0.45) & (s < 0.55)] += 2e-3
    c = dict(ditching_case(levels=5), probes=s.tolist(), peak_times=t.tolist(), wall=20.0, s_last=0.7)
    c["regimes"] = dict(sharp=dict(s=[x for x in s if 0.15 <= x < 0.45], U_P=[22.0, 0.0]),
                        ahead=dict(s=[x for x in s if x >= 0.45], U_P=[19.0, 1.0]))
    assert paper_report.s_late(c) == [0.55, 0.6, 0.65, 0.7]
    assert abs(paper_report.up_late(c) - 24.0) < 1e-9
    assert paper_report.up_settled(c) == paper_report.up_late(c)
    c["regimes"]["late"] = dict(s=[0.6, 0.65, 0.7], U_P=[24.0, 0.0])    # run.py's own list wins
    assert paper_report.s_late(c) == [0.6, 0.65, 0.7]
    # a cheaper run of the level that stops before the later phase has no late fit: the long one stands
    short = dict(c, probes=s[:10].tolist(), peak_times=t[:10].tolist(), wall=10.0, s_last=0.5)
    short["regimes"] = dict(sharp=c["regimes"]["sharp"], ahead=dict(s=[0.45, 0.5], U_P=[np.nan] * 2))
    assert np.isnan(paper_report.up_late(short)) and paper_report.up_settled(short) == 22.0
    assert paper_report.one_per_level([short, c])[0] is c


def test_runs_in_other_tanks_and_uniform_runs_get_their_own_table(tmp_path):
    seed = ditching_case(levels=4)                                   # no 'tank' recorded: the seed's
    seed.update(box=dict(margin=3.0, below=5.0, nest=3.0), separation=1e5, walldiv="mirror", peaks=[1.0] * 6)
    apr = dict(ditching_case(levels=4), tank=dict(width=5.0, depth=1.0),
               named_cp=dict(P4=1.0, P8=2.0, P16=3.0))
    uni = dict(apr, levels=0, peak_times=[t + 2e-4 for t in apr["peak_times"]],
               peaks=None, natoms=6000, wall=40.0)
    s = np.array(apr["probes"])
    apr["peaks"] = (paper_report.Q_DITCH * (1.0 + s)).tolist()
    uni["peaks"] = (paper_report.Q_DITCH * (1.0 + s) * 1.02).tolist()   # 2% higher everywhere
    assert paper_report.seed_tank(seed) and not paper_report.seed_tank(apr) and not paper_report.seed_tank(uni)
    assert paper_report.twin(apr, [apr, uni]) is uni and paper_report.twin(seed, [seed, uni]) is None
    dt, dcp = paper_report.twin_difference(apr, uni)
    assert abs(dt - 0.2) < 1e-9 and abs(dcp - 0.02 / 1.02) < 1e-12
    for name, c in (("dit10_4", seed), ("dit10_4_5x1", apr), ("dit10_u6_5x1", uni)):
        (tmp_path / name).mkdir()
        (tmp_path / name / "summary.json").write_text(json.dumps(c))
    assert paper_report.main([str(tmp_path)]) == 0
    text = (tmp_path / "report.md").read_text()
    main_rows = [r for r in text.splitlines() if r.startswith("| 2D")]
    assert len(main_rows) == 1                                       # only the seed-tank run
    rows = [r.split("|") for r in text.splitlines() if r.startswith("| 10 | 5 x 1 |")]
    assert len(rows) == 2
    by_levels = {r[3].strip(): [x.strip() for x in r] for r in rows}
    # the gain is against a uniform run in this tank: 5 m x 1 m / dx_min^2 over the particles
    assert by_levels["4"][7] == f"{5.0 / (0.1 / 16) ** 2 / 1000:.1f}"
    assert by_levels["0"][15] == "0.200, 2.0%" and by_levels["4"][15] == "0.200, 2.0%"
    assert by_levels["4"][14] == "1.00 / 2.00 / 3.00"
    # the seed-tank run of the scheme as it stands at that pitch and dx_min: the reference row
    assert len([r for r in text.splitlines() if r.startswith("| 10 | 20 x 6 (seed) | 4 |")]) == 1
    assert (tmp_path / "tanks.png").stat().st_size > 1000


def test_long_runs_with_plate_boxes_or_a_softer_water_are_the_dashed_variants():
    c = ditching_case()
    c.update(box=dict(margin=3.0, below=5.0, nest=3.0), separation=1e5, walldiv="mirror",
             s_last=0.8, peaks=[1e6] * 6)
    assert paper_report.current_scheme(c) and not paper_report.long_variant(c)   # a solid line
    c["box"]["frame"] = "plate"
    assert paper_report.long_variant(c)
    assert paper_report.variant_name(c) == "boxes along the plate"
    c.update(c0=400.0)
    assert paper_report.long_variant(c)
    assert paper_report.variant_name(c) == "boxes along the plate, c0 400 m/s"
    c.update(chord=8.0, c0=1480.0, s_last=6.4)     # a longer plate: a variant, not a point of the series
    assert paper_report.long_variant(c) and not paper_report.current_scheme(c)
    assert paper_report.variant_name(c) == "chord 8 m, boxes along the plate"
    assert paper_report.setup_name(c).startswith("chord 8 m, ")
    # its root is drawn to 0.8 chord (P16 on the seed's 1 m plate), not cut at 0.8 m
    far = dict(c, probes=[0.2, 0.4, 0.8, 1.6, 3.2, 6.4, 7.2], peak_times=[1e-3 + x / 40.0 for x in
               [0.2, 0.4, 0.8, 1.6, 3.2, 6.4, 7.2]], peaks=[1e6] * 7)
    x, u = paper_report.along_root(far)[:2]
    assert np.allclose(x * far["dx_min"], [0.2, 0.4, 0.8, 1.6, 3.2, 6.4]) and np.allclose(u[1:-1], 40.0)
    c["tank"] = dict(width=20.0, depth=12.0)                 # and in a deeper tank
    assert paper_report.variant_name(c) == "chord 8 m, tank 20 x 12 m, boxes along the plate"
    c["s_last"] = 0.3                              # drawn however far it got (a long plate)
    assert paper_report.long_variant(c)
    c["box"]["frame"] = "axes"
    assert not paper_report.current_scheme(c) and paper_report.long_variant(c)
    c.update(chord=1.0, s_last=0.8)
    c["box"]["frame"] = "plate"
    c.update(limiter="vanleer")                    # a scheme change: not a variant of the series
    assert not paper_report.long_variant(c)
    c.update(limiter="minmod", s_last=0.5)         # 320 dx_min: too short to add far probes
    assert not paper_report.long_variant(c)


def test_a_run_with_one_box_widened_is_named_and_not_drawn_as_a_variant():
    c = ditching_case()
    c.update(box=dict(margin=3.0, below=5.0, nest=3.0, frame="plate"), separation=1e5, walldiv="mirror",
             s_last=0.8, peaks=[1e6] * 6)
    assert paper_report.long_variant(c)
    c["box"]["nest_at"] = {"3": 10.0}              # as summary.json writes it (json keys are strings)
    assert not paper_report.long_variant(c)
    assert paper_report.layout_name(c) == "margin 3 R, 8 R below, nest 3, along the plate, box 3 nest 10"
