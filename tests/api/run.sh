#!/usr/bin/env bash
# API tests against the real server (bash + curl + jq): every endpoint, the input formats, the
# job life cycle, every error status with its field, a concurrent burst, a hostile corpus, auth,
# TLS and graceful shutdown. Servers run on free loopback ports and are stopped at exit.
# Usage: tests/api/run.sh [path/to/orthogait]
source "$(dirname "$0")/common.sh" "$@"

# start_server NAME [flags...]: sets BASE and PID (the URL scheme follows the TLS flags).
start_server() {
  local name="$1"; shift
  "$bin" serve --port 0 "$@" > "$work/$name.out" 2> "$work/$name.err" &
  PID=$!
  pids+=("$PID")
  for _ in $(seq 100); do
    BASE=$(sed -n 's|.*listening on \(https\?://[0-9.]*:[0-9]*\)/.*|\1|p' "$work/$name.out")
    [ -n "$BASE" ] && return 0
    sleep 0.05
  done
  bad "$name did not start: $(cat "$work/$name.err")"
  return 1
}

post() {  # post PATH BODY_FILE [curl args...] -> status in $status, body in $work/body
  local path="$1" file="$2"; shift 2
  status=$(curl -s -o "$work/body" -w '%{http_code}' -X POST -H 'Content-Type: application/json' \
    --data-binary "@$file" "$@" "$BASE$path")
}
error_field_is() { [ "$(jq -r '.error.field' "$work/body" 2>/dev/null)" = "$1" ]; }

echo '{"subject": {"height_m": 1.65, "mass_kg": 65}}' > "$work/default.json"

# --- every endpoint -------------------------------------------------------------------------
mkdir -p "$work/web"
echo '<html><body>OrthoGait</body></html>' > "$work/web/index.html"
echo 'secret' > "$work/outside.txt"
start_server main --threads 2 --web-root "$work/web" --max-body-bytes 200000 || exit 1
get "$BASE/healthz"; check "healthz 200" [ "$status" = 200 ]
get "$BASE/readyz"; check "readyz 200" [ "$status" = 200 ]
get "$BASE/"; check "static index" grep -q OrthoGait "$work/body"
for evil in '/../outside.txt' '/%2e%2e/outside.txt' '/..%2foutside.txt' '/web/../../outside.txt'; do
  get --path-as-is "$BASE$evil"
  check "no path outside the web root ($evil)" bash -c "! grep -q secret '$work/body'"
done
get "$BASE/api/v1/reference"
check "reference" body_has '.moments_nm_per_kg.ankle_r | length == 70'
get "$BASE/api/v1/formats"
check "formats: the registry's, a .sto named sto" body_has '[.formats[] | select(.extensions | index("sto")) | .name] == ["sto"] and ([.formats[] | select(.name == "c3d")][0] | .content == "binary" and .grf_from_kinematics)'
get "$BASE/api/v1/openapi.json"
check "openapi document" body_has '.openapi == "3.0.3" and (.paths | has("/api/v1/analyses"))'
cp "$work/body" "$work/openapi.json"

post /api/v1/analyses "$work/default.json"
check "analysis 200" [ "$status" = 200 ]
cp "$work/body" "$work/analysis.json"
# The OpenAPI schema's required response fields are all in a real response.
missing=$(jq -r --slurpfile doc "$work/openapi.json" \
  '. as $r | $doc[0].components.schemas.AnalysisResponse.required[] as $k | select(($r | has($k)) | not) | $k' "$work/analysis.json")
check "response has every required field of the OpenAPI schema ($missing)" [ -z "$missing" ]
missing=$(jq -r --slurpfile doc "$work/openapi.json" \
  '. as $r | $doc[0].components.schemas.AnalysisResponse.properties.stiffness.required[] as $k | select(($r.stiffness | has($k)) | not) | $k' "$work/analysis.json")
check "stiffness has every required field ($missing)" [ -z "$missing" ]
# Every property the request schema lists is accepted; one it does not list is refused.
check "request schema lists options.stiffness.refit" jq -e '.components.schemas.Options.properties.stiffness.properties | has("refit")' "$work/openapi.json"
# HTTP returns exactly what the CLI returns (but the fit's wall time).
"$bin" analyze "$work/default.json" > "$work/cli.json"
check "HTTP == CLI" bash -c "diff <(jq -S 'del(.fit.wall_time_ms)' '$work/cli.json') <(jq -S 'del(.fit.wall_time_ms)' '$work/analysis.json') > /dev/null"
# The command line: --help and --version succeed; a bad flag value is a JSON error, not a crash.
check "orthogait --help exits 0" bash -c "'$bin' --help | grep -q 'orthogait summary'"
check "orthogait --version" bash -c "'$bin' --version | grep -Eq '^orthogait [0-9]+\.[0-9]+\.[0-9]+$'"
check "orthogait serve --help exits 0" bash -c "'$bin' serve --help | grep -q -- '--cors-origin'"
"$bin" summary --height-m abc > /dev/null 2> "$work/cli.err"; rc=$?
check "summary --height-m abc: exit 2 and a JSON error (rc $rc)" bash -c "[ $rc = 2 ] && jq -e '.error.field == \"subject.height_m\"' '$work/cli.err' > /dev/null"

