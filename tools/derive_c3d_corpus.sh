#!/usr/bin/env bash
# Writes the corpus strides derived from the clinical C3D trials in data/corpus/sources/ (by
# build/tools/derive_c3d_stride, this project's own C3D path; data/corpus/PROVENANCE.md), or with
# --check re-derives them and fails if any differs from data/corpus/ (the ctest
# corpus_rederive_c3d). A change to the C3D path that moves them: rerun without --check and say
# so in the commit (docs/corpus.md's tables then change too: tools/corpus_table.sh).
# Usage: tools/derive_c3d_corpus.sh [--check] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
if [ "${1:-}" = --check ]; then check=1; shift; fi
tool="${1:-build}/tools/derive_c3d_stride"
status=0
# name | source file | lab | condition | reference (lab: the lab's own moments; bottom_up: ours
# from the plates) | source in words
while IFS='|' read -r name file lab condition reference words; do
  out="data/corpus/$name.csv"
  if [ $check = 1 ]; then
    if ! "$tool" "data/corpus/sources/$file" "$lab" "$condition" "$words" "$reference" | cmp -s - "$out"; then
      echo "differs from $out (rerun tools/derive_c3d_corpus.sh)"; status=1
    fi
  else
    "$tool" "data/corpus/sources/$file" "$lab" "$condition" "$words" "$reference" > "$out"
    echo "wrote $out"
  fi
done <<'LIST'
btk_pig_flatfoot_full|btk_pig_motion_flatfoot_full.c3d|vicon_btk|not_stated|lab|Biomechanical-ToolKit/BTKData Input/C3DSamples/PiG/PiG_Motion-FlatFoot-Full.c3d (BSD 3-clause, commit 6aee093)
bts_btk_561xxa01|bts_btk_561xxa01_anonym.c3d|bts_btk|not_stated|bottom_up|Biomechanical-ToolKit/BTKData Input/C3DSamples/others/561xxa01_anonym.C3D (BTS Elite/SMART; BSD 3-clause, commit 6aee093)
c3dparser_fmc_bp06|c3dparser_fmc_mh0222_bp06.c3d|c3dparser_fmc|not_stated|lab|tsalemink/C3D-parser tests/data/FMC/dynamic/MH0222_BP06.c3d (Apache-2.0, University of Auckland, commit 939b2bd)
c3dparser_rbwh_w1|c3dparser_rbwh_bfnd_w1.c3d|c3dparser_rbwh|not_stated|lab|tsalemink/C3D-parser tests/data/RBWH/dynamic/bfnd w1.c3d (Apache-2.0, University of Auckland, commit 939b2bd)
c3dparser_sydney_gait04|c3dparser_sydney_s4_amgait04.c3d|c3dparser_sydney|not_stated|lab|tsalemink/C3D-parser tests/data/Sydney/dynamic/S4-AMGait04.c3d (Apache-2.0, University of Auckland, commit 939b2bd)
LIST
exit $status
