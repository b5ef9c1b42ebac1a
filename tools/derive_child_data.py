#!/usr/bin/env python3
"""Writes data/td_child_gait.csv from shared/data/td_child_predictcpgait (td_child_gait.csv and
events.json): one stride of a typically developing child with both feet's force plates and the
lab's inverse dynamics, the third validation subject.

What it does to the source, and why:
- time starts at the right heel strike (0 s); the last row, at the stride time, is the end of the
  cycle as the source defines it (the stride does not return exactly to its start: the periodic
  filter removes that mismatch as a linear trend);
- events are the source's 20 N crossings extrapolated along the force's slope (events.json),
  because the source zeroed forces below about 60-75 N; the right heel strike stays at 0;
- no other change: angles, hip-centre estimates, forces, lab CoP and moments are copied.
Usage: python3 tools/derive_child_data.py [SOURCE_DIR]  (default ../shared/data/td_child_predictcpgait)
"""
import csv
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "shared", "data",
                                                         "td_child_predictcpgait")
OUT = os.path.join(HERE, "..", "data", "td_child_gait.csv")
COLUMNS = ["hip_r_deg", "knee_r_deg", "ankle_r_deg", "hip_l_deg", "knee_l_deg", "ankle_l_deg",
           "pelvis_tilt_deg", "est_hip_r_x_m", "est_hip_r_y_m", "est_hip_l_x_m", "est_hip_l_y_m",
           "grf_r_fx_n", "grf_r_fy_n", "grf_r_cop_x_m", "grf_l_fx_n", "grf_l_fy_n",
           "grf_l_cop_x_m", "ankle_r_moment_nm", "knee_r_moment_nm", "hip_r_moment_nm",
           "ankle_l_moment_nm", "knee_l_moment_nm", "hip_l_moment_nm"]


def main():
    with open(os.path.join(SRC, "events.json")) as f:
        events = json.load(f)
    with open(os.path.join(SRC, "td_child_gait.csv")) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    t0 = float(rows[0]["time_s"])
    stride = events["stride"]["duration_s"]
    ev = events["events"]
    lines = [
        "# One stride of a typically developing child (predictcpgait, Falisse et al. 2020, MIT licence,",
        "# Copyright (c) 2020 Antoine Falisse): joint angles, estimated hip centres, both feet's GRF with",
        "# lab-frame CoP, and the lab's 3-D inverse-dynamics moments. From shared/data/td_child_predictcpgait",
        "# (see its PROVENANCE.md) by tools/derive_child_data.py. Angles: hip",
        "# flexion +, knee flexion +, ankle dorsiflexion + (deg), pelvis_tilt + posterior (deg, lab). Moments:",
        "# extensor / plantarflexor + (N m). GRF: ground on foot, N. No trunk angle in the source. Height",
        "# unknown: the leg lengths are the ones fitted to the kinematics (PROVENANCE.md section 5).",
        f"# subject_mass_kg: {events['mass_kg']}",
        "# subject_height_m: 1.56",
        "# thigh_length_m: 0.374",
        "# shank_length_m: 0.394",
        f"# stride_time_s: {stride}",
        "# heel_strike_r_s: 0.000000",
        f"# toe_off_l_s: {ev['left_toe_off']['extrapolated_20n_time_s'] - t0:.6f}",
        f"# heel_strike_l_s: {ev['left_heel_strike']['extrapolated_20n_time_s'] - t0:.6f}",
        f"# toe_off_r_s: {ev['right_toe_off']['extrapolated_20n_time_s'] - t0:.6f}",
        "time_s," + ",".join(COLUMNS),
    ]

    for r in rows:
        lines.append(f"{float(r['time_s']) - t0:.6f}," + ",".join(r[c] for c in COLUMNS))
    with open(OUT, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
