#!/usr/bin/env bash
# Every line the server writes is JSON when its output is not a terminal: the start-up lines on
# stdout, the access lines and the shutdown line on stderr, and the errors it exits with. Starts
# the server, makes a few requests (answered, refused, a job), stops it with SIGTERM, and parses
# every line of both streams; then the same for a bad flag, and the words
# that --log-format text asks for instead.
# Usage: tests/api/json_logs.sh [path/to/orthogait]
source "$(dirname "$0")/common.sh" "$@"

# every_line_json FILE...: each line of each file is one JSON object with time, level, event.
every_line_json() {
  local f n
  for f in "$@"; do
    n=0
    while IFS= read -r line || [ -n "$line" ]; do
      n=$((n + 1))
      jq -e 'type == "object" and (.time | type == "string") and (.level | type == "string")
             and (.event | type == "string")' <<< "$line" > /dev/null 2>&1 ||
        { echo "not a JSON log line ($(basename "$f") line $n): $line" >&2; return 1; }
    done < "$f"
  done
}
events() { jq -r .event "$@" | sort -u | tr '\n' ' '; }
jq_true() { jq -e "$@" > /dev/null; }

"$bin" serve --port 0 --threads 1 > "$work/out" 2> "$work/err" &
pid=$!
pids+=("$pid")
for _ in $(seq 100); do grep -q listening "$work/out" && break; sleep 0.05; done
url=$(jq -r 'select(.event == "listening") | .url' "$work/out" 2> /dev/null)
check "the listening line is JSON and gives the url ($(head -c 300 "$work/out"))" \
  bash -c "[[ '$url' =~ ^http://127\.0\.0\.1:[0-9]+/$ ]]"
url="${url%/}"
echo '{"subject": {"height_m": 1.65, "mass_kg": 65}, "options": {"fit": {"method": "none"}}}' > "$work/ok.json"
curl -s -o /dev/null "$url/healthz"
curl -s -o /dev/null "$url/no/such/path"
curl -s -o /dev/null -X POST -H 'Content-Type: application/json' --data-binary @"$work/ok.json" "$url/api/v1/analyses"
curl -s -o /dev/null -X POST -H 'Content-Type: application/json' --data '{not json' "$url/api/v1/analyses"
curl -s -o "$work/job" -X POST -H 'Content-Type: application/json' --data-binary @"$work/ok.json" "$url/api/v1/jobs"
curl -s -o /dev/null "$url/api/v1/jobs/$(jq -r .id "$work/job")"
curl -s -o /dev/null --data-binary $'\xff\xfe' -X $'B\xffD' "$url/healthz"  # invalid UTF-8 in the method
kill -TERM "$pid"; wait "$pid"; rc=$?
check "exits 0 on SIGTERM (rc $rc)" [ "$rc" = 0 ]
check "every line of stdout and stderr is a JSON log line" every_line_json "$work/out" "$work/err"
check "start-up lines: listening, compute_threads ($(events "$work/out"))" \
  jq_true -s 'map(.event) == ["listening", "compute_threads"] and .[1].compute_threads == 1' "$work/out"
check "stderr: one request line per request, then stopped ($(events "$work/err"))" \
  jq_true -s '(map(select(.event == "request")) | length) == 7 and .[-1].event == "stopped"' "$work/err"

# Errors the server exits with are log lines too.
"$bin" serve --port 0 --bogus-flag 1 > "$work/flag.out" 2> "$work/flag.err"; rc=$?
check "a bad flag exits 2 (rc $rc)" [ "$rc" = 2 ]
check "a bad flag: one JSON error line naming it ($(cat "$work/flag.err"))" jq_true -s \
  'length == 1 and .[0].level == "error" and .[0].event == "invalid_flags" and (.[0].message | test("--bogus-flag"))' "$work/flag.err"
# In words only when asked (or on a terminal): the flag.
"$bin" serve --port 0 --log-format text > "$work/text.out" 2> "$work/text.err" &
pid=$!
pids+=("$pid")
for _ in $(seq 100); do grep -q listening "$work/text.out" && break; sleep 0.05; done
check "--log-format text: the listening line in words ($(head -1 "$work/text.out"))" \
  grep -Eq '^OrthoGait listening on http://127\.0\.0\.1:[0-9]+/$' "$work/text.out"
kill -TERM "$pid"; wait "$pid"
"$bin" serve --port 0 --log-format yaml 2> "$work/yaml.err"; rc=$?
check "--log-format yaml is refused (rc $rc)" bash -c "[ $rc = 2 ] && jq -e '.message | test(\"log-format\")' '$work/yaml.err' > /dev/null"

echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
