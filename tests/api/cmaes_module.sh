#!/usr/bin/env bash
# pagmo's CMA-ES lives in the og_cmaes module beside the binary (core/cmaes_module.hpp): a copy of
# the binary in a folder without it still starts and analyses, refuses `cmaes` with dlopen's
# message naming the module's path (exit 2, a request error, not a crash), and falls back to ESCH
# for ga's default; with the module beside it, or in ../lib/orthogait, cmaes runs, with the same
# result as the build's own binary.
# Usage: tests/api/cmaes_module.sh path/to/orthogait path/to/libog_cmaes.so
source "$(dirname "$0")/common.sh" "$@"
module="$2"
jqe() { jq -e "$@" > /dev/null; }
mkdir -p "$work/alone/bin"
cp "$bin" "$work/alone/bin/"
alone="$work/alone/bin/orthogait"
cmaes='{"subject": {"height_m": 1.65, "mass_kg": 65},
        "options": {"samples": 11, "fit": {"method": "ga", "ga_algorithm": "cmaes", "max_evaluations": 2000}}}'
ga='{"subject": {"height_m": 1.65, "mass_kg": 65},
     "options": {"samples": 11, "fit": {"method": "ga", "max_evaluations": 2000}}}'

"$alone" --version > /dev/null
check "without the module: --version runs" [ $? = 0 ]
"$alone" analyze - <<< "$cmaes" > "$work/refused.json" 2> "$work/refused.err"
rc=$?
check "without the module: cmaes refused as a request error (exit 2), got $rc" [ "$rc" = 2 ]
check "the refusal names the field" jqe '.error.field == "options.fit.ga_algorithm"' "$work/refused.json"
check "the refusal names the module's path and why" \
  jqe --arg p "$work/alone/bin/libog_cmaes.so: cannot open shared object file" \
  '.error.message | contains("pagmo module did not load") and contains($p)' "$work/refused.json"
"$alone" analyze - <<< "$ga" > "$work/fallback.json"
check "without the module: ga's default falls back to esch" jqe '.fit.ga_algorithm == "esch"' "$work/fallback.json"

"$bin" analyze - <<< "$cmaes" | jq -S 'del(.. | .wall_time_ms?)' > "$work/build.json"
cp "$module" "$work/alone/bin/"
"$alone" analyze - <<< "$cmaes" | jq -S 'del(.. | .wall_time_ms?)' > "$work/beside.json"
check "the module beside the binary: cmaes ran" jqe '.fit.ga_algorithm == "cmaes"' "$work/beside.json"
check "... with the build's result" cmp -s "$work/build.json" "$work/beside.json"
mkdir -p "$work/alone/lib/orthogait"
mv "$work/alone/bin/libog_cmaes.so" "$work/alone/lib/orthogait/"
"$alone" analyze - <<< "$cmaes" | jq -S 'del(.. | .wall_time_ms?)' > "$work/lib.json"
check "the module in ../lib/orthogait: the same result" cmp -s "$work/build.json" "$work/lib.json"
echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
