#!/usr/bin/env bash
# Renders docs/performance.md's tables (markdown) from a bench/run.sh report, writes them between
# its bench_tables markers and prints them. Re-rendering needs no benchmark run.
set -euo pipefail
report=$(realpath "${1:-$(dirname "$0")/report.json}")
cd "$(dirname "$0")/.."
tables=$(jq -r '
  def r(n): . * n | round / n;
  "| chain | EOM (ns) | mass matrix (ns) | forward, single support (ns) | forward, double support (ns) | RK4 step of the fit, single support (ns) | RK4 step, double support (ns) | kinematics of 101 samples (µs) | inverse dynamics of 101 samples (µs) | both in one call (µs) |",
  "|---|---|---|---|---|---|---|---|---|---|",
  (.eom.results | to_entries[] | "| \(.key) | \(.value.eom_ns | r(10)) | \(.value.mass_matrix_ns | r(10)) | \(.value.forward_single_support_ns | r(10)) | \(.value.forward_double_support_ns | r(10)) | \(.value.rk4_step_single_support_ns // "" | if type == "number" then r(10) else . end) | \(.value.rk4_step_double_support_ns // "" | if type == "number" then r(10) else . end) | \(.value.kinematics_cycle_us | r(10)) | \(.value.inverse_dynamics_cycle_us | r(10)) | \(.value.inverse_dynamics_with_sampling_cycle_us | r(10)) |"),
  "",
  "| chain, ns per call | mass matrix: ours / Simbody (ratio) | inverse dynamics | forward, single support | forward, loop closed | largest relative difference |",
  "|---|---|---|---|---|---|",
  (.simbody.results | to_entries[] | .value as $v | "| \(.key) | " + ([$v.mass_matrix, $v.inverse_dynamics, $v.forward_single_support, $v.forward_double_support] | map("\(.orthogait_ns | r(1)) / \(.simbody_ns | r(1)) (\(.ratio | r(10))x)") | join(" | ")) + " | \([$v.relative_difference[]] | max) |"),
  "",
  "| command line (wall time, process start included) | median ms | min ms |", "|---|---|---|",
  (.cli.results | [["any process (/bin/true)", .process_floor], ["start-up (orthogait --version)", .startup], ["default analysis (orthogait analyze, fit included)", .analyze_default]][] |
   "| \(.[0]) | \(.[1].median_ms | r(10)) | \(.[1].min_ms | r(10)) |"),
  "",
  "| analysis step | median ms | p95 ms |", "|---|---|---|",
  (.analysis.results | to_entries[] | "| \(.key) | \(.value.median_ms | r(100)) | \(.value.p95_ms | r(100)) |"),
  "",
  "| model | method | median ms, 1 thread (min-max) | 2 threads | speed-up | evaluations | converged | tracking deg | tracking deg/s | single-support moments vs ID, N m/kg | seed spread, largest, N m/kg | worst vs local from ID, N m/kg |",
  "|---|---|---|---|---|---|---|---|---|---|---|---|",
  (.fit.results | group_by([.model, .method])[] | (map(select(.threads == 1))[0]) as $a | (map(select(.threads == 2))[0]) as $b |
   "| \($a.model) | \($a.method) | \($a.median_ms | r(10)) (\($a.min_ms | r(10))-\($a.max_ms | r(10))) | \(if $b then $b.median_ms | r(10) else "(one thread)" end) | \(if $b then $a.median_ms / $b.median_ms | r(100) else "" end) | \($a.evaluations) | \($a.converged) | \($a.rms_angle_deg | r(10000)) | \($a.rms_velocity_deg_s | r(1000)) | \($a.single_support_moment_rms_vs_id_nm_per_kg | r(10000)) | \(if $a.seeds > 1 then $a.seed_spread_max_nm_per_kg | r(1000) else "" end) | \($a.worst_vs_local_from_id_nm_per_kg // "" | if type == "number" then r(10000) else . end) |"),
  "",
  "| HTTP (wrk, \(.http.duration_s) s) | requests/s | p50 | p90 | p99 | non-2xx | socket errors |", "|---|---|---|---|---|---|---|",
  (.http | [["1 compute thread", .one_thread], ["2 compute threads", .two_threads]][] |
   "| \(.[0]) | \(.[1].requests_per_s) | \(.[1].latency_p50) | \(.[1].latency_p90) | \(.[1].latency_p99) | \(.[1].non_2xx) | \(if .[1].socket_errors == "" then "none" else .[1].socket_errors end) |"),
  "",
  "HTTP speed-up on 2 cores: \(.http.speed_up | r(100))x. Made with `\(.command)` (report: bench/report.json), load average \(.machine.load_average_1min.before) before and \(.machine.load_average_1min.after) after." + (if .eom.load_average_1min then " The EOM rows were rerun on their own (`\(.eom.command)`), load average \(.eom.load_average_1min.before) before and \(.eom.load_average_1min.after) after." else "" end) + (if .fit.load_average_1min then " The fit rows were rerun on their own (`\(.fit.command)`), load average \(.fit.load_average_1min.before) before and \(.fit.load_average_1min.after) after, on 2 cores shared with other builds: their times are 3-5x the unloaded ones." else "" end)' "$report")
printf '%s\n' "$tables"
printf '%s\n' "$tables" | python3 tools/replace_between_markers.py docs/performance.md bench_tables

# The evolutionary searches compared (docs/fit_windows.md section 3): one thread, foot7 and paper6.
comparison=$(jq -r '
  def r(n): . * n | round / n;
  "| model | search | wall time, 1 thread, median (min-max) s | evaluations | tracking deg | single-support moments vs ID, N·m/kg RMS | seed spread, largest, N·m/kg | converged |",
  "|---|---|---|---|---|---|---|---|",
  (.fit.results[] | select(.threads == 1 and (.method | test("^ga_|windows"))) |
   "| \(.model) | \(.method) | \(.median_ms / 1000 | r(100)) (\(.min_ms / 1000 | r(100))-\(.max_ms / 1000 | r(100))) | \(.evaluations) | \(.rms_angle_deg | r(1000)) | \(.single_support_moment_rms_vs_id_nm_per_kg | r(100)) | \(if .seeds > 1 then .seed_spread_max_nm_per_kg | r(10) else "(one seed)" end) | \(.converged) |")' "$report")
printf '%s\n' "$comparison" | python3 tools/replace_between_markers.py docs/fit_windows.md fit_comparison
