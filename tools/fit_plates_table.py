#!/usr/bin/env python3
"""Writes docs/fit_windows.md's section 5 tables: the fit with measured plates, and what it identified.

fit-plates: per recording with force plates (the FitMeasuredGrf unit tests, which fail above
0.05 N m/kg), the RMS of fitted minus inverse-dynamics moments per joint and the root residual
(OpenSim's pelvis residual) in N and in body weight.
fit-identification: `orthogait analyze` on the default gait with each fit method, and on Winter's
OpenSim pair with its plate: per joint and leg phase, whether the tracking determined the moments.

Usage: python3 tools/fit_plates_table.py [BUILD_DIR]   (default build/)
"""
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from replace_between_markers import replace_between_markers  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOC = os.path.join(ROOT, "docs", "fit_windows.md")
JOINTS = ["ankle_r", "knee_r", "hip_r", "ankle_l", "knee_l", "hip_l"]
PHASES = ["single_support", "double_support", "swing"]


def plates_table(build):
    out = subprocess.run([os.path.join(build, "bin", "unit_tests"), "--gtest_filter=FitMeasuredGrf.*"],
                         capture_output=True, text=True, cwd=ROOT)
    if out.returncode != 0:
        sys.stderr.write(out.stdout[-3000:])
        raise SystemExit("FitMeasuredGrf failed: the table is not written from a failing run")
    rows = ["| recording | " + " | ".join(JOINTS) + " | residual samples | fx RMS (N, BW) | "
            "fy RMS (N, BW) | largest (N, BW) | moment RMS (N·m, N·m/kg) |",
            "|---" * (len(JOINTS) + 6) + "|"]
    for line in out.stdout.splitlines():
        if not line.startswith("fit-plates "):
            continue
        what, rest = line[len("fit-plates "):].split(":", 1)
        joints, residual = rest.split("|")
        rms = dict(re.findall(r"(\w+) ([\d.]+)", joints))
        r = dict(re.findall(r"(\w+) ([\d.]+)", residual))
        w, m = float(r["weight_n"]), float(r["mass_kg"])
        f = lambda key: f"{float(r[key]):.1f}, {float(r[key]) / w:.3f}"  # noqa: E731
        rows.append(f"| {what} | " + " | ".join(f"{float(rms[j]):.4f}" for j in JOINTS) +
                    f" | {r['samples']} | {f('fx_rms_n')} | {f('fy_rms_n')} | {f('max_n')} | "
                    f"{float(r['moment_rms_nm']):.2f}, {float(r['moment_rms_nm']) / m:.3f} |")
    return "\n".join(rows)


def analyse(build, args):
    out = subprocess.run([os.path.join(build, "bin", "orthogait"), "analyze", *args],
                         capture_output=True, text=True, cwd=ROOT, check=True)
    return json.loads(out.stdout)


def not_identified(missing, total):
    if not missing:
        return "none"
    return "every one" if len(missing) == total else ", ".join(missing)


def identification_table(build):
    runs = [("default gait, local", ["--height-m", "1.65", "--mass-kg", "65"]),
            ("default gait, hybrid", ["--height-m", "1.65", "--mass-kg", "65", "--fit", "hybrid"]),
            ("default gait, ga", ["--height-m", "1.65", "--mass-kg", "65", "--fit", "ga"]),
            ("Winter's .mot with his plate, local",
             ["--mot", "data/samples/winter_gait.mot", "--grf", "data/samples/winter_gait_grf.mot",
              "--height-m", "1.62", "--mass-kg", "56.7"])]
    rows = ["| analysis | tracking (deg RMS) | joint-phases identified | resolution, median (N·m/kg) | "
            "resolution, largest (where) | uncertainty, median (N·m/kg) | not identified |",
            "|---|---|---|---|---|---|---|"]
    for name, args in runs:
        r = analyse(build, args)
        ident = r["fit"]["identification"]
        res = sorted(x["resolution_nm_per_kg"] for x in ident)
        worst = max(ident, key=lambda x: x["resolution_nm_per_kg"])
        unc = sorted(x["uncertainty_nm_per_kg"] for x in ident)
        missing = [f"{x['joint']} {x['phase'].replace('_', ' ')}" for x in ident if not x["identified"]]
        rows.append(f"| {name} | {r['kinematics']['tracking']['rms_angle_deg']:.1e} | "
                    f"{sum(x['identified'] for x in ident)} of {len(ident)} | {res[len(res) // 2]:.1e} | "
                    f"{worst['resolution_nm_per_kg']:.1e} ({worst['joint']} {worst['phase'].replace('_', ' ')}) | "
                    f"{unc[len(unc) // 2]:.3f} | {not_identified(missing, len(ident))} |")
    return "\n".join(rows)


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build")
    replace_between_markers(DOC, "fit-plates", plates_table(build))
    replace_between_markers(DOC, "fit-identification", identification_table(build))


if __name__ == "__main__":
    main()
