#!/usr/bin/env python3
"""A soak run of `sandbox serve` on loopback (standard library only; issue 14).

usage: soak_test.py --sandbox BIN --source DIR [--requests 20000] [--warmup 6000] [--seed 7]

A fixed number of random requests from 4 threads, valid and invalid alike: lessons and problems
listed, sessions created (good and bad parameters, unknown lessons, malformed and oversized
bodies), run, iterated, stepped by halves, paused, reset, re-parametrised, inspected (matrices,
KKT systems, trajectories) and deleted, unknown routes, and SSE clients that connect, read a
little or nothing and vanish (or close half-way through a line). Every answer must be a status
the API documents (no 5xx but the 503 of a full stream cap, no dropped connection), and
afterwards:
  - the server answers /api/health;
  - its thread count is back to what it was after start-up (the HTTP and solver pools are
    fixed; nothing the soak did leaves a thread behind);
  - its memory reached a steady state: the resident size after the soak within 10 % of the one
    after the warm-up round (glibc keeps freed memory, so "back to the start" is not the test), and
    the heap malloc holds allocated (/api/health's `memory.heapKiB`) within 10 % too: a leak shows
    there first. The warm-up is long (6000 requests) because the resident size also counts the
    stacks of the 64 HTTP workers, which grow as each of them meets the deepest request kinds.
Prints the figures (requests, time, statuses, threads, RSS). Exit 0 when all holds.
"""
import argparse
import http.client
import json
import os
import random
import re
import socket
import subprocess
import sys
import threading
import time

LESSONS = ["01-bellman", "02-backward-pass", "03-forward-pass", "06-gauss-kkt"]


def proc_status(pid, key):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith(key + ":"):
                return int(line.split()[1])
    return 0


