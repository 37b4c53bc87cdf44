"""Stress suite: stiff and extreme cases must finish without NaN, keep every fluid
particle out of the body, conserve mass to 1e-12 and keep pressures below twice
the water-hammer pressure rho c0 U; each prints its pressure noise and run time.
Writes out/stress.json.

    python scripts/stress.py [case ...]
"""
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from riemannsph import probes, run_input  # noqa: E402
from riemannsph.scenes import PlateScene  # noqa: E402

OUT = ROOT / "out" / "stress"


def plate_case(name, **kw):
    sc = PlateScene(out=str(OUT / name), probes=[0.1, 0.236, 0.4], track_pmax=True, **kw)
    t0 = time.perf_counter()
    r = sc.run()
    wall = time.perf_counter() - t0
    d = np.loadtxt(OUT / name / "pmax.dat", ndmin=2)
    t, P = probes.read_probes(OUT / name / "probes.dat")
    U = np.hypot(sc.U, sc.Uh)
    hammer = sc.rho0 * sc.c0 * U
    # noise: rms of the probe signal around its 20-sample centred moving average
    smooth = np.column_stack([np.convolve(P[:, k], np.ones(21) / 21, mode="same") for k in range(P.shape[1])])
    noise = float(np.sqrt(np.mean((P[10:-10] - smooth[10:-10]) ** 2)) / hammer)
    return dict(case=name, wall_s=wall, particles=r["natoms"], steps=r["steps"], finite=r["finite"],
                inside=r["inside"], mass_drift=float(abs(d[-1, 2] - d[0, 2]) / d[0, 2]),
                p_max=float(np.nanmax(d[:, 1])), p_limit=2 * hammer, noise=noise,
                note=f"rho c0 U = {hammer/1e5:.1f} bar, max p = {np.nanmax(d[:, 1])/1e5:.1f} bar, "
                     f"deepest fluid centre {r['max_penetration_dx']:.3f} dx past the face")


def tank_case(name, steps, jitter):
    """Hydrostatic tank (H/dx = 20) for a fixed number of steps, optionally starting
    from randomly perturbed positions (jitter in units of dx)."""
    out = OUT / name
    out.mkdir(parents=True, exist_ok=True)
    inp = (ROOT / "examples" / "hydrostatic" / "in.hydrostatic").read_text()
    inp = inp.replace("run          ${nstep} upto", f"run {steps}")
    if jitter:
        inp = inp.replace("group        water type 1", "group        water type 1\n"
                          f"variable     jit equal {jitter}*${{dx}}\n"
                          "displace_atoms water random ${jit} ${jit} 0 4711 units box")
    inp = inp.replace("thermo       500", "thermo       500\ncompute      pmx water reduce max c_st[1]\n"
                      "fix          pmx all print 10 \"$(time:%.10g) $(c_pmx:%.10g) $(f_int[1]:%.17g)\" "
                      "file ${out}/pmax.dat screen no title \"# time max_p mass\"")
    (out / "in.tank").write_text(inp)
    t0 = time.perf_counter()
    lmp = run_input(out / "in.tank", {"nx": 20, "out": out}, log=str(out / "log.lammps"))
    wall = time.perf_counter() - t0
    natoms, nsteps = lmp.get_natoms(), lmp.extract_global("ntimestep")
    lmp.close()
    d = np.loadtxt(out / "hydrostatic.dump", skiprows=9)
    y, p = d[:, 3], d[:, 7]
    finite = bool(np.isfinite(d).all())
    H, rho, g = 1.0, 1000.0, 9.81
    noise = float(np.std(p - rho * g * (H - y)) / (rho * g * H))
    m = np.loadtxt(out / "pmax.dat", ndmin=2)
    inside = int(np.sum((d[:, 2] < 0) | (d[:, 2] > 1.0) | (y < 0)))
    # a hydrostatic tank has no impact speed: bound the pressure by twice rho g H
    return dict(case=name, wall_s=wall, particles=natoms, steps=nsteps, finite=finite, inside=inside,
                mass_drift=float(abs(m[-1, 2] - m[0, 2]) / m[0, 2]), p_max=float(np.nanmax(m[:, 1])),
                p_limit=2 * rho * g * H, noise=noise,
                note="noise = std(p - rho g (H - y))/(rho g H); bound 2 rho g H")


CASES = {
    "real_c0_4deg": lambda: plate_case("real_c0_4deg", c0=1481.0, dx=0.01, width=2.0, depth=1.0),
    "deadrise_4deg": lambda: plate_case("deadrise_4deg", dx=0.01, width=2.0, depth=1.0),
    "deadrise_2deg": lambda: plate_case("deadrise_2deg", alpha=2.0, dx=0.01, width=2.0, depth=1.0),
    "oblique_40ms": lambda: plate_case("oblique_40ms", alpha=10.0, U=1.5, Uh=40.0, c0=1480.0, L=1.0,
                                       dx=0.02, width=3.0, depth=1.0, edge_x=-1.2, t_end=0.02),
    "flat_30ms": lambda: plate_case("flat_30ms", alpha=0.0, U=30.0, c0=600.0, dx=0.01, width=2.0,
                                    depth=1.0, t_end=1.5e-3),
    "hydrostatic_10000": lambda: tank_case("hydrostatic_10000", 10000, 0.0),
    "random_tank": lambda: tank_case("random_tank", 2000, 0.2),
}


def main(argv):
    names = argv or list(CASES)
    rows, ok_all = [], True
    for name in names:
        print(f"== {name}", flush=True)
        try:
            r = CASES[name]()
        except Exception as e:  # a crash is a failed case, reported, not hidden
            r = dict(case=name, error=str(e)[:500], finite=False, inside=-1, mass_drift=float("nan"),
                     p_max=float("nan"), p_limit=0.0, noise=float("nan"), wall_s=0.0, particles=0, steps=0)
        r["pass"] = bool(r["finite"] and r["inside"] == 0 and r["mass_drift"] <= 1e-12
                         and r["p_max"] <= r["p_limit"])
        ok_all &= r["pass"]
        rows.append(r)
        print(f"{'PASS' if r['pass'] else 'FAIL'}  {name:<18s} finite={r['finite']} inside={r['inside']} "
              f"mass drift={r['mass_drift']:.2e} max p/limit={r['p_max']/max(r['p_limit'], 1e-300):.3f} "
              f"noise={r['noise']:.3g} [{r['wall_s']:.1f} s, {r['particles']} particles, {r['steps']} steps]"
              + (f"  {r.get('note', '')}" if r.get("note") else "") + (f"  ERROR {r['error']}" if "error" in r else ""),
              flush=True)
    OUT.mkdir(parents=True, exist_ok=True)
    (ROOT / "out" / "stress.json").write_text(json.dumps(rows, indent=1))
    n = sum(r["pass"] for r in rows)
    print(f"\n{n} passed, {len(rows) - n} failed  (written {ROOT / 'out' / 'stress.json'})")
    return 0 if ok_all else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
