#!/usr/bin/env bash
# Writes docs/kinematics_only_faults.md's generated tables (between its faults_default,
# faults_candidates, faults_consistency, faults_edges, faults_foreaft and faults_coupled
# markers) from build/tools/kinematics_only_faults: every corpus leg under the default split (the diagnostic),
# under every candidate (the measurement), the kinematics' vertical force against the plates' with
# each leg's largest rate, the stride's edges under the default and the last candidates, and the
# coupled split's sweep against the labs' largest rates (faults_coupled); and
# prints them.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./build/tools/kinematics_only_faults
default=$("$bin" foot_contact)
candidates=$("$bin" foot_contact linear_handover smooth_transition min_effort foot_contact+6 \
  linear_handover+6 share_prior prior_bottom_up curve_prior fused_loads trailing_cop \
  trailing_cop_behind trailing_cop_unbound fx_load_ratio fx_load_ratio_half fx_vpp fx_vpp:0.2 fx_vpp_both \
  coupled)
consistency=$("$bin" --consistency)
edges=$("$bin" --edges foot_contact trailing_cop trailing_cop_unbound coupled)
coupled=$("$bin" --jump-line foot_contact coupled:0.1 coupled coupled:10 coupled:100 \
  coupled_unbound coupled_contact:0 coupled_contact)
foreaft=$("$bin" --foreaft foot_contact fx_load_ratio fx_load_ratio_half fx_vpp fx_vpp:0.2 fx_vpp_both \
  coupled)
printf '%s\n\n%s\n\n%s\n\n%s\n\n%s\n\n%s\n' "$default" "$candidates" "$consistency" "$edges" "$foreaft" \
  "$coupled"
printf '%s\n' "$default" | python3 tools/replace_between_markers.py docs/kinematics_only_faults.md faults_default
printf '%s\n' "$candidates" | python3 tools/replace_between_markers.py docs/kinematics_only_faults.md faults_candidates
printf '%s\n' "$consistency" | python3 tools/replace_between_markers.py docs/kinematics_only_faults.md faults_consistency
printf '%s\n' "$edges" | python3 tools/replace_between_markers.py docs/kinematics_only_faults.md faults_edges
printf '%s\n' "$foreaft" | python3 tools/replace_between_markers.py docs/kinematics_only_faults.md faults_foreaft
printf '%s\n' "$coupled" | python3 tools/replace_between_markers.py docs/kinematics_only_faults.md faults_coupled
