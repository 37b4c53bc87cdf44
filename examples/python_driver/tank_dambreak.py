"""A dam break against a wall from TankScene: Lobovsky's tank at H/dx = 20, sensor 1 on the far wall."""
from riemannsph.scenes import TankScene

H = 0.3
sc = TankScene(length=1.61, column=(0.6, H), dx=H / 20, t_end=1.5, out="out/tank_dambreak",
               probes=[("right", 0.003), ("right", 0.015)], sensor=0.0042)
res = sc.run()                                   # a progress bar while it runs
t, p = sc.probe_record()                         # time; point values, then sensor averages
print(f"{res['steps']} steps, fluid inside walls: {res['inside_walls']}, "
      f"sensor 1 peak {p[:, 2].max() / (1000 * 9.81 * H):.2f} rho g H at t = {t[p[:, 2].argmax()]:.3f} s")
