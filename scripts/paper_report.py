"""Tables and error-against-run-time plots of the refined paper-size runs (make paper).

    python scripts/paper_report.py OUTD      # reads OUTD/<case>/summary.json, writes OUTD/report.md
                                             # and OUTD/error_vs_runtime.png (every run) and
                                             # OUTD/error_vs_runtime_current.png (the scheme as it stands)
Cases: v4_<levels> (vertical 4 deg plate, dx0 = 20 mm), dit10_<levels> / dit4_<levels> (2D ditching,
dx0 = 100 mm), dit10_3d_<levels> (3D). The particle gain is against a uniform run at the same
dx_min in the same tank (water area / dx_min^d particles)."""
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from riemannsph.probes import LATE_SKIP_DX, past_transition, propagation_speed, root_probes  # noqa: E402
from riemannsph.plots import save_figure  # noqa: E402
from riemannsph.theory import DITCHING_U, DITCHING_U_P, DITCHING_V  # noqa: E402

REF_VERTICAL = 117.0                     # seed Table 1, SPH, Ma = 0.01
REF_DITCH = {a: r["sph"] for a, r in DITCHING_U_P.items()}      # seed section 4.4, 2D SPH


def dx0(c):
    return c["dx_min"] * 2 ** c["levels"]


# the early window of each pitch, the same probes at every level, and how far from the trailing
# edge (in dx_min) its start must lie for the probes there to be past the first contact's transient.
# 10 deg: at 6 levels the root changes regime at 0.25 m; at 12.5 mm and coarser 0.1 m sees the first
# contact (apparent speeds of 27-85 m/s). 4 deg: the 7-level run reaches 0.25 m, the 8-level one
# 0.2 m; at 4 levels (6.25 mm) the local speeds to 0.25 m (40 dx_min) are 78 and 61 m/s.
EARLY = {10.0: (0.1, 0.2, 16), 4.0: (0.15, 0.2, 48)}


def up_window(c, lo, hi, secant=False):
    """U_P fitted to the peak times of the probes at lo <= s <= hi (nan with fewer than 3; with
    secant, two probes give the secant speed between them)"""
    s, t = np.array(c["probes"], float), np.array(c["peak_times"], float)
    m = (s >= lo - 1e-9) & (s <= hi + 1e-9) & np.isfinite(t)
    if m.sum() >= 3:
        return propagation_speed(s[m], t[m])[0]
    if secant and m.sum() == 2:
        return float(np.diff(s[m])[0] / np.diff(t[m])[0])
    return np.nan


def early_window(c):
    """(lo, hi) of the pitch's early window, or None where the run's probes there are too close
    to the trailing edge (in dx_min) or the pitch has none"""
    w = EARLY.get(c["alpha"])
    if w is None or w[0] < w[2] * c["dx_min"] - 1e-12:
        return None
    return w[:2]


def up_early(c):
    """U_P over the pitch's early window, nan where early_window is None; a row with only the
    window's two end probes there (4 deg, probes 0.05 m apart) gives the secant between them"""
    w = early_window(c)
    return up_window(c, *w, secant=True) if w else np.nan


def up_sharp(c):
    """U_P of the sharp-root phase (examples/ditching/run.py): the whole fit where the wetted
    front never ran ahead of the peak. Where fewer than 3 probes from 0.15 m lie in that phase
    (run.py then records nan), the fit reaches back to 0.1 m (the 10 deg early window)."""
    r = c.get("regimes", {})
    if not r.get("ahead", {}).get("s"):
        return c["U_P"]
    if np.isfinite(r["sharp"]["U_P"][0]):
        return r["sharp"]["U_P"][0]
    end = s_sharp(c)
    return up_window(c, EARLY[10.0][0], end) if end > 0 else np.nan


def at(s, positions):
    """mask of the probes at s that lie at the given positions (summaries store both rounded
    differently)"""
    return np.isin(np.round(s, 6), np.round(positions, 6))


def s_late(c):
    """the probes of the later phase past its change (run.py's regimes['late']; summaries written
    before it record the later phase only, and the same rule picks them here)"""
    r = c.get("regimes", {})
    if "late" in r:
        return list(r["late"]["s"])
    s = np.array(c["probes"], float)
    ahead = at(s, r.get("ahead", {}).get("s", []))
    return s[past_transition(s, ahead, LATE_SKIP_DX * c["dx_min"])].tolist()


