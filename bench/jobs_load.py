#!/usr/bin/env python3
"""Jobs under load across replicas: CLIENTS clients, each submitting the default analysis as a job
to one replica and polling it on another until it is done, for DURATION seconds. Prints JSON:
jobs done, jobs/s, submit-to-done latency percentiles, and every error (a non-2xx answer, a job
that did not end done, a result without the recommendation).

Usage: jobs_load.py DURATION_S CLIENTS URL [URL...]   (bench/redis_jobs_load.sh starts the rest)
"""
import http.client
import json
import sys
import threading
import time
from urllib.parse import urlsplit

BODY = json.dumps({"subject": {"height_m": 1.65, "mass_kg": 65}})


def request(conn, method, path, body=None):
    headers = {"Content-Type": "application/json"} if body else {}
    conn.request(method, path, body=body, headers=headers)
    res = conn.getresponse()
    return res.status, res.read()


def client(index, urls, stop_at, latencies, errors, lock):
    conns = [http.client.HTTPConnection(urlsplit(u).hostname, urlsplit(u).port, timeout=60) for u in urls]
    n = 0
    while time.monotonic() < stop_at:
        submit, poll = conns[(index + n) % len(conns)], conns[(index + n + 1) % len(conns)]
        n += 1
        start = time.monotonic()
        status, body = request(submit, "POST", "/api/v1/jobs", BODY)
        if status != 202:
            with lock:
                errors.append(f"submit {status}")
            time.sleep(0.05)
            continue
        job = json.loads(body)["id"]
        while True:
            status, body = request(poll, "GET", f"/api/v1/jobs/{job}")
            state = json.loads(body).get("status") if status == 200 else None
            if state in ("queued", "running"):
                time.sleep(0.01)
                continue
            ok = state == "done" and isinstance(
                json.loads(body)["result"]["stiffness"]["recommended_k_nm_per_rad"], float)
            with lock:
                if ok:
                    latencies.append(time.monotonic() - start)
                else:
                    errors.append(f"poll {status} {state}")
            break


def percentile(values, p):
    values = sorted(values)
    return values[min(len(values) - 1, int(round(p / 100 * (len(values) - 1))))] if values else None


def main():
    duration, clients, urls = float(sys.argv[1]), int(sys.argv[2]), sys.argv[3:]
    latencies, errors, lock = [], [], threading.Lock()
    stop_at = time.monotonic() + duration
    start = time.monotonic()
    threads = [threading.Thread(target=client, args=(i, urls, stop_at, latencies, errors, lock))
               for i in range(clients)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    wall = time.monotonic() - start
    ms = lambda s: None if s is None else round(s * 1000, 1)
    print(json.dumps({
        "benchmark": "jobs (default analysis) submitted on one replica, polled on another",
        "replicas": len(urls), "clients": clients, "duration_s": round(wall, 1),
        "jobs_done": len(latencies), "jobs_per_s": round(len(latencies) / wall, 2),
        "latency_p50_ms": ms(percentile(latencies, 50)), "latency_p90_ms": ms(percentile(latencies, 90)),
        "latency_p99_ms": ms(percentile(latencies, 99)), "errors": len(errors),
        "error_examples": errors[:5]}))
    sys.exit(1 if errors or not latencies else 0)


if __name__ == "__main__":
    main()
