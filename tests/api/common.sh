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

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

# start_redis: a throwaway redis-server on a free loopback port, no persistence; sets $redis_port.
start_redis() {
  for tool in redis-server redis-cli; do
    command -v "$tool" > /dev/null || { echo "FAIL: $tool is missing (tools/test.sh installs it)"; exit 1; }
  done
  redis_port=$(free_port)
  redis-server --port "$redis_port" --bind 127.0.0.1 --save '' --appendonly no --dir "$work" \
    > "$work/redis.log" 2>&1 &
  redis_pid=$!
  pids+=("$redis_pid")
  for _ in $(seq 100); do redis-cli -p "$redis_port" PING 2> /dev/null | grep -q PONG && break; sleep 0.05; done
}

# start_replica NAME SERVE_FLAGS...: starts `orthogait serve --port 0 FLAGS` and waits for its
# address; sets URL_<NAME> and PID_<NAME>.
start_replica() {
  local name="$1" base=""; shift
  "$bin" serve --port 0 "$@" > "$work/$name.out" 2> "$work/$name.err" &
  local pid=$!
  pids+=("$pid")
  for _ in $(seq 100); do
    base=$(sed -n 's|.*listening on \(http://[0-9.]*:[0-9]*\)/.*|\1|p' "$work/$name.out")
    [ -n "$base" ] && break
    sleep 0.05
  done
  [ -n "$base" ] || bad "$name did not start: $(cat "$work/$name.err")"
  printf -v "URL_$name" '%s' "$base"
  printf -v "PID_$name" '%s' "$pid"
}
