"""TankScene: a rectangular 2D tank with a water column (dam break) or a layer, under gravity,
its walls as named groups, pressure probes on any wall, an optional prescribed tank motion.

    from riemannsph.scenes import TankScene
    sc = TankScene(length=1.61, column=(0.6, 0.3), dx=0.3 / 40, t_end=1.4,
                   probes=[("right", 0.003), ("right", 0.015)], sensor=0.0042, out="out/tank")
    res = sc.run()                    # probes_right.dat, log.lammps, a progress bar
    t, p = sc.probe_record()          # time, [n_t, probes x blocks]

Wall faces lie on the tank's edges (x = 0, x = length, y = 0, y = height): the wall particles sit
on the fluid's lattice outside them, half a spacing away (doc/src/fix_rsph_probe.rst).
"""
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..runner import open_lammps

# wall name -> (edge point as a function of (length, height), tangent, normal into the fluid)
WALLS = {
    "left": (lambda L, H: (0.0, 0.0), (0, 1), (1, 0)),
    "right": (lambda L, H: (L, 0.0), (0, 1), (-1, 0)),
    "floor": (lambda L, H: (0.0, 0.0), (1, 0), (0, 1)),
    "lid": (lambda L, H: (0.0, H), (1, 0), (0, -1)),
}


@dataclass
class TankScene:
    length: float = 1.61            # inner length (m)
    height: float = 0.0             # inner height (0: 2 x the water height)
    column: tuple = (0.6, 0.3)      # water column (width, height) at the left wall (dam break)
    layer: float = 0.0              # > 0: a layer of this depth over the whole floor instead
    dx: float = 0.0075              # particle spacing (m)
    g: float = 9.81
    rho0: float = 1000.0
    c0: float = 0.0                 # sound speed (0: 20 sqrt(g h), h the water height)
    lid: bool = False               # a wall on top (a closed tank: sloshing)
    motion: tuple = ()              # tank velocity (vx, vy) as LAMMPS expressions of time 'time',
    #                                 e.g. ("0.01*2*PI*cos(2*PI*time)", "0"): the walls become a body
    travel: float = 0.0             # with motion: the largest distance the tank moves (m), which
    #                                 the simulation box leaves room for
    probes: list = field(default_factory=list)   # (wall, s): s along the wall from its first corner
    #                                 (left/right: up from the floor; floor/lid: from the left wall)
    sensor: float = 0.0             # sensor diameter (m), 0: point values
    filter_rate: float = 0.0        # moving-average rate (Hz), 0: none
    shift: bool = True
    cfl: float = 0.375
    t_end: float = 1.0              # simulated time (s)
    thermo: int = 200
    out: str = "out/tank"
    progress: bool = True

    @property
    def water_height(self):
        return self.layer if self.layer > 0 else self.column[1]

    @property
    def tank_height(self):
        return self.height or 2.0 * self.water_height

    @property
    def sound_speed(self):
        return self.c0 or 20.0 * math.sqrt(self.g * self.water_height)

    def check(self):
        if self.dx <= 0 or self.length <= 0 or self.t_end <= 0:
            raise ValueError("need dx > 0, length > 0 and t_end > 0")
        w, h = (self.length, self.layer) if self.layer > 0 else self.column
        if not (0 < w <= self.length and 0 < h <= self.tank_height):
            raise ValueError(f"the water ({w} x {h} m) does not fit the tank "
                             f"({self.length} x {self.tank_height} m)")
        if min(w, h) < 4 * self.dx:
            raise ValueError(f"the water is under 4 spacings thick: refine dx (now {self.dx})")
        if self.motion and (len(self.motion) != 2 or self.travel <= 0):
            raise ValueError("motion needs (vx, vy) expressions and travel > 0: the largest distance "
                             "the tank moves, so that the box leaves room for it")
        for wall, s in self.probes:
            if wall not in WALLS or (wall == "lid" and not self.lid):
                raise ValueError(f"probe on '{wall}': the walls are {', '.join(WALLS if self.lid else list(WALLS)[:3])}")
            span = self.tank_height if wall in ("left", "right") else self.length
            if not 0 <= s <= span:
                raise ValueError(f"probe at s = {s} m is not on the {wall} wall (0..{span} m)")

    def commands(self):
        dx, nw, L, H = self.dx, 4, self.length, self.tank_height
        w, h = (L, self.layer) if self.layer > 0 else self.column
        m = (nw + 1) * dx + self.travel
        top = H + m + (0.0 if self.lid else 0.5 * H)     # room for splashes over an open tank
        c0 = self.sound_speed
        lid_out = f"{H + nw * dx}" if self.lid else f"{H}"
        inner_top = f"{H}" if self.lid else "INF"
        lines = f"""
units si
dimension 2
boundary f f p
atom_style rsph
atom_modify map array
region box block {-m} {L + m} {-m} {top} -0.5 0.5 units box
create_box 2 box
lattice sq {dx} origin 0.5 0.5 0
region water block 0 {w} 0 {h} INF INF units box
region outer block {-nw * dx} {L + nw * dx} {-nw * dx} {lid_out} INF INF units box
region inner block 0 {L} 0 {inner_top} INF INF units box side out
region walls intersect 2 outer inner
create_atoms 1 region water
create_atoms 2 region walls
group water type 1
group walls type 2
region r_left block INF 0 INF INF INF INF units box
region r_right block {L} INF INF INF INF INF units box
region r_floor block 0 {L} INF 0 INF INF units box
group left region r_left
group right region r_right
group floor region r_floor
group left intersect left walls
group right intersect right walls
group floor intersect floor walls
"""
        if self.lid:
            lines += f"region r_lid block 0 {L} {H} INF INF INF units box\ngroup lid region r_lid\ngroup lid intersect lid walls\n"
        lines += f"""
variable rhoh atom {self.rho0}*(1+7*{self.g}*({h}-y)/({c0}^2))^(1/7)
set group water sph/rho v_rhoh
set group walls sph/rho {self.rho0}
set group all volume {dx * dx}
pair_style rsph
pair_coeff * * {dx}
neighbor {0.5 * dx} bin
neigh_modify delay 0 every 1 check yes exclude type 2 2
fix int all rsph/integrate eos 1 {self.rho0} {c0} 7 0 wall 2 gravity 0 -{self.g} 0 cfl {self.cfl}
"""
        if self.shift:
            lines += "fix shift water rsph/shift\n"
        if self.motion:
            vx, vy = self.motion
            lines += f'variable tvx equal "{vx}"\nvariable tvy equal "{vy}"\nfix body walls rsph/body vel v_tvx v_tvy 0\n'
        return lines

    def probe_commands(self, pfile):
        if not self.probes:
            return ""
        # one face per wall: a fix per wall that has probes
        out, L, H = [], self.length, self.tank_height
        opt = (f" diameter {self.sensor}" if self.sensor > 0 else "") + \
              (f" filter {self.filter_rate}" if self.filter_rate > 0 else "")
        walls = sorted({w for w, _ in self.probes}, key=list(WALLS).index)
        for wall in walls:
            p0, t, n = WALLS[wall]
            e = p0(L, H)
            ss = [s for w, s in self.probes if w == wall]
            span = H if wall in ("left", "right") else L
            body = " body body" if self.motion else ""
            f = pfile.with_name(f"probes_{wall}.dat")
            out.append(f"fix probe_{wall} all rsph/probe{body} edge {e[0]} {e[1]} 0 tangent {t[0]} {t[1]} 0 "
                       f"normal {n[0]} {n[1]} 0 length {span} probes {len(ss)} "
                       + " ".join(f"{s:.10g}" for s in ss) + f"{opt} file {f}")
        return "\n".join(out)

    def run(self, comm=None, screen=False):
        self.check()
        out = Path(self.out).resolve()
        if comm is None or comm.rank == 0:
            out.mkdir(parents=True, exist_ok=True)
        lmp = open_lammps(comm=comm, screen=screen, log=str(out / "log.lammps"))
        lmp.commands_string(self.commands())
        lmp.commands_string(self.probe_commands(out / "probes.dat"))
        lmp.commands_string(f"""
compute st water rsph/atom
thermo_style custom step time dt f_int[1] f_int[5] cpu
thermo {self.thermo}
thermo_modify flush yes
""")
        dt_est = self.cfl * 4 * self.dx / self.sound_speed
        from ..progress import follow_log
        with follow_log(out / "log.lammps", self.t_end, enabled=self.progress and (comm is None or comm.rank == 0)):
            lmp.command("variable tnow equal time")
            lmp.command(f"fix stop all halt 1 v_tnow >= {self.t_end} error continue")
            lmp.command(f"run {int(10 * self.t_end / dt_est) + 1000}")
        n = lmp.extract_global("nlocal")
        typ = np.array(lmp.numpy.extract_atom("type")[:n])
        x = np.array(lmp.numpy.extract_atom("x")[:n, :2])
        res = dict(natoms=lmp.get_natoms(), steps=lmp.extract_global("ntimestep"),
                   time=lmp.extract_global("atime"), inside_walls=int(lmp.numpy.extract_fix("int", 0, 1, 4)))
        xf = x[typ == 1]
        res["finite"] = bool(np.isfinite(xf).all())
        lmp.close()
        return res

    def probe_record(self, wall=None):
        """(t, values[n_t, n_columns]) of one wall's probe file, probes_<wall>.dat (wall: the only
        one with probes when not given): the point values in the order given, then (with a
        sensor) the sensor averages, then (with a filter) the filtered values"""
        walls = sorted({w for w, _ in self.probes})
        if wall is None:
            if len(walls) != 1:
                raise ValueError(f"probes on {walls}: say which wall")
            wall = walls[0]
        data = np.loadtxt(Path(self.out) / f"probes_{wall}.dat", comments="#", ndmin=2)
        return data[:, 0], data[:, 1:]
