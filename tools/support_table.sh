#!/usr/bin/env bash
# Writes docs/validation.md's support-policy table (markdown, between its support_table markers)
# from `orthogait validate`'s "support" figures, and prints it:
# every double-support criterion, with and without the CoP-prior residual reduction, on every
# recording with force plates (foot7; paper6 is in the JSON).
set -euo pipefail
cd "$(dirname "$0")/.."
model="${1:-foot7}"
table=$(./build/bin/orthogait validate | jq -r --arg model "$model" '
  def cell($s; $r; $set; $interval; $q):
    [.support[] | select(.model == $model and .data_set == $set and .interval == $interval
                         and .quantity == $q and .split == $s and .residual_reduction == $r)]
    | if length > 0 and .[0].value != null then (.[0].value * 100 | round / 100 | tostring)
      else "" end;
  "| split | residual reduction | Winter A DS fy_r / fx_r | child DS fy_r / fy_l | child DS fx_r / fx_l | Winter 1991 DS fy / fx | Winter A SS ankle / knee / hip | child SS ankle / knee / hip (r) | child SS ankle / knee / hip (l) | PF peak Winter A / child r / l | CoP off foot, max m (Winter A / child) | max rate ankle / knee / hip, N·m/kg/s (Winter A; child) |",
  "|---|---|---|---|---|---|---|---|---|---|---|---|",
  ( . as $all | ["min_effort", "smooth_transition", "foot_contact"][] as $s | ["none", "cop_prior"][] as $r |
    $all | "| \($s) | \($r) | " +
    ([cell($s; $r; "winter_a"; "double_support"; "grf_r_fy"), cell($s; $r; "winter_a"; "double_support"; "grf_r_fx")] | join(" / ")) + " | " +
    ([cell($s; $r; "td_child"; "double_support"; "grf_r_fy"), cell($s; $r; "td_child"; "double_support"; "grf_l_fy")] | join(" / ")) + " | " +
    ([cell($s; $r; "td_child"; "double_support"; "grf_r_fx"), cell($s; $r; "td_child"; "double_support"; "grf_l_fx")] | join(" / ")) + " | " +
    ([cell($s; $r; "winter1991"; "double_support"; "grf_r_fy"), cell($s; $r; "winter1991"; "double_support"; "grf_r_fx")] | join(" / ")) + " | " +
    ([cell($s; $r; "winter_a"; "single_support"; "ankle_r"), cell($s; $r; "winter_a"; "single_support"; "knee_r"), cell($s; $r; "winter_a"; "single_support"; "hip_r")] | join(" / ")) + " | " +
    ([cell($s; $r; "td_child"; "single_support"; "ankle_r"), cell($s; $r; "td_child"; "single_support"; "knee_r"), cell($s; $r; "td_child"; "single_support"; "hip_r")] | join(" / ")) + " | " +
    ([cell($s; $r; "td_child"; "single_support"; "ankle_l"), cell($s; $r; "td_child"; "single_support"; "knee_l"), cell($s; $r; "td_child"; "single_support"; "hip_l")] | join(" / ")) + " | " +
    ([cell($s; $r; "winter_a"; "stance"; "ankle_r_peak_ratio"), cell($s; $r; "td_child"; "stance"; "ankle_r_peak_ratio"), cell($s; $r; "td_child"; "stance"; "ankle_l_peak_ratio")] | join(" / ")) + " | " +
    ([([cell($s; $r; "winter_a"; "cycle"; "cop_r_off_foot_max"), cell($s; $r; "winter_a"; "cycle"; "cop_l_off_foot_max")] | join(", ")), ([cell($s; $r; "td_child"; "cycle"; "cop_r_off_foot_max"), cell($s; $r; "td_child"; "cycle"; "cop_l_off_foot_max")] | join(", "))] | join(" / ")) + " | " +
    ([([cell($s; $r; "winter_a"; "cycle"; "max_rate_ankle"), cell($s; $r; "winter_a"; "cycle"; "max_rate_knee"), cell($s; $r; "winter_a"; "cycle"; "max_rate_hip")] | join(" / ")), ([cell($s; $r; "td_child"; "cycle"; "max_rate_ankle"), cell($s; $r; "td_child"; "cycle"; "max_rate_knee"), cell($s; $r; "td_child"; "cycle"; "max_rate_hip")] | join(" / "))] | join("; ")) + " |" )')
printf '%s\n' "$table"
[ "$model" = foot7 ] || exit 0  # the docs show foot7
printf '%s\n' "$table" | python3 tools/replace_between_markers.py docs/validation.md support_table
