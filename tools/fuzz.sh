#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang (ASan + UBSan) and runs each for SECONDS (default 20)
# from its seed corpus in tests/fuzz/corpus; any crash, leak, timeout or out-of-memory fails.
# New crash inputs are left in build-fuzz/crashes/ (copy one into tests/fuzz/corpus to keep it).
# Part of README's test command (tools/test.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DORTHOGAIT_FUZZ=ON \
  -DORTHOGAIT_TESTS=OFF -DORTHOGAIT_BENCH=OFF > /dev/null
targets=(fuzz_request_json fuzz_csv_kinematics fuzz_mot_kinematics fuzz_grf_mot fuzz_trc_markers fuzz_c3d fuzz_analysis)
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]}"
mkdir -p build-fuzz/crashes
status=0
for t in "${targets[@]}"; do
  name="${t#fuzz_}"
  work="build-fuzz/corpus-$name"
  rm -rf "$work" && mkdir -p "$work" && cp tests/fuzz/corpus/"$name"/* "$work"/
  # Instrumented analyses are slow (the first one also builds the validation tables): 60 s a unit.
  if ./build-fuzz/bin/"$t" "$work" -max_total_time="$seconds" -timeout=60 -rss_limit_mb=2048 \
       -artifact_prefix=build-fuzz/crashes/"$name"- -print_final_stats=1 > "build-fuzz/$name.log" 2>&1; then
    echo "fuzz $name: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "build-fuzz/$name.log" | grep -o '[0-9]*$') runs, no crash"
  else
    echo "fuzz $name: FAILED (build-fuzz/$name.log)"; tail -30 "build-fuzz/$name.log"; status=1
  fi
done
exit $status
