#!/usr/bin/env bash
# HTTP throughput of the default analysis (fit included) from a second process on loopback: wrk
# for DURATION seconds (default 30) against the server with 1 and then 2 compute threads. Prints
# JSON: requests/s, latency percentiles, errors and non-2xx answers, and the 2-thread speed-up.
set -euo pipefail
cd "$(dirname "$0")/.."
duration="${1:-30}"
bash tools/setup.sh > /dev/null
if ! command -v wrk > /dev/null; then
  sudo_cmd=""; [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get install -y -qq wrk > /dev/null
fi
work=$(mktemp -d)
trap 'kill "$pid" 2> /dev/null || true; rm -rf "$work"' EXIT
cat > "$work/post.lua" <<'LUA'
wrk.method = "POST"
wrk.headers["Content-Type"] = "application/json"
wrk.body = '{"subject": {"height_m": 1.65, "mass_kg": 65}}'
LUA
results=()
for threads in 1 2; do
  ./build/bin/orthogait serve --port 0 --threads "$threads" --max-queue 64 > "$work/out" 2> /dev/null &
  pid=$!
  for _ in $(seq 100); do grep -q listening "$work/out" && break; sleep 0.05; done
  url=$(sed -n 's|.*listening on \(http://[0-9.]*:[0-9]*\)/.*|\1|p' "$work/out")
  # Two connections per compute thread keep every thread busy without queueing beyond the limit.
  wrk -t 2 -c $((2 * threads)) -d "${duration}s" --latency -s "$work/post.lua" "$url/api/v1/analyses" > "$work/wrk.$threads"
  kill -TERM "$pid"; wait "$pid" || true
  results+=("$(awk -v t="$threads" '
    /Requests\/sec/ { rps = $2 }
    /^ +50%/ { p50 = $2 } /^ +75%/ { p75 = $2 } /^ +90%/ { p90 = $2 } /^ +99%/ { p99 = $2 }
    /requests in/ { n = $1 }
    /Non-2xx/ { non2xx = $NF }
    /Socket errors/ { errors = $0 }
    END {
      printf "{\"compute_threads\": %d, \"requests\": %d, \"requests_per_s\": %s, \"latency_p50\": \"%s\", \"latency_p75\": \"%s\", \"latency_p90\": \"%s\", \"latency_p99\": \"%s\", \"non_2xx\": %d, \"socket_errors\": \"%s\"}", t, n, rps, p50, p75, p90, p99, non2xx + 0, errors
    }' "$work/wrk.$threads")")
done
jq -n --argjson a "${results[0]}" --argjson b "${results[1]}" --arg d "$duration" \
  '{benchmark: "POST /api/v1/analyses, default analysis (fit included), wrk on loopback", duration_s: ($d | tonumber),
    one_thread: $a, two_threads: $b, speed_up: ($b.requests_per_s / $a.requests_per_s)}'
