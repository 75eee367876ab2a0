#!/usr/bin/env python3
"""A bounded load run of `sandbox serve` on loopback (standard library only).

usage: load_test.py --sandbox BIN --source DIR [--streams 32] [--requests 1000] [--rounds 6]
                    [--sessions-per-round 20]

1. `--streams` SSE clients, each on its own session that runs to convergence, read their streams
   while `--requests` ordinary API requests are sent from 8 threads: every request must answer
   (none starved: the slowest answer is reported and must stay under 10 s), every stream must
   see its session's `checks` event, the server must not crash.
2. Memory: `--rounds` rounds of creating and deleting `--sessions-per-round` sessions (each
   iterated once); the server's resident memory (VmRSS) is printed after every round. After the
   first round (allocator warm-up) it must not keep growing: the last round may exceed the
   second by at most 10 MiB.
Exit 0 when all holds.
"""
import argparse
import http.client
import json
import os
import re
import socket
import subprocess
import sys
import threading
import time

LESSON = "02-backward-pass"


def rss_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


class Client:
    def __init__(self, port):
        self.port = port

    def request(self, method, path, body=None):
        c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=60)
        c.request(method, path, body=json.dumps(body) if body is not None else "",
                  headers={"Content-Type": "application/json"})
        r = c.getresponse()
        data = r.read()
        c.close()
        return r.status, (json.loads(data) if data and "json" in r.getheader("Content-Type", "") else data)


def read_stream_until_checks(port, sid, result, index):
    """Reads the SSE stream of `sid` (raw socket) until a `checks` event arrives."""
    try:
        s = socket.create_connection(("127.0.0.1", port), timeout=120)
        s.sendall(f"GET /api/sessions/{sid}/events HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n".encode())
        buf = b""
        events = 0
        while b"event: checks" not in buf:
            chunk = s.recv(1 << 16)
            if not chunk:
                raise EOFError("stream closed early")
            buf = buf[-64:] + chunk
            events += chunk.count(b"\nevent: ")
        s.close()
        result[index] = ("ok", events)
    except Exception as e:  # reported below
        result[index] = ("error", repr(e))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sandbox", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--streams", type=int, default=32)
    ap.add_argument("--requests", type=int, default=1000)
    ap.add_argument("--rounds", type=int, default=6)
    ap.add_argument("--sessions-per-round", type=int, default=20)
    a = ap.parse_args()

    proc = subprocess.Popen([a.sandbox, "serve", "--port", "0", "--lessons", os.path.join(a.source, "lessons"),
                             "--max-sessions", str(max(64, a.streams + a.sessions_per_round + 8))],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    port = None
    while port is None:
        line = proc.stdout.readline()
        if not line:
            print("server did not start:", proc.stderr.read())
            return 1
        m = re.match(r"listening on http://127\.0\.0\.1:(\d+)", line)
        if m:
            port = int(m.group(1))
    # the server logs one line per request on stdout: read it away so the pipe never fills
    threading.Thread(target=lambda: [None for _ in proc.stdout], daemon=True).start()
    cl = Client(port)
    failures = []
    try:
        # ---- 1. streams plus ordinary requests ----------------------------------------------
        t0 = time.monotonic()
        sids = []
        for _ in range(a.streams):
            st, j = cl.request("POST", "/api/sessions", {"lesson": LESSON})
            assert st == 201, (st, j)
            sids.append(j["id"])
        results = [None] * a.streams
        readers = [threading.Thread(target=read_stream_until_checks, args=(port, sid, results, i))
                   for i, sid in enumerate(sids)]
        for r in readers:
            r.start()
        for sid in sids:
            cl.request("POST", f"/api/sessions/{sid}/run", {})
        latencies = []
        errors = []
        lock = threading.Lock()
        paths = ["/api/health", "/api/lessons", f"/api/lessons/{LESSON}", "/api/sessions"]

        def worker(n, offset):
            for i in range(n):
                path = paths[(i + offset) % len(paths)]
                if i % 10 == 9:
                    path = f"/api/sessions/{sids[(i + offset) % len(sids)]}"
                t = time.monotonic()
                try:
                    st, _ = cl.request("GET", path)
                    ok = st == 200
                except Exception as e:
                    ok, st = False, repr(e)
                dt = time.monotonic() - t
                with lock:
                    latencies.append(dt)
                    if not ok:
                        errors.append((path, st))

        per = a.requests // 8
        workers = [threading.Thread(target=worker, args=(per + (1 if k < a.requests % 8 else 0), k))
                   for k in range(8)]
        for w in workers:
            w.start()
        for w in workers:
            w.join()
        for r in readers:
            r.join(240)
        elapsed = time.monotonic() - t0
        latencies.sort()
        p50 = latencies[len(latencies) // 2]
        p95 = latencies[int(len(latencies) * 0.95)]
        print(f"{a.streams} streams + {len(latencies)} requests in {elapsed:.1f} s: "
              f"request p50 {p50 * 1e3:.1f} ms, p95 {p95 * 1e3:.1f} ms, max {latencies[-1] * 1e3:.1f} ms")
        bad = [r for r in results if r is None or r[0] != "ok"]
        print(f"streams that saw their checks event: {a.streams - len(bad)}/{a.streams}; "
              f"events per stream: {min(r[1] for r in results if r and r[0] == 'ok') if len(bad) < a.streams else 0}+")
        if errors:
            failures.append(f"{len(errors)} requests failed, e.g. {errors[:3]}")
        if bad:
            failures.append(f"{len(bad)} streams failed: {bad[:3]}")
        if latencies[-1] > 10.0:
            failures.append(f"a request waited {latencies[-1]:.1f} s (starved)")
        for sid in sids:
            cl.request("DELETE", f"/api/sessions/{sid}")
        if proc.poll() is not None:
            failures.append("the server died")

        # ---- 2. memory over rounds of create / delete ---------------------------------------
        rss = [rss_kib(proc.pid)]
        print(f"RSS before the rounds: {rss[0] / 1024:.1f} MiB")
        for rnd in range(a.rounds):
            ids = []
            for _ in range(a.sessions_per_round):
                st, j = cl.request("POST", "/api/sessions", {"lesson": LESSON})
                assert st == 201, (st, j)
                ids.append(j["id"])
            for sid in ids:
                cl.request("POST", f"/api/sessions/{sid}/iterate", {})
            for sid in ids:
                deadline = time.monotonic() + 60
                while time.monotonic() < deadline:
                    st, j = cl.request("GET", f"/api/sessions/{sid}")
                    if j["state"] != "running":
                        break
                    time.sleep(0.01)
            for sid in ids:
                st, _ = cl.request("DELETE", f"/api/sessions/{sid}")
                assert st == 200
            rss.append(rss_kib(proc.pid))
            print(f"round {rnd + 1}: {a.sessions_per_round} sessions created, iterated, deleted; "
                  f"RSS {rss[-1] / 1024:.1f} MiB")
        if len(rss) >= 3 and rss[-1] - rss[2] > 10 * 1024:
            failures.append(f"memory grows: {rss[2] / 1024:.1f} MiB after round 2, {rss[-1] / 1024:.1f} MiB at the end")
        st, j = cl.request("GET", "/api/health")
        if st != 200 or j["sessions"] != 0:
            failures.append(f"health after the rounds: {st} {j}")
    finally:
        proc.terminate()
        try:
            rc = proc.wait(20)
        except subprocess.TimeoutExpired:
            proc.kill()
            rc = "killed"
        if rc != 0:
            failures.append(f"the server exited with {rc} on SIGTERM")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
