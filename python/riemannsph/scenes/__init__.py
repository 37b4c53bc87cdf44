"""Scene builders: each writes and runs the LAMMPS input of one kind of case from its physical
parameters, with only the fixes the case needs.

PlateScene  -- a flat plate entering water, vertically or oblique (ditching), 2D or 3D (plate.py)
WedgeScene  -- a wedge, symmetric or not, at constant speed, 2D or a 3D prism (wedge.py)
TankScene   -- a rectangular tank: a dam-break column or a layer, walls as groups, tank motion (tank.py)
body_particles, polygon_particles, stl_particles -- wall particles of any body on its own lattice (body.py)
"""
from .body import polygon_particles, stl_particles  # noqa: F401
from .plate import PlateScene  # noqa: F401
from .record import (fold_probe_segment, newest_restart, read_probe_record,  # noqa: F401
                     record_probe_names, restart_step, wall_at_step, widen_probe_rows)
from .tank import TankScene  # noqa: F401
from .tube import piston_tube_commands, piston_tube_fixes  # noqa: F401
from .wedge import WedgeScene  # noqa: F401
