"""Reading a run's snapshots: the frames of a LAMMPS custom dump (text, one frame after another)
and the (step, time) pairs of its log's thermo lines, to put a time on each frame."""
from pathlib import Path

import numpy as np


def frames(path):
    """(step, array of the atom rows) for each frame of a LAMMPS text dump"""
    with open(path) as f:
        while True:
            head = [f.readline() for _ in range(9)]
            if not head[0]:
                return
            step, n = int(head[1]), int(head[3])
            yield step, np.loadtxt([f.readline() for _ in range(n)], ndmin=2)


def step_time(log):
    """(steps, times) of the thermo lines of a log (step and time in its first two columns)"""
    st, tt = [], []
    for line in Path(log).read_text().splitlines():
        f = line.split()
        if len(f) >= 4 and f[0].isdigit():
            try:
                st.append(int(f[0]))
                tt.append(float(f[1]))
            except ValueError:
                st = st[:len(tt)]
    return np.array(st), np.array(tt)


def timed_frames(dump, log):
    """(time, array) for each frame of dump, its time interpolated from the log's thermo"""
    st, tt = step_time(log)
    for step, a in frames(dump):
        yield float(np.interp(step, st, tt)), a
