"""Records of scene runs: restart files (their step, the newer of two), run time at a restart,
probe files across resumed runs."""
import struct
from pathlib import Path

import numpy as np


def _probe_rows(path):
    """(header lines, data lines) of a probe file; [] and [] if it does not exist"""
    if not path.is_file():
        return [], []
    lines = path.read_text().splitlines(keepends=True)
    return [x for x in lines if x.startswith("#")], [x for x in lines if x.strip() and not x.startswith("#")]


def wall_at_step(out, step):
    """Run time (s) of the earlier run(s) at a restart step, from wall.dat (written with the
    restart files); 0 when it was not recorded."""
    path = Path(out) / "wall.dat"
    if not path.is_file():
        return 0.0
    found = 0.0
    for line in path.read_text().splitlines():
        f = line.split()
        if len(f) == 2 and not line.startswith("#") and int(float(f[0])) == step:
            found = float(f[1])     # the last record of that step: the run the restart came from
    return found


def restart_step(path):
    """The timestep a LAMMPS restart file was written at, read from its header (the magic
    string, the endian and revision ints, then flag/value pairs: VERSION and UNITS are
    strings, NTIMESTEP a bigint, the others before it ints; lmprestart.h)."""
    VERSION, UNITS, NTIMESTEP = 0, 4, 5
    with open(path, "rb") as f:
        magic = f.read(16)
        if magic != b"LammpS RestartT\0":
            raise ValueError(f"{path} is not a LAMMPS restart file")
        endian, _revision = struct.unpack("<ii", f.read(8))
        if endian != 1:
            raise ValueError(f"{path}: restart file of the other byte order")
        for _ in range(16):
            (flag,) = struct.unpack("<i", f.read(4))
            if flag == NTIMESTEP:
                return struct.unpack("<q", f.read(8))[0]
            if flag in (VERSION, UNITS):
                (n,) = struct.unpack("<i", f.read(4))
                f.seek(n, 1)
            else:
                f.read(4)
    raise ValueError(f"{path}: no timestep in the restart header")


def newest_restart(out):
    """The later of a run's two alternating restart files (restart.a, restart.b) by the step
    written in them: copying a run directory changes the files' times, not their steps."""
    files = [p for p in (Path(out) / "restart.a", Path(out) / "restart.b") if p.is_file()]
    if not files:
        raise FileNotFoundError(f"{out}: no restart.a or restart.b (run with --restart-every N)")
    return max(files, key=restart_step)


def _probe_layout(head):
    """(probe names, number of column blocks) from a probe file's header: the '# probes (s...):'
    line names the probes, the '# time ...' line has one block (p, sensor, filtered) per probe"""
    names = next((x.split(":", 1)[1].split() for x in head if x.startswith("# probes")), None)
    cols = next((x.split()[2:] for x in head if x.startswith("# time")), None)
    if not names or cols is None or len(cols) % len(names):
        return None, None
    return names, len(cols) // len(names)


def widen_probe_rows(head, rows, new_head):
    """The rows of a record made with head's probes, in the columns of new_head (a run resumed
    with more probes: --smax or --ds changed): a probe of new_head that head did not have reads
    nan before the resume. Raises ValueError where new_head drops a probe or changes the blocks."""
    old, nb = _probe_layout(head)
    new, nb2 = _probe_layout(new_head)
    if old == new:
        return rows
    if old is None or new is None or nb != nb2 or not set(old) <= set(new):
        raise ValueError(f"a resumed run must keep the probes it had and their outputs: had "
                         f"{old} x {nb} columns, now {new} x {nb2}")
    where = [old.index(x) if x in old else None for x in new]
    out = []
    for r in rows:
        v = r.split()
        if len(v) != 1 + nb * len(old):
            raise ValueError(f"a probe row of {len(v)} columns where {1 + nb * len(old)} were expected: {r[:80]}")
        w = [v[0]] + [v[1 + b * len(old) + k] if k is not None else "nan" for b in range(nb) for k in where]
        out.append(" ".join(w) + "\n")
    return out


def _record_rows(out):
    """(header, rows) of a run's probe record: probes.dat, with the rows of a resumed segment
    (probes.segment.dat, while that run goes on) replacing its rows from the segment's first time.
    A segment with more probes (a run resumed with --smax or --ds changed) gives its header, and
    the earlier rows read nan at the probes they did not have."""
    head, rows = _probe_rows(Path(out) / "probes.dat")
    head2, rows2 = _probe_rows(Path(out) / "probes.segment.dat")
    if rows2:
        t_first = float(rows2[0].split()[0])
        rows = [x for x in rows if float(x.split()[0]) < t_first]
        if head and head2:
            rows = widen_probe_rows(head, rows, head2)
        rows += rows2
        head = head2 or head
    return head, rows


def record_probe_names(out):
    """The probe names (positions along the plate, as text) of a run's probe record: those of
    the resumed segment still going where it has more (run.py --smax or --ds changed)"""
    names, _ = _probe_layout(_record_rows(out)[0])
    return names


def read_probe_record(out):
    """(t, P[n_t, n_columns]) of a run's whole probe record, also while a resumed run is still
    writing its segment (the files are left as they are)"""
    head, rows = _record_rows(out)
    if not rows:
        raise FileNotFoundError(f"{out}: no probe rows in probes.dat or probes.segment.dat")
    data = np.loadtxt(rows, ndmin=2)
    return data[:, 0], data[:, 1:]


def fold_probe_segment(out, t_cut=None):
    """Keep one probe record across resumed runs: the rows of a resumed segment
    (probes.segment.dat) replace those of probes.dat from the segment's first time on;
    with t_cut (the time of the restart about to be read), rows after it are dropped,
    as the run is about to compute them again."""
    out = Path(out)
    main, seg = out / "probes.dat", out / "probes.segment.dat"
    head, rows = _record_rows(out)
    if t_cut is not None:
        rows = [x for x in rows if float(x.split()[0]) <= t_cut * (1 + 1e-9)]
    if head or rows:
        tmp = main.with_suffix(".tmp")
        tmp.write_text("".join(head + rows))
        tmp.replace(main)
    seg.unlink(missing_ok=True)