def up_late(c):
    """U_P of the later phase past its change (nan with fewer than 3 probes there)"""
    s, t = np.array(c["probes"], float), np.array(c["peak_times"], float)
    m = at(s, s_late(c)) & np.isfinite(t)
    return propagation_speed(s[m], t[m])[0] if m.sum() >= 3 else np.nan


def up_settled(c):
    """U_P of the phase a run ends in: past the change where 3 probes lie there, else the
    sharp-root phase (the whole fit where there is one phase)"""
    u = up_late(c)
    return u if np.isfinite(u) else up_sharp(c)


TANK = (20.0, 6.0)                       # the seed's numerical tank (width, depth) [m]


def tank(c):
    """(width, depth) of a ditching run's tank; runs before run.py recorded it used TANK"""
    w = c.get("tank", {})
    return (w.get("width", TANK[0]), w.get("depth", TANK[1]))


def uniform_particles(c):
    """particles a uniform tank at the run's dx_min would hold: its water over dx_min^dim (3D: the
    tank is run.py's --zwidth, 3 m, across the motion)"""
    w, d = tank(c)
    dim = c.get("dim", 2)
    return w * d * (3.0 if dim == 3 else 1.0) / c["dx_min"] ** dim


def point(c):
    """pitch, tank and dx_min: runs at one such point compare refinement and tank directly"""
    return (c["alpha"], tank(c), round(c["dx_min"], 12))


def behind(c):
    """the water between the tank's left wall and the trailing edge at the start (m): run.py's
    --behind, 2 m before it was an option"""
    return c.get("tank", {}).get("behind", 2.0)


def tank_name(c, unit=" m"):
    """a run's tank in words: 'W x D m' (unit '' under a 'tank (m)' heading), where the plate
    started if not 2 m from the left wall, and '(seed)' for the seed's"""
    wall = f", left wall {behind(c):g} m behind" if behind(c) != 2.0 else ""
    return f"{tank(c)[0]:g} x {tank(c)[1]:g}{unit}{wall}{' (seed)' if seed_tank(c) else ''}"


def seed_tank(c):
    """a refined run in the seed's tank, the plate started 2 m from its left wall: a point of the
    convergence series; runs in another tank and uniform runs (levels 0) go to the tank table instead"""
    return tank(c) == TANK and behind(c) == 2.0 and c["levels"] > 0


def cost(c):
    """core-seconds (run time x ranks): 1- and 2-rank runs on one axis"""
    return c["wall"] * c.get("nprocs", 1)


def plot_vertical(ax, runs, label, fontsize):
    """the vertical plate's error against cost, each point named by its dx_min"""
    err = [abs(c["U_P"] / REF_VERTICAL - 1) for c in runs]
    ax.loglog([cost(c) for c in runs], err, "o-", label=label)
    for c, e in zip(runs, err):
        ax.annotate(f"{c['dx']*1e3:.3g} mm", (cost(c), e), fontsize=fontsize)


# run.py's --margin, --below, --nest, --boxes and --nest-at (as sorted (level, nest) pairs; older runs record none)
DEFAULT_LAYOUT = (3.0, 0.0, 3.0, "axes", ())
DEEP_LAYOUT = (3.0, 5.0, 3.0, "axes", ())     # --below 5: the boxes 8 R deep under the plate (the series since 2026-12-13)


def layout(c):
    """the refinement boxes of a ditching run: (margin, below, nest) in kernel radii, their
    frame ('axes', or 'plate': along the face) and the boxes --nest-at widened"""
    b = c.get("box", {})
    return (tuple(b.get(k, d) for k, d in zip(("margin", "below", "nest", "frame"), DEFAULT_LAYOUT))
            + (tuple(sorted(nest_at(c).items())),))


def chord(c):
    """the plate chord of a ditching run (m): the seed's 1 m; a longer plate lets a coarse run reach
    the wetted lengths in dx_min of a finer one (runs before 2026-12-17 record none)"""
    return c.get("chord", 1.0)


def seed_plate(c):
    """a run on the seed's 1 m plate"""
    return chord(c) == 1.0


def plate_words(c):
    """a plate other than the seed's, in words (a list: empty for the seed's)"""
    return [] if seed_plate(c) else [f"chord {chord(c):g} m"]


def separation(c):
    """the tension (Pa) the plate holds before the water leaves it; < 0: any (runs before
    run.py had --separation record none and held any)"""
    return c.get("separation", -1.0)


