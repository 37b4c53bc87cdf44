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
