#!/usr/bin/env bash
# Every benchmark into one JSON report (default bench/report.json), then docs/performance.md's tables
# from it (bench/tables.sh, written between its bench_tables markers). Medians of repeated runs; run
# it on an otherwise idle machine (the report records the load average it ran under).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh > /dev/null
out="${1:-bench/report.json}"
load_before=$(cut -d' ' -f1 /proc/loadavg)
eom=$(./build/bin/bench_eom)
simbody=$(./build/bin/bench_simbody)
cli=$(python3 bench/cli_time.py 30)
analysis=$(./build/bin/bench_analysis 50)
fit=$(./build/bin/bench_fit 5 2> /dev/null)
http=$(bash bench/http_load.sh 30)
load_after=$(cut -d' ' -f1 /proc/loadavg)
jq -n --argjson e "$eom" --argjson s "$simbody" --argjson c "$cli" --argjson a "$analysis" \
  --argjson f "$fit" --argjson h "$http" \
  '{machine: {cores: '"$(nproc)"', load_average_1min: {before: '"$load_before"', after: '"$load_after"'}},
    command: "bash bench/run.sh", eom: $e, simbody: $s, cli: $c, analysis: $a, fit: $f, http: $h}' > "$out"
bash bench/tables.sh "$out"
