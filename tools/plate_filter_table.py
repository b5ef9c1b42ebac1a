#!/usr/bin/env python3
"""docs/plate_filtering.md's tables: our bottom-up stance moments against the lab's own, with the
plates filtered as the kinematics are (the default) and raw at the kinematics' frames as the labs
take them (options.plate_filter_cutoff_hz "none"), on every Plug-in Gait trial with the lab's
moments and on OpenSim's subject01 with and without its .osim.

usage: tools/plate_filter_table.py BUILD_DIR pig C3D ...      the Plug-in Gait rows
       tools/plate_filter_table.py BUILD_DIR opensim          subject01's rows
       tools/plate_filter_table.py BUILD_DIR lengths C3D ...  own lengths against the height's
           (tools/subject_model_table.py's rows, its column "lab about our lateral axis", with
           the default plate filtering and with the plates raw; tests/data/c3d's trial first)
       tools/plate_filter_table.py BUILD_DIR kinematics C3D ...  the hip, plates raw, with the
           kinematics' cutoff (options.filter_cutoff_hz) at 6, 10, 15 and 20 Hz
       tools/plate_filter_table.py BUILD_DIR grid C3D ...  ankle / knee / hip with the kinematics
           at 6, 8, 10, 12, 15, 20 and 30 Hz, the plates filtered with them or raw
       tools/plate_filter_table.py BUILD_DIR processing C3D ...  the default against
           options.processing plug_in_gait, and where in stance the preset's hip differs most
       tools/plate_filter_table.py BUILD_DIR opensim_grid   subject01, plates raw, kinematics at
           6, 8, 10, 12 and 15 Hz, with and without the .osim

Each C3D is sent as tools/clinical_c3d_table.py sends it (the file as exported, its plates, fit
none, its first stride; 1.70 m / 70 kg only where PROCESSING gives none). Per leg solved from a
plate: ankle / knee / hip RMS against the lab, like with like (the knee and hip against the lab's
moment about our lateral axis, reference.lab.rms_difference_about_lateral_axis_nm_per_kg, the
ankle against its X, rms_difference_nm_per_kg), then the hip's RMS over the first 60 ms of each
of that leg's plated stretches ("impact") and over the rest. subject01: right stance 0.618-1.41 s
against OpenSim's ID at its own samples (as tests/unit/test_opensim_subject.cpp computes it), and
the hip before and after 0.70 s.
"""
import base64
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from subject_model_table import run  # noqa: E402
import subject_model_table as smt  # noqa: E402

JOINTS = ("ankle", "knee", "hip")
IMPACT_S = 0.060
RAW = {"plate_filter_cutoff_hz": "none"}


def c3d_request(path, options, subject=None):
    req = {"kinematics": {"format": "c3d",
                          "data_base64": base64.b64encode(open(path, "rb").read()).decode()},
           "grf": {"format": "c3d"}, "options": dict({"fit": {"method": "none"}}, **options)}
    if subject:
        req["subject"] = subject
    return req


# Ours by name: a file with the lab's moments and plates would otherwise get the lab's (auto).
DEFAULT = {"processing": "default"}


def analyse_c3d(cli, path, options):
    r, err = run(cli, c3d_request(path, options))
    if err and "subject" in err:
        r, err = run(cli, c3d_request(path, options, {"height_m": 1.7, "mass_kg": 70}))
    return r, err


def rms(values):
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else float("nan")


def hip_series(r, side):
    """The leg's sample sources, the times, our hip and the lab's (about our axis where it has
    one, else as exported; None where the lab has no finite value)."""
    leg = r["moments"]["source"]["right_leg" if side == "r" else "left_leg"]
    ours = r["moments"]["inverse_dynamics_nm_per_kg"]["hip_" + side]
    lab = r["reference"]["lab"]
    ref = lab.get("moments_about_lateral_axis_nm_per_kg", {}).get("hip_" + side) or \
        lab["moments_nm_per_kg"].get("hip_" + side, [])
    ref = [v if isinstance(v, (int, float)) and math.isfinite(v) else None for v in ref]
    ref += [None] * (len(leg) - len(ref))
    return leg, r["time_s"], ours, ref


def hip_split(r, side):
    """The hip's RMS against the lab about our axis over the first IMPACT_S of each plated stretch
    of the leg, and over the rest of its plated samples."""
    leg, t, ours, ref = hip_series(r, side)
    impact, rest, start = [], [], None
    for i, s in enumerate(leg):
        if s != "measured_grf":
            start = None
            continue
        if start is None:
            start = t[i]
        if ref[i] is not None:
            (impact if t[i] - start < IMPACT_S else rest).append(ours[i] - ref[i])
    return rms(impact), rms(rest)