# --- HTTP conventions (issue 15) ------------------------------------------------------------
# 405 with Allow on every known path, for every method the OpenAPI document does not list there
# (these were 404, or 400 after 5 s).
jq -r '.paths | to_entries[] | [.key, ([.value | keys[] | select(. != "parameters" and . != "options")] | join(","))] | @tsv' \
  "$work/openapi.json" > "$work/paths.tsv"
check "the OpenAPI document lists the known paths" [ "$(wc -l < "$work/paths.tsv")" -ge 8 ]
while IFS=$'\t' read -r path methods; do
  url="$BASE${path//\{id\}/some-job}"
  for m in GET POST PUT PATCH DELETE; do
    [[ ",$methods," == *",${m,,},"* ]] && continue
    status=$(curl -s -o "$work/body" -D "$work/headers" -w '%{http_code}' -X "$m" "$url")
    allow=$(sed -n 's/^Allow: \(.*\)\r$/\1/Ip' "$work/headers")
    check "$m $path: 405 (got $status)" [ "$status" = 405 ]
    check "$m $path: JSON error method_not_allowed" body_has '.error.code == "method_not_allowed"'
    for listed in ${methods//,/ }; do
      check "$m $path: Allow ($allow) lists ${listed^^}" bash -c "[[ ', $allow,' == *', ${listed^^},'* ]]"
    done
  done
  status=$(curl -s -o /dev/null -D "$work/headers" -w '%{http_code}' -X OPTIONS "$url")
  check "OPTIONS $path: 200 with Allow (got $status)" bash -c "[ $status = 200 ] && grep -qi '^Allow: .*OPTIONS' '$work/headers'"
done < "$work/paths.tsv"
# Fast answers to wrong methods without a body (cpp-httplib waited 5 s for a body that never came).
for m in POST PUT PATCH; do
  t=$(curl -s -o /dev/null -w '%{time_total}' -X "$m" "$BASE/healthz")
  check "$m /healthz answered in under 1 s (${t} s)" awk "BEGIN { exit !($t < 1) }"
done
t=$(curl -s -o "$work/body" -w '%{time_total}' -X POST "$BASE/api/v1/analyses")
check "POST /api/v1/analyses without a body answered in under 1 s (${t} s)" awk "BEGIN { exit !($t < 1) }"
# Static files: a content ETag and Cache-Control, 304 on a matching If-None-Match.
curl -s -o "$work/body" -D "$work/headers" "$BASE/index.html"
etag=$(sed -n 's/^ETag: \(.*\)\r$/\1/Ip' "$work/headers")
check "static file has an ETag ($etag)" [ -n "$etag" ]
check "static file has Cache-Control" grep -qi '^Cache-Control: no-cache' "$work/headers"
rm -f "$work/body"  # curl leaves the file alone when no body comes
status=$(curl -s -o "$work/body" -D "$work/headers" -w '%{http_code}' -H "If-None-Match: $etag" "$BASE/index.html")
check "If-None-Match with the ETag: 304 (got $status)" [ "$status" = 304 ]
check "304 has no body" bash -c "[ ! -s '$work/body' ] && grep -qi '^ETag: $etag' '$work/headers'"
status=$(curl -s -o "$work/body" -w '%{http_code}' -H 'If-None-Match: "stale"' "$BASE/index.html")
check "If-None-Match with another tag: 200 (got $status)" bash -c "[ $status = 200 ] && grep -q OrthoGait '$work/body'"
# A big script to a browser (Accept-Encoding: br) comes fast: cpp-httplib's brotli at quality 11
# took 23-36 s for the page's plotly.min.js.
if [ -f "$root/web/vendor/plotly.min.js" ]; then
  cp "$root/web/vendor/plotly.min.js" "$work/web/big.js"
  t=$(curl -s -o /dev/null -H 'Accept-Encoding: gzip, deflate, br' -w '%{time_total}' "$BASE/big.js")
  check "a 4.8 MB script to a browser in under 3 s (${t} s)" awk "BEGIN { exit !($t < 3) }"
  rm -f "$work/body"
  status=$(curl -s -o "$work/body" -w '%{http_code}' -H 'Accept-Encoding: gzip, br' "$BASE/big.js" --compressed)
  check "the compressed script arrives whole" cmp -s "$work/body" "$root/web/vendor/plotly.min.js"
fi
# X-Request-Id: a valid one is echoed, an invalid one replaced by a generated one.
curl -s -o /dev/null -D "$work/headers" -H 'X-Request-Id: client-id.42_x' "$BASE/healthz"
check "a valid X-Request-Id is echoed" grep -qi '^X-Request-Id: client-id\.42_x' "$work/headers"
curl -s -o /dev/null -D "$work/headers" -H 'X-Request-Id: bad id;<script>' "$BASE/healthz"
rid=$(sed -n 's/^X-Request-Id: \(.*\)\r$/\1/Ip' "$work/headers")
check "an invalid X-Request-Id is replaced by a generated one ($rid)" bash -c "[[ '$rid' =~ ^[0-9a-f]{16}$ ]]"
curl -s -o /dev/null -D "$work/headers" -H "X-Request-Id: $(printf 'a%.0s' $(seq 65))" "$BASE/healthz"
check "a 65-character X-Request-Id is replaced" bash -c "grep -Eqi '^X-Request-Id: [0-9a-f]{16}'$'\r''$' '$work/headers'"
curl -s -o /dev/null -D "$work/headers" "$BASE/healthz"
rid2=$(sed -n 's/^X-Request-Id: \(.*\)\r$/\1/Ip' "$work/headers")
check "generated request ids differ ($rid, $rid2)" bash -c "[[ '$rid2' =~ ^[0-9a-f]{16}$ ]] && [ '$rid' != '$rid2' ]"
# Without --cors-origin, no CORS header at all, not even on a preflight.
curl -s -o /dev/null -D "$work/headers" -H 'Origin: https://clinic.example' "$BASE/healthz"
check "no CORS headers when not configured" bash -c "! grep -qi '^Access-Control-' '$work/headers'"
curl -s -o /dev/null -D "$work/headers" -X OPTIONS -H 'Origin: https://clinic.example' \
  -H 'Access-Control-Request-Method: POST' "$BASE/api/v1/analyses"
check "no CORS headers on a preflight when not configured" bash -c "! grep -qi '^Access-Control-' '$work/headers'"
# A request whose body and headers carry patient data, to look for in the log below.
printf '{"subject": {"height_m": 1.71, "mass_kg": 64.5, "name_zq": "Jane Patient-Zq"}}' > "$work/marked.json"
post /api/v1/analyses "$work/marked.json" -H 'X-Request-Id: marked-request'
check "the marked request is refused (unknown field) (got $status)" [ "$status" = 400 ]

# --- input formats ----------------------------------------------------------------------------
jq '{subject: {height_m: 1.65, mass_kg: 65}, kinematics: {format: "segment_angles", time_s: .time_s,
     angles_deg: .segment_angles_deg, events: (.events | del(.stride_time_s))}, options: {fit: {method: "none"}}}' \
  <(curl -s "$BASE/api/v1/reference") > "$work/segments.json"
