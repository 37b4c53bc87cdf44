"""The water along a 2D plate's wetted face, from one state of a run (restart file or dump):
where the first fluid row sits, the face pressure and the spray root, and the water ahead of the
root with its speed along the face relative to the plate (the jet).

Coordinates follow scenes.PlateScene: the face is the plate's lower face through its left (first
wetted, trailing) edge, t = (cos a, sin a) along it towards the other edge, and the plate's
particles sit at (k + 1/2) dx above it, so a fluid lattice touching the face has its first row at
dx/2 below it."""
import math

import numpy as np

from .theory import cp_ditching, stiffened_pressure


def face_frame(x, typ, alpha_deg, dx, plate_type=3):
    """s along the face from the plate's trailing edge and h below the face (h > 0 in the water)
    for every particle, from the plate particles' own positions"""
    a = math.radians(alpha_deg)
    t = np.array([math.cos(a), math.sin(a)])
    n_in = np.array([-math.sin(a), math.cos(a)])           # from the face into the plate
    plate = typ == plate_type
    if not plate.any():
        raise ValueError(f"no plate particles (type {plate_type}) in this state")
    sp, npl = x[plate] @ t, x[plate] @ n_in
    s = x @ t - (sp.min() - 0.5 * dx)
    h = (npl.min() - 0.5 * dx) - x @ n_in
    return s, h, t, n_in


def face_profile(x, v, rho, typ, alpha_deg, dx, rho0=1000.0, c0=1480.0, U=40.0, V=1.5, u_p=None,
                 chord=1.0, plate_type=3, fluid_types=None, ahead_dx=40, sheet_dx=3.0):
    """Profile of the water on the face of one 2D state (x, v: n x 2 or n x 3; rho, typ: n).

    Returns a dict:
      root_s, root_cp: the largest face pressure (fluid within 2 dx of the face), as C_p of eq. 6;
      gap: [(s, h_first / dx)] the distance of the nearest fluid particle below the face, per
           0.1 m of wetted face behind the root (dx/2 for water touching the face as a lattice);
      ahead: the fluid within sheet_dx spacings of the face over ahead_dx spacings ahead of the
           root: count, the largest and the mean speed along the face relative to the plate
           (> 0 towards the leading edge), the front of that sheet (s of its farthest particle);
      jet_theory: U + 2 U_P, a Wagner root's jet speed relative to the plate (with u_p given)."""
    x = np.asarray(x, float)[:, :2]
    v = np.asarray(v, float)[:, :2]
    typ = np.asarray(typ)
    s, h, t, _ = face_frame(x, typ, alpha_deg, dx, plate_type)
    plate = typ == plate_type
    vp = v[plate].mean(axis=0)
    fluid = np.isin(typ, fluid_types) if fluid_types is not None else (typ == 1) | (typ > 3)
    ut = (v - vp) @ t
    cp = cp_ditching(stiffened_pressure(np.asarray(rho, float), rho0, c0), rho0, U, V)
    face = fluid & (h > -dx) & (h < 2.0 * dx) & (s > 0) & (s < chord)
    if not face.any():
        raise ValueError("no water on the face in this state")
    k = np.argmax(np.where(face, cp, -np.inf))
    root_s, root_cp = float(s[k]), float(cp[k])
    gap = []
    for lo in np.arange(0.0, root_s - 0.05, 0.1):
        sel = fluid & (s >= lo) & (s < lo + 0.1) & (h > -dx) & (h < 6.0 * dx)
        if sel.any():
            # the first row: per spacing of face the nearest particle, then the median of those
            bins = np.floor((s[sel] - lo) / dx).astype(int)
            first = np.full(bins.max() + 1, np.inf)
            np.minimum.at(first, bins, h[sel])
            gap.append((round(float(lo + 0.05), 4), float(np.median(first[np.isfinite(first)]) / dx)))
    sheet = fluid & (s > root_s) & (s < root_s + ahead_dx * dx) & (h > -dx) & (h < sheet_dx * dx)
    ahead = dict(count=int(sheet.sum()))
    if sheet.any():
        ahead.update(u_max=float(ut[sheet].max()), u_mean=float(ut[sheet].mean()),
                     front_dx=float((s[sheet].max() - root_s) / dx))
    out = dict(plate_v=[float(c) for c in vp], root_s=root_s, root_dx=root_s / dx, root_cp=root_cp,
               gap=gap, ahead=ahead)
    if u_p is not None:
        out["jet_theory"] = U + 2.0 * u_p
    return out
