#!/usr/bin/env python3
"""docs/clinical_c3d.md's trial table: every walking C3D trial found, analysed end to end with its
force plates by `orthogait analyze`, with our bottom-up stance moments against the lab's own
(reference.lab) and the moment rate at the stride's first and last samples.

usage: tools/clinical_c3d_table.py BUILD_DIR [NAME=]DIR ... [--markdown OUT.md] [--json OUT.json]

Each DIR (its rows' names prefixed with NAME/ where given) is searched recursively for .c3d files (fetch the public sets first, e.g.
Biomechanical-ToolKit/BTKData, biomechanics-foundation/c3dio, pyomeca/ezc3d-testFiles; most of
their files may not be shipped). Every file is sent as exported: {"kinematics": {"format": "c3d",
"data_base64": ...}, "grf": {"format": "c3d"}, "options": {"fit": {"method": "none"}}}, with
"subject": 1.70 m, 70 kg only where the file's PROCESSING group gives no height or mass. A file
refused with its plates is also tried without them ("markers only"), so the row says whether the
plates or the markers stopped it. Prints one Markdown row per file on stdout (or to OUT.md).
A knee or hip cell where the file carries the lab's 3-D moment and segment axes reads "L a, X b
(n)": a against the lab's moment resolved about our lateral axis (reference.lab.
rms_difference_about_lateral_axis_nm_per_kg, like with like), b against its X as exported.
"""
import base64
import json
import os
import subprocess
import sys

JOINTS = ["ankle_r", "knee_r", "hip_r", "ankle_l", "knee_l", "hip_l"]
# The labs' moment rate limit (N m/kg/s) per joint kind, as analysis/moment_uncertainty derives it
# (validation/table_derivation.cpp, build/generated/validated_tables.cpp): ankle, knee, hip.
RATE_LIMIT = {"ankle": 39.96, "knee": 17.15, "hip": 39.97}