def walldiv(c):
    """pair rsph walldiv of a run: 'mirror' (the default since 2026-12-14) or 'body' (the runs
    before it record none)"""
    return c.get("walldiv", "body")


# pair rsph's limiter and dissipation, the ditching run's shifting speed (its vertical speed V) and its
# sound speed (the real one; a softer water is a cheaper proxy, not a point of a series); runs before
# 2026-12-14 record neither and used these (nor the dissipation, before 2026-12-15); wallstate particle
# is the series' scheme (pair rsph's default until 2026-12-20: runs since record muscl, and are apart)
DEFAULT_SCHEME = dict(limiter="minmod", shift_uref=1.5, dissipation="acoustic", wallstate="particle", c0=1480.0)


def changed_settings(c):
    """the keys of DEFAULT_SCHEME a run sets otherwise"""
    return [k for k, d in DEFAULT_SCHEME.items() if c.get(k, d) != d]


def scheme_changes(c):
    """the scheme settings of a run that differ from DEFAULT_SCHEME, in words"""
    words = dict(limiter=lambda v: f"limiter {v}", shift_uref=lambda v: f"shift uref {v:g} m/s",
                 dissipation=lambda v: f"dissipation {v}", wallstate=lambda v: f"wallstate {v}",
                 c0=lambda v: f"c0 {v:g} m/s")
    return [words[k](c[k]) for k in changed_settings(c)]


def default_scheme(c):
    """True for a run with the default scheme settings (the sensitivity runs are not points of a
    convergence series)"""
    return not scheme_changes(c)


def setup_name(c):
    """the boxes, the separation and the wall's div v0 of a run, in words (the report's last column)"""
    sep = f"separation {separation(c) / 1e5:g} bar" if separation(c) >= 0 else "no separation"
    return ", ".join(plate_words(c) + [layout_name(c), sep, f"walldiv {walldiv(c)}"] + scheme_changes(c))


def nest_at(c):
    """run.py's --nest-at: {level: nest} of single boxes wider than --nest (runs before it record none)"""
    return {int(l): n for l, n in c.get("box", {}).get("nest_at", {}).items()}


def layout_name(c):
    """the refinement boxes of a run, in words"""
    m, b, n, f, wide = layout(c)
    if layout(c) == DEFAULT_LAYOUT:
        return "default boxes"
    return (f"margin {m:g} R, {m + b:g} R below, nest {n:g}" + (", along the plate" if f == "plate" else "")
            + "".join(f", box {l} nest {w:g}" for l, w in wide))


def load(outd):
    cases = {}
    for p in sorted(Path(outd).glob("*/summary.json")):
        cases[p.parent.name] = json.loads(p.read_text())
    return cases