post /api/v1/analyses "$work/segments.json"
check "segment_angles arrays" [ "$status" = 200 ]
jq '.kinematics |= (.format = "joint_angles" | .angles_deg = (.angles_deg as $a | {trunk: $a.trunk,
     hip_r: [range(0; $a.trunk | length) as $i | $a.thigh_r[$i] - $a.trunk[$i]],
     knee_r: [range(0; $a.trunk | length) as $i | $a.thigh_r[$i] - $a.shank_r[$i]],
     ankle_r: [range(0; $a.trunk | length) as $i | $a.foot_r[$i] - $a.shank_r[$i]],
     hip_l: [range(0; $a.trunk | length) as $i | $a.thigh_l[$i] - $a.trunk[$i]],
     knee_l: [range(0; $a.trunk | length) as $i | $a.thigh_l[$i] - $a.shank_l[$i]],
     ankle_l: [range(0; $a.trunk | length) as $i | $a.foot_l[$i] - $a.shank_l[$i]]}))' \
  "$work/segments.json" > "$work/joints.json"
post /api/v1/analyses "$work/joints.json"
check "joint_angles arrays" [ "$status" = 200 ]
for sample in "$root"/data/samples/*.csv "$root"/data/samples/*.mot "$root"/data/samples/*.trc; do
  [ -f "$sample" ] || continue
  case "$sample" in *_grf.mot) continue ;; esac  # force plates, below
  fmt="${sample##*.}"
  jq -n --rawfile text "$sample" --arg fmt "$fmt" \
    '{subject: {height_m: 1.65, mass_kg: 65}, kinematics: {format: $fmt, text: $text}, options: {fit: {method: "none"}}}' \
    > "$work/file.json"
  post /api/v1/analyses "$work/file.json"
  check "$fmt file ($(basename "$sample")): $(head -c 200 "$work/body")" [ "$status" = 200 ]
  check "$fmt file: events detected" body_has '.events.source == "detected"'
done

jq -n --rawfile kin "$root/data/samples/winter_gait.mot" --rawfile grf "$root/data/samples/winter_gait_grf.mot" \
  '{subject: {height_m: 1.62, mass_kg: 56.7}, kinematics: {format: "mot", text: $kin},
    grf: {format: "mot", text: $grf}, options: {fit: {method: "none"}}}' > "$work/plates.json"
post /api/v1/analyses "$work/plates.json"
check "force-plate .mot with kinematics .mot: $(head -c 200 "$work/body")" [ "$status" = 200 ]
check "force-plate contact given to the right foot" body_has '.grf.plates[0].foot == "right" and .grf.plates[0].decided_by == "nearest_foot"'
check "kinematics convention reported" body_has '.kinematics.convention_used == "gait2392" and .kinematics.convention_decided_by == "knee_sign"'

# A C3D trial: the .trc's markers and the GRF .mot's plates in one binary file, base64.
base64 -w0 "$root/data/samples/winter_gait.c3d" > "$work/c3d.b64"
jq -n --rawfile data "$work/c3d.b64" \
  '{subject: {height_m: 1.62, mass_kg: 56.7}, kinematics: {format: "c3d", data_base64: $data},
    grf: {format: "c3d"}, options: {fit: {method: "none"}}}' > "$work/c3d.json"
post /api/v1/analyses "$work/c3d.json"
check "C3D markers and force plates: $(head -c 200 "$work/body")" [ "$status" = 200 ]
check "C3D: lab axes found, a plate given to the right foot" \
  body_has '.kinematics.lab_axes == "forward +Y, up +Z" and .grf.plates[0].foot == "right" and (.grf.plates[0].plate | startswith("plate_"))'
post /api/v1/analyses/inverse_dynamics.sto "$work/c3d.json"
"$bin" analyze --kinematics "$root/data/samples/winter_gait.c3d" --grf "$root/data/samples/winter_gait.c3d" \
  --height-m 1.62 --mass-kg 56.7 --fit none --format sto > "$work/cli_c3d.sto"
check "orthogait analyze --kinematics X.c3d --grf X.c3d = the service's inverse_dynamics.sto" cmp -s "$work/cli_c3d.sto" "$work/body"
"$bin" analyze --kinematics "$root/tests/data/c3d/btk_pig_motion3_ff.c3d" --fit none > "$work/cli_pig.json"
check "orthogait analyze X.c3d without --height-m/--mass-kg: the file's subject (PROCESSING), said" \
  jq -e '.model.subject.mass_kg == 74 and ([.warnings[] | select(.code == "subject_from_file")] | length == 2)' "$work/cli_pig.json"
"$bin" analyze --kinematics "$root/data/samples/winter_gait.c3d" --fit none > /dev/null 2> "$work/cli.err"; rc=$?
check "a C3D without a subject and no --mass-kg: exit 2 naming the field (rc $rc)" \
  bash -c "[ $rc = 2 ] && jq -e '.error.field | startswith(\"subject.\")' '$work/cli.err' > /dev/null"
head -c 2000 "$work/c3d.b64" > "$work/c3d_short.b64"
jq -n --rawfile data "$work/c3d_short.b64" \
  '{subject: {height_m: 1.62, mass_kg: 56.7}, kinematics: {format: "c3d", data_base64: $data}}' > "$work/c3d_short.json"
post /api/v1/analyses "$work/c3d_short.json"
check "a truncated C3D is a 422 naming kinematics.data_base64" \
  bash -c "[ $status = 422 ] && jq -e '.error.field == \"kinematics.data_base64\" and (.error.message | test(\"truncated\"))' '$work/body' > /dev/null"

# --- files labs compare: OpenSim .sto and the CSV, from the same request ----------------------
post /api/v1/analyses/inverse_dynamics.sto "$work/plates.json" -D "$work/headers"
check "inverse_dynamics.sto 200" [ "$status" = 200 ]
check "inverse_dynamics.sto header and OpenSim column names" \
  bash -c "head -1 '$work/body' | grep -q '^Inverse Dynamics Generalized Forces' && grep -q 'hip_flexion_r_moment.knee_angle_r_moment.ankle_angle_r_moment' '$work/body'"
check "inverse_dynamics.sto is text" grep -qi '^Content-Type: text/plain' "$work/headers"
post /api/v1/analyses/external_loads.sto "$work/plates.json"
check "external_loads.sto in the external-loads layout" grep -q 'r_ground_force_vx.r_ground_force_vy' "$work/body"
post /api/v1/analyses "$work/plates.json" -H 'Accept: text/csv' -D "$work/headers"
check "Accept: text/csv gives the CSV" grep -qi '^Content-Type: text/csv' "$work/headers"
check "CSV carries subject, options and K" \
  bash -c "grep -q '^# subject: height_m 1.62' '$work/body' && grep -q '^# options: model foot7' '$work/body' && grep -q '^# k_nm_per_rad' '$work/body'"
"$bin" analyze --mot "$root/data/samples/winter_gait.mot" --grf "$root/data/samples/winter_gait_grf.mot" \
  --height-m 1.62 --mass-kg 56.7 --fit none --format sto > "$work/cli.sto"
post /api/v1/analyses/inverse_dynamics.sto "$work/plates.json"
check "orthogait analyze --mot --grf --format sto = the service's inverse_dynamics.sto" cmp -s "$work/cli.sto" "$work/body"
"$bin" analyze --mot "$root/data/samples/winter_gait.mot" --height-m 9 --mass-kg 56.7 > /dev/null 2> "$work/cli.err"; rc=$?
check "CLI flags refused like the request's fields (exit 2, subject.height_m; rc $rc)" \
  bash -c "[ $rc = 2 ] && jq -e '.error.field == \"subject.height_m\"' '$work/cli.err' > /dev/null"
post /api/v1/analyses/result.csv "$work/plates.json"
check "result.csv: 101 rows after its header" [ "$(grep -cv '^#' "$work/body")" = 102 ]
echo '{"subject": {"height_m": 9}}' > "$work/bad_export.json"
post /api/v1/analyses/inverse_dynamics.sto "$work/bad_export.json"
check "a bad request to an export is a JSON 400" bash -c "[ $status = 400 ] && jq -e .error.field '$work/body' > /dev/null"

# --- jobs ----------------------------------------------------------------------------------
echo '{"subject": {"height_m": 1.65, "mass_kg": 65}, "options": {"fit": {"method": "ga", "ga_algorithm": "esch", "max_evaluations": 400000}}}' > "$work/ga.json"
post /api/v1/jobs "$work/ga.json" -D "$work/headers"
check "job 202" [ "$status" = 202 ]
check "job Location" grep -qi '^Location: /api/v1/jobs/' "$work/headers"
job=$(jq -r .id "$work/body")
watch_job "$BASE/api/v1/jobs/$job"
check "job progress moved (seen $moved rising values)" [ "$moved" -ge 2 ]
check "job done with a result" body_has '.status == "done" and .progress == 1 and (.result.fit.method == "ga")'
check "job reports cost_so_far, and best_cost as its alias" body_has '(.cost_so_far | type == "number") and .cost_so_far > 0 and .best_cost == .cost_so_far'
# A done job's result as the files the POST siblings give.
get -D "$work/headers" "$BASE/api/v1/jobs/$job/inverse_dynamics.sto"
check "job inverse_dynamics.sto 200, text" \
  bash -c "[ $status = 200 ] && grep -qi '^Content-Type: text/plain' '$work/headers' && head -1 '$work/body' | grep -q '^Inverse Dynamics Generalized Forces'"
get "$BASE/api/v1/jobs/$job/external_loads.sto"
check "job external_loads.sto" bash -c "[ $status = 200 ] && grep -q 'r_ground_force_vx.r_ground_force_vy' '$work/body'"
get "$BASE/api/v1/jobs/$job/result.csv"; cp "$work/body" "$work/job.csv"
check "job result.csv: 101 rows after its header" bash -c "[ $status = 200 ] && [ \$(grep -cv '^#' '$work/job.csv') = 102 ]"
get -H 'Accept: text/csv' -D "$work/headers" "$BASE/api/v1/jobs/$job"
check "GET job with Accept: text/csv = its result.csv" \
  bash -c "[ $status = 200 ] && grep -qi '^Content-Type: text/csv' '$work/headers' && cmp -s '$work/body' '$work/job.csv'"
get "$BASE/api/v1/jobs/no-such-job/result.csv"; check "unknown job's file 404" [ "$status" = 404 ]
post /api/v1/jobs "$work/ga.json"
job=$(jq -r .id "$work/body")
sleep 0.2
status=$(curl -s -o "$work/body" -w '%{http_code}' -X DELETE "$BASE/api/v1/jobs/$job")
check "job cancel 202" [ "$status" = 202 ]
for _ in $(seq 100); do
  get "$BASE/api/v1/jobs/$job"
  [ "$(jq -r .status "$work/body")" = cancelled ] && break
  sleep 0.05
done
check "job cancelled" body_has '.status == "cancelled"'
get "$BASE/api/v1/jobs/$job/inverse_dynamics.sto"
check "a cancelled job's file is a 409 naming its state" \
  bash -c "[ $status = 409 ] && jq -e '.error.code == \"job_not_done\" and (.error.message | test(\"cancelled\"))' '$work/body' > /dev/null"
get "$BASE/api/v1/jobs/no-such-job"; check "unknown job 404" [ "$status" = 404 ]

# --- errors, each with its status and field ----------------------------------------------------
expect_error() {  # expect_error STATUS FIELD BODY
  printf '%s' "$3" > "$work/err.json"
  post /api/v1/analyses "$work/err.json"
  check "status $1 for $3 (got $status: $(head -c 160 "$work/body"))" [ "$status" = "$1" ]
  check "field '$2' for $3 (got $(jq -r .error.field "$work/body" 2>/dev/null))" error_field_is "$2"
}
expect_error 400 subject.mass_kg '{"subject": {"height_m": 1.65, "mass_kg": -65}}'
expect_error 400 subject.height_m '{"subject": {"height_m": 3.0, "mass_kg": 65}}'
expect_error 400 subject.mass_kg '{"subject": {"height_m": 1.65, "mass_kg": 301}}'
expect_error 400 "" '{"subject": {"height_m": NaN, "mass_kg": 65}}'
# A force plate whose CoP lies 0.8 m from the ankle (lab coordinates) is refused, naming the field.
plate='"percent_gait_cycle": [0, 10, 20, 30, 40, 50, 60], "fx_n": [-50, -80, -20, 10, 60, 90, 0], "fy_n": [500, 700, 600, 580, 700, 500, 0], "cop_rel_ankle_y_m": [-0.08, -0.08, -0.08, -0.08, -0.08, -0.08, -0.08]'
expect_error 422 grf.right.cop_rel_ankle_x_m '{"subject": {"height_m": 1.65, "mass_kg": 65}, "grf": {"right": {'"$plate"', "cop_rel_ankle_x_m": [0.8, 0.8, 0.8, 0.8, 0.8, 0.8, 0.8]}}}'
expect_error 400 options.stiffness.k_max_nm_per_radd '{"subject": {"height_m": 1.65, "mass_kg": 65}, "options": {"stiffness": {"k_max_nm_per_radd": 30}}}'
jq '.kinematics.time_s[10] = 0' "$work/segments.json" > "$work/e.json"; expect_error 400 'kinematics.time_s[10]' "$(cat "$work/e.json")"
jq '.kinematics.events.heel_strike_l_s = 0.05' "$work/segments.json" > "$work/e.json"; expect_error 400 kinematics.events "$(cat "$work/e.json")"
jq '.kinematics.angles_deg.trunk[3] = 500' "$work/segments.json" > "$work/e.json"; expect_error 400 'kinematics.angles_deg.trunk[3]' "$(cat "$work/e.json")"
jq '.kinematics.time_s |= .[0:10] | .kinematics.angles_deg |= map_values(.[0:10]) | .kinematics.events = {heel_strike_r_s: 0, toe_off_l_s: 0.01, heel_strike_l_s: 0.02, toe_off_r_s: 0.03}' \
  "$work/segments.json" > "$work/e.json"; expect_error 400 kinematics.time_s "$(cat "$work/e.json")"
printf 'subject=1' > "$work/form"
status=$(curl -s -o "$work/body" -w '%{http_code}' -X POST -H 'Content-Type: text/plain' --data-binary @"$work/form" "$BASE/api/v1/analyses")
check "415 for text/plain" [ "$status" = 415 ]
head -c 300000 /dev/zero | tr '\0' ' ' > "$work/big.json"
post /api/v1/analyses "$work/big.json"
check "413 over the body limit (got $status)" [ "$status" = 413 ]
check "413 body is a JSON error" body_has '.error.code == "payload_too_large"'
check "413 message states the limit in bytes ($(jq -r .error.message "$work/body"))" body_has '.error.message | test("200000 bytes")'
# 422: valid JSON whose gait cannot be analysed (a file with no complete stride).
if [ -f "$root/data/samples/winter_gait.csv" ]; then
  head -n 20 "$root/data/samples/winter_gait.csv" > "$work/short.csv"
  jq -n --rawfile text "$work/short.csv" '{subject: {height_m: 1.65, mass_kg: 65}, kinematics: {format: "csv", text: $text}}' > "$work/e.json"
  post /api/v1/analyses "$work/e.json"
  check "422 for a file without a complete stride (got $status)" [ "$status" = 422 ]
fi

# --- hostile corpus: all 4xx with a JSON error, memory bounded -------------------------------
rss() { awk '/VmRSS/ { print $2 }' "/proc/$PID/status"; }
rss_before=$(rss)
corpus_ok=0
for f in "$here"/hostile/*.json; do
  post /api/v1/analyses "$f"
  if [ "$status" -ge 400 ] && [ "$status" -lt 500 ] && jq -e '.error.code' "$work/body" > /dev/null 2>&1; then
    corpus_ok=$((corpus_ok + 1))
  else
    bad "hostile $(basename "$f"): status $status $(head -c 120 "$work/body")"
  fi
done
corpus_size=$(ls "$here"/hostile/*.json | wc -l)
check "hostile corpus: $corpus_ok of $corpus_size answered 4xx + JSON error" [ "$corpus_ok" = "$corpus_size" ]
# Header/parameter disagreements real writers make: read as the field's readers read them (the
# parameters win); warns-CODE.json must carry warning CODE.
for f in "$here"/readable_c3d/*.json; do
  name=$(basename "$f" .json)
  code=${name#warns-}
  [ "$code" = "$name" ] && code=""
  post /api/v1/analyses "$f"
  check "readable C3D variant $name: 200 (got $status)${code:+ with warning $code}" \
    bash -c '[ "$1" = 200 ] && { [ -z "$2" ] || jq -e --arg c "$2" "any(.warnings[]; .code == \$c)" "$3" > /dev/null; }' _ "$status" "$code" "$work/body"
done
rss_after=$(rss)
check "memory bounded after the corpus (${rss_before} -> ${rss_after} kB)" [ "$rss_after" -lt $((rss_before + 51200)) ]
get "$BASE/metrics"
check "metrics by route and status" grep -q 'orthogait_http_requests_total{route="/api/v1/analyses",status="400"}' "$work/body"
check "metrics latency histogram" grep -q 'orthogait_http_request_duration_seconds_bucket' "$work/body"
check "metrics analyses by method" grep -q 'orthogait_analyses_total{method="local"}' "$work/body"
# The timing fields are numbers that may read 1.65 (a duration, a time of day): not patient data.
check "logs hold no patient data" bash -c "! jq -c 'del(.time, .duration_ms)' '$work/main.err' | grep -Eq '1\\.65|mass|height|angles'"
# One JSON log line per request on stderr, with the fields, and no body content.
cp "$work/main.err" "$work/log.jsonl"
log_has() { jq -e -s "$@" "$work/log.jsonl" > /dev/null; }
check "every log line is one JSON object" log_has 'length > 100 and all(type == "object")'
check "every request's log line has the fields" log_has 'map(select(.event == "request")) | length > 100 and all(has("time") and (.request_id | type == "string") and (.method | type == "string")
  and (.route | type == "string") and (.status | type == "number") and (.duration_ms | type == "number")
  and (.request_bytes | type == "number") and (.response_bytes | type == "number"))'
check "the client's request id is in its log line" log_has 'any(.request_id == "client-id.42_x" and .route == "/healthz" and .status == 200)'
check "the marked request's line: route, status, sizes" log_has --argjson n "$(wc -c < "$work/marked.json")" \
  'any(.request_id == "marked-request" and .route == "/api/v1/analyses" and .status == 400 and .request_bytes == $n and .response_bytes > 0)'
check "the log holds no body content" bash -c "! grep -Eq 'Jane|Patient|name_zq' '$work/main.err'"
check "a 405 is logged by its route" log_has 'any(.method == "POST" and .route == "/healthz" and .status == 405)'

# --- graceful shutdown with a job running -------------------------------------------------------
post /api/v1/jobs "$work/ga.json"
kill -TERM "$PID"
for _ in $(seq 100); do kill -0 "$PID" 2>/dev/null || break; sleep 0.05; done
check "SIGTERM stops the server within 5 s" bash -c "! kill -0 $PID 2>/dev/null"
wait "$PID"; check "exit status 0 after SIGTERM" [ $? = 0 ]

# --- a concurrent burst against a small queue -------------------------------------------------
start_server burst --threads 1 --max-queue 2 || exit 1
echo '{"subject": {"height_m": 1.65, "mass_kg": 65}, "options": {"fit": {"method": "ga", "ga_algorithm": "esch", "max_evaluations": 20000}}}' > "$work/small_ga.json"
burst_pids=()
for i in $(seq 24); do
  curl -s -o "$work/burst.$i" -D "$work/burst.$i.h" -w '%{http_code}\n' -X POST -H 'Content-Type: application/json' \
    --data-binary @"$work/small_ga.json" "$BASE/api/v1/analyses" > "$work/burst.$i.code" &
  burst_pids+=($!)
done
wait "${burst_pids[@]}"
codes=$(cat "$work"/burst.*.code | sort | uniq -c | tr '\n' ' ')
n200=$(cat "$work"/burst.*.code | grep -c '^200$')
n503=$(cat "$work"/burst.*.code | grep -c '^503$')
check "burst: every answer 200 or 503 ($codes)" [ $((n200 + n503)) = 24 ]
check "burst: some refused with 503 ($n503) and some served ($n200)" [ "$n503" -ge 1 ] && [ "$n200" -ge 1 ]
retry=0
for h in "$work"/burst.*.h; do grep -q '^HTTP/1.1 503' "$h" && grep -qi '^Retry-After:' "$h" && retry=$((retry + 1)); done
check "every 503 carries Retry-After ($retry of $n503)" [ "$retry" = "$n503" ]
get "$BASE/healthz"; check "server still answers after the burst" [ "$status" = 200 ]
kill -TERM "$PID"; wait "$PID"

# --- bearer token -------------------------------------------------------------------------------
echo 's3cret-token' > "$work/token"
start_server auth --api-token-file "$work/token" || exit 1
post /api/v1/analyses "$work/default.json"; check "401 without the token" [ "$status" = 401 ]
post /api/v1/analyses "$work/default.json" -H 'Authorization: Bearer wrong'; check "401 with a wrong token" [ "$status" = 401 ]
post /api/v1/analyses "$work/default.json" -H 'Authorization: Bearer s3cret-token'; check "200 with the token" [ "$status" = 200 ]
get "$BASE/healthz"; check "healthz needs no token" [ "$status" = 200 ]
kill -TERM "$PID"; wait "$PID"

# --- CORS allow-list (--cors-origin, repeatable) -------------------------------------------------
start_server cors --cors-origin https://clinic.example --cors-origin http://localhost:3000 \
  --api-token-file "$work/token" || exit 1
for origin in https://clinic.example http://localhost:3000; do
  curl -s -o /dev/null -D "$work/headers" -H "Origin: $origin" "$BASE/healthz"
  check "CORS: $origin allowed" grep -qi "^Access-Control-Allow-Origin: $origin"$'\r'"\$" "$work/headers"
  check "CORS: Vary: Origin" grep -qi '^Vary: Origin' "$work/headers"
done
check "CORS: X-Request-Id exposed to the page" grep -qi '^Access-Control-Expose-Headers: .*X-Request-Id' "$work/headers"
curl -s -o /dev/null -D "$work/headers" -H 'Origin: https://evil.example' "$BASE/healthz"
check "CORS: another origin gets no Allow-Origin" bash -c "! grep -qi '^Access-Control-Allow-Origin' '$work/headers'"
# The preflight needs no token (browsers send none on it) and names the path's methods.
status=$(curl -s -o /dev/null -D "$work/headers" -w '%{http_code}' -X OPTIONS -H 'Origin: https://clinic.example' \
  -H 'Access-Control-Request-Method: POST' -H 'Access-Control-Request-Headers: content-type, authorization' \
  "$BASE/api/v1/analyses")
check "CORS preflight: 200 without a token (got $status)" [ "$status" = 200 ]
check "CORS preflight: Allow-Origin" grep -qi '^Access-Control-Allow-Origin: https://clinic.example' "$work/headers"
check "CORS preflight: Allow-Methods has POST" grep -qi '^Access-Control-Allow-Methods: .*POST' "$work/headers"
check "CORS preflight: Allow-Headers has Content-Type and Authorization" \
  bash -c "grep -i '^Access-Control-Allow-Headers:' '$work/headers' | grep -i content-type | grep -qi authorization"
post /api/v1/analyses "$work/default.json" -H 'Origin: https://clinic.example'
check "CORS: a 401 still carries Allow-Origin, so the page can read the error (got $status)" \
  bash -c "[ $status = 401 ] && curl -s -D - -o /dev/null -X POST -H 'Origin: https://clinic.example' '$BASE/api/v1/jobs' | grep -qi '^Access-Control-Allow-Origin'"
kill -TERM "$PID"; wait "$PID"
check "--cors-origin refuses a value that is no origin" bash -c "! '$bin' serve --port 0 --cors-origin '*' > /dev/null 2>&1"

# --- TLS ----------------------------------------------------------------------------------------
if command -v openssl > /dev/null; then
  openssl req -x509 -newkey rsa:2048 -nodes -keyout "$work/key.pem" -out "$work/cert.pem" -days 1 \
    -subj '/CN=127.0.0.1' > /dev/null 2>&1
  start_server tls --tls-cert "$work/cert.pem" --tls-key "$work/key.pem" || exit 1
  check "TLS URL" bash -c "[[ '$BASE' == https://* ]]"
  get -k "$BASE/healthz"; check "healthz over TLS" [ "$status" = 200 ]
  kill -TERM "$PID"; wait "$PID"
else
  bad "openssl is missing (tools/setup.sh installs it)"
fi

echo "$passed passed, $failed failed"
[ "$failed" = 0 ]
