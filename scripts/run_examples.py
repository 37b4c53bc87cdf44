"""Run every example at its CI size: one line per check, out/examples.json.

    python scripts/run_examples.py [name ...]
"""
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))
from riemannsph.runner import load_example  # noqa: E402
REPORT = ROOT / "out" / "examples.json"
EXAMPLES = {                       # name: arguments of its run.py at CI size
    "hydrostatic": [],
    "dambreak": ["--nx", "25", "50"],
    "dambreak_wall": ["--hdx", "40"],
    "dambreak3d": [],
    "plate4deg": [],
    "plate4deg/run": ["--dx", "0.005", "--levels", "2", "--out", str(ROOT / "out" / "plate4deg_apr")],
    "apr_hydrostatic": [],
    "apr_hydrostatic/translate": [],
    "dambreak/apr": [],
    "ditching": [],
    "wedge": [],
}


def main(argv):
    names = argv or list(EXAMPLES)
    if REPORT.exists() and not argv:
        REPORT.unlink()
    status = 0
    for name in names:
        print(f"== {name}", flush=True)
        status |= load_example(name).main(EXAMPLES[name] + ["--report", str(REPORT)])
    rows = json.loads(REPORT.read_text())["checks"]
    npass = sum(r["pass"] for r in rows)
    print(f"\n{npass} passed, {len(rows) - npass} failed  (written {REPORT})")
    return 1 if status or npass != len(rows) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