def analyse(build, path, plates, subject=None, timeout=120, options=None):
    """options: more request options beside the fit's (e.g. {"processing": "default"})."""
    req = {"kinematics": {"format": "c3d",
                          "data_base64": base64.b64encode(open(path, "rb").read()).decode()},
           "options": dict({"fit": {"method": "none"}}, **(options or {}))}
    if plates:
        req["grf"] = {"format": "c3d"}
    if subject:
        req["subject"] = subject
    try:
        p = subprocess.run([os.path.join(build, "bin", "orthogait"), "analyze", "-"],
                           input=json.dumps(req), capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "timed out after %d s" % timeout
    except OSError as e:  # the binary being rebuilt
        return None, "could not run orthogait: %s" % e
    if p.returncode == 0:
        return json.loads(p.stdout), None
    try:
        e = json.loads((p.stderr or p.stdout).strip().splitlines()[-1])
        e = e.get("error", e)
        if e.get("field", "").startswith("subject") and not subject:
            return analyse(build, path, plates, {"height_m": 1.7, "mass_kg": 70}, timeout, options)
        return None, e.get("message", str(e))
    except (ValueError, IndexError, AttributeError):
        return None, (p.stderr or p.stdout).strip()[:300]


def edge_ratio(r):
    """The largest moment rate between the first two and the last two samples, over the legs
    solved from a plate at that edge, against the labs' limit (1: at the limit)."""
    m = r["moments"]["inverse_dynamics_nm_per_kg"]
    t = r["time_s"]
    src = r["moments"]["source"]
    worst, where = 0.0, ""
    for a, b in ((0, 1), (len(t) - 2, len(t) - 1)):
        for j in JOINTS:
            leg = src["right_leg" if j.endswith("_r") else "left_leg"]
            if "measured_grf" not in (leg[a], leg[b]):
                continue
            rate = abs(m[j][b] - m[j][a]) / (t[b] - t[a]) / RATE_LIMIT[j.split("_")[0]]
            if rate > worst:
                worst, where = rate, j + (" first" if a == 0 else " last")
    return worst, where


def short(text, n=110):
    text = text.replace("C3D file: ", "")
    return text if len(text) <= n else text[: n - 1] + "…"


def row(build, root, path):
    name = os.path.relpath(path, root)
    r, err = analyse(build, path, True)
    out = {"file": name}
    if r is None:
        out["plates"] = "refused: " + short(err)
        r2, err2 = analyse(build, path, False)
        out["markers_only"] = "analysed" if r2 else "refused: " + short(err2, 70)
        return out
    out["plates"] = "analysed"
    out["set"] = r.get("marker_set", {}).get("recognised", "—")
    out["events"] = r["events"]["source"]
    out["feet"] = ", ".join(sorted({"%s→%s" % (p["plate"], p.get("foot") or "none")
                                   for p in r["grf"].get("plates", [])})) or "no contact"
    lab = r.get("reference", {}).get("lab")
    if lab:
        rms, n = lab.get("rms_difference_nm_per_kg") or {}, lab.get("compared_samples", {})
        lat = lab.get("rms_difference_about_lateral_axis_nm_per_kg") or {}
        out["lab"] = {j: (rms.get(j), n.get(j, 0)) for j in JOINTS}
        out["lab_lateral"] = {j: lat[j] for j in JOINTS if lat.get(j) is not None}
    out["edge"] = edge_ratio(r)
    out["said"] = said_about_file(r)
    return out


def said_about_file(r):
    """What the response says is the file's own part of the gap: the lab's frame-to-frame swing
    where lab_moment_rough names it (reference.lab.frame_to_frame_swing_nm_per_kg), and the legs'
    lengths where legs_differ_in_length does."""
    out = []
    rough = [w["message"] for w in r.get("warnings", []) if w["code"] == "lab_moment_rough"]
    if rough:  # the joints the warning names (its "JOINT 0.21 (" items)
        swing = r["reference"]["lab"].get("frame_to_frame_swing_nm_per_kg") or {}
        out.append("lab swing " + ", ".join("%s %.2f" % (j, swing[j]) for j in JOINTS
                                            if " %s 0." % j in rough[0] or " %s 1." % j in rough[0]))
    legs = [w["message"].split("'s centres")[0].replace("the right ", "")
            for w in r.get("warnings", []) if w["code"] == "legs_differ_in_length"]
    if legs:
        out.append("legs differ: " + ", ".join(legs))
    return "; ".join(out) or "—"


def cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown(rows):
    lines = ["| trial | plates (foot) | " + " | ".join(JOINTS) +
             " | worst edge rate / limit | said about the file |", "|---" * 10 + "|"]
    for o in rows:
        if o["plates"] != "analysed":
            lines.append("| %s | %s; markers only: %s |%s — | — |" % (
                cell(o["file"]), cell(o["plates"]), cell(o["markers_only"]), " — |" * 6))
            continue
        cells = []
        for j in JOINTS:
            v = o.get("lab", {}).get(j, (None, 0))
            lat = o.get("lab_lateral", {}).get(j)
            if v[0] is None:
                cells.append("—")
            elif lat is not None:
                cells.append("L %.3f, X %.3f (%d)" % (lat, v[0], v[1]))
            else:
                cells.append("%.3f (%d)" % v)
        e = o["edge"]
        lines.append("| %s | %s | %s | %s | %s |" % (
            cell(o["file"]), o["feet"], " | ".join(cells), "%.2f (%s)" % e if e[1] else "—",
            cell(o.get("said", "—"))))
    return "\n".join(lines) + "\n"


def main():
    args = sys.argv[1:]
    if len(args) < 2:
        sys.exit(__doc__)
    md_out = json_out = None
    if "--markdown" in args:
        i = args.index("--markdown")
        md_out = args[i + 1]
        del args[i:i + 2]
    if "--json" in args:
        i = args.index("--json")
        json_out = args[i + 1]
        del args[i:i + 2]
    build, dirs = args[0], args[1:]
    rows = []
    for spec in dirs:
        name, _, d = spec.rpartition("=")
        files = sorted(os.path.join(a, f) for a, _, fs in os.walk(d) for f in fs
                       if f.lower().endswith(".c3d"))
        for path in files:
            rows.append(row(build, d, path))
            if name:
                rows[-1]["file"] = name + "/" + rows[-1]["file"]
            print(json.dumps(rows[-1]), file=sys.stderr)
    text = markdown(rows)
    if md_out:
        open(md_out, "w").write(text)
    else:
        sys.stdout.write(text)
    if json_out:
        json.dump(rows, open(json_out, "w"), indent=1)


if __name__ == "__main__":
    main()
