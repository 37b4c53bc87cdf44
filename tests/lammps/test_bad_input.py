"""Bad input stops with a LAMMPS error that says what to change."""
import numpy as np
import pytest

import conftest
from conftest import ROOT, open_lammps, periodic_box, state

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


def full_error_of(tmp_path, commands, pre=SETUP):
    """The whole LAMMPS error message, from the log (the Python exception keeps its first 100
    characters only)."""
    log = tmp_path / "log.error"
    L = open_lammps(log=str(log))
    try:
        with pytest.raises(Exception):
            L.commands_string(pre + commands)
    finally:
        L.close()
    return " ".join(line.strip() for line in log.read_text().splitlines() if line.startswith("ERROR"))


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


def test_particles_without_volume(tmp_path):
    pre = SETUP.replace("set group all volume 1e-4\n", "")
    msg = full_error_of(tmp_path, "pair_style rsph\npair_coeff * * 0.01\n"
                   "fix int all rsph/integrate eos 1 1000 20 7 0\nrun 1\n", pre=pre)
    assert "atom 1 has volume 0: the volume of a fluid particle must be finite and > 0" in msg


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


PAIR = "pair_style rsph\npair_coeff * * 0.01\n"
FIX = "fix int all rsph/integrate eos 1 1000 20 7 0"


@pytest.mark.parametrize("eos", ["eos 1 1000 20 7 0 eos 1 1000 30 7 0", "eos * 1000 20 7 0 eos 1 1000 20 7 0"])
def test_two_eos_for_one_type(eos, tmp_path):
    msg = full_error_of(tmp_path, PAIR + f"fix int all rsph/integrate {eos}\n")
    assert "atom type 1 has two 'eos' entries" in msg


SETUP_WALL = SETUP.replace("create_box 1 box", "create_box 2 box") + "set atom 1*4 type 2\n"


def test_shift_on_wall_particles(tmp_path):
    msg = full_error_of(tmp_path, PAIR + "fix int all rsph/integrate eos 1 1000 20 7 0 wall 2\n"
                   "fix shift all rsph/shift\nrun 0\n", pre=SETUP_WALL)
    assert "fix rsph/shift: group all holds wall particles (atom 1" in msg


def test_shift_on_particles_not_integrated(tmp_path):
    msg = full_error_of(tmp_path, PAIR + "group some id 1:8\nfix int some rsph/integrate eos 1 1000 20 7 0\n"
                   "fix shift all rsph/shift\nrun 0\n")
    assert "group all holds atom 9, which is not in the group of fix rsph/integrate (some)" in msg


@pytest.mark.parametrize("args,limit", [("cfl 5", "0.45 of scheme rk2 in 2D"), ("cfl 0.46", "0.45 of scheme rk2 in 2D"),
                                        ("scheme rk4 cfl 0.61", "0.6 of scheme rk4 in 2D"),
                                        ("scheme euler", "0.075 of scheme euler in 2D"),
                                        ("cfl 0.1 scheme euler", "0.075 of scheme euler in 2D")])
def test_cfl_above_the_stability_limit(args, limit, tmp_path):
    msg = full_error_of(tmp_path, PAIR + f"{FIX} {args}\n")
    assert f"is above the stability limit {limit}" in msg


SETUP_3D = SETUP.replace("dimension 2", "dimension 3").replace("lattice sq", "lattice sc").replace(
    "-0.5 0.5", "0 4").replace("volume 1e-4", "volume 1e-6")


@pytest.mark.parametrize("args,limit", [("cfl 0.45", "0.4 of scheme rk2 in 3D"),
                                        ("scheme rk4 cfl 0.6", "0.5 of scheme rk4 in 3D")])
def test_cfl_above_the_stability_limit_3d(args, limit, tmp_path):
    msg = full_error_of(tmp_path, PAIR + f"{FIX} {args}\n", pre=SETUP_3D)
    assert f"is above the stability limit {limit}" in msg


# the values used in the repository (examples, scripts, doc) and the limits themselves
@pytest.mark.parametrize("dim,args", [(2, ""), (2, "cfl 0.2"), (2, "cfl 0.09375"), (2, "scheme rk4 cfl 0.3"),
                                      (2, "cfl 0.45"), (2, "scheme rk4 cfl 0.6"), (2, "scheme euler cfl 0.075"),
                                      (3, ""), (3, "cfl 0.4"), (3, "scheme rk4 cfl 0.5")])
def test_cfl_within_the_limit_runs(dim, args):
    L = open_lammps()
    try:
        L.commands_string((SETUP if dim == 2 else SETUP_3D) + PAIR + f"{FIX} {args}\nrun 3\n")
        assert np.isfinite(state(L)["x"]).all()
    finally:
        L.close()


@pytest.mark.parametrize("support", ["1.9", "12.5", "40"])
def test_support_outside_its_range(support, tmp_path):
    msg = full_error_of(tmp_path, f"pair_style rsph support {support}\n")
    assert f"support {support} is outside [2, 12]" in msg