class Soak:
    def __init__(self, port, seed):
        self.port = port
        self.rng = random.Random(seed)
        self.lock = threading.Lock()
        self.sessions = []
        self.statuses = {}
        self.bad = []

    def request(self, method, path, body=None, raw=None, timeout=30):
        c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=timeout)
        data = raw if raw is not None else (json.dumps(body) if body is not None else "")
        try:
            c.request(method, path, body=data, headers={"Content-Type": "application/json"})
            r = c.getresponse()
            text = r.read()
            status = r.status
        except (OSError, http.client.HTTPException) as e:
            status, text = -1, str(e).encode()
        finally:
            c.close()
        with self.lock:
            self.statuses[status] = self.statuses.get(status, 0) + 1
            if status < 0 or (status >= 500 and status != 503):
                self.bad.append((method, path, status, text[:200]))
        try:
            return status, json.loads(text) if text[:1] in (b"{", b"[") else text
        except ValueError:
            return status, text

    def pick(self):
        with self.lock:
            return self.rng.choice(self.sessions) if self.sessions else "nope"

    def stream(self, sid, mode):
        # An SSE client that reads a little (or nothing) and vanishes.
        try:
            s = socket.create_connection(("127.0.0.1", self.port), timeout=5)
            s.sendall((f"GET /api/sessions/{sid}/events HTTP/1.1\r\nHost: 127.0.0.1:{self.port}\r\n"
                       "Accept: text/event-stream\r\n\r\n").encode())
            if mode == 1:
                s.recv(256)
            elif mode == 2:
                s.recv(4096)
                s.recv(4096)
            s.close()
        except OSError:
            pass
        with self.lock:
            self.statuses["stream"] = self.statuses.get("stream", 0) + 1

    def one(self):
        r = self.rng.random()
        if r < 0.10:
            self.request("GET", self.rng.choice(["/api/health", "/api/lessons", "/api/problems", "/api/sessions"]))
        elif r < 0.16:
            self.request("GET", "/api/lessons/" + self.rng.choice(LESSONS + ["99-none", "%2e%2e%2fetc", "x" * 300]))
        elif r < 0.30:
            with self.lock:
                full = len(self.sessions) >= 8
            if full:
                sid = self.pick()
                if self.request("DELETE", f"/api/sessions/{sid}")[0] == 200:
                    with self.lock:
                        if sid in self.sessions:
                            self.sessions.remove(sid)
                return
            lesson = self.rng.choice(LESSONS)
            body = {"lesson": lesson}
            if lesson == "02-backward-pass" and self.rng.random() < 0.5:
                body["params"] = {"tip_weight": self.rng.choice([0.5, 2.0, 1e308, -1, "x"])}
            st, j = self.request("POST", "/api/sessions", body)
            if st == 201:
                with self.lock:
                    self.sessions.append(j["id"])
        elif r < 0.36:
            self.request("POST", "/api/sessions", raw=self.rng.choice([
                "{", "[]", '{"lesson": 7}', '{"lesson": "02-backward-pass", "step": 99}',
                '{"problem": "robot: {urdf: /etc/passwd}\\nhorizon: {knots: 3, dt: 0.1}"}',
                '{"lesson": ' + "[" * 2000 + "]" * 2000 + "}", '{"x": "' + "\xff" * 10 + '"}']))
        elif r < 0.60:
            sid = self.pick()
            self.request("POST", f"/api/sessions/{sid}/" + self.rng.choice(
                ["run", "iterate", "backward", "forward", "pause", "reset", "step", "explode"]))
        elif r < 0.66:
            sid = self.pick()
            self.request("PATCH", f"/api/sessions/{sid}/params",
                         {"params": {self.rng.choice(["tip_weight", "control_weight", "nope"]): self.rng.choice([0.1, 1.0, 3.0])}})
        elif r < 0.74:
            sid = self.pick()
            self.request("GET", self.rng.choice([
                f"/api/sessions/{sid}", f"/api/sessions/{sid}/iterations/0?knot=3",
                f"/api/sessions/{sid}/iterations/{self.rng.randint(0, 50)}", f"/api/sessions/{sid}/kkt?knot=5",
                f"/api/sessions/{sid}/kkt?knot=-2", f"/api/sessions/{sid}/trajectory.json",
                f"/api/sessions/{sid}/trajectory.csv", f"/api/sessions/{sid}/meshes/0"]))
        elif r < 0.80:
            self.request("POST", f"/api/sessions/{self.pick()}/speed", {"rate": self.rng.choice([0, 5, -1, "fast"])})
        elif r < 0.86:
            self.request(self.rng.choice(["GET", "PUT", "DELETE"]), self.rng.choice(
                ["/api/nothing", "/api/sessions/../../etc/passwd", "/%00", "/api/sessions//run", "/index.html"]))
        else:
            self.stream(self.pick(), self.rng.randint(0, 2))

    def run(self, n, threads=4):
        counter = [0]

        def work():
            while True:
                with self.lock:
                    if counter[0] >= n:
                        return
                    counter[0] += 1
                self.one()

        ts = [threading.Thread(target=work) for _ in range(threads)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sandbox", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--requests", type=int, default=20000)
    ap.add_argument("--warmup", type=int, default=6000)
    ap.add_argument("--seed", type=int, default=7)
    a = ap.parse_args()
    # The server caps glibc's arenas itself (`sandbox serve`); nothing set here.
    env = dict(os.environ)
    env.pop("MALLOC_ARENA_MAX", None)
    proc = subprocess.Popen([a.sandbox, "serve", "--port", "0", "--quiet", "--lessons", os.path.join(a.source, "lessons"),
                             "--max-streams", "24", "--session-grace", "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    port = None
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and port is None:
        m = re.match(r"listening on http://[^:/]+:(\d+)", proc.stdout.readline())
        if m:
            port = int(m.group(1))
    if port is None:
        proc.kill()
        print("soak: the server did not start", proc.stderr.read())
        return 1
    threading.Thread(target=lambda: [None for _ in proc.stdout], daemon=True).start()
    try:
        soak = Soak(port, a.seed)
        # an answered request first: the HTTP pool's base workers start with the listen loop,
        # after the banner
        soak.request("GET", "/api/health")
        time.sleep(0.5)
        threads0 = proc_status(proc.pid, "Threads")
        t0 = time.monotonic()
        soak.run(a.warmup)

        def settle():
            # let runs finish and closed streams be noticed, then delete what is left
            time.sleep(3)
            for sid in list(soak.sessions):
                soak.request("DELETE", f"/api/sessions/{sid}")
            soak.sessions.clear()
            time.sleep(1)

        settle()
        rss_warm = proc_status(proc.pid, "VmRSS")
        heap_warm = soak.request("GET", "/api/health")[1]["memory"]["heapKiB"]
        soak.run(a.requests)
        settle()
        elapsed = time.monotonic() - t0
        rss_end = proc_status(proc.pid, "VmRSS")
        threads_end = proc_status(proc.pid, "Threads")
        st, health = soak.request("GET", "/api/health")
        heap_end = health["memory"]["heapKiB"] if st == 200 else -1
        ok = True
        print(f"soak: {a.warmup} + {a.requests} requests in {elapsed:.1f} s; statuses "
              + ", ".join(f"{k}: {v}" for k, v in sorted(soak.statuses.items(), key=lambda kv: str(kv[0]))))
        print(f"soak: threads {threads0} at start, {threads_end} after; VmRSS {rss_warm} KiB after the warm-up, "
              f"{rss_end} KiB after the soak ({100.0 * (rss_end - rss_warm) / max(rss_warm, 1):+.1f} %); "
              f"heap {heap_warm} KiB after the warm-up, {heap_end} KiB after the soak "
              f"({100.0 * (heap_end - heap_warm) / max(heap_warm, 1):+.1f} %)")
        if soak.bad:
            ok = False
            print(f"soak: {len(soak.bad)} answers outside the API (5xx or dropped), first: {soak.bad[:5]}")
        if st != 200:
            ok = False
            print(f"soak: /api/health answers {st} afterwards")
        if threads_end != threads0:
            ok = False
            print("soak: the thread count did not come back")
        if rss_end > 1.10 * rss_warm:
            ok = False
            print("soak: the resident size grew by more than 10 % after the warm-up")
        if heap_warm >= 0 and heap_end > 1.10 * heap_warm:
            ok = False
            print("soak: the heap grew by more than 10 % after the warm-up (a leak?)")
        if proc.poll() is not None:
            ok = False
            print("soak: the server died", proc.stderr.read()[-2000:])
        return 0 if ok else 1
    finally:
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()


if __name__ == "__main__":
    sys.exit(main())
