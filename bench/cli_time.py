#!/usr/bin/env python3
"""Wall time of whole command-line calls, JSON on stdout: start-up (`orthogait --version`) and the
default analysis (`orthogait analyze` on the minimal request, fit included), median and min of
repeated runs. Usage: bench/cli_time.py [RUNS] (from the repository root)."""
import json
import statistics
import subprocess
import sys
import time

runs = int(sys.argv[1]) if len(sys.argv) > 1 else 30
binary = "./build/bin/orthogait"
request = json.dumps({"subject": {"height_m": 1.65, "mass_kg": 65}})


def wall_ms(args, stdin=None):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(args, input=stdin, stdout=subprocess.DEVNULL, check=True, text=True)
        times.append(1000 * (time.perf_counter() - start))
    return {"median_ms": statistics.median(times), "min_ms": min(times), "runs": runs}


true = wall_ms(["/bin/true"])  # what creating any process costs here
print(json.dumps({
    "benchmark": "command-line calls, wall time (process start included)",
    "results": {
        "process_floor": true,
        "startup": wall_ms([binary, "--version"]),
        "analyze_default": wall_ms([binary, "analyze", "-"], request),
    },
}, indent=1))
