"""Water-entry theory used by the plate examples (seed paper eqs. 3-6, physics.md 1.2, 4).

All functions take SI values and angles in degrees.
"""
import math

# the ditching cases of seed section 4: speeds (m/s) and the spray-root speed U_P along the plate,
# relative to it, by pitch (deg): the seed's 2D SPH and the 2D potential flow of its ref. [19]
DITCHING_U, DITCHING_V = 40.0, 1.5
DITCHING_U_P = {10.0: dict(sph=23.9, pot=23.6), 4.0: dict(sph=41.7, pot=47.3)}


def wagner_up(U, alpha_deg):
    """Wagner spray-root (pressure-peak) speed along a wedge, seed eq. 5: (pi/2) U cot(alpha)."""
    return 0.5 * math.pi * U / math.tan(math.radians(alpha_deg))


def wagner_peak_pressure(rho, U, alpha_deg):
    """Wagner peak pressure, seed eq. 3: 1/2 rho U^2 (pi^2/4) / tan^2(alpha)."""
    t = math.tan(math.radians(alpha_deg))
    return 0.5 * rho * U * U * (math.pi ** 2 / 4.0) / (t * t)


def water_hammer(rho, c0, U):
    """Acoustic (water-hammer) limit rho c0 U."""
    return rho * c0 * U


def cp_peak(p_max, rho, u_p):
    """Peak-pressure / propagation-speed correlation, seed eq. 4: P_max / (1/2 rho U_P^2); ~1."""
    return p_max / (0.5 * rho * u_p * u_p)


def cp_ditching(p, rho, U, V):
    """Pressure coefficient of the ditching cases, seed eq. 6: P / (1/2 rho U^2 (1 + (V/U)^2))."""
    return p / (0.5 * rho * U * U * (1.0 + (V / U) ** 2))


def cp_peak_ditching(U, V, u_p):
    """Expected C_p peak for oblique entry with the spray-root speed relative to still
    water, (U + U_P)^2 / (U^2 + V^2) (physics.md 4.4)."""
    return (U + u_p) ** 2 / (U * U + V * V)


def stiffened_pressure(rho, rho0, c0, gamma=7.0):
    """pair rsph's EOS with no background pressure (fix rsph/integrate 'eos T rho0 c0 7 0'):
    rho0 c0^2 / gamma ((rho / rho0)^gamma - 1); works on numpy arrays."""
    return rho0 * c0 ** 2 / gamma * ((rho / rho0) ** gamma - 1.0)


# --- symmetric wedge at constant speed V, deadrise beta (physics.md 4.1; examples/wedge) ---------

def wagner_gamma(beta_deg):
    """Wagner's wetting speed over the entry speed, c'/V = pi / (2 tan beta)."""
    return 0.5 * math.pi / math.tan(math.radians(beta_deg))


def wagner_half_width(V, t, beta_deg):
    """Wagner's wetted half-width c(t) = (pi/2) V t / tan beta (horizontal, from the keel)."""
    return wagner_gamma(beta_deg) * V * t


def wagner_jet_thickness(c, beta_deg):
    """Thickness of the spray jet in Wagner's inner solution, delta = pi V^2 c / (8 (dc/dt)^2)
    (Howison, Ockendon & Wilson 1991, J. Fluid Mech. 222; recalled, not checked against the
    paper here): for a wedge at constant speed, c tan^2(beta) / (2 pi)."""
    return c * math.tan(math.radians(beta_deg)) ** 2 / (2.0 * math.pi)


def wagner_jet_cdx(beta_deg):
    """The half-width c/dx at which Wagner's jet is one spacing thick: 2 pi / tan^2(beta)."""
    return 1.0 / wagner_jet_thickness(1.0, beta_deg)


def wagner_cp(x, c, beta_deg):
    """Wagner's outer pressure coefficient 2p/(rho V^2) at |x| < c (physics.md 4.1):
    (pi / tan beta) / sqrt(1 - x^2/c^2) - (x^2/c^2) / (1 - x^2/c^2)."""
    import numpy as np
    q2 = (np.asarray(x, dtype=float) / c) ** 2
    return 2.0 * wagner_gamma(beta_deg) / np.sqrt(1.0 - q2) - q2 / (1.0 - q2)


def wagner_wedge_force(rho, V, t, beta_deg):
    """Wagner's vertical force per unit length on the whole wedge, rho pi c c' V."""
    g = wagner_gamma(beta_deg)
    return rho * math.pi * g * g * V ** 3 * t


def mlm_wedge_cp(x, c, beta_deg):
    """Modified Logvinovich model (Korobkin 2004, Eur. J. Appl. Math. 15) for a wedge at constant
    speed: Bernoulli's equation on the body surface with the body-surface potential
    phi = -V (sqrt(c^2 - x^2) + f(x) - h) (Wagner's flat-plate potential continued to the body by
    its first Taylor term), which gives
        2p/(rho V^2) = 2 gamma / sqrt(1 - x^2/c^2) - (x^2/c^2) / ((1 - x^2/c^2)(1 + tan^2 beta)) - 1
    with gamma = c'/V = pi/(2 tan beta); negative values (near c) are cut to 0."""
    import numpy as np
    s = 1.0 + math.tan(math.radians(beta_deg)) ** 2
    q2 = (np.asarray(x, dtype=float) / c) ** 2
    cp = 2.0 * wagner_gamma(beta_deg) / np.sqrt(1.0 - q2) - q2 / ((1.0 - q2) * s) - 1.0
    return np.maximum(cp, 0.0)


def mlm_wedge_force(rho, V, t, beta_deg):
    """Vertical force per unit length on the whole wedge from mlm_wedge_cp, integrated in closed form
    over |x| < q* c where the pressure falls to 0:
        F = rho V^2 c * 2 [gamma asin q* - (atanh q* - q*) / (2 (1 + tan^2 beta)) - q*/2]."""
    from scipy.optimize import brentq
    g = wagner_gamma(beta_deg)
    s = 1.0 + math.tan(math.radians(beta_deg)) ** 2
    q = brentq(lambda q: g / math.sqrt(1 - q * q) - 0.5 * q * q / ((1 - q * q) * s) - 0.5, 0.0, 1 - 1e-15)
    c = g * V * t
    return rho * V * V * c * 2.0 * (g * math.asin(q) - (math.atanh(q) - q) / (2.0 * s) - 0.5 * q)


def wedge_chine_time(V, half_breadth, beta_deg):
    """Wagner's time at which the wetted half-width reaches the chine (half_breadth)."""
    return half_breadth / (wagner_gamma(beta_deg) * V)
