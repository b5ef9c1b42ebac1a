#!/usr/bin/env python3
"""Our bottom-up stance moments against Plug-in Gait's, candidate by candidate, on every leg the
lab has moments for (issue 27; docs/clinical_c3d.md, "The hip's gap on eight labs").

usage: tools/hip_processing_candidates.py BUILD_DIR [--write FILE] FILE.c3d...

Each file sent as tools/clinical_c3d_table.py sends it (the file's subject, else 1.70 m / 70 kg;
first stride, fit none), once per candidate (CANDIDATES: request options; the default by name, and last the request
with no options, as kept-back checks send it: options.processing auto, the column naming the
processing it chose). Per leg the lab solved
over at least MIN_SAMPLES of our stance samples, the response's
own figures, N m/kg RMS over its compared stance samples: the ankle against the lab's X as
exported, knee and hip like with like (the lab's moment about our lateral axis). Then the hip's
difference by default split over the stance: the first 60 ms of each plated stretch, the last
60 ms, and between (midstance); and the preset's hip against the lab's hip with its thigh's
inertia put back to Dempster's about the COM (tools/pig_thigh_terms.py, from the lab's own joint
forces; "—" where the file has none).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pig_axis_check as pig  # noqa: E402
import pig_thigh_terms as thigh  # noqa: E402

CANDIDATES = (("default", {}, "default"),
              ("plates raw", {"plate_filter_cutoff_hz": "none"}, None),
              ("both at 12 Hz", {"filter_cutoff_hz": 12}, None),
              ("both at 30 Hz", {"filter_cutoff_hz": 30}, None),
              ("plug_in_gait", {}, "plug_in_gait"),
              ("no options", {}, None))
PRESET = 4  # the plug_in_gait candidate's place
EDGE_S = 0.06
MIN_SAMPLES = 10  # a leg the lab solved over fewer samples is not a stance to compare


def respond(build, path, options, processing):
    pig.OPTIONS, pig.PROCESSING = options, processing
    return pig.analyse(build, path)


def differences(r, side, joint):
    """(time, ours - lab) over the response's compared samples (like with like at knee and hip)."""
    lab = r["reference"]["lab"]
    key = joint + "_" + side[0]
    ref = (lab["moments_nm_per_kg"] if joint == "ankle"
           else lab.get("moments_about_lateral_axis_nm_per_kg", {})).get(key)
    if ref is None:
        return []
    return [(t, r["moments"]["inverse_dynamics_nm_per_kg"][key][k] - ref[k])
            for k, t in enumerate(r["time_s"])
            if r["moments"]["source"][side + "_leg"][k] == "measured_grf" and ref[k] is not None]


def split(d, dt):
    """RMS over the first EDGE_S of each plated stretch, the last EDGE_S, and between."""
    starts = [t for i, (t, _) in enumerate(d) if i == 0 or t - d[i - 1][0] > 1.5 * dt]
    ends = [d[i - 1][0] for i, (t, _) in enumerate(d) if i > 0 and t - d[i - 1][0] > 1.5 * dt] + [d[-1][0]]
    first = lambda t: any(0 <= t - t0 < EDGE_S for t0 in starts)
    last = lambda t: any(0 <= t1 - t < EDGE_S for t1 in ends) and not first(t)
    return (pig.rms([x for t, x in d if first(t)]),
            pig.rms([x for t, x in d if not first(t) and not last(t)]),
            pig.rms([x for t, x in d if last(t)]))


def against_dempster(r, c, side, legs):
    """The preset's hip minus the lab's hip with Dempster's thigh inertia, over the response's
    compared samples both neighbouring frames of which the lab's forces cover."""
    t_leg = legs.get(side)
    if not t_leg:
        return None
    ref = r["reference"]["lab"].get("moments_about_lateral_axis_nm_per_kg", {}).get("hip_" + side[0])
    out = []
    for k, t in enumerate(r["time_s"]):
        if r["moments"]["source"][side + "_leg"][k] != "measured_grf" or ref is None or ref[k] is None:
            continue
        ff = (r["events"]["stride_start_s"] + t) * c["rate"] - (c["first"] - 1)
        lo, w = int(math.floor(ff)), ff - math.floor(ff)
        if lo not in t_leg["lab_hip"] or lo + 1 not in t_leg["lab_hip"]:
            continue
        shift = sum(wt * (t_leg["lab_hip_dempster"][fr] - t_leg["lab_hip"][fr])
                    for fr, wt in ((lo, 1 - w), (lo + 1, w)))
        out.append(r["moments"]["inverse_dynamics_nm_per_kg"]["hip_" + side[0]][k] - ref[k] - shift)
    return (pig.rms(out), len(out)) if out else None


def rows(build, path):
    c = pig.read_c3d(path)
    legs = {side: thigh.leg(c, side) for side in ("right", "left")}
    resp = [respond(build, path, o, p) for _, o, p in CANDIDATES]
    for side in ("right", "left"):
        cells, n = [], 0
        for r in resp:
            d = [differences(r, side, j) for j in ("ankle", "knee", "hip")]
            if not d[2]:
                break
            n = len(d[2])
            cells.append("%.3f / %.3f / %.3f" % tuple(pig.rms([x for _, x in dj]) for dj in d))
        if len(cells) != len(CANDIDATES) or n < MIN_SAMPLES:
            continue
        dt = resp[0]["time_s"][1] - resp[0]["time_s"][0]
        parts = split(differences(resp[0], side, "hip"), dt)
        dem = against_dempster(resp[PRESET], c, side, legs)
        ran = resp[-1]["model"]["filtering"]
        yield ("| %s, %s (%d) | %s | %s (%s) | %s | %s |"
               % (thigh.trial_name(path), side, n, " | ".join(cells[:-1]), cells[-1],
                  ran["processing"], "%.3f / %.3f / %.3f" % parts, "%.3f" % dem[0] if dem else "—"))


HEADER = ("| trial, leg (samples) | " + " | ".join("%s: ankle / knee / hip" % n for n, _, _ in CANDIDATES[:-1])
          + " | no options: ankle / knee / hip (the processing auto chose)"
          + " | default's hip: first 60 ms / midstance / last 60 ms | plug_in_gait's hip against the "
          "lab's with Dempster's thigh inertia |\n|---" + "|---" * (len(CANDIDATES) + 2) + "|")


def main():
    args = sys.argv[1:]
    if not args:
        raise SystemExit(__doc__)
    build, args, out = args[0], args[1:], None
    if args[:1] == ["--write"]:
        out, args = args[1], args[2:]
    lines = [HEADER]
    for path in args:
        lines.extend(rows(build, path))
    thigh.emit(lines, out, "hip_processing_candidates")


if __name__ == "__main__":
    main()
