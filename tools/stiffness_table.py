#!/usr/bin/env python3
"""Writes docs/study.md's orthosis-study tables (markdown, between its stiffness_table markers) from
`build/bin/orthogait analyze`, and prints them.

Two subjects: the default gait for the paper's subject (1.65 m, 65 kg, kinematics only), and
Winter's subject (1.62 m, 56.7 kg) with his own force plate under the right foot (the right leg
solved bottom-up, a right-side spring). Standard library only; run from anywhere.
"""
import csv
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from replace_between_markers import replace_between_markers  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
CLI = os.path.join(ROOT, "build", "bin", "orthogait")


def winter_force_plate():
    """Winter's right-foot force plate from the shipped default gait, as the request's grf.right."""
    with open(os.path.join(ROOT, "data", "winter_default_gait.csv")) as f:
        meta = {}
        rows = []
        for line in f:
            if line.startswith("# ") and ": " in line:
                k, v = line[2:].split(": ", 1)
                meta[k.strip()] = v.strip()
            elif not line.startswith("#"):
                rows.append(line)
    table = list(csv.DictReader(rows))
    stride = float(meta["stride_time_s"])
    g = {"percent_gait_cycle": [], "fx_n": [], "fy_n": [], "cop_rel_ankle_x_m": [], "cop_rel_ankle_y_m": []}
    for r in table:
        if r["ref_grf_r_fy_n"] == "":
            continue
        g["percent_gait_cycle"].append(100 * float(r["time_s"]) / stride)
        g["fx_n"].append(float(r["ref_grf_r_fx_n"]))
        g["fy_n"].append(float(r["ref_grf_r_fy_n"]))
        g["cop_rel_ankle_x_m"].append(float(r["ref_cop_r_rel_ankle_x_m"]))
        g["cop_rel_ankle_y_m"].append(float(r["ref_cop_r_rel_ankle_y_m"]))
    return g


SUBJECTS = [
    ("default gait, 1.65 m / 65 kg, kinematics only", {"subject": {"height_m": 1.65, "mass_kg": 65.0}}, "both"),
    ("Winter's subject, 1.62 m / 56.7 kg, his force plate (right leg bottom-up, right spring)",
     {"subject": {"height_m": 1.62, "mass_kg": 56.7}, "grf": {"right": winter_force_plate()}}, "right"),
]


def analyze(base, stiffness):
    req = json.loads(json.dumps(base))
    req["options"] = {"fit": {"method": "none"}, "stiffness": stiffness}
    out = subprocess.run([CLI, "analyze", "-"], input=json.dumps(req), capture_output=True, text=True, check=True)
    return json.loads(out.stdout)["stiffness"]


def f(v, nd=1):
    return "∞" if v is None else f"{v:.{nd}f}"


def band(b):
    return f"{f(b[0])}–{f(b[1])}"


def main():
    lines = []
    row = lines.append  # the tables, printed and written into docs/study.md at the end
    row("| subject | engagement | rest angle | K* N·m/rad | K* N·m/deg | J falls | 1 % band | 5 % band | "
          "interval from the moments | identifiable | verdict |")
    row("|---|---|---|---|---|---|---|---|---|---|---|")
    details = []
    for name, base, side in SUBJECTS:
        for engagement in ("bilateral", "dorsiflexion", "plantarflexion"):
            for rest in (0, "optimize"):
                st = analyze(base, {"side": side, "engagement": engagement, "rest_angle_deg": rest})
                row(f"| {name} | {engagement} | {f(st['rest_angle_deg'])}° | {f(st['recommended_k_nm_per_rad'])} | "
                      f"{f(st['recommended_k_nm_per_deg'], 3)} | {f(st['reduction_pct'], 2)} % | "
                      f"{band(st['within_1pct_k_nm_per_rad'])} | {band(st['within_5pct_k_nm_per_rad'])} | "
                      f"{band(st['interval_nm_per_rad'])} | {str(st['identifiable']).lower()} | {st['verdict']} |")
                if engagement == "bilateral" and rest == 0:
                    details.append((name, st))
    row("")
    row("| subject | K*(φ0) at −5 / 0 / +5° (N·m/rad) | dK*/dφ0 at 0° (N·m/rad per deg) | "
          "quasi-stiffness, right ankle: controlled plantarflexion / controlled dorsiflexion / push-off "
          "(N·m/rad, R²) |")
    row("|---|---|---|---|")
    for name, st in details:
        m = st["rest_angle_map"]
        by_rest = dict(zip([round(x) for x in m["rest_angle_deg"]], m["k_star_nm_per_rad"]))
        q = st["quasi_stiffness"]

        def qs(p):
            return "—" if q[p] is None else f"{q[p]['k_nm_per_rad']:.0f} ({q[p]['r_squared']:.2f})"
        row(f"| {name} | {f(by_rest[-5])} / {f(by_rest[0])} / {f(by_rest[5])} | "
              f"{f(m['dk_star_drest_nm_per_rad_per_deg'], 2)} | {qs('controlled_plantarflexion')} / "
              f"{qs('controlled_dorsiflexion')} / {qs('push_off')} |")

    text = "\n".join(lines)
    sys.stdout.write(text + "\n")
    replace_between_markers(os.path.join(ROOT, "docs", "study.md"), "stiffness_table", text)


if __name__ == "__main__":
    sys.exit(main())