def leg_cells(r, side):
    lab = r.get("reference", {}).get("lab")
    if not lab:
        return None
    about = lab.get("rms_difference_about_lateral_axis_nm_per_kg", {})
    exported = lab.get("rms_difference_nm_per_kg", {})
    vals = []
    for j in JOINTS:
        key = j + "_" + side
        v = about.get(key) if j != "ankle" else None
        v = v if v is not None else exported.get(key)
        vals.append(v)
    if all(v is None for v in vals):
        return None
    return vals, hip_split(r, side)


def fmt(v):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else "%.3f" % v


def comparison_rows(cli, paths, second, label, short, largest=False):
    """Per trial and leg: the default against the options `second` (named `label`, `short` in
    the hip's columns), ankle / knee / hip and the hip's first 60 ms and after; with `largest`,
    where the second's hip differs most."""
    print("| trial | leg | default: ankle / knee / hip | %s: ankle / knee / hip | "
          "hip, first 60 ms: default / %s | hip, after: default / %s |" % (label, short, short) +
          (" %s's largest hip difference (%% of the plated stance, ms) |" % label
           if largest else ""))
    print("|---|---|---|---|---|---|" + ("---|" if largest else ""))
    for path in paths:
        name = "/".join(path.split("/")[-2:])
        d, err = analyse_c3d(cli, path, DEFAULT)
        other, err2 = analyse_c3d(cli, path, second)
        if err or err2:
            print("| %s | - | refused: %s | | | |" % (name, (err or err2).replace("|", "/")) +
                  (" |" if largest else ""))
            continue
        for side in ("r", "l"):
            a, b = leg_cells(d, side), leg_cells(other, side)
            if not a or not b:
                continue
            row = "| %s | %s | %s | %s | %s / %s | %s / %s |" % (
                name, "right" if side == "r" else "left", " / ".join(fmt(v) for v in a[0]),
                " / ".join(fmt(v) for v in b[0]), fmt(a[1][0]), fmt(b[1][0]), fmt(a[1][1]),
                fmt(b[1][1]))
            if largest:
                row += " %.3f at %.0f %% (%.0f ms) |" % largest_hip_difference(other, side)
            print(row)


def opensim_lab():
    """OpenSim's ID (N m) in our signs: time, ankle, knee, hip (as test_opensim_subject.cpp)."""
    lines = open("data/opensim_subject01/std_subject01_InverseDynamics.sto").read().splitlines()
    start = next(i for i, l in enumerate(lines) if "endheader" in l) + 1
    names = lines[start].split()
    cols = [(names.index("ankle_angle_r_moment"), -1), (names.index("knee_angle_r_moment"), 1),
            (names.index("hip_flexion_r_moment"), -1)]
    out = []
    for l in lines[start + 1:]:
        v = [float(x) for x in l.split()]
        if len(v) == len(names):
            out.append((v[0], [s * v[c] for c, s in cols]))
    return out


def interpolate(x, y, at):
    for i in range(1, len(x)):
        if x[i] >= at:
            return y[i - 1] + (y[i] - y[i - 1]) * (at - x[i - 1]) / (x[i] - x[i - 1])
    return y[-1]


def opensim_rows(cli, option_sets=({}, RAW)):
    folder = "data/opensim_subject01/"
    mass = 72.6
    lab = opensim_lab()
    print("| .osim | plates | ankle / knee / hip | hip before 0.70 s / from 0.70 s |")
    print("|---|---|---|---|")
    for osim in (True, False):
        for options in option_sets:
            req = {"subject": {"height_m": 1.8034, "mass_kg": mass},
                   "kinematics": {"format": "mot",
                                  "text": open(folder + "subject01_walk1_ik.mot").read()},
                   "grf": {"format": "mot", "text": open(folder + "subject01_walk1_grf.mot").read()},
                   "options": dict({"fit": {"method": "none"}}, **options)}
            if osim:
                req["model"] = {"format": "osim", "text": open(folder + "subject01.osim").read()}
            r, err = run(cli, req)
            if err:
                print("| %s | %s | refused: %s | |" % (osim, options, err))
                continue
            t = [r["events"]["stride_start_s"] + x for x in r["time_s"]]
            m = r["moments"]["inverse_dynamics_nm_per_kg"]
            d = [[], [], []]
            early, late = [], []
            for time, ref in lab:
                if time < 0.618 or time > 1.41 or time > t[-1]:
                    continue
                for j, key in enumerate(("ankle_r", "knee_r", "hip_r")):
                    d[j].append(interpolate(t, m[key], time) - ref[j] / mass)
                (early if time < 0.70 else late).append(d[2][-1])
            label = "raw" if options == RAW else "default" if not options else \
                "raw, kinematics %g Hz" % options["filter_cutoff_hz"]
            print("| %s | %s | %s | %s / %s |" % (
                "with" if osim else "without", label,
                " / ".join(fmt(rms(x)) for x in d), fmt(rms(early)), fmt(rms(late))))