def main(argv):
    outd = Path(argv[0] if argv else "out/paper")
    cases = load(outd)
    lines = ["# Refined runs (fix rsph/apr)", ""]
    vert = sorted((c for n, c in cases.items() if n.startswith("v4_")), key=lambda c: c["dx"], reverse=True)
    if vert:
        lines += ["## Vertical 4 deg plate, U = 6 m/s, c0 = 600 m/s, tank 4 m x 2 m, dx0 = 20 mm", "",
                  "| dx_min (mm) | L/dx | particles | uniform equiv. | gain | ranks | run time (s) | U_P (m/s) | "
                  "error vs 117 | P12 raw (bar) | P12 100 kHz (bar) | C_P | walldiv |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for c in vert:
            uni = c["width"] * c["depth"] / c["dx"] ** 2
            lines.append(f"| {c['dx']*1e3:.4g} | {0.64/c['dx']:.0f} | {c['natoms']} | {uni:.3g} | "
                         f"{uni / c['natoms']:.1f} | {c['nprocs']} | {c['wall']:.0f} | {c['U_P']:.1f} +- "
                         f"{c['U_P_sd']:.1f} | {abs(c['U_P'] / REF_VERTICAL - 1) * 100:.1f}% | "
                         f"{c['P12_max']/1e5:.1f} | {c['P12_filtered']/1e5:.1f} | {c['C_P']:.2f} | {walldiv(c)} |")
        lines.append("")
    order = lambda c: (c.get("dim", 2), c["alpha"], c["levels"])
    ditall = [c for n, c in cases.items() if n.startswith("dit")]
    dit = sorted((c for c in ditall if seed_tank(c)), key=order)
    # the tank table is the seed's 1 m plate in other tanks; a longer plate in another tank is only
    # a variant of the resolution plot
    other = sorted((c for c in ditall if not seed_tank(c) and seed_plate(c)),
                   key=lambda c: (tank(c), c["alpha"], c["dx_min"], c["levels"]))
    longplate = [c for c in ditall if not seed_tank(c) and not seed_plate(c) and c["levels"] > 0]
    if dit:
        lines += ["## Ditching, U = 40 m/s, V = 1.5 m/s, c0 = 1480 m/s, tank 20 m x 6 m", "",
                  "| dim | pitch | dx0 (mm) | levels | dx_min (mm) | last probe reached (m) | particles | uniform equiv. | gain | "
                  "ranks | steps | run time (s) | particle-steps/s | U_P (m/s) | error vs seed SPH | U_P sharp root | "
                  "U_P past the regime change | "
                  "U_P early (10 deg 0.1-0.2 m, 4 deg 0.15-0.2 m) | "
                  "C_p last probe | (U+U_P)^2/(U^2+V^2) | boxes, separation, walldiv |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for c in dit:
            d = c.get("dim", 2)
            uni = uniform_particles(c)
            ref = REF_DITCH.get(c["alpha"], np.nan)
            early = f"{up_early(c):.2f}" if np.isfinite(up_early(c)) else "-"
            late = (f"{up_late(c):.2f} ({min(s_late(c)):g}-{max(s_late(c)):g} m)" if np.isfinite(up_late(c))
                    else "-")
            lines.append(f"| {d}D | {c['alpha']:g} | {dx0(c)*1e3:.0f} | {c['levels']} | {c['dx_min']*1e3:.4g} | "
                         f"{c.get('s_last', c['probes'][-1]):g} | {c['natoms']} | "
                         f"{uni:.3g} | {uni / c['natoms']:.0f} | {c['nprocs']} | {c['steps']} | {c['wall']:.0f} | "
                         f"{c['steps'] * c['natoms'] / c['wall']:.2g} | {c['U_P']:.2f} +- {c['U_P_sd']:.2f} | {abs(c['U_P'] / ref - 1) * 100:.1f}% | "
                         f"{up_sharp(c):.2f} | {late} | {early} | {c['cp_last']:.2f} | {c['cp_pred']:.2f} | {setup_name(c)} |")
        lines.append("")
    refs = seed_refs(dit, other)
    if other:
        lines += tank_table(other + refs)
    (outd / "report.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    # the plot on top, the legend (one line per series) below it; 20 colours for as many series
    fig = plt.figure(figsize=(8.5, 9.5))
    ax = fig.add_axes([0.11, 0.5, 0.85, 0.46])
    ax.set_prop_cycle(color=plt.get_cmap("tab20").colors)
    for wd in sorted({walldiv(c) for c in vert}):
        plot_vertical(ax, [c for c in vert if walldiv(c) == wd], f"vertical 4 deg, walldiv {wd}: |U_P/117 - 1|", 7)
    # a convergence series: 2D, dx0 = 100 mm, the same probe row and box layout
    pool = [c for c in dit if c.get("dim", 2) == 2 and abs(dx0(c) - 0.1) < 1e-9 and default_scheme(c)
            and seed_plate(c)]
    key = lambda c: (c["alpha"], c["probes"][-1], layout(c), separation(c), walldiv(c))
    for alpha, smax, lay, sep, wd in sorted({key(c) for c in pool}):
        s = one_per_level(c for c in pool if key(c) == (alpha, smax, lay, sep, wd))
        if s:
            e = [abs(c["U_P"] / REF_DITCH[alpha] - 1) for c in s]
            deep = lay != DEFAULT_LAYOUT
            marker = ("D-" if deep else "s-") if sep < 0 else ("^-" if deep else "o-")
            line, = ax.loglog([cost(c) for c in s], e, marker,
                      label=f"2D ditching {alpha:g} deg, probes to {smax:g} m, {setup_name(s[0])}: "
                            f"|U_P/{REF_DITCH[alpha]} - 1|")
            for c, ee in zip(s, e):
                ax.annotate(f"{c['levels']} lev", (cost(c), ee), fontsize=7)
            es = [abs(up_sharp(c) / REF_DITCH[alpha] - 1) for c in s]
            if es != e:
                ax.loglog([cost(c) for c in s], es, "s--", mfc="none", color=line.get_color(),
                          label="  the same, sharp-root phase only")
    ax.set_xlabel("cost [core-seconds: run time x ranks] (2-core machine)")
    ax.set_ylabel("relative error of U_P")
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.1))   # below: the points stay visible
    ax.grid(True, which="both", alpha=0.3)
    fig.savefig(outd / "error_vs_runtime.png", dpi=110)
    print(f"plot: {outd / 'error_vs_runtime.png'}")
    plot_current(vert, dit, outd / "error_vs_runtime_current.png", plt)
    plot_resolution(dit, outd / "resolution.png", plt, variants=longplate)
    if other:
        plot_tanks(other + refs, outd / "tanks.png", plt)
    return 0


def seed_refs(dit, other):
    """for each pitch and dx_min of the tank table, the seed-tank run of the scheme as it stands
    there (one_per_level's pick), as the table's and the plot's reference"""
    keys = {(a, dx) for a, _, dx in map(point, other)}
    pool = [c for c in dit if current_scheme(c) and (point(c)[0], point(c)[2]) in keys]
    return [c for a in sorted({c["alpha"] for c in pool}) for c in one_per_level(c for c in pool if c["alpha"] == a)]


def twin(c, runs):
    """the run of the other kind (uniform against refined) at the same pitch, dx_min and tank;
    None where there is none, or (a uniform run against two box layouts) more than one"""
    o = [o for o in runs if point(o) == point(c) and (o["levels"] == 0) != (c["levels"] == 0)]
    return o[0] if len(o) == 1 else None


def twin_difference(c, o):
    """largest differences of the peaks past the first contact's transient between two runs on the
    same probes: (|dt| [ms], |dC_p| / C_p)"""
    if o is None or o["probes"] != c["probes"]:
        return np.nan, np.nan
    s = np.array(c["probes"], float)
    pa, pb = np.array(c["peaks"], float) / Q_DITCH, np.array(o["peaks"], float) / Q_DITCH
    m = root_probes(s, pa) & root_probes(s, pb)
    ta, tb = np.array(c["peak_times"], float)[m], np.array(o["peak_times"], float)[m]
    return float(np.nanmax(abs(ta - tb)) * 1e3), float(np.max(abs(pa[m] - pb[m]) / pb[m]))


def tank_table(runs):
    """ditching runs in other tanks than the seed's, and uniform runs (levels 0): what the tank and
    what refinement do at one dx_min; the gain is against a uniform run in the same tank"""
    lines = ["## Ditching: the tank, and refinement against a uniform run at the same dx_min", "",
             "| pitch | tank (m) | levels | dx_min (mm) | particles | uniform in this tank | gain | ranks | steps | "
             "run time (s) | particle-steps/s | U_P (m/s, whole row) | error vs seed SPH | C_p P4 / P8 / P16 | "
             "against the other kind here: max peak-time difference (ms), max C_p difference |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in runs:
        uni = uniform_particles(c)
        ref = REF_DITCH.get(c["alpha"], np.nan)
        named = " / ".join(f"{c['named_cp'][k]:.2f}" if k in c.get("named_cp", {}) else "-" for k in ("P4", "P8", "P16"))
        dt, dcp = twin_difference(c, twin(c, runs))
        vs = f"{dt:.3f}, {dcp * 100:.1f}%" if np.isfinite(dt) else "-"
        lines.append(f"| {c['alpha']:g} | {tank_name(c, unit='')} | {c['levels']} | {c['dx_min'] * 1e3:.4g} | {c['natoms']} | "
                     f"{uni:.3g} | {uni / c['natoms']:.1f} | {c['nprocs']} | {c['steps']} | {c['wall']:.0f} | "
                     f"{c['steps'] * c['natoms'] / c['wall']:.2g} | {c['U_P']:.2f} +- {c['U_P_sd']:.2f} | "
                     f"{(c['U_P'] / ref - 1) * 100:+.1f}% | {named} | {vs} |")
    return lines + [""]


def plot_tanks(runs, path, plt):
    """local peak speed and peak C_p along the plate for the runs of the tank table: refined
    (filled; squares: the default boxes) and uniform (open) at one dx_min, one colour per tank and
    dx_min (the seed's tank black); the speed axis is cut
    at 0.6-1.5 times the seed's U_P (the first contact's transient lies above it)"""
    fig, ax = plt.subplots(1, 2, figsize=(12, 6.4))
    tanks = sorted({point(c) for c in runs if not seed_tank(c)})
    for c in runs:
        x, u, pk, _, _ = along_root(c)
        x = x * c["dx_min"]
        col = "k" if seed_tank(c) else f"C{tanks.index(point(c)) % 10}"
        uni = c["levels"] == 0
        lab = (f"{c['alpha']:g} deg, tank {tank_name(c)}, "
               f"dx_min {c['dx_min'] * 1e3:.4g} mm, "
               + ("uniform" if uni else f"{c['levels']} levels, {layout_name(c)}"))
        for k, y in enumerate((u, pk)):
            ax[k].plot(x, y, "--" if uni else "-", marker="s" if layout(c) == DEFAULT_LAYOUT and not uni else "o",
                       mfc="none" if uni else col, color=col,
                       ms=7 if uni else 4, lw=0.8, label=lab)
    for alpha in sorted({c["alpha"] for c in runs}):
        if alpha in REF_DITCH:
            ax[0].axhline(REF_DITCH[alpha], color="k", ls="--", lw=0.8, label=f"seed SPH {REF_DITCH[alpha]} m/s")
    refs = [REF_DITCH[a] for a in {c["alpha"] for c in runs} if a in REF_DITCH]
    if refs:
        ax[0].set_ylim(0.6 * min(refs), 1.5 * max(refs))
    ax[0].set_ylabel("local peak speed [m/s] (secant over 0.1 m)")
    ax[1].set_ylabel("C_p of the peak (3.8 mm sensor)")
    for a in ax:
        a.set_xlabel("s from the trailing edge [m]")
        a.grid(True, alpha=0.3)
    fig.suptitle("2D ditching: the tank, and refinement against a uniform run at the same dx_min", fontsize=10)
    # the legend below, off the data: the figure grows by its rows, and the long labels are kept whole
    handles, labels = ax[0].get_legend_handles_labels()
    rows = (len(labels) + 1) // 2
    height = 4.8 + 0.16 * rows
    fig.set_size_inches(12, height)
    fig.tight_layout(rect=(0, (0.16 * rows + 0.3) / height, 1, 1))
    fig.legend(handles, labels, loc="lower center", ncol=2, fontsize=7)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    print(f"plot: {path}")


def s_sharp(c):
    """the farthest probe up_sharp uses: with a regime change, the last of the sharp-root phase
    (0 if none), else the last probe reached"""
    r = c.get("regimes", {})
    if r.get("ahead", {}).get("s"):
        return max(r["sharp"]["s"], default=0.0)
    return c["s_last"]


def s_settled(c):
    """the farthest probe up_settled uses"""
    return max(s_late(c)) if np.isfinite(up_late(c)) else s_sharp(c)


def one_per_level(runs):
    """the runs of a convergence series, one per level: of the runs of a level (the same case on
    1 and 2 ranks, or to two lengths), one with a U_P past the regime change if any has it, then
    the one whose U_P reaches the farthest probe, and of those the cheapest, since probes that
    U_P does not use and a run sharing the cores only cost more"""
    key = lambda c: (not np.isfinite(up_late(c)), -s_settled(c), cost(c))
    best = {}
    for c in runs:
        k = c["levels"]
        if k not in best or key(c) < key(best[k]):
            best[k] = c
    return [best[k] for k in sorted(best)]


def seed_setup_deep(c):
    """a 2D ditching run at dx0 = 100 mm with walldiv mirror, separation and the boxes 8 R deep
    under the plate (along the axes or along the plate), none widened by --nest-at"""
    lay = layout(c)
    return (c.get("dim", 2) == 2 and abs(dx0(c) - 0.1) < 1e-9 and walldiv(c) == "mirror"
            and separation(c) >= 0 and lay[:3] + lay[4:] == DEEP_LAYOUT[:3] + DEEP_LAYOUT[4:])


def current_scheme(c):
    """a 2D ditching run of the scheme as it stands: dx0 = 100 mm, walldiv mirror, separation,
    boxes deep under the plate, the default limiter, dissipation and shifting, the seed's 1 m plate"""
    return seed_setup_deep(c) and layout(c) == DEEP_LAYOUT and default_scheme(c) and seed_plate(c)


def plot_current(vert, dit, path, plt):
    """error against cost of the scheme as it stands (walldiv mirror; ditching: separation, boxes
    deep under the plate, dx0 = 100 mm), one line per case whatever the probe row, U_P of the
    sharp-root phase (the whole fit where there is one regime)"""
    fig, ax = plt.subplots(figsize=(8, 5.5))
    v = [c for c in vert if walldiv(c) == "mirror"]
    if v:
        plot_vertical(ax, v, "vertical 4 deg plate: |U_P/117 - 1|", 8)
    for alpha in sorted(REF_DITCH, reverse=True):
        s = one_per_level(c for c in dit if c["alpha"] == alpha and current_scheme(c))
        if not s:
            continue
        e = [abs(up_settled(c) / REF_DITCH[alpha] - 1) for c in s]
        line, = ax.loglog([cost(c) for c in s], e, "^-", label=f"2D ditching {alpha:g} deg: |U_P/{REF_DITCH[alpha]} - 1|, "
                          "the phase the run ends in (past the regime change, else the sharp root)")
        for c, ee in zip(s, e):
            ax.annotate(f"{c['levels']} lev" + (" (past the change)" if np.isfinite(up_late(c)) else ""),
                        (cost(c), ee), fontsize=8)
        es = [abs(up_sharp(c) / REF_DITCH[alpha] - 1) for c in s]
        if es != e:
            ax.loglog([cost(c) for c in s], es, "^:", color=line.get_color(), mfc="none",
                      label="  the same, sharp-root phase only (from 0.15 m to the regime change)")
        # the same probes for every level (10 deg: the window 6 levels leaves before its regime
        # change; 4 deg: the one 8 levels reaches)
        w = [(cost(c), abs(up_early(c) / REF_DITCH[alpha] - 1)) for c in s if np.isfinite(up_early(c))]
        if w:
            lo, hi = EARLY[alpha][:2]
            ax.loglog(*zip(*w), "v--", color=line.get_color(), mfc="none",
                      label=f"  the same over {lo:g}-{hi:g} m at every level")
    ax.axhline(0.05, color="k", lw=0.8, ls=":", label="5%")
    ax.set_xlabel("cost [core-seconds: run time x ranks] (2-core machine)")
    ax.set_ylabel("relative error of U_P against the seed's SPH")
    ax.set_title("walldiv mirror; ditching with separation 1 bar and boxes 8 R deep", fontsize=9)
    ax.legend(fontsize=7, loc="center")          # the middle of the log axis stays empty
    ax.grid(True, which="both", alpha=0.3)
    save_figure(fig, path)


Q_DITCH = 0.5 * 1000.0 * (DITCHING_U ** 2 + DITCHING_V ** 2)     # eq. 6's dynamic pressure [Pa]
POT_DITCH = {a: r["pot"] for a, r in DITCHING_U_P.items()}       # 2D potential flow [19], via the seed


def along_root(c):
    """the root's passage in units of the run's own dx_min: for each probe past the first
    contact's transient (probes.root_probes, the fit's probes in run.py), s/dx_min,
    the local peak speed (secant between its two neighbours, nan at the ends), C_p of its peak
    and whether its wetted front ran ahead of the peak (run.py's second regime)"""
    s, t = np.array(c["probes"], float), np.array(c["peak_times"], float)
    pk = np.array(c["peaks"], float) / Q_DITCH
    tw = np.array(c.get("wet_times", [np.nan] * len(s)), float)
    m = root_probes(s, pk, chord=chord(c)) & np.isfinite(t)
    s, t, pk, tw = s[m], t[m], pk[m], tw[m]
    u = np.full(len(s), np.nan)
    u[1:-1] = (s[2:] - s[:-2]) / (t[2:] - t[:-2])
    ahead = at(s, c.get("regimes", {}).get("ahead", {}).get("s", []))
    # the wetted front's lead over the peak, in dx_min at the seed's U_P
    lead = (t - tw) * REF_DITCH.get(c["alpha"], 20.0) / c["dx_min"]
    return s / c["dx_min"], u, pk, ahead, lead


def long_variant(c):
    """a 2D ditching run that differs from the scheme as it stands only by its boxes (along the
    plate) or its sound speed (a softer water, the cheaper proxy), out to 500 dx_min or more, or
    by its chord and tank (a longer plate, to reach far in dx_min at a coarse level): drawn dashed
    beside the series in the resolution plot, where the far probes are"""
    far = c.get("s_last", 0.0) >= 500 * c["dx_min"] - 1e-9 or not seed_plate(c)
    return (seed_setup_deep(c) and changed_settings(c) in ([], ["c0"]) and not current_scheme(c)
            and far and "peaks" in c)


def variant_name(c):
    """what a long_variant run changes, in words"""
    return ", ".join(plate_words(c) + ([f"tank {tank_name(c)}"] if not seed_tank(c) else []) +
                     (["boxes along the plate"] if layout(c)[3] == "plate" else []) + scheme_changes(c))


def plot_resolution(dit, path, plt, variants=()):
    """local peak speed and peak C_p along the plate against s/dx_min, every 2D run of the scheme
    as it stands: the flow from the trailing edge's first contact is self-similar (no length scale
    while gravity and the plate's far edge do not matter), so what changes at a fixed s/dx_min
    across levels is set by the resolution, not by the physics"""
    runs = [c for c in dit if current_scheme(c) and "peaks" in c]
    alphas = sorted({c["alpha"] for c in runs if c["alpha"] in REF_DITCH}, reverse=True)
    if not alphas:
        return
    fig, ax = plt.subplots(3, len(alphas), figsize=(6 * len(alphas), 12.5), squeeze=False, sharex="col")
    for j, alpha in enumerate(alphas):
        for c in one_per_level(c for c in runs if c["alpha"] == alpha):
            x, u, pk, ahead, lead = along_root(c)
            col = f"C{c['levels'] % 10}"
            lab = f"{c['levels']} levels ({c['dx_min'] * 1e3:.4g} mm)"
            for row, y in ((0, u), (1, pk), (2, lead)):
                ax[row, j].plot(x, y, "-", color=col, lw=0.8)
                ax[row, j].plot(x[~ahead], y[~ahead], "o", color=col, label=lab if row == 2 else None)
                ax[row, j].plot(x[ahead], y[ahead], "o", color=col, mfc="none",
                                label="  wetted front ahead of the peak" if row == 2 and ahead.any() else None)
        longer = iter(("C9", "C8", "C1", "C0", "C2", "C3", "C4", "C6"))      # a longer plate: colours of its own
        for c in sorted((c for c in list(dit) + list(variants) if long_variant(c) and c["alpha"] == alpha),
                        key=lambda c: (c["levels"], chord(c), tank(c))):
            x, u, pk, ahead, lead = along_root(c)
            col = (("k" if c.get("c0", 1480.0) != 1480.0 else f"C{c['levels'] % 10}") if seed_plate(c)
                   else next(longer, "k"))    # a softer water in black, off its level's colour
            lab = f"{c['levels']} levels ({c['dx_min'] * 1e3:.4g} mm), {variant_name(c)}"
            for row, y in ((0, u), (1, pk), (2, lead)):
                ax[row, j].plot(x, y, "--", color=col, lw=0.8)
                ax[row, j].plot(x, y, "s", color=col, mfc="none", ms=4, label=lab if row == 2 else None)
        for ref, ls, name in ((REF_DITCH[alpha], "--", "seed SPH"), (POT_DITCH[alpha], ":", "potential flow")):
            ax[0, j].axhline(ref, color="k", ls=ls, lw=0.8, label=f"{name} {ref} m/s")
            cp = (40.0 + ref) ** 2 / (40.0 ** 2 + 1.5 ** 2)
            ax[1, j].axhline(cp, color="k", ls=ls, lw=0.8, label=f"(U+U_P)^2/(U^2+V^2) at {name}'s U_P: {cp:.2f}")
        ax[0, j].set_title(f"2D ditching {alpha:g} deg", fontsize=10)
        ax[0, j].set_ylabel("local peak speed [m/s] (secant, neighbour probes)")
        ax[1, j].set_ylabel("C_p of the peak (3.8 mm sensor)")
        ax[2, j].set_ylabel(f"lead of the wetted front [dx_min at {REF_DITCH[alpha]} m/s]")
        ax[2, j].set_xlabel("s / dx_min (wetted length in finest spacings)")
        # past a regime change the secants scatter (to 60 m/s at 4 deg): the axis keeps the root's range
        ax[0, j].set_ylim(0.55 * REF_DITCH[alpha], 1.3 * REF_DITCH[alpha])
        # the references where they are drawn; the series below the column, off the data
        for row in range(2):
            ax[row, j].legend(fontsize=7, loc="lower right")
        ax[2, j].legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14))
        for row in range(3):
            ax[row, j].grid(True, alpha=0.3)
    save_figure(fig, path)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
