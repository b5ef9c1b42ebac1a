#!/usr/bin/env bash
# Writes docs/validation.md's validation table (markdown, between its validation_table markers)
# from `orthogait validate`, and prints it.
set -euo pipefail
cd "$(dirname "$0")/.."
table=$(./build/bin/orthogait validate | jq -r '
  "| model | method | interval | ankle_r | knee_r | hip_r | grf_r_fx | grf_r_fy |",
  "|---|---|---|---|---|---|---|---|",
  ( .figures | group_by([.model, .method, .interval])[] |
    . as $g | ($g[0] | "| \(.model) | \(.method) | \(.interval) |") +
    ( ["ankle_r","knee_r","hip_r","grf_r_fx","grf_r_fy"] | map(. as $q |
        ($g | map(select(.quantity == $q)) | if length > 0 then (.[0].rms * 1000 | round / 1000 | tostring) else "" end))
      | join(" | ") ) + " |" )')
printf '%s\n' "$table"
printf '%s\n' "$table" | python3 tools/replace_between_markers.py docs/validation.md validation_table
