"""A 20 deg wedge at 1 m/s from WedgeScene (half of it against a symmetry wall), against Wagner and the MLM."""
import numpy as np
from riemannsph import theory
from riemannsph.scenes import WedgeScene

sc = WedgeScene(beta=20.0, V=1.0, half_breadth=0.1, dx=0.002, out="out/wedge_driver")
res = sc.run()                                   # the tank is sized from the acoustic round trip
t, fy = np.loadtxt(f"{sc.out}/force.dat", usecols=(0, 2), unpack=True)
k = np.argmin(np.abs(t - 0.8 * sc.t_end))
print(f"{res['natoms']} particles; force at 0.8 t_end {2 * fy[k]:.0f} N/m, MLM "
      f"{theory.mlm_wedge_force(1000, 1.0, t[k], 20.0):.0f}, Wagner {theory.wagner_wedge_force(1000, 1.0, t[k], 20.0):.0f}")
