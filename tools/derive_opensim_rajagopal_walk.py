#!/usr/bin/env python3
"""Writes data/opensim_rajagopal_walk/ from opensim-core (Apache-2.0): Rajagopal et al. 2016's
walking subject as OpenSim's Moco examples and tests ship it (the Rajagopal family: walker knee,
patella, arms), its IK, its force plates, its scaled model and OpenSim's own inverse dynamics:
the project's second OpenSim recording, another lab and model family than subject01
(docs/files.md, "OpenSim recordings from other labs").

What it does to the source, and why:
- subject_walk_armless_coordinates.mot (OpenSim/Moco/Test/, 0-2.37 s at 100 Hz, degrees): copied
  unchanged; it holds the whole right stride 0.26-1.39 s;
- coordinates.sto and id_walk.sto (OpenSim/Examples/Moco/example3DWalking/: the IK the inverse
  dynamics was computed from, 0.45-1.80 s at 1 kHz, radians, and that inverse dynamics): the rows
  from 0.45 s to 1.10 s only (the right stance the tests compare, 0.45-1.02 s, and a margin),
  every 5th (200 Hz: the analysis low-passes at 6 Hz), header counts updated, values as written;
- grf_walk.mot (example3DWalking, 2 kHz): the rows from 0 to 1.6 s (the stride ends at 1.39 s),
  every 2nd (1 kHz), header counts updated, values as written;
- subject_walk_scaled.osim (example3DWalking): the ForceSet (the muscles, which inverse dynamics
  excludes), the bodies' WrapObjectSets (the muscles' wrapping surfaces) and attached_geometry
  (mesh file names for display) removed, everything else unchanged; still a valid .osim.
The sizes: 4.4 MB of source, 0.84 MB written.
Usage: python3 tools/derive_opensim_rajagopal_walk.py OPENSIM_CORE_CHECKOUT [OUT_DIR]
"""
import os
import re
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = sys.argv[1]
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "data",
                                                         "opensim_rajagopal_walk")
EXAMPLE = os.path.join(SRC, "OpenSim", "Examples", "Moco", "example3DWalking")
TEST = os.path.join(SRC, "OpenSim", "Moco", "Test")


def cut_rows(src, name, t0, t1, every):
    with open(src) as f:
        lines = f.read().splitlines()
    end = next(i for i, line in enumerate(lines) if line.strip() == "endheader")
    header, columns, rows = lines[:end], lines[end + 1], lines[end + 2:]
    kept = [r for r in rows if r.strip() and t0 - 1e-9 <= float(r.split()[0]) <= t1 + 1e-9]
    kept = kept[::every]
    out = []
    for line in header:
        if line.startswith("nRows="):
            line = "nRows=%d" % len(kept)
        out.append(line)
    with open(os.path.join(OUT, name), "w") as f:
        f.write("\n".join(out + ["endheader", columns] + kept) + "\n")


def strip_forces():
    with open(os.path.join(EXAMPLE, "subject_walk_scaled.osim")) as f:
        text = f.read()
    stripped, n = re.subn(r"[ \t]*<ForceSet\b.*?</ForceSet>[ \t]*\n", "", text, flags=re.S)
    if n != 1:
        sys.exit("expected one ForceSet in subject_walk_scaled.osim, found %d" % n)
    for tag in ("WrapObjectSet", "attached_geometry"):
        # The element with its content (<tag> or <tag name="...">); a self-closed <tag /> stays.
        stripped = re.sub(r"[ \t]*<%s(\s[^>]*[^/>])?>.*?</%s>[ \t]*\n" % (tag, tag), "", stripped,
                          flags=re.S)
    with open(os.path.join(OUT, "subject_walk_scaled.osim"), "w") as f:
        f.write(stripped)


def main():
    os.makedirs(OUT, exist_ok=True)
    shutil.copyfile(os.path.join(TEST, "subject_walk_armless_coordinates.mot"),
                    os.path.join(OUT, "subject_walk_armless_coordinates.mot"))
    cut_rows(os.path.join(EXAMPLE, "coordinates.sto"), "coordinates.sto", 0.45, 1.10, 5)
    cut_rows(os.path.join(EXAMPLE, "id_walk.sto"), "id_walk.sto", 0.45, 1.10, 5)
    cut_rows(os.path.join(EXAMPLE, "grf_walk.mot"), "grf_walk.mot", 0.0, 1.6, 2)
    strip_forces()


if __name__ == "__main__":
    main()
