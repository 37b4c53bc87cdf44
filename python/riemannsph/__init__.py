"""riemannsph: Python side of the Riemann-ALE SPH plugin for LAMMPS.

runner   -- open a LAMMPS instance with the plugin loaded (loudly checked), run inputs
fields   -- numpy views of the per-particle state
"""
from .runner import open_lammps, plugin_path, repo_root, run_input  # noqa: F401
