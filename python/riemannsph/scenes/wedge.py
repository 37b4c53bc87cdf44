"""WedgeScene: a wedge entering still water at constant speed, 2D or a 3D prism.

    from riemannsph.scenes import WedgeScene
    sc = WedgeScene(beta=10.0, V=1.0, half_breadth=0.1, dx=0.002, out="out/wedge")
    res = sc.run()          # probes along the right face, force.dat, progress bar

A symmetric wedge is modelled by default as its right half against a wall at x = 0 (pair rsph's
wall mirror is a symmetry plane for this inviscid flow): half the particles. half=False (or an
asymmetric wedge, beta_left) builds the whole wedge from a polygon, each face on its own lattice.
The tank is sized from the acoustic round trip: the sound of the first contact, reflected from
the floor and the side walls, comes back to the wedge later than the end of the run.
"""
import math
from dataclasses import dataclass, field

import numpy as np

from .. import theory
from .body import polygon_particles, prism
from .plate import PlateScene


@dataclass
class WedgeScene(PlateScene):
    beta: float = 10.0              # deadrise of the right face (degrees)
    beta_left: float = None         # deadrise of the left face (None: symmetric)
    V: float = 1.0                  # entry speed (m/s, downwards)
    half_breadth: float = 0.1       # horizontal distance keel to chine (m), each side
    half: bool = None               # model the right half against a symmetry wall (None: if symmetric)
    c0: float = 0.0                 # sound speed (0: 12 times Wagner's wetting speed c' = V pi/(2 tan beta);
    #                                 the force falls short of the incompressible one by about 0.7 c'/c0,
    #                                 examples/wedge/README.md)
    width: float = 0.0              # tank width (0: from the acoustic round trip)
    depth: float = 0.0              # water depth (0: from the acoustic round trip)
    chine_fraction: float = 0.9     # end the run when Wagner's c(t) reaches this part of the half-breadth
    probe_ds: float = 0.0           # probe spacing along the face (0: dx/2)
    probes: list = field(default_factory=list)   # right-face probe positions s from the keel (m);
    #                                 [] : a row every probe_ds over the whole face
    probes_left: list = field(default_factory=list)   # left face (whole wedge only)
    force_every: int = 1
    pbody: bool = True              # probes also write the normal stress the wedge feels (fix
    #                                 rsph/probe pbody: its face integral is the body's force)
    out: str = "out/wedge"

    def __post_init__(self):
        if self.beta_left is None:
            self.beta_left = self.beta
        if self.half is None:
            self.half = self.beta_left == self.beta
        if self.half and self.beta_left != self.beta:
            raise ValueError("half=True needs a symmetric wedge (beta_left == beta)")
        for b in (self.beta, self.beta_left):
            if not 1.0 <= b < 60.0:
                raise ValueError(f"deadrise {b} deg: WedgeScene takes 1 <= beta < 60 degrees")
        if self.V <= 0 or self.half_breadth <= 0 or self.dx <= 0:
            raise ValueError("need V > 0, half_breadth > 0 and dx > 0")
        if self.half_breadth < 10 * self.dx:
            raise ValueError(f"half_breadth {self.half_breadth} m is under 10 spacings: refine dx")
        # the plate of PlateScene is the right face: from the keel, at the deadrise
        self.alpha, self.U, self.Uh, self.edge_x = self.beta, self.V, 0.0, 0.0
        self.L = self.half_breadth / math.cos(math.radians(self.beta))
        if self.c0 <= 0:
            self.c0 = 12.0 * theory.wagner_gamma(min(self.beta, self.beta_left)) * self.V
        if self.t_end <= 0:
            self.t_end = self.chine_fraction * theory.wedge_chine_time(self.V, self.half_breadth, self.beta)
        reach = 0.6 * self.c0 * self.t_end     # sound out and back: 1.2 t_end
        if self.depth <= 0:
            self.depth = max(reach, 2 * self.half_breadth)
        if self.width <= 0:
            # from the keel to a side wall and back to the chine: width/2 + width/2 - B > 1.2 c0 t_end
            self.width = 2 * reach + self.half_breadth + 2 * self.half_breadth
        if self.half:
            self.x_left = 0.0
        if not self.probes:
            ds = self.probe_ds or self.dx / 2
            self.probes = list(np.arange(ds, self.L - 0.5 * ds, ds))

    @property
    def acoustic_round_trip(self):
        """time for the sound of the first contact to come back from the floor (s)"""
        return 2 * self.depth / self.c0

    def chine_height(self, beta):
        return 0.5 * self.dx + self.half_breadth * math.tan(math.radians(beta))

    def polygon(self):
        """the whole wedge's outline at t = 0: keel half a spacing above the water, chines, and a
        vertical side of a kernel radius above each chine (counter-clockwise)"""
        B, lid = self.half_breadth, self.layers * self.dx
        yr, yl = self.chine_height(self.beta), self.chine_height(self.beta_left)
        return np.array([(0.0, 0.5 * self.dx), (B, yr), (B, yr + lid), (-B, yl + lid), (-B, yl)])

    def plate_particles(self):
        """(particles, keel, tangent and fluid normal of the right face)"""
        a = math.radians(self.beta)
        t = np.array([math.cos(a), math.sin(a)])
        n_fluid = np.array([math.sin(a), -math.cos(a)])
        keel = np.array([0.0, 0.5 * self.dx])
        if self.half:
            pts, _, _, _ = PlateScene.plate_particles(self)
            pts = pts[pts[:, 0] > -0.45 * self.dx]     # up to the symmetry wall's first column
        else:
            pts = polygon_particles(self.polygon(), self.dx, self.layers)
            if self.dim == 3:
                pts = prism(pts, self.dx, self.span)
        return pts, keel, t, n_fluid

    def probe_commands(self, edge, t, n_fluid, probes, opt, pfile):
        opt += " pbody yes" if self.pbody else ""
        cmds = PlateScene.probe_commands(self, edge, t, n_fluid, probes, opt, pfile)
        if not self.half and self.probes_left:
            a = math.radians(self.beta_left)
            tl, nl = (-math.cos(a), math.sin(a)), (-math.sin(a), -math.cos(a))
            pl = " ".join(f"{s:.10g}" + (" 0" if self.dim == 3 else "") for s in self.probes_left)
            Ll = self.half_breadth / math.cos(a)
            cmds += (f"\nfix probeL all rsph/probe body body edge {edge[0]} {edge[1]} 0 tangent {tl[0]} {tl[1]} 0 "
                     f"normal {nl[0]} {nl[1]} 0 length {Ll}{f' width {self.span}' if self.dim == 3 else ''} "
                     f"probes {len(self.probes_left)} {pl}{opt} file {pfile.with_name('probes_left.dat')}")
        return cmds

    def check_geometry(self):
        PlateScene.check_geometry(self)
        if self.acoustic_round_trip < self.t_end:
            raise ValueError(f"the tank is {self.depth:.3g} m deep: sound reflected from its floor "
                             f"returns after {self.acoustic_round_trip:.3g} s, before the end "
                             f"({self.t_end:.3g} s); deepen it or leave depth = 0")

    def count_inside(self, xf, time, depth=0.25):
        """fluid particles more than depth*dx inside the wedge (moved to 'time'); sets
        self.max_penetration (in dx) past its faces"""
        from matplotlib.path import Path as MPath
        poly = self.polygon() - np.array([0.0, self.V * time])
        p = xf[:, :2]
        if self.half:
            p = p[p[:, 0] > 0.0]
        inside = MPath(poly).contains_points(p)
        def dist(a, b):     # distance of p to the line through a face
            e, r = b - a, p - a
            return np.abs(e[0] * r[:, 1] - e[1] * r[:, 0]) / np.linalg.norm(e)
        d = np.minimum(dist(poly[0], poly[1]), dist(poly[0], poly[4]))
        self.max_penetration = float(d[inside].max(initial=0.0) / self.dx)
        return int(np.sum(inside & (d > depth * self.dx)))

    def wagner(self, t):
        """Wagner's c(t) and force (whole wedge), the modified Logvinovich force, at times t"""
        t = np.asarray(t, dtype=float)
        return dict(c=theory.wagner_half_width(self.V, t, self.beta),
                    F_wagner=theory.wagner_wedge_force(self.rho0, self.V, t, self.beta),
                    F_mlm=np.array([theory.mlm_wedge_force(self.rho0, self.V, x, self.beta) for x in np.atleast_1d(t)]))
