"""A progress bar for LAMMPS runs, fed from the thermo output in the run's log file.

    with follow_log("out/run/log.lammps", t_end):
        lmp.command("run 100000")

A thread follows the log, reads the simulated time from the thermo columns ('Time', or 'v_T' /
'v_t' where an input prints its own time) and shows it against t_end with tqdm: the rate, the
time left, and the steps per second. Off when disabled, when tqdm is missing, or when $RSPH_PROGRESS
is 0; on a terminal it redraws, elsewhere (CI logs) it writes a line every minute.
"""
import contextlib
import os
import sys
import threading
import time
from pathlib import Path

TIME_COLUMNS = ("Time", "v_T", "v_t", "v_tnow")


def parse_thermo(lines, state):
    """Update state {'cols', 'time', 'step'} from new log lines: a header line starting with 'Step'
    gives the columns; a line of numbers under it gives the step and the time."""
    for line in lines:
        f = line.split()
        if not f:
            continue
        if f[0] == "Step":
            state["cols"] = f
            continue
        cols = state.get("cols")
        if not cols or len(f) != len(cols):
            continue
        try:
            vals = [float(v) for v in f]
        except ValueError:
            continue
        state["step"] = int(vals[0])
        for name in TIME_COLUMNS:
            if name in cols:
                state["time"] = vals[cols.index(name)]
                break
    return state


@contextlib.contextmanager
def follow_log(log, t_end, enabled=True, desc=None, time_scale=1.0):
    """Show the progress of the run writing 'log' towards simulated time t_end while the body runs.
    time_scale multiplies the logged time (an input that logs T = t sqrt(g/H): pass t_end in T)."""
    try:
        from tqdm import tqdm
    except ImportError:
        enabled = False
    if not enabled or os.environ.get("RSPH_PROGRESS", "1") == "0" or t_end <= 0:
        yield None
        return
    log, stop = Path(log), threading.Event()
    tty = sys.stderr.isatty()
    bar = tqdm(total=float(t_end), desc=desc or log.parent.name, unit="s(sim)", file=sys.stderr,
               mininterval=0.5 if tty else 60.0, bar_format="{desc}: {percentage:3.0f}%|{bar}| t = {n:.4g}/"
               "{total:.4g} [{elapsed}<{remaining}{postfix}]", dynamic_ncols=True)

    def follow():
        state, pos, t0, s0, shown = {}, 0, time.time(), None, 0.0
        start = time.time() - 1.0
        while not stop.is_set():
            try:
                st = os.stat(log)
                if st.st_mtime < start:          # an earlier run's log, not yet rewritten
                    raise OSError
                if st.st_size < pos:             # rewritten since: read it from the start
                    pos, state, s0 = 0, {}, None
                with open(log) as f:
                    f.seek(pos)
                    chunk = f.read()
                    pos = f.tell()
            except OSError:
                chunk = ""
            if chunk:
                parse_thermo(chunk.splitlines(), state)
                if "time" in state:
                    if s0 is None:
                        s0, t0 = state["step"], time.time()
                    rate = (state["step"] - s0) / max(time.time() - t0, 1e-9)
                    bar.n = min(state["time"] * time_scale, float(t_end))
                    bar.set_postfix_str(f"step {state['step']}, {rate:.3g} steps/s", refresh=False)
                    if tty or time.time() - shown > 60.0:     # a log gets a line a minute
                        bar.refresh()
                        shown = time.time()
            stop.wait(1.0)

    th = threading.Thread(target=follow, daemon=True)
    th.start()
    try:
        yield bar
    finally:
        stop.set()
        th.join()
        bar.close()
