"""One record per example check, printed as one line and collected into out/examples.json."""
import json
import math
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path


@dataclass
class Check:
    example: str
    metric: str
    value: float
    reference: float
    tolerance: float
    kind: str = "abs"          # abs: |value-reference| <= tolerance; max: value <= tolerance;
    #                            rel: |value-reference| <= tolerance*|reference|
    wall_s: float = 0.0
    particles: int = 0
    steps: int = 0
    note: str = ""
    passed: bool = field(default=False)

    def __post_init__(self):
        self.value = float(self.value) if self.value is not None else float("nan")
        self.reference, self.tolerance = float(self.reference), float(self.tolerance)
        self.wall_s, self.particles, self.steps = float(self.wall_s), int(self.particles), int(self.steps)
        v, r, t = self.value, self.reference, self.tolerance
        if v is None or (isinstance(v, float) and not math.isfinite(v)):
            self.passed = False
        elif self.kind == "max":
            self.passed = v <= t
        elif self.kind == "rel":
            self.passed = abs(v - r) <= t * abs(r)
        else:
            self.passed = abs(v - r) <= t
        self.passed = bool(self.passed)

    def line(self):
        tol = {"max": f"<= {self.tolerance:.4g}", "rel": f"within {100*self.tolerance:.3g}% of {self.reference:.6g}",
               "abs": f"{self.reference:.6g} +- {self.tolerance:.3g}"}[self.kind]
        return (f"{'PASS' if self.passed else 'FAIL'}  {self.example:<14s} {self.metric:<34s} "
                f"{self.value:.6g}  ({tol})  [{self.wall_s:.1f} s, {self.particles} particles, "
                f"{self.steps} steps]" + (f"  {self.note}" if self.note else ""))


class Timer:
    def __enter__(self):
        self.t0 = time.perf_counter()
        return self

    def __exit__(self, *a):
        self.s = time.perf_counter() - self.t0


def write_report(checks, path):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    old = []
    if path.exists():
        try:
            old = [c for c in json.loads(path.read_text())["checks"]
                   if c["example"] not in {k.example for k in checks}]
        except (ValueError, KeyError):
            old = []
    rows = old + [{("pass" if k == "passed" else k): v for k, v in asdict(c).items()} for c in checks]
    path.write_text(json.dumps({"checks": rows}, indent=1))
    return rows


def finish(checks, report):
    """Write the report (if a path is given) and return the exit status of the example."""
    if report:
        write_report(checks, report)
    return 0 if all(c.passed for c in checks) else 1
