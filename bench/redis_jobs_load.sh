#!/usr/bin/env bash
# The jobs API under load on two replicas sharing Redis: a redis-server on a free loopback port, two
# servers with 1 compute thread each (2 in all, one per core), and bench/jobs_load.py's clients
# submitting on one replica and polling on the other for DURATION seconds (default 30). Prints JSON.
# Usage: bash bench/redis_jobs_load.sh [DURATION_S] [CLIENTS]
set -euo pipefail
cd "$(dirname "$0")/.."
duration="${1:-30}"
clients="${2:-4}"
bin=build/bin/orthogait
work=$(mktemp -d)
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done; rm -rf "$work"' EXIT
export no_proxy='*'
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
redis-server --port "$port" --bind 127.0.0.1 --save '' --appendonly no --dir "$work" > /dev/null &
pids+=($!)
for _ in $(seq 100); do redis-cli -p "$port" PING 2> /dev/null | grep -q PONG && break; sleep 0.05; done
urls=()
for r in a b; do
  "$bin" serve --port 0 --threads 1 --max-queue 16 --job-store "redis://127.0.0.1:$port" \
    > "$work/$r.out" 2> /dev/null &
  pids+=($!)
  for _ in $(seq 100); do grep -q listening "$work/$r.out" && break; sleep 0.05; done
  urls+=("$(sed -n 's|.*listening on \(http://[0-9.]*:[0-9]*\)/.*|\1|p' "$work/$r.out")")
done
python3 bench/jobs_load.py "$duration" "$clients" "${urls[@]}"