@pytest.mark.parametrize("support", ["2", "3", "12"])
def test_support_within_its_range_runs(support):
    L = open_lammps()
    try:
        periodic_box(L, n=4)
        L.command(f"pair_style rsph support {support}")
        L.command("pair_coeff * * 0.01")
        L.command("run 2")
        assert np.isfinite(state(L)["x"]).all()
    finally:
        L.close()


def test_negative_density(tmp_path):
    # (a negative volume is refused by the set command itself)
    msg = full_error_of(tmp_path, "set group all sph/rho -1000\n" + PAIR + FIX + "\nrun 1\n")
    assert "atom 1 has density -1000: the density of a fluid particle must be finite and > 0" in msg


def test_volume_that_does_not_fit_the_spacing(tmp_path):
    msg = full_error_of(tmp_path, "set group all volume 1e-6\n" + PAIR + FIX + "\nrun 1\n")
    assert "atom 1 has volume 1e-06 but pair_coeff gives its type 1 the spacing dx = 0.01" in msg


def test_density_set_after_the_mass_was_fixed_warns(tmp_path):
    log = tmp_path / "log.warn"
    L = open_lammps(log=str(log))
    try:
        L.commands_string(SETUP + PAIR + FIX + "\nrun 1\nset group all sph/rho 1100\nrun 0\n")
        rho = state(L)["rho"]
    finally:
        L.close()
    text = " ".join(log.read_text().split())
    assert "WARNING: fix rsph/integrate: atom 1 has density 1100 but mass/volume" in text
    assert "(16 fluid atoms differ)" in text and "set ... mass" in text
    assert np.all(np.abs(rho - 1000) < 5)     # the mass wins, as the warning says


def test_two_particles_at_one_point(tmp_path):
    # atom 1 sits at the lattice point (0, 0); atom 17 is put on it
    msg = full_error_of(tmp_path, "create_atoms 1 single 0 0 0 units box\nset atom 17 sph/rho 1000\n"
                   "set atom 17 volume 1e-4\n" + PAIR + FIX + "\nrun 1\n")
    assert "atoms 1 and 17 are at the same point" in msg


NAN = "variable nan atom (id==3)*1e308*1e308-(id==3)*1e308*1e308\n"    # inf - inf on atom 3


@pytest.mark.parametrize("field", ["vx", "vy"])
def test_nan_velocity_before_the_run(field, tmp_path):
    # (a NaN position LAMMPS refuses itself: "Non-numeric atom coords")
    msg = full_error_of(tmp_path, NAN + f"set atom 3 {field} v_nan\n" + PAIR + FIX + "\nrun 1\n")
    assert "before the run (step 0) atom 3 has a velocity (v) = " in msg and "nan" in msg


@pytest.mark.parametrize("field,word", [("sph/rho", "density"), ("volume", "volume")])
def test_nan_density_or_volume_before_the_run(field, word, tmp_path):
    msg = full_error_of(tmp_path, NAN + f"set atom 3 {field} v_nan\n" + PAIR + FIX + "\nrun 1\n")
    assert f"atom 3 has {word} " in msg and "must be finite and > 0" in msg


# an infinite force on atom 1 from step 3 on: the state goes non-finite within the step
INF_FORCE = "variable inf atom (id==1)*(step>=3)*1e308*1e308\nfix push all addforce v_inf 0 0\n"


def test_non_finite_state_stops_the_run_after_a_restart(tmp_path):
    msg = full_error_of(tmp_path, INF_FORCE + PAIR + FIX + f" failrestart {tmp_path}/failed.*.restart\nrun 10\n")
    restart = tmp_path / "failed.2.restart"
    assert "at step 3 atom 1 has" in msg and f"wrote restart file {restart}" in msg, msg
    # the restart holds the state of step 2 as it was: the same as a run that stops there
    L = open_lammps()
    try:
        L.commands_string(SETUP + INF_FORCE + PAIR + FIX + "\nrun 2\n")
        ref = state(L)
        box = L.extract_box()
    finally:
        L.close()
    L = open_lammps()
    try:
        L.command(f"read_restart {restart}")
        assert L.extract_global("ntimestep") == 2
        got = state(L)
    finally:
        L.close()
    size = np.array(box[1]) - np.array(box[0])
    wrap = (got["x"] - ref["x"] + size / 2) % size - size / 2    # read_restart remaps into the box
    assert np.abs(wrap).max() < 1e-15
    for k in ("rho", "vol", "m", "id"):
        assert np.array_equal(got[k], ref[k]), k
    assert np.allclose(got["v"], ref["v"], rtol=1e-14, atol=0)


def test_failrestart_none_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    msg = full_error_of(tmp_path, INF_FORCE + PAIR + FIX + " failrestart none\nrun 10\n")
    assert "at step 3 atom 1 has" in msg and "no restart file written" in msg
    assert not list(tmp_path.glob("*restart*"))
