# Sourced by the API test scripts: the binary under test, a scratch folder, the processes to kill at
# exit, and the pass/fail counting that ends each script with "N passed, N failed".
# Usage: source tests/api/common.sh "$@"   (the first argument: path/to/orthogait)
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[1]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
bin="${1:-$root/build/bin/orthogait}"
work="$(mktemp -d)"
pids=()
passed=0
failed=0
trap 'for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done; rm -rf "$work"' EXIT
export no_proxy='*'  # loopback only, never a proxy

ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*" >&2; }
check() {  # check "what" condition...
  local what="$1"; shift
  if "$@"; then ok; else bad "$what"; fi
}

get() {  # get [curl args...] URL -> status in $status, body in $work/body
  status=$(curl -s -o "$work/body" -w '%{http_code}' "$@")
}
body_has() { jq -e "$1" "$work/body" > /dev/null 2>&1; }

# watch_job JOB_URL: polls until the job is done (60 s at most: the sanitizer build is several
# times slower), counting in $moved the polls whose progress rose below 1; the last answer stays
# in $work/body.
watch_job() {
  local last=-1 state progress
  moved=0
  for _ in $(seq 1200); do
    get "$1"
    state=$(jq -r .status "$work/body"); progress=$(jq -r .progress "$work/body")
    if awk "BEGIN { exit !($progress > $last && $progress < 1) }"; then moved=$((moved + 1)); fi
    last=$progress
    [ "$state" = done ] && break
    sleep 0.05
  done
}
