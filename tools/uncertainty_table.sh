#!/usr/bin/env bash
# Writes docs/validation.md's moment-uncertainty table (markdown, between its uncertainty_table
# markers) from `orthogait validate`'s "support" figures, and prints it:
# per recording and leg, the RMS moment error (N m/kg) per phase of that leg, kinematics only under
# the default policy and bottom-up from the recording's plates. The analysis reports, per cell, the
# largest of these (analysis/moment_uncertainty.cpp).
set -euo pipefail
cd "$(dirname "$0")/.."
model="${1:-foot7}"
table=$(./build/bin/orthogait validate | jq -r --arg model "$model" '
  def r2: . * 100 | round / 100 | tostring;
  "| source | leg | SS ankle | SS knee | SS hip | DS ankle | DS knee | DS hip | swing ankle | swing knee | swing hip |",
  "|---|---|---|---|---|---|---|---|---|---|---|",
  ( . as $all
    | ([["foot_contact", "cop_prior", "kinematics only"], ["measured_grf", "none", "bottom-up"]][]) as $p
    | $all
    | [.support[] | select(.model == $model and .split == $p[0] and .residual_reduction == $p[1]
                           and (.quantity | test("^(ankle|knee|hip)_[rl]$")))]
    | (group_by([.data_set, (.quantity | .[-1:])])[]
       | . as $leg
       | "| \($p[2]) | \($leg[0].data_set) \($leg[0].quantity | .[-1:]) | " +
         ([["single_support", "double_support", "swing"][] as $i | ["ankle", "knee", "hip"][] as $j
           | [$leg[] | select(.interval == $i and (.quantity | startswith($j)))][0].value | r2]
          | join(" | ")) + " |"),
      ( . as $rows
        | "| \($p[2]) | **reported (worst leg)** | " +
          ([["single_support", "double_support", "swing"][] as $i | ["ankle", "knee", "hip"][] as $j
            | [$rows[] | select(.interval == $i and (.quantity | startswith($j))) | .value] | max | r2]
           | join(" | ")) + " |") )')
printf '%s\n' "$table"
[ "$model" = foot7 ] || exit 0  # the docs show foot7
printf '%s\n' "$table" | python3 tools/replace_between_markers.py docs/validation.md uncertainty_table
