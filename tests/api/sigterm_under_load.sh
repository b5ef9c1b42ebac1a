#!/usr/bin/env bash
# SIGTERM under load: eight clients send analyses back to back; the server gets SIGTERM while
# requests are queued and running. Every request it accepted must be answered 200 with the
# analysis (none cut off: no empty reply or reset), later ones refused at connect, and the process
# must exit 0 within its deadline.
# Usage: tests/api/sigterm_under_load.sh [path/to/orthogait]
source "$(dirname "$0")/common.sh" "$@"

"$bin" serve --port 0 --threads 2 --max-queue 32 > "$work/out" 2> "$work/err" &
pid=$!
pids+=("$pid")
for _ in $(seq 100); do grep -q listening "$work/out" && break; sleep 0.05; done
url=$(sed -n 's|.*listening on \(http://[0-9.]*:[0-9]*\)/.*|\1|p' "$work/out")
[ -n "$url" ] || { echo "FAIL: the server did not start"; exit 1; }
echo '{"subject": {"height_m": 1.65, "mass_kg": 65}}' > "$work/default.json"
# One analysis's time on this build (a sanitizer build is several times slower): the stop may take
# as long as draining what is in flight on two threads, three times over (the machine may be busy
# with other tests), and never less than 10 s.
one=$(curl -s -o /dev/null -w '%{time_total}' -X POST -H 'Content-Type: application/json' \
  --data-binary @"$work/default.json" "$url/api/v1/analyses")

# client N: requests until one is refused at connect (curl exit 7), one line per request:
# "curl-exit http-code analysed(0/1)".
client() {
  local n=$1 i=0 rc code
  while [ $i -lt 200 ]; do
    i=$((i + 1))
    code=$(curl -s -o "$work/body.$n" -w '%{http_code}' -X POST -H 'Content-Type: application/json' \
      --data-binary @"$work/default.json" "$url/api/v1/analyses")
    rc=$?
    echo "$rc $code $(jq -e '.stiffness.recommended_k_nm_per_rad | type == "number"' "$work/body.$n" > /dev/null 2>&1 && echo 1 || echo 0)" >> "$work/client.$n"
    [ "$rc" = 7 ] && break
  done
}
clients=()
for n in $(seq 8); do client "$n" & clients+=($!); done

# SIGTERM once the compute threads are busy and requests wait in the queue.
busy=0
for _ in $(seq 200); do
  m=$(curl -s "$url/metrics")
  queued=$(awk '/^orthogait_compute_queued / { print $2 }' <<< "$m")
  running=$(awk '/^orthogait_compute_running / { print $2 }' <<< "$m")
  if [ "${running:-0}" = 2 ] && [ "${queued:-0}" -ge 2 ]; then busy=1; break; fi
  sleep 0.02
done
check "load reached the server: 2 running and requests queued" [ "$busy" = 1 ]
inflight=$(( ${running:-0} + ${queued:-0} ))
start=$(date +%s.%N)
kill -TERM "$pid"
wait "$pid"
rc=$?
took=$(awk "BEGIN { printf \"%.2f\", $(date +%s.%N) - $start }")
wait "${clients[@]}"
cat "$work"/client.* > "$work/all"
answered=$(awk '$1 == 0' "$work/all" | wc -l)
ok200=$(awk '$1 == 0 && $2 == 200 && $3 == 1' "$work/all" | wc -l)
cut=$(awk '$1 != 0 && $1 != 7' "$work/all" | wc -l)
refused=$(awk '$1 == 7' "$work/all" | wc -l)
echo "requests answered $answered (200 with an analysis: $ok200), cut off $cut, refused after the stop $refused; exit $rc after $took s"
check "exit status 0 after SIGTERM under load" [ "$rc" = 0 ]
limit=$(awk "BEGIN { l = 3 * $inflight * $one / 2; printf \"%.1f\", (l > 10 ? l : 10) }")
check "stopped within $limit s ($took s; one analysis $one s)" awk "BEGIN { exit !($took < $limit) }"
check "every accepted request answered 200 with the analysis ($ok200 of $answered)" [ "$ok200" = "$answered" ]
check "no request cut off ($cut)" [ "$cut" = 0 ]
check "the $inflight requests queued or running at the stop were all answered ($answered)" [ "$answered" -ge "$inflight" ]
check "every client was refused after the stop" [ "$refused" = 8 ]

echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
