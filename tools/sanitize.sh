#!/usr/bin/env bash
# The sanitizer build (AddressSanitizer + UndefinedBehaviorSanitizer, any finding fails) running
# the unit and API tests. Part of README's test command (tools/test.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DORTHOGAIT_SANITIZE=ON -DORTHOGAIT_BENCH=OFF > /dev/null
cmake --build build-asan -j"$(nproc)" --target unit_tests server_unit_tests orthogait orthogait-serve \
  derive_c3d_stride kinematics_only_faults
# A 64 MB quarantine (ASan's default is 256 MB): freed memory stays resident until the quarantine
# is full, which the API test's bound on the server's growth over the hostile corpus would read
# as growth whenever the earlier requests had freed less than the quarantine holds.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:quarantine_size_mb=64
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -E browser
