"""Conservation: mass to 1e-12 with walls and gravity; mass and momentum to
round-off in a periodic box without walls or gravity (2D and 3D, with shifting)."""
import numpy as np
import pytest

from conftest import periodic_box, run_dambreak, state


# with the dissipation limiter p* of a pair stays one value for both particles: round-off as without it
@pytest.mark.parametrize("dim,steps,pair", [(2, 300, ""), (3, 60, ""), (2, 300, "dissipation limited")])
def test_periodic_box_conserves_mass_and_momentum(lmp, dim, steps, pair):
    periodic_box(lmp, dim=dim, n=12 if dim == 2 else 8)
    if pair:
        lmp.command(f"pair_style rsph {pair}")
        lmp.command("pair_coeff * * 0.01")
    lmp.command("fix shift all rsph/shift")
    lmp.command("run 0")
    s0 = state(lmp)
    p0 = (s0["m"][:, None] * s0["v"]).sum(axis=0)
    scale = (s0["m"][:, None] * np.abs(s0["v"])).sum()
    lmp.command(f"run {steps}")
    s1 = state(lmp)
    p1 = (s1["m"][:, None] * s1["v"]).sum(axis=0)
    # the particles really moved and exchanged mass (ALE): a non-trivial test
    assert np.abs(s1["m"] - s0["m"]).max() > 1e-9 * s0["m"].mean()
    assert np.abs(s1["x"] - s0["x"]).max() > 1e-4
    assert abs(s1["m"].sum() - s0["m"].sum()) <= 1e-13 * s0["m"].sum()
    assert np.all(np.abs(p1 - p0) <= 1e-13 * scale), (p1 - p0) / scale


def test_dambreak_mass_constant_over_1000_steps():
    L = run_dambreak({"nx": 10, "nrun": 1000, "out": "/tmp/rsph_test_mass"})
    m_end = L.extract_fix("int", 0, 1, 0)
    L.close()
    L = run_dambreak({"nx": 10, "nrun": 1, "out": "/tmp/rsph_test_mass"})
    m_start = L.extract_fix("int", 0, 1, 0)
    L.close()
    assert abs(m_end - m_start) <= 1e-12 * m_start

