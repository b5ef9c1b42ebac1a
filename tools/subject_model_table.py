#!/usr/bin/env python3
"""docs/subject_model.md, the C3D trials' rows: each C3D trial the tests hold that carries the lab's
own moments (tests/data/c3d), analysed with `options.segment_lengths` recording (its own
landmarks' lengths) and height (Winter's fractions of its stated height), bottom-up with its plates
and kinematics only, against the lab's moments.

usage: tools/subject_model_table.py BUILD_DIR [--write] [--options JSON] [C3D ...]
       every C3D in tests/data/c3d and the files given (e.g. the fetched BTKData Plug-in Gait
       trials with the lab's moments, docs/clinical_c3d.md); the table is written between
       docs/subject_model.md's subject_model_c3d markers when no file is given or with --write;
       --options JSON: merged into every request's options (e.g. '{"plate_filter_cutoff_hz":
       "none"}' for docs/plate_filtering.md), printed only, never written

The RMS per joint is over the stance samples the plated analysis solved bottom-up from a plate
on that leg where the lab wrote a moment, the same samples with and without plates, so that the
columns compare like with like. The stride is the one with the most such samples over both legs
(of the first four). Prints the markdown rows. Bottom-up, the knee and hip are against the lab's
3-D moment resolved about our lateral axis where the file has it (reference.lab.
moments_about_lateral_axis_nm_per_kg, docs/clinical_c3d.md), and beside that against its X
component as exported; kinematics only against the X as exported, as before.
"""
import base64
import json
import math
import os
import subprocess
import sys
import tempfile

JOINTS = ["ankle", "knee", "hip"]
EXTRA_OPTIONS = {}  # --options


def analyse(cli, data_b64, mode, plates, stride):
    req = {"kinematics": {"format": "c3d", "data_base64": data_b64, "stride_index": stride},
           "options": dict({"segment_lengths": mode, "fit": {"method": "none"},
                             "processing": "default"}, **EXTRA_OPTIONS)}
    if plates:
        req["grf"] = {"format": "c3d"}
    return run(cli, req)


def run(cli, req):
    """`orthogait analyze` on one request: the response, or None and the error's last line."""
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(req, f)
    try:
        p = subprocess.run([cli, "analyze", f.name], capture_output=True, text=True, timeout=300)
    finally:
        os.unlink(f.name)
    if p.returncode:
        return None, (p.stdout + p.stderr).strip().splitlines()[-1][:200]
    return json.loads(p.stdout), None


def plated(r, side):
    """The samples the plated analysis solved bottom-up from a measured plate on that leg."""
    leg = r["moments"]["source"]["right_leg" if side == "r" else "left_leg"]
    return [s == "measured_grf" for s in leg]


def rms_against_lab(r, side, mask, lateral=False):
    """Per joint, RMS (ours - lab) over the masked samples where the lab has a value, and the
    count; `lateral`: against the lab's moment about our lateral axis where the file has it."""
    ours = r["moments"]["inverse_dynamics_nm_per_kg"]
    exported = r["reference"]["lab"]["moments_nm_per_kg"]
    about = r["reference"]["lab"].get("moments_about_lateral_axis_nm_per_kg", {}) if lateral else {}
    out, n = [], 0
    for j in JOINTS:
        key = j + "_" + side
        lab = about if key in about else exported
        d = [o - l for o, l, m in zip(ours[key], lab.get(key, []), mask)
             if m and isinstance(l, (int, float)) and math.isfinite(l)]
        n = len(d)
        out.append(math.sqrt(sum(x * x for x in d) / len(d)) if d else float("nan"))
    return out, n


def lengths(r):
    s = r["model"]["segment_lengths_m"]
    return " / ".join("%.3f" % s[k]["length_m"] for k in ("thigh", "shank", "foot"))


def floor_points(r):
    """The heel and toe floor points' x (foot frame, m) and their source."""
    f = r["model"]["foot_geometry"]
    return "%.3f / %.3f (%s)" % (f["heel_m"]["x"], f["toe_m"]["x"], f["source"])


def fmt(v):
    return " / ".join("%.3f" % x for x in v)


def rows_for(cli, path):
    data = base64.b64encode(open(path, "rb").read()).decode()
    name = os.path.basename(path)
    best = None  # the stride with the most plated samples over both legs
    for stride in range(4):
        r, err = analyse(cli, data, "recording", True, stride)
        if err:
            if best is None and stride == 0:
                return ["| %s | - | refused: %s | | | | | |" % (name, err.replace("|", "/"))]
            break
        count = sum(plated(r, "r")) + sum(plated(r, "l"))
        if best is None or count > best[1]:
            best = (stride, count)
    stride = best[0]
    results = {}
    for mode in ("recording", "height"):
        for plates in (True, False):
            r, err = analyse(cli, data, mode, plates, stride)
            if err:
                break
            results[(mode, plates)] = r
        if err:
            break
    if err:
        return ["| %s | - | refused: %s | | | | | |" % (name, err.replace("|", "/"))]
    if "lab" not in results[("recording", True)].get("reference", {}):
        return ["| %s | - | no lab moments in the file | | | | | |" % name]
    out = []
    for side in ("r", "l"):
        for mode in ("recording", "height"):
            mask = plated(results[(mode, True)], side)
            with_plates, n = rms_against_lab(results[(mode, True)], side, mask, lateral=True)
            as_exported, _ = rms_against_lab(results[(mode, True)], side, mask)
            without, _ = rms_against_lab(results[(mode, False)], side, mask)
            if n == 0:
                continue
            out.append("| %s, stride %d | %s | %s | %s (%d) | %s | %s | %s | %s |" % (
                name, stride, "right" if side == "r" else "left", mode,
                fmt(with_plates), n, fmt(as_exported), fmt(without), lengths(results[(mode, True)]),
                floor_points(results[(mode, True)])))
    return out


def main():
    build = sys.argv[1]
    args = [a for a in sys.argv[2:] if a != "--write"]
    if "--options" in args:
        at = args.index("--options")
        EXTRA_OPTIONS.update(json.loads(args[at + 1]))
        del args[at:at + 2]
    write = ("--write" in sys.argv[2:] or not args) and not EXTRA_OPTIONS
    files = [os.path.join("tests/data/c3d", f)
             for f in sorted(os.listdir("tests/data/c3d")) if f.endswith(".c3d")] + args
    cli = os.path.join(build, "bin", "orthogait")
    lines = ["| trial | leg | lengths | bottom-up with plates, lab about our lateral axis (samples) | "
             "bottom-up with plates, lab's X as exported | kinematics only (X as exported) | "
             "thigh / shank / foot (m) | heel / toe floor point x (m) |",
             "|---|---|---|---|---|---|---|---|"]
    for f in files:
        lines += [row for row in rows_for(cli, f) if "refused" not in row and "no lab" not in row]
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if write:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        from replace_between_markers import replace_between_markers
        replace_between_markers("docs/subject_model.md", "subject_model_c3d", text)


if __name__ == "__main__":
    main()
