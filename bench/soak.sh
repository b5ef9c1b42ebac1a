#!/usr/bin/env bash
# Soak: the default analysis (fit included) under wrk on loopback for DURATION seconds (default
# 600) against one server with 2 compute threads, sampling the server's resident memory every 10 s.
# After a WARMUP (default 60 s, allocator pools and caches filling) the RSS must stay within 10 % of
# its first sample. Prints JSON and exits non-zero when the RSS grew or any request failed.
# Usage: bash bench/soak.sh [DURATION_S] [WARMUP_S]   (not part of the test command: it takes minutes)
set -euo pipefail
cd "$(dirname "$0")/.."
duration="${1:-600}"
warmup="${2:-60}"
command -v wrk > /dev/null || { echo "soak: wrk is missing (apt-get install wrk)" >&2; exit 1; }
bin=build/bin/orthogait
work=$(mktemp -d)
pid=""
trap '[ -n "$pid" ] && kill "$pid" 2> /dev/null; rm -rf "$work"' EXIT
export no_proxy='*'
cat > "$work/post.lua" <<'LUA'
wrk.method = "POST"
wrk.headers["Content-Type"] = "application/json"
wrk.body = '{"subject": {"height_m": 1.65, "mass_kg": 65}}'
LUA
"$bin" serve --port 0 --threads 2 --max-queue 64 > "$work/out" 2> /dev/null &
pid=$!
for _ in $(seq 100); do grep -q listening "$work/out" && break; sleep 0.05; done
url=$(sed -n 's|.*listening on \(http://[0-9.]*:[0-9]*\)/.*|\1|p' "$work/out")
rss_kb() { awk '/^VmRSS/ { print $2 }' "/proc/$pid/status"; }
start_kb=$(rss_kb)
# A 30 s timeout: on a shared machine an answer can take seconds, which is slow, not lost.
wrk -t 2 -c 4 -d "${duration}s" --timeout 30s --latency -s "$work/post.lua" "$url/api/v1/analyses" > "$work/wrk" &
wrk_pid=$!
samples=()
for ((t = 10; t <= duration; t += 10)); do
  sleep 10
  samples+=("$t $(rss_kb)")
done
wait "$wrk_pid"
kill -TERM "$pid"; wait "$pid" || true
pid=""
printf '%s\n' "${samples[@]}" > "$work/rss"
requests=$(awk '/requests in/ { print $1 }' "$work/wrk")
rps=$(awk '/Requests\/sec/ { print $2 }' "$work/wrk")
non2xx=$(awk '/Non-2xx/ { print $NF }' "$work/wrk")
# "Socket errors: connect 0, read 0, write 0, timeout 3" is printed only when there were some.
errors=$(awk -F'[ ,]+' '/Socket errors/ { print $5 + $7 + $9 + $11 }' "$work/wrk")
awk -v w="$warmup" -v start="$start_kb" -v n="$requests" -v rps="$rps" -v bad="${non2xx:-0}" \
    -v errs="${errors:-0}" -v d="$duration" '
  $1 >= w { if (!base) base = $2; if ($2 > max) max = $2; if (!min || $2 < min) min = $2; last = $2 }
  END {
    growth = (last - base) / base * 100; spread = (max - base) / base * 100
    ok = (spread <= 10 && bad == 0 && errs == 0)
    printf "{\"duration_s\": %d, \"requests\": %d, \"requests_per_s\": %s, \"non_2xx\": %d, \"socket_errors\": %d, \"rss_at_start_kb\": %d, \"rss_after_warmup_kb\": %d, \"rss_min_kb\": %d, \"rss_max_kb\": %d, \"rss_last_kb\": %d, \"rss_growth_pct\": %.1f, \"rss_max_over_warmup_pct\": %.1f, \"flat_within_10pct\": %s}\n", d, n, rps, bad, errs, start, base, min, max, last, growth, spread, ok ? "true" : "false"
    exit !ok
  }' "$work/rss"
