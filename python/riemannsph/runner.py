"""Open LAMMPS with the riemannsph plugin, check that it really loaded, run inputs.

A failed ``plugin load`` is only a log line in LAMMPS; here it is an exception.
The plugin is found from $RSPH_PLUGIN, else <repo>/build/riemannsphplugin.so.
"""
import os
from pathlib import Path

STYLES = (("atom", "rsph"), ("pair", "rsph"), ("fix", "rsph/integrate"),
          ("fix", "rsph/shift"), ("fix", "rsph/body"), ("fix", "rsph/probe"), ("fix", "rsph/apr"),
          ("compute", "rsph/atom"))


def repo_root():
    return Path(__file__).resolve().parents[2]


def plugin_path():
    p = os.environ.get("RSPH_PLUGIN") or str(repo_root() / "build" / "riemannsphplugin.so")
    if not Path(p).is_file():
        raise FileNotFoundError(f"riemannsph plugin not found at {p}: run 'make build' "
                                "or set RSPH_PLUGIN")
    return str(Path(p).resolve())


def open_lammps(comm=None, screen=False, log=None, plugin=None):
    """A lammps instance with the plugin loaded; raises if any style is missing."""
    from lammps import lammps
    args = ["-nocite", "-log", log or "none"]
    if not screen:
        args += ["-screen", "none"]
    lmp = lammps(cmdargs=args, comm=comm) if comm is not None else lammps(cmdargs=args)
    path = plugin or plugin_path()
    lmp.command(f"plugin load {path}")
    missing = [f"{c} {n}" for c, n in STYLES if not lmp.has_style(c, n)]
    if missing:
        lmp.close()
        raise RuntimeError(f"plugin load {path} did not register {', '.join(missing)}: "
                           "check the LAMMPS log for 'Open of file ... failed' and rebuild "
                           "the plugin against this LAMMPS")
    return lmp


def run_input(path, variables=None, comm=None, screen=False, log=None, pre=(), cwd=None):
    """Run a LAMMPS input file with index variables set; 'pre' commands run first
    (e.g. 'newton off'). The input's own 'plugin load' is skipped.

    The input runs in 'cwd', by default its own folder (as 'cd folder; lmp -in file' would), so
    that the files it names relative to itself are found: relative paths in 'variables' (an
    output folder) are then relative to that folder too. Pass absolute paths, or cwd=".", to
    write elsewhere."""
    lmp = open_lammps(comm=comm, screen=screen, log=log)
    for c in pre:
        lmp.command(c)
    variables = dict(variables or {})
    variables["plugin_loaded"] = 1    # the input's own 'plugin load' is skipped
    for k, v in variables.items():
        lmp.command(f'variable {k} index "{v}"')
    path = Path(path).resolve()    # before the chdir: a relative path is relative to the caller
    cwd = os.getcwd()
    try:
        os.chdir(Path(cwd).resolve() if cwd is not None else path.parent)
        lmp.file(str(path))
    finally:
        os.chdir(cwd)
    return lmp


def mpi_world():
    """MPI.COMM_WORLD when running under mpirun with more than one rank (mpi4py), else None."""
    try:
        from mpi4py import MPI
    except ImportError:
        return None
    return MPI.COMM_WORLD if MPI.COMM_WORLD.size > 1 else None


def load_example(name):
    """The run.py module of examples/<name>, or examples/<dir>/<script>.py for a name
    'dir/script' (each has main(argv) -> exit status)."""
    import importlib.util
    folder, _, script = name.partition("/")
    path = repo_root() / "examples" / folder / f"{script or 'run'}.py"
    spec = importlib.util.spec_from_file_location(f"riemannsph_example_{folder}_{script or 'run'}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod
