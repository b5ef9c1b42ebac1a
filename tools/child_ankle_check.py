#!/usr/bin/env python3
"""Where the planar chain puts the shipped child's ankle, checked without the model's dynamics.

data/td_child_gait.csv has no markers: its thigh and shank (0.374 / 0.394 m) were fitted to the
kinematics with a 3-D chain (pelvis list and rotation, hip ab/adduction and rotation; its
PROVENANCE section 5), and its hip paths come from that fit. The planar model puts the lengths
on sagittal angles (pelvis tilt + hip flexion, minus knee flexion). This script places the ankle
so, from the estimated hip path, with the fitted lengths and with Winter's fractions of the
assumed 1.56 m, and compares the moment of the measured GRF about it (quasi-static: the foot's
weight and inertia left out) with the lab's ankle moment over each stance (vertical force above
50 N). Standard library only.

usage: tools/child_ankle_check.py   (prints one row per length set and foot)
"""
import csv
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
MASS_KG = 32.7


def load():
    path = os.path.join(HERE, "..", "data", "td_child_gait.csv")
    rows = list(csv.reader(l for l in open(path) if not l.startswith("#")))
    return {k: [float(r[i]) for r in rows[1:]] for i, k in enumerate(rows[0])}


def ankle(d, s, thigh_m, shank_m, k):
    th = math.radians(d["pelvis_tilt_deg"][k] + d[f"hip_{s}_deg"][k])
    sh = th - math.radians(d[f"knee_{s}_deg"][k])
    return (d[f"est_hip_{s}_x_m"][k] + thigh_m * math.sin(th) + shank_m * math.sin(sh),
            d[f"est_hip_{s}_y_m"][k] - thigh_m * math.cos(th) - shank_m * math.cos(sh))


def rms(d, s, thigh_m, shank_m):
    err = []
    for k in range(len(d["time_s"])):
        fy, cop = d[f"grf_{s}_fy_n"][k], d[f"grf_{s}_cop_x_m"][k]
        if not (fy > 50 and math.isfinite(cop)):
            continue
        ax, ay = ankle(d, s, thigh_m, shank_m, k)
        m = (cop - ax) * fy + ay * d[f"grf_{s}_fx_n"][k]  # plate at y = 0; plantarflexor +
        err.append(m - d[f"ankle_{s}_moment_nm"][k])
    return math.sqrt(sum(e * e for e in err) / len(err)) / MASS_KG, len(err)


def main():
    d = load()
    print("| lengths | thigh / shank (m) | foot | quasi-static ankle vs lab, RMS N m/kg (samples) |")
    print("|---|---|---|---|")
    for name, t, s in (("fitted (3-D chain)", 0.374, 0.394),
                       ("height 1.56 m", 0.245 * 1.56, 0.246 * 1.56)):
        for side in ("r", "l"):
            v, n = rms(d, side, t, s)
            print(f"| {name} | {t:.3f} / {s:.3f} | {'right' if side == 'r' else 'left'} | "
                  f"{v:.3f} ({n}) |")


if __name__ == "__main__":
    main()
