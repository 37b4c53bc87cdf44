"""Wall particles of a body of any shape, each face on its own lattice.

pair rsph finds a wall particle's faces from the empty sites of its own lattice
(src/USER-RIEMANNSPH/rsph_wall_normal.h), so a body's particles must lie in rows along each face:
a body filled on the tank's axis-aligned lattice would have a staircase face. Here every face
(an edge in 2D, a triangle in 3D) gets a lattice aligned with it, ``layers`` rows deep into the
body, and keeps the sites nearer to it than to any other face; sites closer than ``min_gap``
spacings to a site already kept (where two faces meet) are dropped.
"""
import numpy as np


def _segment_distance(p, a, b):
    """distance of points p[n, 2] to the segment a-b"""
    ab = b - a
    s = np.clip(((p - a) @ ab) / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(p - (a + s[:, None] * ab), axis=1)


def _inside_polygon(p, poly):
    """points p[n, 2] inside the closed polygon (even-odd rule)"""
    from matplotlib.path import Path
    return Path(poly).contains_points(p)


def _thin_out(pts, min_dist):
    """pts with every point closer than min_dist to an earlier kept one dropped"""
    from scipy.spatial import cKDTree
    keep = np.ones(len(pts), bool)
    tree = cKDTree(pts)
    for i in range(len(pts)):
        if keep[i]:
            near = np.array(tree.query_ball_point(pts[i], min_dist * (1 - 1e-12)), dtype=int)
            keep[near[near > i]] = False
    return pts[keep]


def polygon_particles(vertices, dx, layers=4, faces=None, min_gap=0.6):
    """Wall particles (n, 2) of the closed polygon 'vertices' (counter-clockwise or not): for each
    edge in 'faces' (indices i of edges vertices[i] -> vertices[i+1]; default all), sites at
    (i + 1/2) ds along the edge (ds = its length / round(length / dx)) and (k + 1/2) dx into the
    body for k < layers, kept where that edge is the nearest and the site is inside the polygon.
    The outer row lies dx/2 inside each face, so the face is where pair rsph puts it."""
    P = np.asarray(vertices, dtype=float)
    if P.ndim != 2 or P.shape[1] != 2 or len(P) < 3:
        raise ValueError("a polygon needs at least 3 (x, y) vertices")
    n = len(P)
    edges = [(P[i], P[(i + 1) % n]) for i in range(n)]
    if any(np.linalg.norm(b - a) < dx for a, b in edges):
        raise ValueError(f"an edge of the polygon is shorter than the spacing dx = {dx}")
    area2 = sum(a[0] * b[1] - b[0] * a[1] for a, b in edges)
    sign = 1.0 if area2 > 0 else -1.0           # inward normal: left of the edge if counter-clockwise
    faces = range(n) if faces is None else faces
    out = []
    for f in faces:
        a, b = edges[f]
        L = np.linalg.norm(b - a)
        t = (b - a) / L
        n_in = sign * np.array([-t[1], t[0]])
        m = max(1, int(round(L / dx)))
        ds = L / m
        s = (np.arange(m) + 0.5) * ds
        k = (np.arange(layers) + 0.5) * dx
        pts = (a + s[:, None, None] * t + k[None, :, None] * n_in).reshape(-1, 2)
        d = np.array([_segment_distance(pts, *e) for e in edges])      # [edge, point]
        own = d[f] <= d.min(axis=0) + 1e-12 * dx
        out.append(pts[own & _inside_polygon(pts, P)])
    pts = np.concatenate(out)
    return _thin_out(pts, min_gap * dx)


def prism(pts2d, dx, span):
    """2D particles repeated across z over 'span' (centred on z = 0), on the spacing dx"""
    nz = max(1, int(round(span / dx)))
    z = (np.arange(nz) + 0.5) * span / nz - 0.5 * span
    return np.array([[p[0], p[1], zz] for zz in z for p in pts2d])


def stl_particles(path, dx, layers=3, min_gap=0.6):
    """Wall particles (n, 3) of the closed triangle mesh in an STL (or any file trimesh reads):
    each planar facet (coplanar neighbouring triangles, or one triangle) gets a square lattice in
    its plane with rows along its longest boundary edge; its sites inside the facet, at
    (k + 1/2) dx into the body for k < layers, are kept where that facet's plane is the nearest
    face and the site is inside the body; sites closer than min_gap spacings to one kept are dropped."""
    import trimesh
    from matplotlib.path import Path
    mesh = trimesh.load_mesh(str(path))
    if not mesh.is_watertight:
        raise ValueError(f"{path}: the mesh is not closed (watertight); wall particles need an inside")
    if mesh.volume < 0:
        mesh.invert()
    grouped = set(int(f) for g in mesh.facets for f in g)
    facets = [list(g) for g in mesh.facets] + [[f] for f in range(len(mesh.faces)) if f not in grouped]
    V = mesh.vertices
    out, normal_of = [], []
    for g in facets:
        nrm = mesh.face_normals[g[0]]                    # outward
        # the facet's boundary edges: those of its triangles that only one of them has
        edges = {}
        for f in g:
            tri = mesh.faces[f]
            for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
                edges[tuple(sorted((a, b)))] = edges.get(tuple(sorted((a, b))), 0) + 1
        boundary = [e for e, cnt in edges.items() if cnt == 1]
        a, b = max(boundary, key=lambda e: np.linalg.norm(V[e[1]] - V[e[0]]))
        o, u = V[a], (V[b] - V[a]) / np.linalg.norm(V[b] - V[a])
        w = np.cross(nrm, u)
        tris = [np.array([[(V[v] - o) @ u, (V[v] - o) @ w] for v in mesh.faces[f]]) for f in g]
        q = np.concatenate(tris)
        lo, hi = q.min(axis=0), q.max(axis=0)
        su, sw = np.arange(lo[0] + 0.5 * dx, hi[0], dx), np.arange(lo[1] + 0.5 * dx, hi[1], dx)
        if not len(su) or not len(sw):
            continue
        U, W = np.meshgrid(su, sw)
        uv = np.column_stack([U.ravel(), W.ravel()])
        on = np.zeros(len(uv), bool)
        for t in tris:
            on |= Path(t).contains_points(uv)
        uv = uv[on]
        for k in range(layers):
            out.append(o + uv[:, :1] * u + uv[:, 1:] * w - (k + 0.5) * dx * nrm)
            normal_of.append(np.tile(nrm, (len(uv), 1)))
    if not out:
        raise ValueError(f"{path}: no facet is larger than the spacing dx = {dx}")
    pts, nrm = np.concatenate(out), np.concatenate(normal_of)
    _, _, nearest = trimesh.proximity.closest_point(mesh, pts)
    own = np.einsum("ij,ij->i", mesh.face_normals[nearest], nrm) > 1 - 1e-6
    pts = pts[own & mesh.contains(pts)]
    return _thin_out(pts, min_gap * dx)
