"""riemannsph: Python side of the Riemann-ALE SPH plugin for LAMMPS.

runner   -- open a LAMMPS instance with the plugin loaded (loudly checked), run inputs
scenes   -- whole cases from physical parameters: PlateScene, WedgeScene, TankScene, body particles
theory   -- Wagner, the modified Logvinovich model, U_P, C_P, water hammer
probes   -- reading probe files: peaks, U_P fits, moving averages
progress -- a progress bar fed from a run's thermo output
checks, plots, face -- example check records, figures, the water on a plate's face
"""
from .runner import open_lammps, plugin_path, repo_root, run_input  # noqa: F401
