#!/usr/bin/env bash
# README's test command: set up, build, and run every test: the libFuzzer harnesses for a bounded
# time, the unit and API tests under AddressSanitizer + UndefinedBehaviorSanitizer, then the whole
# suite (unit, API, browser) on the release build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh all
# Test-only packages: Debian's Chromium (browser tests, driven by playwright-core from npm) and
# clang with its sanitizer/fuzzer runtime; redis-server (with redis-cli) for the shared job store's
# test.
need=()
command -v redis-server > /dev/null || need+=(redis-server)
command -v chromium > /dev/null || need+=(chromium)
command -v clang++ > /dev/null || need+=(clang)
dpkg-query -W -f='${Status}' libclang-rt-14-dev 2>/dev/null | grep -q "install ok installed" || need+=(libclang-rt-14-dev)
if [ ${#need[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
bash tools/fuzz.sh 20
bash tools/sanitize.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
