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
import shutil
import sys

from opensim_source_cuts import cut_rows, strip_model

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = sys.argv[1]
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "data",
                                                         "opensim_rajagopal_walk")
EXAMPLE = os.path.join(SRC, "OpenSim", "Examples", "Moco", "example3DWalking")
TEST = os.path.join(SRC, "OpenSim", "Moco", "Test")


def main():
    os.makedirs(OUT, exist_ok=True)
    shutil.copyfile(os.path.join(TEST, "subject_walk_armless_coordinates.mot"),
                    os.path.join(OUT, "subject_walk_armless_coordinates.mot"))
    for name, t0, t1, every in (("coordinates.sto", 0.45, 1.10, 5), ("id_walk.sto", 0.45, 1.10, 5),
                                ("grf_walk.mot", 0.0, 1.6, 2)):
        cut_rows(os.path.join(EXAMPLE, name), os.path.join(OUT, name), t0, t1, every)
    strip_model(os.path.join(EXAMPLE, "subject_walk_scaled.osim"),
                os.path.join(OUT, "subject_walk_scaled.osim"),
                ("WrapObjectSet", "attached_geometry"))


if __name__ == "__main__":
    main()
