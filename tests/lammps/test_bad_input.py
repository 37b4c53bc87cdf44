"""Bad input stops with a LAMMPS error that says what to change."""
import pytest

import conftest
from conftest import ROOT, open_lammps, periodic_box

SETUP = """
units si
dimension 2
boundary p p p
atom_style rsph
lattice sq 0.01
region box block 0 4 0 4 -0.5 0.5
create_box 1 box
create_atoms 1 box
set group all sph/rho 1000
set group all volume 1e-4
"""


def error_of(commands, pre=SETUP):
    return conftest.error_of(commands, pre)


def test_unknown_pair_keyword():
    assert "unknown keyword 'foo'" in error_of("pair_style rsph foo 1\n")


def test_unknown_limiter():
    assert "unknown limiter 'superbee'" in error_of("pair_style rsph limiter superbee\n")


def test_unknown_walldiv():
    assert "unknown walldiv 'ghost'" in error_of("pair_style rsph walldiv ghost\n")


def test_unknown_wallstate():
    assert "unknown wallstate 'ghost'" in error_of("pair_style rsph wallstate ghost\n")


def test_unknown_fix_keyword():
    msg = error_of("pair_style rsph\npair_coeff * * 0.01\nfix int all rsph/integrate bogus 1\n")
    assert "unknown keyword 'bogus'" in msg


def test_missing_pair_coeff():
    msg = error_of("pair_style rsph\nfix int all rsph/integrate eos 1 1000 20 7 0\nrun 0\n")
    assert "All pair coeffs are not set" in msg


def test_wrong_atom_style():
    pre = SETUP.replace("atom_style rsph", "atom_style atomic").replace(
        "set group all sph/rho 1000\nset group all volume 1e-4\n", "mass 1 1\n")
    msg = error_of("pair_style rsph\npair_coeff * * 0.01\nrun 0\n", pre=pre)
    assert "requires atom_style rsph" in msg


@pytest.mark.parametrize("args,word", [("1 1000 0 7 0", "c0 must be > 0"),
                                       ("1 -5 20 7 0", "rho0 must be > 0"),
                                       ("1 1000 -3 7 0", "c0 must be > 0")])
def test_non_positive_eos(args, word):
    msg = error_of(f"pair_style rsph\npair_coeff * * 0.01\nfix int all rsph/integrate eos {args}\n")
    assert word in msg


def test_negative_dtmax():
    msg = error_of("pair_style rsph\npair_coeff * * 0.01\n"
                   "fix int all rsph/integrate eos 1 1000 20 7 0 dtmax -1e-5\n")
    assert "dtmax must be >= 0" in msg


def test_missing_eos_for_a_type():
    msg = error_of("pair_style rsph\npair_coeff * * 0.01\nfix int all rsph/integrate\nrun 0\n")
    assert "atom type 1 has no EOS" in msg


def test_fixed_timestep_above_cfl():
    msg = error_of("pair_style rsph\npair_coeff * * 0.01\ntimestep 0.01\n"
                   "fix int all rsph/integrate eos 1 1000 20 7 0 dt fixed\nrun 1\n")
    assert "above the acoustic CFL limit" in msg and "timestep" in msg


def test_particles_without_volume():
    pre = SETUP.replace("set group all volume 1e-4\n", "")
    msg = error_of("pair_style rsph\npair_coeff * * 0.01\n"
                   "fix int all rsph/integrate eos 1 1000 20 7 0\nrun 1\n", pre=pre)
    assert "has no volume or density" in msg


def test_version_mismatch_refuses_to_register():
    L = open_lammps()
    L.close()
    from lammps import lammps
    L = lammps(cmdargs=["-nocite", "-log", "none", "-screen", "none"])
    try:
        with pytest.raises(Exception) as e:
            L.command(f"plugin load {ROOT / 'build' / 'rsph_mismatch_test.so'}")
        assert "built for LAMMPS version '1 Jan 2000'" in str(e.value)
    finally:
        L.close()


def test_missing_plugin_file_is_loud(tmp_path, monkeypatch):
    monkeypatch.setenv("RSPH_PLUGIN", str(tmp_path / "nosuchplugin.so"))
    with pytest.raises(FileNotFoundError, match="plugin not found"):
        open_lammps()


def test_plugin_that_loads_nothing_raises(tmp_path):
    bogus = tmp_path / "bogusplugin.so"
    bogus.write_bytes(b"not an ELF file")
    with pytest.raises(RuntimeError, match="did not register"):
        open_lammps(plugin=str(bogus))


def test_periodic_helper_runs(lmp):
    periodic_box(lmp, n=4)
    lmp.command("run 2")


def test_autoload_through_lammps_plugin_path(tmp_path):
    import subprocess
    inp = tmp_path / "in.auto"
    inp.write_text(SETUP + "pair_style rsph\npair_coeff * * 0.01\n"
                   "fix int all rsph/integrate eos 1 1000 20 7 0\nrun 5\n")
    env = conftest.child_env()
    env["LAMMPS_PLUGIN_PATH"] = str(ROOT / "build")
    r = subprocess.run([conftest.LMP, "-in", str(inp), "-log", "none"],
                       capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stdout[-2000:]
    assert "Loaded 1 plugins from" in r.stdout
    assert "Loop time" in r.stdout