def lengths_rows(cli, paths):
    files = [os.path.join("tests/data/c3d", f)
             for f in sorted(os.listdir("tests/data/c3d")) if f.endswith(".c3d")] + paths
    print("| trial | leg | own lengths, default | own lengths, plates raw | height's, default | "
          "height's, plates raw |")
    print("|---|---|---|---|---|---|")
    for f in files:
        cells = {}
        for raw in (False, True):
            smt.EXTRA_OPTIONS.clear()
            smt.EXTRA_OPTIONS.update(RAW if raw else {})
            for row in smt.rows_for(cli, f):
                c = [x.strip() for x in row.strip("|").split("|")]
                if len(c) > 3 and c[2] in ("recording", "height"):
                    cells[(c[0], c[1], c[2], raw)] = c[3]
        for trial, leg in dict.fromkeys((k[0], k[1]) for k in cells):
            get = lambda mode, raw: cells.get((trial, leg, mode, raw), "-")
            print("| %s | %s | %s | %s | %s | %s |" % (
                trial, leg, get("recording", False), get("recording", True),
                get("height", False), get("height", True)))


def kinematics_rows(cli, paths):
    cutoffs = (6, 10, 15, 20)
    print("| trial | leg | hip, plates raw, kinematics at " + " / ".join("%d" % c for c in cutoffs) +
          " Hz | the same, first 60 ms |")
    print("|---|---|---|---|")
    for path in paths:
        name = "/".join(path.split("/")[-2:])
        runs = [analyse_c3d(cli, path, dict(RAW, filter_cutoff_hz=c))[0] for c in cutoffs]
        if any(r is None for r in runs):
            continue
        for side in ("r", "l"):
            cells = [leg_cells(r, side) for r in runs]
            if not all(cells):
                continue
            print("| %s | %s | %s | %s |" % (name, "right" if side == "r" else "left",
                                             " / ".join(fmt(c[0][2]) for c in cells),
                                             " / ".join(fmt(c[1][0]) for c in cells)))


GRID_HZ = (6, 8, 10, 12, 15, 20, 30)
PIG = {"processing": "plug_in_gait"}


def grid_rows(cli, paths):
    print("| trial | leg | plates | " + " | ".join("%d Hz" % c for c in GRID_HZ) + " |")
    print("|---|---|---|" + "---|" * len(GRID_HZ))
    for path in paths:
        name = "/".join(path.split("/")[-2:])
        for plates, extra in (("equal", {}), ("raw", RAW)):
            runs = [analyse_c3d(cli, path, dict(extra, filter_cutoff_hz=c))[0] for c in GRID_HZ]
            for side in ("r", "l"):
                cells = [leg_cells(r, side) if r else None for r in runs]
                if not all(cells):
                    continue
                print("| %s | %s | %s | %s |" % (
                    name, "right" if side == "r" else "left", plates,
                    " | ".join(" / ".join(fmt(v) for v in c[0]) for c in cells)))


def largest_hip_difference(r, side):
    """Where in its plated stretch the hip differs most from the lab: (|difference|, percent of
    the stretch, ms from its start)."""
    leg, t, ours, ref = hip_series(r, side)
    best, start = (0.0, float("nan"), float("nan")), None
    ends = [i for i in range(len(leg)) if leg[i] == "measured_grf" and
            (i + 1 == len(leg) or leg[i + 1] != "measured_grf")]
    for i, s in enumerate(leg):
        if s != "measured_grf":
            start = None
            continue
        start = i if start is None else start
        end = next(e for e in ends if e >= i)
        if ref[i] is not None and abs(ours[i] - ref[i]) > best[0]:
            best = (abs(ours[i] - ref[i]), 100.0 * (i - start) / max(end - start, 1),
                    1000.0 * (t[i] - t[start]))
    return best


def main():
    cli = os.path.join(sys.argv[1], "bin", "orthogait")
    if sys.argv[2] == "pig":
        comparison_rows(cli, sys.argv[3:], RAW, "raw plates", "raw")
    elif sys.argv[2] == "kinematics":
        kinematics_rows(cli, sys.argv[3:])
    elif sys.argv[2] == "grid":
        grid_rows(cli, sys.argv[3:])
    elif sys.argv[2] == "processing":
        comparison_rows(cli, sys.argv[3:], PIG, "plug_in_gait", "plug_in_gait",
                        largest=True)
    elif sys.argv[2] == "opensim_grid":
        opensim_rows(cli, [dict(RAW, filter_cutoff_hz=c) for c in (6, 8, 10, 12, 15)])
    elif sys.argv[2] == "lengths":
        lengths_rows(cli, sys.argv[3:])
    else:
        opensim_rows(cli)


if __name__ == "__main__":
    main()
