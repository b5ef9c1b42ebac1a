#!/usr/bin/env bash
# Installs what the build needs (Debian 12 packages) when missing, then configures and builds.
# Usage: tools/setup.sh [service|all]
#   service: what the service needs and only that: its packages, the page's charting library, and
#            the orthogait and orthogait-serve binaries with what they link (tools/run.sh, the
#            Dockerfile). No unit tests, benchmarks, GoogleTest or Simbody.
#   all (default): everything the tests and benchmarks need too, and the whole build
#            (tools/test.sh, bench/, CI).
set -euo pipefail
cd "$(dirname "$0")/.."
role="${1:-all}"
case "$role" in
  service | all) ;;
  *) echo "usage: tools/setup.sh [service|all]" >&2; exit 2 ;;
esac

# pagmo for the fit's CMA-ES window search, the og_cmaes module beside the binaries (optional in
# CMake: without it that search alone is refused).
packages=(build-essential cmake pkg-config libeigen3-dev libnlopt-cxx-dev nlohmann-json3-dev
          libcpp-httplib-dev libhiredis-dev libssl-dev libsleef-dev libpugixml-dev ca-certificates
          libpagmo-dev)
# The tests' and benchmarks' own: GoogleTest, the Simbody peer (bench), the layering check
# (python3), the API tests' tools (jq, curl, openssl for the TLS test), numpy and scipy for
# tools/derive_corpus.py (its ctest corpus_rederive re-derives the corpus's in-repository strides).
[ "$role" = all ] && packages+=(libgtest-dev libsimbody-dev python3 python3-numpy python3-scipy
                                jq curl openssl)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
command -v npm > /dev/null || missing+=(nodejs npm)
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The page's charting library (npm), served by the service itself from web/vendor, and the samples
# it links to.
if [ ! -f web/node_modules/.package-lock.json ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
fi
# The schema tests' validators (Kubernetes manifests, OpenAPI responses), pinned by their lockfile.
if [ "$role" = all ] && { [ ! -f tests/schema/node_modules/.package-lock.json ] ||
                          [ tests/schema/package-lock.json -nt tests/schema/node_modules/.package-lock.json ]; }; then
  (cd tests/schema && npm ci --no-audit --no-fund --loglevel=error)
fi
mkdir -p web/vendor web/samples
cp web/node_modules/plotly.js-dist-min/plotly.min.js web/vendor/
cp data/samples/* web/samples/

if [ "$role" = all ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DORTHOGAIT_TESTS=ON -DORTHOGAIT_BENCH=ON > /dev/null
  cmake --build build -j"$(nproc)"
else
  # A build folder the tests configured keeps its settings (its tests stay registered); a new one
  # is configured without the tests and benchmarks, so that GoogleTest and Simbody are not needed.
  [ -f build/CMakeCache.txt ] ||
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DORTHOGAIT_TESTS=OFF -DORTHOGAIT_BENCH=OFF > /dev/null
  cmake --build build -j"$(nproc)" --target orthogait orthogait-serve  # og_cmaes with them
fi
