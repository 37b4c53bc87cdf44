"""Table of the plate study (out/plate_study/*/summary.json) against the paper and theory."""
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def main(argv):
    d = Path(argv[0]) if argv else ROOT / "out" / "plate_study"
    rows = sorted((json.loads(p.read_text()) for p in d.glob("*/summary.json")),
                  key=lambda r: (r["symmetric"], r["c0"], -r["dx"], r["width"]))
    print("| case | c0 [m/s] | dx [mm] | tank [m] | particles | steps | run time [s] (ranks) | U_P [m/s] | ref U_P | "
          "P12 max raw / 100 kHz / 3.8 mm sensor [bar] | C_P |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        ref = 134.8 if r["symmetric"] else (119.0 if r["c0"] > 1000 else 117.0)
        print(f"| {'symmetric' if r['symmetric'] else 'asymmetric'} | {r['c0']:g} | {r['dx']*1e3:g} | {r['width']:g} x {r['depth']:g} | "
              f"{r['natoms']} | {r['steps']} | {r['wall']:.0f} ({r['nprocs']}) | {r['U_P']:.1f} +- {r['U_P_sd']:.1f} | "
              f"{ref} | {r['P12_max']/1e5:.1f} / {r['P12_filtered']/1e5:.1f} / {r['P12_sensor']/1e5:.1f} | {r['C_P']:.2f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
