#!/usr/bin/env python3
"""What the measured heel and toe floor points buy, apart from the lengths (docs/subject_model.md).

Each C3D trial given is analysed twice in `options.segment_lengths` recording mode: as sent (the
floor points measured on its foot markers, model.foot_geometry.source recording), and with its own
measured foot length given as subject.segment_lengths_m.foot (Winter's foot shape scaled to it,
source height); thigh and shank are the recording's in both. RMS against the lab's moments over
the stance samples the plated analysis solved bottom-up from a plate (tools/subject_model_table.py).

usage: tools/floor_points_effect.py BUILD_DIR [--write] C3D:STRIDE ...   (prints the Markdown rows;
       --write puts them between docs/subject_model.md's floor_points_effect markers)
"""
import base64
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import subject_model_table as T  # noqa: E402


def analyse(cli, req):
    p = subprocess.run([cli, "analyze", "-"], input=json.dumps(req), capture_output=True,
                       text=True, check=True)
    return json.loads(p.stdout)


def main():
    cli = os.path.join(sys.argv[1], "bin", "orthogait")
    write = "--write" in sys.argv[2:]
    lines = []
    print = lines.append  # noqa: A001  (the rows, printed or written at the end)
    print("| trial | leg | with plates: measured vs Winter's shape | kinematics only: measured vs "
          "Winter's shape |")
    print("|---|---|---|---|")
    for arg in [a for a in sys.argv[2:] if a != "--write"]:
        path, stride = arg.rsplit(":", 1)
        data = base64.b64encode(open(path, "rb").read()).decode()
        base = {"kinematics": {"format": "c3d", "data_base64": data, "stride_index": int(stride)},
                "options": {"segment_lengths": "recording", "fit": {"method": "none"},
                            "processing": "default"}}
        runs = {}
        for plates in (True, False):
            req = json.loads(json.dumps(base))
            if plates:
                req["grf"] = {"format": "c3d"}
            runs[("measured", plates)] = analyse(cli, req)
            m = runs[("measured", True)]["model"]
            req["subject"] = {"height_m": m["subject"]["height_m"],
                              "mass_kg": m["subject"]["mass_kg"],
                              "segment_lengths_m": {
                                  "foot": m["segment_lengths_m"]["foot"]["length_m"]}}
            runs[("winter", plates)] = analyse(cli, req)
        for side in ("r", "l"):
            mask = T.plated(runs[("measured", True)], side)
            cells = []
            for plates in (True, False):
                a, n = T.rms_against_lab(runs[("measured", plates)], side, mask)
                b, _ = T.rms_against_lab(runs[("winter", plates)], side, mask)
                cells.append("%s vs %s" % (T.fmt(a), T.fmt(b)))
            if n:
                print("| %s, stride %s | %s | %s | %s |" % (os.path.basename(path), stride,
                      "right" if side == "r" else "left", cells[0], cells[1]))

    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if write:
        from replace_between_markers import replace_between_markers
        replace_between_markers("docs/subject_model.md", "floor_points_effect", text)


if __name__ == "__main__":
    main()
