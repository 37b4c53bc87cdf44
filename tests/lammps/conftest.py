import os
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
from riemannsph import open_lammps, run_input  # noqa: E402

DAMBREAK = ROOT / "examples" / "dambreak" / "in.dambreak"
LMP = os.environ.get("RSPH_LMP", "lmp")
PLUGIN = ROOT / "build" / "riemannsphplugin.so"


def child_env():
    """This process's environment without its Open MPI / PMIx variables: pytest may be an MPI
    singleton already, and a child lmp or mpirun must not inherit that."""
    return {k: v for k, v in os.environ.items()
            if not k.startswith(("PMIX_", "OPAL_", "OMPI_")) or k.startswith("OMPI_ALLOW_RUN_AS_ROOT")}


def run_dambreak_lmp(nprocs, out, variables):
    """examples/dambreak/in.dambreak through the lmp binary on nprocs ranks (mpirun when > 1),
    with -var NAME VALUE for each of variables; out is its output folder. Fails on a non-zero exit."""
    import subprocess
    out.mkdir(parents=True, exist_ok=True)
    cmd = [LMP, "-in", str(DAMBREAK), "-log", "none", "-screen", "none", "-var", "plugin", str(PLUGIN),
           "-var", "out", str(out)]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe"] + cmd
    r = subprocess.run(cmd, cwd=DAMBREAK.parent, timeout=600, env=child_env(), capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]


@pytest.fixture
def lmp():
    L = open_lammps()
    yield L
    L.close()


def state(L):
    """Owned-particle state sorted by atom ID: x, v, rho, V, m."""
    n = L.extract_global("nlocal")
    tag = L.numpy.extract_atom("id")[:n].copy()
    o = np.argsort(tag)
    get = lambda name: np.array(L.numpy.extract_atom(name)[:n])[o]  # noqa: E731
    return dict(id=tag[o], x=get("x"), v=get("v"), rho=get("rho"), vol=get("vfrac"),
                m=get("rmass"), type=get("type"))


def periodic_box(L, dim=2, n=12, dx=0.01, c0=20.0, jitter=0.2, vel=0.3, seed=1, extra=""):
    """A periodic box of fluid without walls or gravity, perturbed positions and velocities."""
    z = f"0 {n}" if dim == 3 else "-0.5 0.5"
    L.commands_string(f"""
units si
dimension {dim}
boundary p p p
atom_style rsph
atom_modify map array
lattice {'sq' if dim == 2 else 'sc'} {dx}
region box block 0 {n} 0 {n} {z}
create_box 1 box
create_atoms 1 box
displace_atoms all random {jitter*dx} {jitter*dx} {jitter*dx if dim == 3 else 0} {seed} units box
variable vx atom {vel}*sin(2*PI*y/{n*dx})
variable vy atom {vel}*cos(2*PI*x/{n*dx})
velocity all set v_vx v_vy NULL
set group all sph/rho 1000
set group all volume {dx**dim}
pair_style rsph
pair_coeff * * {dx}
neighbor {0.5*dx} bin
neigh_modify delay 0 every 1 check yes
fix int all rsph/integrate eos 1 1000 {c0} 7 0 {extra}
""")


def run_dambreak(variables, comm=None, pre=()):
    Path(variables.get("out", "out")).mkdir(parents=True, exist_ok=True)
    return run_input(DAMBREAK, variables, comm=comm, pre=pre)


def error_of(commands, pre=""):
    """The LAMMPS error message that the commands raise (fails if they raise none)."""
    L = open_lammps()
    try:
        with pytest.raises(Exception) as e:
            L.commands_string(pre + commands)
        return str(e.value)
    finally:
        L.close()
