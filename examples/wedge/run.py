#!/usr/bin/env python3
"""Symmetric wedge entering still water at constant speed (deadrise 10 and 20 deg): the pressure
along the face against Wagner theory, the force against the modified Logvinovich model (MLM,
Korobkin 2004), the spray root's position and speed against Wagner's c(t).

    python examples/wedge/run.py                       # CI size: B/dx = 50, both angles
    python examples/wedge/run.py --bdx 50 100 200      # the convergence study of the README

The half-width (the position of the pressure peak) is compared at the time since the contact that
the force shows (see analyse), over the fit window.
"""
import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "python"))
from riemannsph import theory  # noqa: E402
from riemannsph.checks import Check, finish  # noqa: E402
from riemannsph.probes import read_probe_columns  # noqa: E402
from riemannsph.scenes import WedgeScene  # noqa: E402

B, V, RHO = 0.1, 1.0, 1000.0
WINDOW = (0.3, 0.85)        # part of the run (of its end time) over which rates are fitted
CDX_STEP = 10               # width of the c/dx windows of the force rate (force_rate_by_cdx)


def force_rate_by_cdx(sc, tf, F, slope_mlm):
    """the force rate over the MLM's in windows of Wagner's half-width in spacings, c' t / dx. A wedge
    at constant speed without gravity has no length but dx: the run at B/dx = 2N is the run at N
    carried on to twice the c/dx (until the flow nears the chine), so this is the convergence with
    the spacing, from one run"""
    cdx = theory.wagner_gamma(sc.beta) * sc.V * tf / sc.dx
    top = cdx[np.searchsorted(tf, WINDOW[1] * sc.t_end)]
    rows = []
    for lo in range(CDX_STEP, int(top) - CDX_STEP + 1, CDX_STEP):
        w = (cdx >= lo) & (cdx < lo + CDX_STEP)
        if w.sum() > 5:
            rows.append([lo, lo + CDX_STEP, float(np.polyfit(tf[w], F[w], 1)[0] / slope_mlm)])
    return rows


def analyse(sc, out):
    """figures of one run against Wagner and the MLM. The body feels the water a little before
    the geometric contact (its wall condition acts across the kernel radius), which shifts every
    history in time by a fraction of dx/V; the time origin t0 is therefore the zero of a line
    fitted to the force over the window, and the half-width is compared at t - t0. The growth
    rate of the force needs no origin."""
    f = np.loadtxt(out / "force.dat", ndmin=2)
    tf, F = f[:, 0], (2.0 if sc.half else 1.0) * f[:, 2]          # the whole wedge
    rec = read_probe_columns(out / "probes.dat")
    tp, P = rec["t"], rec["p"]
    Pb = rec.get("pbody")
    xs = np.array(sc.probes) * math.cos(math.radians(sc.beta))
    lo, hi = WINDOW[0] * sc.t_end, WINDOW[1] * sc.t_end
    wf, w = (tf > lo) & (tf < hi), (tp > lo) & (tp < hi)
    slope, icpt = np.polyfit(tf[wf], F[wf], 1)
    t0 = -icpt / slope                                          # the force's contact time
    t_geom = 0.5 * sc.dx / sc.V                                 # keel at dx/2 above the water
    i_peak = np.argmax(P, axis=1)
    x_root, p_max = xs[i_peak], P[np.arange(len(tp)), i_peak]
    k = np.argmin(np.abs(tp - hi))
    g = theory.wagner_gamma(sc.beta)
    slope_mlm = theory.mlm_wedge_force(RHO, sc.V, 1.0, sc.beta)
    q = 0.5 * RHO * sc.V ** 2
    # the face integrals of the fluid pressure and of the stress the body feels, over the body force
    ds = sc.probes[1] - sc.probes[0]
    Fy = np.interp(tp, tf, F) / (2.0 if sc.half else 1.0)
    cb = math.cos(math.radians(sc.beta))
    integ = lambda A: np.trapezoid(A, dx=ds, axis=1) * cb
    ratio = lambda A: float(np.sum(integ(A)[w]) / np.sum(Fy[w]))
    extra = {}
    if Pb is not None:
        ib = np.argmax(Pb, axis=1)
        extra = dict(cp_max_body=float(np.mean(Pb[np.arange(len(tp)), ib][w]) / q),
                     pbody_force_ratio=ratio(Pb))
    extra["force_rate_by_cdx"] = force_rate_by_cdx(sc, tf, F, slope_mlm)
    return dict(**extra, probe_force_ratio=ratio(P), beta=sc.beta, bdx=round(B / sc.dx), dx=sc.dx, c0=sc.c0, t_end=sc.t_end, half=sc.half, t0=t0,
                contact_lead_dx=(t_geom - t0) * sc.V / sc.dx,
                force_slope_ratio=slope / slope_mlm,
                force_slope_wagner_ratio=slope / theory.wagner_wedge_force(RHO, sc.V, 1.0, sc.beta),
                half_width=float(x_root[k]), half_width_time=float(tp[k] - t0),
                half_width_ratio=float(x_root[k] / theory.wagner_half_width(sc.V, tp[k] - t0, sc.beta)),
                half_width_ratio_geom=float(x_root[k] / theory.wagner_half_width(sc.V, tp[k] - t_geom, sc.beta)),
                root_speed_ratio=float(np.polyfit(tp[w], x_root[w], 1)[0] / (g * sc.V)),
                cp_max=float(np.mean(p_max[w]) / q), cp_max_wagner=g * g,
                cp_max_x_over_c=float(np.mean(x_root[w] / theory.wagner_half_width(sc.V, tp[w] - t0, sc.beta))))


def run_case(beta, bdx, out, reuse=False, mach=0.0):
    c0 = mach * theory.wagner_gamma(beta) * V     # 0: the scene's default
    sc = WedgeScene(beta=beta, V=V, half_breadth=B, dx=B / bdx, c0=c0, out=str(out))
    done = out / "result.json"
    if reuse and done.is_file():
        res = json.loads(done.read_text())
        res.setdefault("particle_steps_per_s", res["natoms"] * res["steps"] / res["wall"])
    else:
        t = time.time()
        res = sc.run()
        res["wall"] = time.time() - t
        res["particle_steps_per_s"] = res["natoms"] * res["steps"] / res["wall"]
        done.write_text(json.dumps(res, indent=1))
    res.update(analyse(sc, out))
    return sc, res


def plot(cases, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 4, figsize=(20, 4))
    for sc, r in cases:
        out = Path(sc.out)
        t0 = r["t0"]
        f = np.loadtxt(out / "force.dat", ndmin=2)
        tt = f[:, 0] - t0
        ax[0].plot(tt / sc.t_end, (2 if sc.half else 1) * f[:, 2] / (RHO * V ** 3 * sc.t_end), label=f"rsph {sc.beta:g} deg, B/dx {r['bdx']}")
        rec = read_probe_columns(out / "probes.dat")
        k = np.argmin(np.abs(rec["t"] - t0 - 0.7 * sc.t_end))
        c = theory.wagner_half_width(V, rec["t"][k] - t0, sc.beta)
        xs = np.array(sc.probes) * math.cos(math.radians(sc.beta))
        line, = ax[1].plot(xs / c, rec["p"][k] / (0.5 * RHO * V * V), label=f"fluid p, {sc.beta:g} deg, B/dx {r['bdx']}")
        if "pbody" in rec:
            ax[1].plot(xs / c, rec["pbody"][k] / (0.5 * RHO * V * V), "-.", color=line.get_color(),
                       label=f"p_body, {sc.beta:g} deg, B/dx {r['bdx']}")
    for beta in sorted({sc.beta for sc, _ in cases}):
        sc = next(s for s, _ in cases if s.beta == beta)
        tt = np.linspace(0, sc.t_end, 50)
        ax[0].plot(tt / sc.t_end, [theory.mlm_wedge_force(RHO, V, x, beta) / (RHO * V ** 3 * sc.t_end) for x in tt], "k--", lw=1)
        ax[0].plot(tt / sc.t_end, theory.wagner_wedge_force(RHO, V, tt, beta) / (RHO * V ** 3 * sc.t_end), "k:", lw=1)
        q = np.linspace(0, 0.995, 200)
        ax[1].plot(q, theory.wagner_cp(q, 1.0, beta), "k:", lw=1)
        ax[1].plot(q, theory.mlm_wedge_cp(q, 1.0, beta), "k--", lw=1)
    for beta, mark in zip(sorted({sc.beta for sc, _ in cases}), "os^v"):
        rs = sorted((r for sc, r in cases if sc.beta == beta), key=lambda r: r["wall"])
        wall = [r["wall"] for r in rs]
        ax[2].loglog(wall, [abs(r["force_slope_ratio"] - 1) for r in rs], mark + "-", label=f"force rate, {beta:g} deg")
        ax[2].loglog(wall, [abs(r["half_width_ratio"] - 1) for r in rs], mark + "--", label=f"half-width, {beta:g} deg")
    for sc, r in cases:
        rc = np.array(r["force_rate_by_cdx"])
        if len(rc):
            ax[3].plot(0.5 * (rc[:, 0] + rc[:, 1]), rc[:, 2], "o-", ms=3,
                       label=f"{sc.beta:g} deg, B/dx {r['bdx']}, c0 {r['c0'] / (theory.wagner_gamma(sc.beta) * V):.0f} c'")
    for beta in sorted({sc.beta for sc, _ in cases}):
        ax[3].axvline(theory.wagner_jet_cdx(beta), color="0.6", lw=0.8, ls=":")
    ax[3].axhline(1.0, color="k", lw=0.8, ls="--")
    ax[3].set(xlabel="c / dx (Wagner's half-width in spacings)", ylabel="dF/dt : MLM",
              title="force rate against c/dx (: jet thickness = dx)", xscale="log")
    ax[2].set(xlabel="run time (s, 1 core)", ylabel="relative error", title="error against run time (B/dx 50, 100, ...)")
    ax[0].set(xlabel="t / t_end", ylabel="F / (rho V^3 t_end)", title="force (-- MLM, : Wagner)")
    ax[1].set(xlabel="x / c_Wagner", ylabel="C_p = 2p/(rho V^2)", title="face pressure at 0.7 t_end", ylim=(0, None))
    for a in ax:
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--beta", type=float, nargs="+", default=[10.0, 20.0])
    ap.add_argument("--bdx", type=int, nargs="+", default=[50], help="half-breadth over spacing")
    ap.add_argument("--mach", type=float, nargs="+", default=[0.0],
                    help="c0 over Wagner's wetting speed c' (0: the scene's default, 12)")
    ap.add_argument("--out", default=str(ROOT / "out" / "wedge"))
    ap.add_argument("--reuse", action="store_true", help="take finished runs found in --out")
    ap.add_argument("--report", default=str(ROOT / "out" / "examples.json"))
    a = ap.parse_args(argv)
    out = Path(a.out).resolve()
    cases = []
    for beta in a.beta:
        for bdx in a.bdx:
            for m in a.mach:
                tag = f"_mach{m:g}" if m else ""
                cases.append(run_case(beta, bdx, out / f"beta{beta:g}_bdx{bdx}{tag}", reuse=a.reuse, mach=m))
    print(f"{'beta':>5} {'B/dx':>5} {'c0/c_':>5} {'dF/dt:MLM':>9} {'dF/dt:W':>7} {'c:c_W':>6} {'c:c_W geo':>9} {'lead/dx':>7} "
          f"{'Cp_max':>6} {'body':>6} {'Wagner':>6} {'∫p/F':>5} {'∫pb/F':>5} {'inside':>6} {'run s':>6} {'p-steps/s':>9}")
    rows, checks = [], []
    for sc, r in cases:
        row = {k: r[k] for k in ("beta", "bdx", "c0", "half", "force_slope_ratio", "force_slope_wagner_ratio",
                                 "half_width_ratio", "half_width_ratio_geom", "contact_lead_dx", "root_speed_ratio",
                                 "cp_max", "cp_max_wagner", "cp_max_x_over_c", "inside", "wall", "probe_force_ratio",
                                 "particle_steps_per_s", "natoms", "steps", "force_rate_by_cdx")}
        row.update({k: r.get(k, float("nan")) for k in ("cp_max_body", "pbody_force_ratio")})
        row["mach"] = r["c0"] / (theory.wagner_gamma(r["beta"]) * V)
        rows.append(row)
        print(f"{row['beta']:5g} {row['bdx']:5d} {row['mach']:5.0f} {row['force_slope_ratio']:9.3f} {row['force_slope_wagner_ratio']:7.3f} "
              f"{row['half_width_ratio']:6.3f} {row['half_width_ratio_geom']:9.3f} {row['contact_lead_dx']:7.2f} "
              f"{row['cp_max']:6.1f} {row['cp_max_body']:6.1f} {row['cp_max_wagner']:6.1f} {row['probe_force_ratio']:5.2f} "
              f"{row['pbody_force_ratio']:5.2f} {row['inside']:6d} "
              f"{row['wall']:6.0f} {row['particle_steps_per_s']:9.3g}")
        common = dict(wall_s=r["wall"], particles=r["natoms"], steps=r["steps"])
        name = f"{r['beta']:g}deg B/dx={r['bdx']}" + (f" c0={row['mach']:.0f}c'" if len(a.mach) > 1 else "")
        checks += [Check("wedge", f"force rate / MLM {name}", row["force_slope_ratio"], 1.0, 0.10, "rel", **common),
                   # the peak's position over the fit window, not one sample: at c/dx ~ 45 (the 20 deg
                   # CI run's end) the spray root's transition moves the single peak by a probe or two
                   Check("wedge", f"half-width / Wagner, fit window {name}", row["cp_max_x_over_c"], 1.0, 0.05, "rel",
                         **common, note=f"at the window's end {row['half_width_ratio']:.3f}"),
                   Check("wedge", f"fluid inside the wedge {name}", row["inside"], 0, 0, "max", **common)]
    print("force rate : MLM in windows of c/dx (one self-similar problem at every B/dx; the Wagner jet is a "
          "spacing thick at c/dx = " + ", ".join(f"{theory.wagner_jet_cdx(b):.0f} ({b:g} deg)" for b in a.beta) + ")")
    for row in rows:
        print(f"  {row['beta']:g} deg B/dx {row['bdx']} c0 {row['mach']:.0f} c': " +
              " ".join(f"{lo}-{hi} {x:.2f}" for lo, hi, x in row["force_rate_by_cdx"]))
    (out / "summary.json").write_text(json.dumps(rows, indent=1))
    plot(cases, out / "wedge.png")
    print(f"plot: {out / 'wedge.png'}")
    for c in checks:
        print(c.line())
    return finish(checks, a.report)


if __name__ == "__main__":
    sys.exit(main())
