#!/usr/bin/env bash
# Captures what a refactoring must not change: `orthogait validate`, and the responses and errors
# of the command line for every input form of data/samples (as JSON requests and as file flags),
# a few options and every export, plus the service's GET endpoints. Take one snapshot before a
# change and one after, then diff them:
#   tools/behaviour_snapshot.sh /tmp/before [build/bin]
#   ... change, rebuild ...
#   tools/behaviour_snapshot.sh /tmp/after [build/bin] && diff -r /tmp/before /tmp/after
# The fit's wall time (wall_time_ms, and the summary's "N ms") is all that differs between
# identical runs; it is zeroed.
set -euo pipefail
out="${1:?usage: tools/behaviour_snapshot.sh OUTDIR [BINDIR]}"
bindir="${2:-build/bin}"
bin="$bindir/orthogait"
root="${ORTHOGAIT_ROOT:-$(cd "$(dirname "$0")/.." && pwd)}"
samples="$root/data/samples"
mkdir -p "$out"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

untimed() { sed -E -e 's/"wall_time_ms":[-0-9.eE+]+/"wall_time_ms":0/g' -e 's/evaluations, [0-9]+ ms/evaluations, 0 ms/'; }

# run NAME CMD...: stdout, stderr and exit status of one command line.
run() {
  local name="$1"; shift
  set +e
  "$@" > "$work/stdout" 2> "$out/$name.err"
  echo "$?" > "$out/$name.status"
  set -e
  untimed < "$work/stdout" > "$out/$name.out"
}

run validate "$bin" validate

# JSON requests built from the samples, as a client sends them.
python3 - "$samples" "$work" <<'EOF'
import base64, json, sys
samples, work = sys.argv[1], sys.argv[2]
subject = {"height_m": 1.62, "mass_kg": 56.7}
def text(name):
    return open(f"{samples}/{name}").read()
c3d = base64.b64encode(open(f"{samples}/winter_gait.c3d", "rb").read()).decode()
requests = {
    "default": {"subject": {"height_m": 1.65, "mass_kg": 65}},
    "default_knee": {"subject": {"height_m": 1.8, "mass_kg": 80},
                     "options": {"model": "foot7", "stiffness": {"joint": "knee", "side": "right",
                                 "engagement": "flexion", "rest_angle_deg": "optimize"}}},
    "default_fit_local": {"subject": {"height_m": 1.65, "mass_kg": 65},
                          "options": {"fit": {"method": "local", "max_evaluations": 300}}},
    "csv": {"subject": subject, "kinematics": {"format": "csv", "text": text("winter_gait.csv")}},
    "mot": {"subject": subject, "kinematics": {"format": "mot", "text": text("winter_gait.mot")}},
    "sto": {"subject": subject, "kinematics": {"format": "sto", "text": text("winter_gait.mot"),
                                               "convention": "gait2392"}},
    "trc": {"subject": subject, "kinematics": {"format": "trc", "text": text("winter_gait.trc")}},
    "c3d": {"subject": subject, "kinematics": {"format": "c3d", "data_base64": c3d}},
    "c3d_plates": {"subject": subject, "kinematics": {"format": "c3d", "data_base64": c3d},
                   "grf": {"format": "c3d"}},
    "mot_grf": {"subject": subject,
                "kinematics": {"format": "mot", "text": text("winter_gait.mot")},
                "grf": {"format": "mot", "text": text("winter_gait_grf.mot")},
                "options": {"double_support": "foot_contact", "samples": 51}},
    "err_format": {"subject": subject, "kinematics": {"format": "bvh", "text": "x"}},
    "err_text_with_c3d": {"subject": subject, "kinematics": {"format": "c3d", "text": "x"}},
    "err_base64_with_csv": {"subject": subject,
                            "kinematics": {"format": "csv", "data_base64": "AAAA"}},
    "err_convention_csv": {"subject": subject,
                           "kinematics": {"format": "csv", "text": "x", "convention": "gait2392"}},
    "err_grf_format": {"subject": subject,
                       "kinematics": {"format": "mot", "text": text("winter_gait.mot")},
                       "grf": {"format": "csv", "text": "x"}},
    "err_height": {"subject": {"height_m": 3, "mass_kg": 60}},
    "err_mass": {"subject": {"height_m": 1.7, "mass_kg": 5}},
    "err_bad_c3d": {"subject": subject, "kinematics": {"format": "c3d", "data_base64": "AAAA"}},
}
for name, body in requests.items():
    with open(f"{work}/{name}.json", "w") as f:
        json.dump(body, f)
EOF
for req in "$work"/*.json; do
  name="$(basename "$req" .json)"
  run "request_$name" "$bin" analyze "$req"
done

# The file flags of `orthogait analyze`.
s="$samples"
h=(--height-m 1.62 --mass-kg 56.7)
run files_csv "$bin" analyze --kinematics "$s/winter_gait.csv" "${h[@]}"
run files_mot "$bin" analyze --mot "$s/winter_gait.mot" "${h[@]}"
run files_trc "$bin" analyze --kinematics "$s/winter_gait.trc" "${h[@]}"
run files_c3d "$bin" analyze --kinematics "$s/winter_gait.c3d" "${h[@]}"
run files_c3d_plates "$bin" analyze --kinematics "$s/winter_gait.c3d" --grf "$s/winter_gait.c3d" "${h[@]}"
run files_mot_grf "$bin" analyze --kinematics "$s/winter_gait.mot" --grf "$s/winter_gait_grf.mot" "${h[@]}"
cp "$s/winter_gait.mot" "$work/winter_gait.sto"
run files_sto "$bin" analyze --kinematics "$work/winter_gait.sto" --convention gait2392 "${h[@]}"
for fmt in sto external_loads_sto csv; do
  run "files_export_$fmt" "$bin" analyze --kinematics "$s/winter_gait.mot" --grf "$s/winter_gait_grf.mot" "${h[@]}" --format "$fmt"
done
run files_err_grf_c3d "$bin" analyze --kinematics "$s/winter_gait.mot" --grf "$s/winter_gait.c3d" "${h[@]}"
run files_err_height "$bin" analyze --kinematics "$s/winter_gait.mot" --height-m 9 --mass-kg 60
run files_err_missing "$bin" analyze --kinematics "$s/winter_gait.mot" --height-m 1.7
run files_err_unreadable "$bin" analyze --kinematics /nonexistent/orthogait.mot "${h[@]}"
run summary "$bin" summary --height-m 1.7 --mass-kg 70
run summary_err "$bin" summary --height-m 0.1

# The service's GET endpoints (a server on a free loopback port, stopped at exit).
if [ -x "$bindir/orthogait-serve" ] && command -v curl > /dev/null; then
  "$bindir/orthogait-serve" --port 0 --threads 1 > "$work/serve.out" 2> "$work/serve.err" &
  pid=$!
  trap 'kill "$pid" 2> /dev/null || true; rm -rf "$work"' EXIT
  base=""
  for _ in $(seq 100); do
    base=$(sed -n 's|.*listening on \(http://[0-9.]*:[0-9]*\)/.*|\1|p' "$work/serve.out")
    [ -n "$base" ] && break
    sleep 0.05
  done
  if [ -n "$base" ]; then
    curl -s "$base/api/v1/reference" > "$out/get_reference.out"
    curl -s -X POST -H 'Content-Type: application/json' --data-binary "@$work/mot_grf.json" \
      "$base/api/v1/analyses" | untimed > "$out/post_mot_grf.out"
  else
    echo "the service did not start: $(cat "$work/serve.err")" >&2
  fi
fi
echo "snapshot in $out ($(ls "$out" | wc -l) files)"
