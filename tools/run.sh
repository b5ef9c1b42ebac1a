#!/usr/bin/env bash
# README's main command: set up, build, and start the service on loopback (flags go to
# `orthogait serve`, e.g. tools/run.sh --port 9000). It prints the address to open.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh service  # the service's packages and binaries only; tools/test.sh builds the rest
web=()
[ -d web ] && web=(--web-root web)
exec ./build/bin/orthogait serve "${web[@]}" "$@"
