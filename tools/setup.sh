#!/usr/bin/env bash
# Installs what the build needs (Debian 12 packages) when missing, then configures and builds.
# Used by tools/run.sh and tools/test.sh (README's two commands) and by CI.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config libeigen3-dev libnlopt-cxx-dev nlohmann-json3-dev
          libcpp-httplib-dev libhiredis-dev libssl-dev libsleef-dev libgtest-dev libsimbody-dev python3 jq curl openssl
          ca-certificates)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The page's charting library (npm), served by the service itself from web/vendor, and the samples
# it links to.
if ! command -v npm > /dev/null; then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends nodejs npm
fi
if [ ! -f web/node_modules/.package-lock.json ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
fi
# The schema tests' validators (Kubernetes manifests, OpenAPI responses), pinned by their lockfile.
if [ ! -f tests/schema/node_modules/.package-lock.json ] || [ tests/schema/package-lock.json -nt tests/schema/node_modules/.package-lock.json ]; then
  (cd tests/schema && npm ci --no-audit --no-fund --loglevel=error)
fi
mkdir -p web/vendor web/samples
cp web/node_modules/plotly.js-dist-min/plotly.min.js web/vendor/
cp data/samples/* web/samples/

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)"
