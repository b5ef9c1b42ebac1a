#!/usr/bin/env python3
"""Writes data/opensim_subject01/ from opensim-core's inverse-dynamics test resources
(Applications/ID/tests/resources/, Apache-2.0): OpenSim's own walking example (gait2392 family,
subject01, 72.6 kg), its IK, its force plates, its scaled model and OpenSim's own inverse dynamics
of them: the OpenSim recording the project validates the .osim path on (docs/subject_model.md).

What it does to the source, and why:
- subject01_walk1_ik.mot and std_subject01_InverseDynamics.sto: copied unchanged;
- subject01_walk1_grf.mot: the rows from 0.4 s to 2.0 s only (the source holds 15 s at 600 Hz,
  1.3 MB; the IK starts at 0.5 s and the stride the tests analyse ends at 1.853 s), header counts
  updated; every value kept as written;
- subject01.osim: the ForceSet (the 92 muscles, which inverse dynamics excludes: the source's
  setup says forces_to_exclude muscles) removed, everything else (bodies, joints, coordinates,
  markers, credits) unchanged; the result is still a valid .osim.
Usage: python3 tools/derive_opensim_subject01.py SOURCE_DIR [OUT_DIR]
  SOURCE_DIR: a checkout's Applications/ID/tests/resources (opensim-core commit in PROVENANCE.md)
"""
import os
import shutil
import sys

from opensim_source_cuts import cut_rows, strip_model

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = sys.argv[1]
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "data", "opensim_subject01")
T0, T1 = 0.4, 2.0


def main():
    os.makedirs(OUT, exist_ok=True)
    for name in ("subject01_walk1_ik.mot", "std_subject01_InverseDynamics.sto"):
        shutil.copyfile(os.path.join(SRC, name), os.path.join(OUT, name))
    cut_rows(os.path.join(SRC, "subject01_walk1_grf.mot"),
             os.path.join(OUT, "subject01_walk1_grf.mot"), T0, T1)
    strip_model(os.path.join(SRC, "subject01.osim"), os.path.join(OUT, "subject01.osim"))


if __name__ == "__main__":
    main()
