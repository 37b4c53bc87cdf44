"""Plots and dump reading for plate scenes: pressure-field snapshots near the spray
root and the jet tip through MDAnalysis (LAMMPS dump files with extra columns)."""
from pathlib import Path

import numpy as np


def save_figure(fig, path, dpi=110):
    """Lay the figure out, write it to path and say where it went (the examples' one way)."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    print(f"plot: {path}")


def read_dump(path, columns=("c_st[1]",)):
    """All frames of a LAMMPS custom dump (id type x y z + columns) through MDAnalysis.
    Returns a list of dicts: time step, positions (n, 3) sorted by id, and the columns.
    MDAnalysis needs a fixed atom count; with refinement (fix rsph/apr) the count changes,
    and each frame is then read as a trajectory of its own."""
    path = Path(path)
    counts, starts = [], []
    with open(path) as f:
        lines = f.readlines()
    for k, ln in enumerate(lines):
        if ln.startswith("ITEM: TIMESTEP"):
            starts.append(k)
        elif ln.startswith("ITEM: NUMBER OF ATOMS"):
            counts.append(int(lines[k + 1]))
    if len(set(counts)) <= 1:
        return _read_frames(path, columns)
    import tempfile
    frames = []
    with tempfile.TemporaryDirectory() as tmp:
        for n, k in enumerate(starts):
            end = starts[n + 1] if n + 1 < len(starts) else len(lines)
            one = Path(tmp) / f"frame{n}.dump"
            one.write_text("".join(lines[k:end]))
            fr = _read_frames(one, columns)[0]
            fr["frame"] = n
            frames.append(fr)
    return frames


def _read_frames(path, columns):
    import warnings

    import MDAnalysis as mda
    # MDAnalysis moves the box origin to 0: add the dump's lower box bounds back
    lo = box_lower_bounds(path)
    frames = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")    # LAMMPS dumps carry no masses and no dt (warned per frame)
        u = mda.Universe(str(path), format="LAMMPSDUMP", additional_columns=list(columns),
                         lammps_coordinate_convention="unscaled")
        for ts in u.trajectory:
            fr = dict(step=ts.data.get("step", ts.frame), frame=ts.frame, x=u.atoms.positions.astype(float) + lo,
                      type=np.array(u.atoms.types).astype(int),
                      **{c: np.array(ts.data[c], dtype=float).copy() for c in columns})
            if "i_rsph_apr" in fr:    # refinement: keep the active particles (each place once)
                keep = (fr["i_rsph_apr"].astype(int) & 1) == 0
                fr = {k: (v[keep] if isinstance(v, np.ndarray) else v) for k, v in fr.items()}
            frames.append(fr)
    return frames


def box_lower_bounds(path):
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM: BOX BOUNDS"):
                return np.array([float(next(f).split()[0]) for _ in range(3)])
    raise ValueError(f"{path}: no BOX BOUNDS item")


def jet_tip(frames, wall_types=(2, 3)):
    """Highest fluid particle (y in 2D, z in 3D is not assumed) per frame: (step, x, y)."""
    out = []
    for f in frames:
        m = ~np.isin(f["type"], wall_types)
        k = np.argmax(f["x"][m, 1])
        out.append((f["step"], f["x"][m][k, 0], f["x"][m][k, 1]))
    return np.array(out)


def pressure_snapshot(frame, path, centre, half=0.05, pcol="c_st[1]", title=""):
    """Pressure field of one frame in a square window around 'centre' (e.g. the spray root)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    x = frame["x"]
    m = (np.abs(x[:, 0] - centre[0]) < half) & (np.abs(x[:, 1] - centre[1]) < half)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    sc = ax.scatter(x[m, 0], x[m, 1], c=frame[pcol][m] / 1e5, s=6, cmap="jet")
    fig.colorbar(sc, ax=ax, label="p [bar]")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title or "pressure near the spray root")
    fig.tight_layout()
    fig.savefig(Path(path), dpi=110)
    plt.close(fig)



def plate_coords(frame, first, edge0, tangent, normal, plate_type=3):
    """2D coordinates of a frame's particles in the frame of a translating plate: s along the
    face from its edge, h from the face into the fluid (tangent and normal are unit vectors;
    edge0 is the edge in 'first', the frame at the start). The plate's displacement is read
    from its own particles. Returns s, h and the displacement."""
    x0 = first["x"][first["type"] == plate_type, :2].mean(axis=0)
    x = frame["x"][:, :2]
    d = x[frame["type"] == plate_type].mean(axis=0) - x0
    r = x - (np.asarray(edge0) + d)
    return r @ np.asarray(tangent), r @ np.asarray(normal), d


def plate_face_panels(panels, path, half_s=0.1, depth=0.08, q=1.0, wall_types=(2, 3), pcol="c_st[1]",
                      suptitle=""):
    """2D: the fluid under a moving plate, one panel per (frame, s, h, s at the centre, title) in
    panels, with s, h the frame's plate coordinates (plate_coords), coloured by p/q."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    nc = min(3, len(panels))
    nr = -(-len(panels) // nc)
    fig, axs = plt.subplots(nr, nc, figsize=(5.2 * nc, 2.3 * nr + 0.6), squeeze=False)
    for ax, (fr, s, h, sc, label) in zip(axs.flat, panels):
        m = ~np.isin(fr["type"], wall_types) & (np.abs(s - sc) < half_s) & (h > -0.01) & (h < depth)
        im = ax.scatter(s[m], h[m], c=fr[pcol][m] / q, s=1.5, cmap="jet", vmin=-1, vmax=3, rasterized=True)
        ax.set_xlim(sc - half_s, sc + half_s)
        ax.set_ylim(depth, -0.01)          # the face on top, the fluid below it
        ax.set_title(label, fontsize=8)
        ax.set_aspect("equal")
    for ax in axs.flat[len(panels):]:
        ax.set_visible(False)
    for ax in axs[-1]:
        ax.set_xlabel("s along the face [m]")
    for ax in axs[:, 0]:
        ax.set_ylabel("h below the face [m]")
    fig.colorbar(im, ax=axs, label="C_p", shrink=0.8)
    fig.suptitle(suptitle, fontsize=9)
    fig.savefig(Path(path), dpi=110)
    plt.close(fig)
