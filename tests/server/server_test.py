#!/usr/bin/env python3
"""Tests of `sandbox serve` over HTTP (standard library only): sandbox/API.md end to end.

usage: server_test.py --sandbox BIN --source DIR [CASE ...]
       server_test.py --list

Each case starts its own server on an ephemeral port (--port 0, the port read from the line
`listening on http://HOST:PORT`) and stops it at the end. CTest registers one test per case.
"""
import http.client
import json
import shutil
import math
import os
import re
import socket
import subprocess
import sys
import tempfile
import threading
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from python_cases import run_cases  # noqa: E402

CFG = {}
LESSON = "02-backward-pass"


class Server:
    """A running `sandbox serve` with a tiny HTTP client."""

    def __init__(self, *extra):
        lessons = [] if "--lessons" in extra else ["--lessons", os.path.join(CFG["source"], "lessons")]
        self.proc = subprocess.Popen(
            [CFG["sandbox"], "serve", "--port", "0", *lessons, *extra],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 30
        self.port = None
        self.banner = []
        while time.monotonic() < deadline:
            line = self.proc.stdout.readline()
            if not line:
                break
            self.banner.append(line)
            m = re.match(r"listening on http://[^:/]+:(\d+)", line)
            if m:
                self.port = int(m.group(1))
                break
        if self.port is None:
            self.proc.kill()
            raise RuntimeError("server did not start: " + "".join(self.banner) + self.proc.stderr.read())
        # the request log (one line per request) is read as it comes, so the pipe never fills
        self.log = []
        self._reader = threading.Thread(target=self._drain, daemon=True)
        self._reader.start()

    def wait_log(self, text, timeout=10):
        """The first line of the server's stdout that holds `text` (None after `timeout` s)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for l in list(self.log):
                if text in l:
                    return l
            time.sleep(0.02)
        return None

    def _drain(self):
        for line in self.proc.stdout:
            self.log.append(line.rstrip("\n"))

    def close(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                raise
        try:  # what the server said on stderr, for the failure messages (it has ended: no wait)
            self.stderr = self.proc.stderr.read()[-4000:]
        except (OSError, ValueError):
            self.stderr = ""
        return self.proc.returncode

    def request(self, method, path, body=None, headers=None, raw=None):
        c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=30)
        data = raw if raw is not None else (json.dumps(body) if body is not None else "")
        h = {"Content-Type": "application/json"}
        h.update(headers or {})
        c.request(method, path, body=data, headers=h)
        r = c.getresponse()
        text = r.read()
        c.close()
        ctype = r.getheader("Content-Type", "")
        if "json" in ctype:
            return r.status, json.loads(text)
        return r.status, text

    def get(self, path):
        return self.request("GET", path)

    def post(self, path, body=None):
        return self.request("POST", path, body if body is not None else {})

    def create(self, lesson=LESSON, **kw):
        body = {"lesson": lesson}
        body.update(kw)
        st, j = self.post("/api/sessions", body)
        assert st == 201, (st, j)
        return j["id"]

    def healthy(self):
        st, j = self.get("/api/health")
        return st == 200 and j["status"] == "ok"


class Stream:
    """An SSE reader on a raw socket: yields (id, type, data) in arrival order."""

    def __init__(self, server, sid, last=None, query=""):
        self.sock = socket.create_connection(("127.0.0.1", server.port), timeout=60)
        extra = f"Last-Event-ID: {last}\r\n" if last is not None else ""
        self.sock.sendall(f"GET /api/sessions/{sid}/events{query} HTTP/1.1\r\nHost: 127.0.0.1:{server.port}\r\n{extra}\r\n".encode())
        self.buf = b""
        self.status = None
        self.headers = ""
        self._read_headers()

    def _fill(self):
        chunk = self.sock.recv(65536)
        if not chunk:
            raise EOFError("stream closed")
        self.buf += chunk

    def _read_headers(self):
        while b"\r\n\r\n" not in self.buf:
            self._fill()
        head, self.buf = self.buf.split(b"\r\n\r\n", 1)
        self.headers = head.decode()
        self.status = int(self.headers.split()[1])
        self.chunked = "chunked" in self.headers.lower()
        self.body = b""

    def _body_until(self, marker):
        # De-chunk as much as is available until the decoded body holds `marker`.
        while marker not in self.body:
            if not self.chunked:
                self._fill()
                self.body += self.buf
                self.buf = b""
                continue
            while b"\r\n" not in self.buf:
                self._fill()
            size_line, rest = self.buf.split(b"\r\n", 1)
            size = int(size_line.split(b";")[0], 16)
            if size == 0:
                raise EOFError("stream ended")
            while len(rest) < size + 2:
                self._fill()
                size_line, rest = self.buf.split(b"\r\n", 1)
            self.body += rest[:size]
            self.buf = rest[size + 2:]

    def next(self):
        """The next event (comments skipped)."""
        while True:
            self._body_until(b"\n\n")
            block, self.body = self.body.split(b"\n\n", 1)
            fields = {}
            for line in block.decode().split("\n"):
                if line.startswith(":"):
                    continue
                k, _, v = line.partition(": ")
                fields[k] = v
            if "event" in fields:
                return int(fields["id"]), fields["event"], json.loads(fields["data"])

    def until(self, kind, pred=lambda d: True, limit=100000):
        seen = []
        for _ in range(limit):
            e = self.next()
            seen.append(e)
            if e[1] == kind and pred(e[2]):
                return seen
        raise AssertionError(f"no {kind} event in {limit}")

    def close(self):
        try:
            self.sock.close()
        except OSError:
            pass


def wait_state(server, sid, states, timeout=60):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        st, j = server.get(f"/api/sessions/{sid}")
        if j.get("state") in states:
            return j
        time.sleep(0.02)
    raise AssertionError(f"session {sid} never reached {states}: {j}")


def shape(value):
    """The JSON type structure of a value (dict keys, list element shape, scalar kinds)."""
    if isinstance(value, dict):
        return {k: shape(v) for k, v in value.items()}
    if isinstance(value, list):
        return [shape(value[0])] if value else []
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, (int, float)):
        return "number"
    if value is None:
        return "null"
    return "string"


def same_shape(example, actual, path="$"):
    """Every key of the example exists in `actual` with the same JSON type (recursively).
    Empty example objects/lists match any object/list; a null matches null or any type."""
    errors = []
    if isinstance(example, dict):
        if not isinstance(actual, dict):
            return [f"{path}: expected an object, got {type(actual).__name__}"]
        for k, v in example.items():
            if k not in actual:
                errors.append(f"{path}.{k}: missing")
            else:
                errors += same_shape(v, actual[k], f"{path}.{k}")
        return errors
    if isinstance(example, list):
        if not isinstance(actual, list):
            return [f"{path}: expected a list, got {type(actual).__name__}"]
        if example and actual:
            errors += same_shape(example[0], actual[0], f"{path}[0]")
        return errors
    if example is None or actual is None:
        return []
    if shape(example) != shape(actual):
        return [f"{path}: expected {shape(example)}, got {shape(actual)} ({actual!r})"]
    return []


def api_examples():
    text = open(os.path.join(CFG["source"], "sandbox", "API.md")).read()
    out = {}
    for name, body in re.findall(r"```json example=(\w+)\n(.*?)```", text, re.S):
        out[name] = json.loads(body)
    return out


def inline_pendulum():
    """The pendulum problem of LESSON as inline text (robot paths relative to assets/, as the
    server resolves an inline problem's files)."""
    with open(os.path.join(CFG["source"], "lessons", LESSON, "pendulum.yaml")) as f:
        return f.read().replace("../../assets/", "")


class ServerTest(unittest.TestCase):
    def setUp(self):
        self.server = Server(*getattr(self, "extra_args", ()))

    def tearDown(self):
        rc = self.server.close()
        self.assertEqual(rc, 0, "the server did not stop cleanly on SIGTERM; its stderr:\n" + self.server.stderr)

    # ---- the event stream -------------------------------------------------------------------
    def test_events_arrive_in_order(self):
        s = self.server
        sid = s.create()
        ev = Stream(s, sid)
        self.assertEqual(ev.status, 200)
        self.assertIn("text/event-stream", ev.headers)
        first = ev.until("status")
        self.assertEqual([e[1] for e in first], ["model", "initial", "status"])
        self.assertEqual([e[0] for e in first], [1, 2, 3])
        self.assertEqual(s.post(f"/api/sessions/{sid}/iterate")[0], 202)
        seen = ev.until("iteration")
        kinds = [e[1] for e in seen]
        self.assertIn("backward", kinds)
        b = kinds.index("backward")
        trials = [i for i, k in enumerate(kinds) if k == "trial"]
        self.assertTrue(trials and min(trials) > b, kinds)
        self.assertEqual(kinds[-1], "iteration")
        ids = [e[0] for e in first + seen]
        self.assertEqual(ids, list(range(1, len(ids) + 1)), "ids are 1, 2, 3, … without holes")
        it = seen[-1][2]
        self.assertEqual(it["iteration"], 0)
        self.assertEqual(len(it["trials"]), len(trials))
        traj = it["trajectory"]
        model = first[0][2]
        self.assertEqual(traj["knots"], model["T"] + 1)
        self.assertEqual(len(traj["placements"]), model["T"] + 1)
        self.assertEqual(len(traj["placements"][0]), len(model["visuals"]))
        self.assertEqual(len(traj["u"]), model["T"])
        ev.close()

    def test_backward_then_forward_is_one_iterate(self):
        s = self.server
        a, b = s.create(), s.create()
        ea, eb = Stream(s, a), Stream(s, b)
        ea.until("status"), eb.until("status")
        for _ in range(3):  # three iterations, each both ways
            self.assertEqual(s.post(f"/api/sessions/{a}/backward")[0], 202)
            back = ea.until("backward")[-1][2]
            wait_state(s, a, {"paused"})
            st, j = s.get(f"/api/sessions/{a}")
            self.assertEqual(j["pending"], "forward")
            self.assertEqual(j["iteration"], back["iteration"])
            self.assertEqual(s.post(f"/api/sessions/{a}/forward")[0], 202)
            ia = ea.until("iteration")[-1][2]
            wait_state(s, a, {"paused"})
            self.assertEqual(s.post(f"/api/sessions/{b}/iterate")[0], 202)
            ib = eb.until("iteration")[-1][2]
            wait_state(s, b, {"paused"})
            for d in (ia, ib):
                d.pop("stamp")
            self.assertEqual(ia, ib, "backward + forward must equal iterate bit for bit")
            self.assertEqual(back["d1"], ia["d1"])
        st, ja = s.get(f"/api/sessions/{a}")
        st, jb = s.get(f"/api/sessions/{b}")
        self.assertEqual(ja["iteration"], 3)
        self.assertEqual(ja["cost"], jb["cost"])

    def test_forward_without_backward_is_409(self):
        s = self.server
        sid = s.create()
        st, j = s.post(f"/api/sessions/{sid}/forward")
        self.assertEqual(st, 409)
        self.assertIn("backward", j["error"])
        self.assertEqual(s.post(f"/api/sessions/{sid}/backward")[0], 202)
        wait_state(s, sid, {"paused"})
        st, j = s.post(f"/api/sessions/{sid}/backward")
        self.assertEqual(st, 409, "a second backward pass while one is pending")
        st, j = s.post(f"/api/sessions/{sid}/nonsense")
        self.assertEqual(st, 404)
        self.assertEqual(j["field"], "command")

    def test_commands_while_running_are_409_but_pause(self):
        s = self.server
        sid = s.create("03-forward-pass")  # long enough to catch it running
        ev = Stream(s, sid)
        self.assertEqual(s.post(f"/api/sessions/{sid}/run")[0], 202)
        # The answer to the run command says running, and the worker only drops that state when
        # it stops; so an immediate second command meets a running session or a finished one.
        st, j = s.post(f"/api/sessions/{sid}/iterate")
        if st != 409:
            self.skipTest("the solve finished before the second command arrived")
        self.assertIn("running", j["error"])
        self.assertEqual(s.post(f"/api/sessions/{sid}/pause")[0], 202)
        j = wait_state(s, sid, {"paused", "converged", "stopped", "failed"})
        ev.close()

    def test_reconnect_with_last_event_id_gets_only_the_missing_events(self):
        s = self.server
        sid = s.create()
        ev = Stream(s, sid)
        ev.until("status")
        s.post(f"/api/sessions/{sid}/run")
        wait_state(s, sid, {"converged", "stopped"})
        total = s.get(f"/api/sessions/{sid}")[1]["events"]
        got = [ev.next() for _ in range(10)]  # read a little, then drop the connection
        ev.close()
        last = got[-1][0]
        again = Stream(s, sid, last=last)
        rest = [again.next() for _ in range(total - last)]
        self.assertEqual([e[0] for e in rest], list(range(last + 1, total + 1)))
        again.close()
        # the query parameter works as the header does
        q = Stream(s, sid, query=f"?lastEventId={total - 2}")
        self.assertEqual(q.next()[0], total - 1)
        q.close()
        # a new stream without an id starts with the whole log, the model first
        fresh = Stream(s, sid)
        self.assertEqual(fresh.next()[:2], (1, "model"))
        fresh.close()
        # a malformed id is a 400
        bad = Stream(s, sid, last="abc")
        self.assertEqual(bad.status, 400)
        bad.close()

    # ---- the same numbers as `sandbox run` ----------------------------------------------------
    def test_session_matches_sandbox_run(self):
        s = self.server
        for lesson, step in (("01-bellman", 1), (LESSON, 1), (LESSON, 2), ("03-forward-pass", 1),
                             ("03-forward-pass", 2), ("03-forward-pass", 3)):
            sid = s.create(lesson, step=step)
            ev = Stream(s, sid)
            s.post(f"/api/sessions/{sid}/run")
            checks = ev.until("checks")[-1][2]
            ev.close()
            st, j = s.get(f"/api/sessions/{sid}")
            p = subprocess.run([CFG["sandbox"], "run", lesson, "--step", str(step), "--json", "--lessons",
                                os.path.join(CFG["source"], "lessons")], capture_output=True, text=True)
            ref = json.loads(p.stdout)
            r = [x for x in ref["steps"] if x["step"] == step][0]
            self.assertEqual(j["iteration"], r["iterations"], lesson)
            self.assertEqual(j["state"] == "converged", r["converged"], lesson)
            self.assertEqual(j["cost"], r["cost"], lesson)
            self.assertEqual([c["passed"] for c in checks["results"]], [c["passed"] for c in r["checks"]])
            self.assertEqual([c["measured"] for c in checks["results"]], [c["measured"] for c in r["checks"]])
            self.assertTrue(checks["passed"])

    # ---- documented payloads ------------------------------------------------------------------
    def test_api_examples_match_the_server(self):
        s = self.server
        ex = api_examples()
        self.assertGreaterEqual(len(ex), 17, sorted(ex))
        actual = {}
        actual["health"] = s.get("/api/health")[1]
        actual["lessons"] = s.get("/api/lessons")[1]
        actual["problems"] = s.get("/api/problems")[1]
        actual["lesson"] = s.get(f"/api/lessons/{LESSON}")[1]
        st, actual["session_created"] = s.post("/api/sessions", {"lesson": LESSON, "params": {"tip_weight": 2.0}})
        sid = actual["session_created"]["id"]
        actual["sessions"] = s.get("/api/sessions")[1]
        ev = Stream(s, sid)
        st, actual["command"] = s.post(f"/api/sessions/{sid}/backward")
        events = ev.until("backward")
        wait_state(s, sid, {"paused"})
        actual["session"] = s.get(f"/api/sessions/{sid}")[1]
        actual["iteration_matrices"] = s.get(f"/api/sessions/{sid}/iterations/0")[1]
        kkt_sid = s.create("06-gauss-kkt", step=1)
        st, actual["kkt"] = s.get(f"/api/sessions/{kkt_sid}/kkt?knot=20")
        self.assertEqual(st, 200, actual["kkt"])
        s.post(f"/api/sessions/{sid}/run")
        events += ev.until("checks")
        for _, kind, data in events:
            actual.setdefault(kind, data)
        st, actual["speed"] = s.post(f"/api/sessions/{sid}/speed", {"rate": 0})
        self.assertEqual(st, 200)
        st, actual["box2d_toggle"] = s.post(f"/api/sessions/{sid}/box2d", {"enabled": True})
        self.assertEqual(st, 200, actual["box2d_toggle"])
        actual["box2d"] = ev.until("box2d")[-1][2]
        actual["trajectory"] = s.get(f"/api/sessions/{sid}/trajectory.json")[1]
        actual["error"] = s.post("/api/sessions", {"lesson": LESSON, "params": {"tip_weight": 500}})[1]
        # the lessons example has an error entry; produce one with a broken lesson folder
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "09-typo"))
            with open(os.path.join(d, "09-typo", "lesson.yaml"), "w") as f:
                f.write("id: typo\ntitle: T\nsummary: S\nsteps:\n  - {title: x}\n")
            other = Server("--lessons", d)
            try:
                lessons_with_error = other.get("/api/lessons")[1]
            finally:
                other.close()
        self.assertEqual(len(lessons_with_error["errors"]), 1, lessons_with_error)
        self.assertFalse(lessons_with_error["errors"][0]["file"].startswith("/"), "no server paths")
        self.assertTrue(lessons_with_error["errors"][0]["file"].endswith("09-typo/lesson.yaml"))
        self.assertEqual(same_shape(ex["lessons"]["errors"][0], lessons_with_error["errors"][0]), [])
        # the trajectory example stands for every "trajectory" member
        for name in ("initial", "trial", "iteration"):
            self.assertEqual(same_shape(ex["trajectory"], actual[name]["trajectory"], name + ".trajectory"), [])
        for mode in ("open_loop", "closed_loop"):
            self.assertEqual(same_shape(ex["trajectory"], actual["box2d"]["trajectories"][mode], "box2d." + mode), [])
        if actual["box2d"]["open_loop"]["impacts"]:
            self.fail("a pendulum without contacts has no impacts")
        # the queue event needs a saturated pool: test_a_session_behind_a_busy_pool_is_told_it_is_queued
        # and the outer event a problem of the single formulation: test_single_formulation_streams_its_rounds
        missing = sorted(set(ex) - set(actual) - {"queue", "outer"})
        self.assertEqual(missing, [], "examples never produced")
        for name, example in ex.items():
            if name in actual:
                self.assertEqual(same_shape(example, actual[name], name), [], name)
        ev.close()

    # ---- the solver pool (one worker: every session must take turns) ---------------------------
    def one_worker(self):
        s = Server("--solvers", "1")
        self.addCleanup(s.close)
        st, h = s.get("/api/health")
        self.assertEqual(h["solvers"]["workers"], 1, h)
        return s

    def test_sessions_interleaving_on_one_worker_compute_what_they_compute_alone(self):
        s = self.one_worker()
        alone = s.create()
        ev = Stream(s, alone)
        s.post(f"/api/sessions/{alone}/run")
        ev.until("checks")
        ev.close()
        ref = s.get(f"/api/sessions/{alone}")[1]
        ref_traj = s.get(f"/api/sessions/{alone}/trajectory.json")[1]
        sids = [s.create() for _ in range(3)]
        streams = [Stream(s, sid) for sid in sids]
        for st in streams:
            st.until("status")
        # every stream is read at once (a stream left unread fills its socket, and the server
        # drops a client whose writes block for longer than its write timeout)
        runs = [None] * len(streams)

        def read(i):
            runs[i] = streams[i].until("checks")
        readers = [threading.Thread(target=read, args=(i,)) for i in range(len(streams))]
        for t in readers:
            t.start()
        for sid in sids:
            self.assertEqual(s.post(f"/api/sessions/{sid}/run")[0], 202)
        for t in readers:
            t.join(timeout=120)
        self.assertTrue(all(r is not None for r in runs), "every stream saw its checks")
        # they took turns: every session's iterations began before the others' ended
        first = [min(d["stamp"] for _, k, d in r if k == "iteration") for r in runs]
        last = [max(d["stamp"] for _, k, d in r if k == "iteration") for r in runs]
        self.assertLess(max(first), min(last), "the runs did not share the worker")
        for sid in sids:
            got = s.get(f"/api/sessions/{sid}")[1]
            self.assertEqual(got["iteration"], ref["iteration"])
            self.assertEqual(got["cost"], ref["cost"], "bit for bit the cost of the session alone")
            self.assertEqual(got["stop"], ref["stop"])
            self.assertEqual(s.get(f"/api/sessions/{sid}/trajectory.json")[1]["q"], ref_traj["q"])
        for st in streams:
            st.close()

    def test_a_paused_session_does_not_hold_the_worker(self):
        s = self.one_worker()
        a, b = s.create(), s.create()
        ea, eb = Stream(s, a), Stream(s, b)
        s.post(f"/api/sessions/{a}/run")
        ea.until("iteration")
        self.assertEqual(s.post(f"/api/sessions/{a}/pause")[0], 202)
        paused = wait_state(s, a, {"paused"})
        self.assertLess(paused["iteration"], 141, "the pendulum was paused before converging")
        s.post(f"/api/sessions/{b}/run")
        eb.until("checks")  # b ran to the end on the only worker
        self.assertEqual(s.get(f"/api/sessions/{b}")[1]["state"], "converged")
        self.assertEqual(s.get(f"/api/sessions/{a}")[1]["iteration"], paused["iteration"])
        # b's last quantum ends just after its checks event: then nothing runs or waits
        deadline = time.monotonic() + 5
        while True:
            h = s.get("/api/health")[1]["solvers"]
            if (h["running"], h["waiting"]) == (0, 0) or time.monotonic() > deadline:
                break
            time.sleep(0.01)
        self.assertEqual((h["running"], h["waiting"]), (0, 0), h)
        # and a resumes where it stopped
        s.post(f"/api/sessions/{a}/run")
        ea.until("checks")
        self.assertEqual(s.get(f"/api/sessions/{a}")[1]["state"], "converged")
        ea.close()
        eb.close()

    def test_stepping_and_params_while_the_worker_is_shared(self):
        s = self.one_worker()
        busy = s.create()
        s.post(f"/api/sessions/{busy}/run")
        d = s.create()
        ev = Stream(s, d)
        ev.until("status")
        self.assertEqual(s.post(f"/api/sessions/{d}/backward")[0], 202)
        back = ev.until("backward")[-1][2]
        self.assertEqual(wait_state(s, d, {"paused"})["pending"], "forward")
        self.assertEqual(s.post(f"/api/sessions/{d}/forward")[0], 202)
        it = ev.until("iteration")[-1][2]
        self.assertEqual(it["iteration"], back["iteration"])
        self.assertEqual(wait_state(s, d, {"paused"})["pending"], "backward")
        st, _ = s.request("PATCH", f"/api/sessions/{d}/params", {"params": {"tip_weight": 2.0}})
        self.assertEqual(st, 200)
        ev.until("initial")
        s.post(f"/api/sessions/{d}/pause")
        self.assertIn(wait_state(s, d, {"paused", "converged"})["state"], {"paused", "converged"})
        self.assertIn(s.get(f"/api/sessions/{busy}")[1]["state"], {"running", "converged"})
        s.post(f"/api/sessions/{busy}/pause")
        wait_state(s, busy, {"paused", "converged"})
        ev.close()

    def test_a_session_behind_a_busy_pool_is_told_it_is_queued(self):
        s = self.one_worker()
        # the busy session must still be running when q asks: the pendulum converged in 0.2 s on
        # CI before q's iterate arrived (then nothing queues); the biped walk runs for seconds
        busy = s.create("09-biped-walk", step=1)
        s.post(f"/api/sessions/{busy}/run")
        wait_state(s, busy, {"running"})
        q = s.create()
        ev = Stream(s, q)
        ev.until("status")
        s.post(f"/api/sessions/{q}/iterate")
        seen = ev.until("iteration")
        kinds = [k for _, k, _ in seen]
        self.assertIn("queue", kinds)
        queued = [d for _, k, d in seen if k == "queue"]
        self.assertEqual(same_shape(api_examples()["queue"], queued[0], "queue"), [])
        self.assertTrue(queued[0]["queued"])
        self.assertEqual(queued[0]["workers"], 1)
        self.assertFalse(queued[-1]["queued"], "the queue event that says it left the queue")
        self.assertLess(kinds.index("queue"), kinds.index("backward"))
        s.post(f"/api/sessions/{busy}/pause")
        ev.close()

    def test_slow_clients_that_trickle_a_request_do_not_starve_the_others(self):
        # Slowloris: 200 connections send a request line, then one header byte every 0.4 s, never
        # ending their headers. Each holds an HTTP worker while it reads; httplib's fixed pool of
        # --threads (64) workers was all theirs and /api/lessons went unanswered for 20 s. The pool
        # grows while every worker is busy (elastic_pool.hpp), and shrinks back once they are gone.
        s = self.server

        def threads():
            with open(f"/proc/{s.proc.pid}/status") as f:
                return int(next(l for l in f if l.startswith("Threads:")).split()[1])

        # the banner comes before httplib's listen loop builds the pool (its base workers start
        # then): an answered request first, so `before` counts them (under ASan it was 14, not 70)
        self.assertEqual(s.get("/api/health")[0], 200)
        before = threads()
        socks = []
        for _ in range(200):
            sk = socket.create_connection(("127.0.0.1", s.port), timeout=30)
            sk.sendall(f"GET /api/lessons HTTP/1.1\r\nHost: 127.0.0.1:{s.port}\r\nX-Slow: ".encode())
            socks.append(sk)
        stop = threading.Event()

        def trickle():
            while not stop.is_set():
                for sk in socks:
                    try:
                        sk.sendall(b"a")
                    except OSError:
                        pass
                stop.wait(0.4)

        t = threading.Thread(target=trickle)
        t.start()
        try:
            worst = 0.0
            for _ in range(8):
                t0 = time.monotonic()
                st, j = s.get("/api/lessons")
                worst = max(worst, time.monotonic() - t0)
                self.assertEqual(st, 200)
                time.sleep(0.25)
            self.assertLess(worst, 2.0, "a request waited behind the slow clients")
            self.assertGreater(threads(), before + 100, "each slow client holds a worker of its own")
        finally:
            stop.set()
            t.join()
            for sk in socks:
                sk.close()
        deadline = time.monotonic() + 20
        while threads() > before + 8 and time.monotonic() < deadline:
            time.sleep(0.2)
        self.assertLessEqual(threads(), before + 8, "the extra workers end when idle")
        self.assertEqual(s.get("/api/health")[0], 200)

    def test_a_request_that_is_not_delivered_in_time_is_cut(self):
        # httplib times each read (10 s), not a request: a client that sends a byte every few
        # seconds held its worker for ever. With --request-deadline 1 a connection that has not
        # delivered its request (headers or body) 1 s after it began waiting is shut down; one that
        # is answered, or streams events, is not timed (request_deadline.hpp).
        self.server.close()
        s = self.server = Server("--request-deadline", "1")
        self.assertEqual(s.get("/api/health")[1]["connections"], {"requestDeadline": 1.0, "cut": 0})

        def trickled(first, byte):
            sk = socket.create_connection(("127.0.0.1", s.port), timeout=30)
            sk.sendall(first.encode())
            sk.settimeout(0.2)
            t0 = time.monotonic()
            try:
                while time.monotonic() - t0 < 10:
                    try:
                        sk.sendall(byte)
                        if sk.recv(4096) == b"":
                            return time.monotonic() - t0
                    except socket.timeout:
                        pass
                    except OSError:
                        return time.monotonic() - t0
                return None
            finally:
                sk.close()

        host = f"Host: 127.0.0.1:{s.port}\r\n"
        headers = trickled(f"GET /api/lessons HTTP/1.1\r\n{host}X-Slow: ", b"a")
        body = trickled(f"POST /api/sessions HTTP/1.1\r\n{host}Content-Type: application/json\r\n"
                        "Content-Length: 100000\r\n\r\n{\"lesson\": \"", b"a")
        for what, t in (("headers", headers), ("body", body)):
            self.assertIsNotNone(t, f"a trickled {what} was never cut")
            self.assertGreater(t, 0.8, what)
            self.assertLess(t, 4.0, what)
        self.assertEqual(s.get("/api/health")[1]["connections"]["cut"], 2)

        # one connection that asks again and again, each request in time, is served throughout
        c = http.client.HTTPConnection("127.0.0.1", s.port, timeout=30)
        for _ in range(6):
            c.request("GET", "/api/health")
            r = c.getresponse()
            self.assertEqual(r.status, 200)
            r.read()
            time.sleep(0.5)
        c.close()
        # an event stream lasts longer than the deadline
        sid = s.create()
        ev = Stream(s, sid)
        ev.next()
        time.sleep(2.5)
        s.post(f"/api/sessions/{sid}/run")
        self.assertIn("checks", [k for _, k, _ in ev.until("checks")])
        ev.close()
        self.assertEqual(s.get("/api/health")[1]["connections"]["cut"], 2)
        for bad in ("-1", "abc", "0.05", "1e9"):
            p = subprocess.run([CFG["sandbox"], "serve", "--port", "0", "--request-deadline", bad],
                               capture_output=True, text=True, timeout=30)
            self.assertEqual(p.returncode, 2, bad)
            self.assertIn("--request-deadline", p.stderr, bad)

    def test_a_burst_of_connections_is_not_dropped(self):
        # A class whose browsers connect at once: cpp-httplib listens with a backlog of 5, and a
        # burst beyond it overflowed the listen queue (the kernel's TcpExtListenOverflows rose by
        # hundreds and the learners' requests stalled). The listening socket's backlog (ss: Send-Q
        # of a LISTEN socket) must be the system's, and 64 connections at once are all served.
        import shutil
        if shutil.which("ss"):
            out = subprocess.run(["ss", "-ltnH", f"sport = :{self.server.port}"], capture_output=True,
                                 text=True).stdout.split()
            self.assertGreaterEqual(int(out[2]), 128, out)
        socks = [socket.create_connection(("127.0.0.1", self.server.port), timeout=30) for _ in range(64)]
        for sk in socks:
            sk.sendall(f"GET /api/health HTTP/1.1\r\nHost: 127.0.0.1:{self.server.port}\r\nConnection: close\r\n\r\n".encode())
        answered = 0
        for sk in socks:
            data = b""
            try:
                while True:
                    chunk = sk.recv(65536)
                    if not chunk:
                        break
                    data += chunk
            except ConnectionResetError:
                pass
            answered += data.startswith(b"HTTP/1.1 200")
            sk.close()
        self.assertEqual(answered, 64)

    # ---- the Box2D overlay -------------------------------------------------------------------
    def test_box2d_overlay_replays_without_resolving(self):
        s = self.server
        sid = s.create()
        ev = Stream(s, sid)
        ev.until("status")
        s.post(f"/api/sessions/{sid}/run")
        ev.until("checks")
        before = s.get(f"/api/sessions/{sid}")[1]
        self.assertFalse(before["box2d"])
        self.assertTrue(before["box2dAvailable"])
        st, body = s.post(f"/api/sessions/{sid}/box2d", {"enabled": True})
        self.assertEqual((st, body), (200, {"box2d": True}))
        seen = ev.until("box2d")
        self.assertNotIn("iteration", [e[1] for e in seen], "turning the overlay on must not re-solve")
        b = seen[-1][2]
        after = s.get(f"/api/sessions/{sid}")[1]
        self.assertEqual(after["iteration"], before["iteration"])
        self.assertEqual(b["iteration"], before["iteration"])
        T = b["trajectories"]["closed_loop"]["knots"]
        self.assertEqual(len(b["closed_loop"]["deviation"]["values"]), T)
        self.assertEqual(len(b["closed_loop"]["forces"]), T - 1)
        # the converged swing-up, replayed closed loop in Box2D, still ends upright (0.1 rad)
        self.assertLess(b["closed_loop"]["final_joint_error"], 0.1)
        self.assertGreater(b["open_loop"]["max_joint_error"], b["closed_loop"]["max_joint_error"])
        # off: further iterations send no box2d event
        self.assertEqual(s.post(f"/api/sessions/{sid}/box2d", {"enabled": False})[0], 200)
        s.post(f"/api/sessions/{sid}/reset")
        wait_state(s, sid, {"idle"})
        s.post(f"/api/sessions/{sid}/iterate")
        kinds = [e[1] for e in ev.until("iteration")]
        self.assertNotIn("box2d", kinds)
        # bad bodies
        self.assertEqual(s.post(f"/api/sessions/{sid}/box2d", {"enabled": 1})[0], 400)
        self.assertEqual(s.post(f"/api/sessions/{sid}/box2d", {"enabled": True, "x": 1})[0], 400)
        self.assertEqual(s.post("/api/sessions/nope/box2d", {"enabled": True})[0], 404)
        ev.close()

    def test_box2d_refused_for_a_model_that_is_not_planar(self):
        s = self.server
        arm = "robot: {urdf: robots/arm7.urdf, root: fixed}\nhorizon: {knots: 10, dt: 0.01}\n"
        st, body = s.post("/api/sessions", {"problem": arm, "box2d": True})
        self.assertEqual(st, 400, body)
        self.assertEqual(body["field"], "box2d")
        self.assertIn("not planar", body["error"])
        self.assertIn("arm_joint1", body["error"])
        st, body = s.post("/api/sessions", {"problem": arm})
        self.assertEqual(st, 201, body)
        st, err = s.post(f"/api/sessions/{body['id']}/box2d", {"enabled": True})
        self.assertEqual(st, 400, err)
        self.assertIn("not planar", err["error"])
        summary = s.get(f"/api/sessions/{body['id']}")[1]
        self.assertFalse(summary["box2d"])
        self.assertFalse(summary["box2dAvailable"])
        self.assertEqual(s.post("/api/sessions", {"lesson": LESSON, "box2d": "yes"})[0], 400)

    # ---- inspector data ---------------------------------------------------------------------
    def test_iteration_matrices_agree_with_the_backward_event(self):
        s = self.server
        sid = s.create()
        ev = Stream(s, sid)
        s.post(f"/api/sessions/{sid}/backward")
        back = ev.until("backward")[-1][2]
        wait_state(s, sid, {"paused"})
        st, m = s.get(f"/api/sessions/{sid}/iterations/0")
        self.assertEqual(st, 200)
        self.assertEqual(len(m["knots"]), len(back["knots"]))
        for kn, summary in zip(m["knots"], back["knots"]):
            quu, qux, qu = kn["Quu"][0][0], kn["Qux"][0], kn["Qu"][0]
            # the notes' signs: k = −Quu⁻¹Qu, K = −Quu⁻¹Qux (nu = 1 here)
            self.assertAlmostEqual(kn["kff"][0], -qu / quu, delta=1e-9 * (1 + abs(qu / quu)))
            for a, b in zip(kn["K"][0], qux):
                self.assertAlmostEqual(a, -b / quu, delta=1e-9 * (1 + abs(b / quu)))
            knorm = math.sqrt(sum(x * x for x in kn["K"][0]))
            # the summaries carry 7 significant digits
            self.assertAlmostEqual(summary["KNorm"], knorm, delta=1e-6 * abs(knorm) + 1e-300)
            self.assertAlmostEqual(summary["QuuMinEig"], quu, delta=1e-6 * abs(quu) + 1e-300)
        st, one = s.get(f"/api/sessions/{sid}/iterations/0?knot=7")
        self.assertEqual(st, 200)
        self.assertEqual([kn["k"] for kn in one["knots"]], [7])
        self.assertEqual(one["knots"][0], m["knots"][7])
        self.assertEqual(one["terminal"], m["terminal"])
        self.assertEqual(s.get(f"/api/sessions/{sid}/iterations/0?knot=100")[0], 404)
        self.assertEqual(s.get(f"/api/sessions/{sid}/iterations/0?knot=x")[0], 400)
        st, j = s.get(f"/api/sessions/{sid}/iterations/5")
        self.assertEqual(st, 404)
        self.assertIn("kept: 0", j["error"])
        self.assertEqual(s.get(f"/api/sessions/{sid}/iterations/-1")[0], 400)

    def test_no_compression_and_cached_assets(self):
        s = self.server
        c = http.client.HTTPConnection("127.0.0.1", s.port, timeout=30)
        c.request("GET", "/api/lessons", headers={"Accept-Encoding": "gzip, deflate, br"})
        r = c.getresponse()
        r.read()
        self.assertIsNone(r.getheader("Content-Encoding"), "answers are never compressed")
        c.close()

    def test_trajectory_csv(self):
        s = self.server
        sid = s.create()
        st, text = s.get(f"/api/sessions/{sid}/trajectory.csv")
        self.assertEqual(st, 200)
        rows = text.decode().strip().split("\n")
        self.assertEqual(rows[0], "t,q0,v0,u0")
        st, model = 0, None
        self.assertEqual(len(rows), 1 + 101)
        self.assertTrue(rows[-1].endswith(","), "the last row has no control")

    def test_params_patch_re_solves_from_the_initial_guess_or_warm(self):
        s = self.server
        sid = s.create()
        ev = Stream(s, sid)
        s.post(f"/api/sessions/{sid}/run")
        ev.until("checks")
        # the default: a parameter change re-solves from the step's initial guess — the solve a
        # fresh session with that value makes, iteration for iteration (what the lesson texts say)
        st, j = s.request("PATCH", f"/api/sessions/{sid}/params", {"params": {"tip_weight": 1.5}})
        self.assertEqual(st, 200, j)
        self.assertEqual(j["params"]["tip_weight"], 1.5)
        seen = ev.until("checks")
        initial = [e for e in seen if e[1] == "initial"]
        self.assertEqual(len(initial), 1)
        self.assertEqual(initial[0][2]["reason"], "params")
        self.assertFalse(initial[0][2]["warm"])
        self.assertEqual(initial[0][2]["params"]["tip_weight"], 1.5)
        cold = s.get(f"/api/sessions/{sid}")[1]
        fresh = s.create(params={"tip_weight": 1.5})
        fe = Stream(s, fresh)
        first = fe.until("initial")[-1][2]
        self.assertEqual(initial[0][2]["cost"], first["cost"])
        s.post(f"/api/sessions/{fresh}/run")
        fe.until("checks")
        ref = s.get(f"/api/sessions/{fresh}")[1]
        self.assertEqual((cold["iteration"], cold["cost"]), (ref["iteration"], ref["cost"]))
        # warm_start: from the current solution, in fewer iterations
        st, j = s.request("PATCH", f"/api/sessions/{sid}/params",
                          {"params": {"tip_weight": 1.6}, "warm_start": True})
        self.assertEqual(st, 200, j)
        seen = ev.until("checks")
        self.assertTrue([e for e in seen if e[1] == "initial"][0][2]["warm"])
        warm = s.get(f"/api/sessions/{sid}")[1]
        self.assertEqual(warm["state"], "converged")
        self.assertLess(warm["iteration"], cold["iteration"], "a warm start needs fewer iterations")
        st, j = s.request("PATCH", f"/api/sessions/{sid}/params", {"params": {"tip_weight": 1e9}})
        self.assertEqual(st, 400)
        self.assertEqual(j["field"], "params.tip_weight")
        st, j = s.request("PATCH", f"/api/sessions/{sid}/params", {"params": {}, "warm_start": "yes"})
        self.assertEqual((st, j["field"]), (400, "warm_start"))
        ev.close()
        fe.close()

    def test_run_speed_paces_a_run_without_holding_the_solver(self):
        # 5 iterations per second: a pace an iteration keeps well inside even under ASan on one
        # core, so that the paced run has time to sleep between its iterations
        rate = 5
        s = self.one_worker()
        paced, free = s.create(), s.create()
        self.assertEqual(s.post(f"/api/sessions/{paced}/speed", {"rate": rate})[1], {"rate": rate})
        self.assertEqual(s.get(f"/api/sessions/{paced}")[1]["rate"], rate)
        ep, ef = Stream(s, paced), Stream(s, free)
        s.post(f"/api/sessions/{paced}/run")
        its = ep.until("iteration", lambda d: d["iteration"] >= 5)
        # closed while the free run goes on: a stream nobody reads fills its socket, and the server
        # drops it after its write timeout (5 s; the free run takes that long under ASan)
        ep.close()
        s.post(f"/api/sessions/{free}/run")
        ef.until("checks")  # the unpaced session ran to the end on the only worker meanwhile
        self.assertEqual(s.get(f"/api/sessions/{free}")[1]["state"], "converged")
        self.assertEqual(s.get(f"/api/sessions/{paced}")[1]["state"], "running")
        # between its iterations the paced run sleeps without a worker (health counts it as paced)
        deadline, sleeping = time.monotonic() + 5, 0
        while time.monotonic() < deadline and sleeping != 1:
            sleeping = s.get("/api/health")[1]["solvers"]["paced"]
            if sleeping != 1:
                time.sleep(0.01)  # leave the one core to the run between two polls
        self.assertEqual(sleeping, 1, "the paced run is never seen sleeping")
        stamps = [d["stamp"] for _, k, d in its if k == "iteration"]
        gaps = [b - a for a, b in zip(stamps, stamps[1:])]
        # never faster than asked (a lower bound: a busy machine only makes it slower)
        self.assertGreaterEqual(sum(gaps) / len(gaps), 0.9 * 1e6 / rate, gaps)
        # pause wakes a paced run at once; then at full speed it ends where a free run ends
        s.post(f"/api/sessions/{paced}/pause")
        wait_state(s, paced, {"paused"})
        self.assertEqual(s.post(f"/api/sessions/{paced}/speed", {"rate": 0})[0], 200)
        ep = Stream(s, paced)  # the log from its start: the first checks event is the end of this run
        s.post(f"/api/sessions/{paced}/run")
        ep.until("checks")
        a, b = s.get(f"/api/sessions/{paced}")[1], s.get(f"/api/sessions/{free}")[1]
        self.assertEqual((a["iteration"], a["cost"]), (b["iteration"], b["cost"]))
        for bad in ({"rate": -1}, {"rate": 1e9}, {"rate": "fast"}, {}, {"rate": 1, "x": 2}):
            self.assertEqual(s.post(f"/api/sessions/{paced}/speed", bad)[0], 400, bad)
        ep.close()
        ef.close()

    def test_reset_returns_to_the_initial_guess(self):
        s = self.server
        sid = s.create()
        ev = Stream(s, sid)
        first = ev.until("initial")[-1][2]
        s.post(f"/api/sessions/{sid}/iterate")
        wait_state(s, sid, {"paused"})
        self.assertEqual(s.post(f"/api/sessions/{sid}/reset")[0], 202)
        again = ev.until("initial", lambda d: d["reason"] == "reset")[-1][2]
        self.assertEqual(again["cost"], first["cost"])
        self.assertEqual(again["trajectory"], first["trajectory"])
        j = wait_state(s, sid, {"idle"})
        self.assertEqual(j["iteration"], 0)

    # ---- bad input ----------------------------------------------------------------------------
    def test_bad_input_is_a_4xx_json_error_and_the_server_keeps_serving(self):
        s = self.server
        cases = [
            ("POST", "/api/sessions", "{not json", 400, "body"),
            ("POST", "/api/sessions", "[1, 2]", 400, "body"),
            ("POST", "/api/sessions", json.dumps({"lesson": "no-such-lesson"}), 404, "lesson"),
            ("POST", "/api/sessions", json.dumps({"lesson": LESSON, "step": 9}), 400, "step"),
            ("POST", "/api/sessions", json.dumps({"lesson": LESSON, "bogus": 1}), 400, "bogus"),
            ("POST", "/api/sessions", json.dumps({"lesson": LESSON, "params": {"tip_weight": 500}}), 400,
             "params.tip_weight"),
            ("POST", "/api/sessions", json.dumps({"lesson": LESSON, "params": {"tip_weight": "NaN"}}), 400,
             "params.tip_weight"),
            ("POST", "/api/sessions", '{"lesson": "%s", "params": {"tip_weight": NaN}}' % LESSON, 400, "body"),
            ("POST", "/api/sessions", '{"lesson": "%s", "params": {"tip_weight": 1e999}}' % LESSON, 400, "body"),
            ("POST", "/api/sessions", json.dumps({"lesson": LESSON, "params": {"nope": 1}}), 400, "params.nope"),
            ("GET", "/api/sessions/s999", "", 404, "session"),
            ("POST", "/api/sessions/s999/run", "", 404, "session"),
            ("DELETE", "/api/sessions/s999", "", 404, "session"),
            ("GET", "/api/lessons/nope", "", 404, "lesson"),
            ("GET", "/api/nothing-here", "", 404, "path"),
        ]
        for method, path, raw, status, field in cases:
            st, j = s.request(method, path, raw=raw)
            self.assertEqual(st, status, (method, path, raw, j))
            self.assertIsInstance(j, dict, (path, j))
            self.assertTrue(j["error"], (path, j))
            self.assertEqual(j["field"], field, (path, raw, j))
            self.assertTrue(s.healthy())

    def test_absurd_horizon_is_refused(self):
        s = self.server
        pendulum = inline_pendulum()
        huge = re.sub(r"knots: \d+", "knots: 1000000000", pendulum)
        st, j = s.post("/api/sessions", {"problem": huge})
        self.assertEqual(st, 400, j)
        self.assertEqual(j["field"], "horizon.knots")
        big = re.sub(r"knots: \d+", "knots: 50000", pendulum)
        st, j = s.post("/api/sessions", {"problem": big})
        self.assertEqual(st, 400, j)
        self.assertIn("at most", j["error"])
        st, j = s.post("/api/sessions", {"problem": pendulum})
        self.assertEqual(st, 201, j)
        self.assertTrue(s.healthy())

    def test_payload_limit(self):
        s = self.server
        c = http.client.HTTPConnection("127.0.0.1", s.port, timeout=60)
        body = b'{"lesson": "' + b"x" * (100 << 20) + b'"}'
        try:
            c.request("POST", "/api/sessions", body=body, headers={"Content-Type": "application/json"})
            r = c.getresponse()
            self.assertEqual(r.status, 413)
            j = json.loads(r.read())
            self.assertIn("payload", j["error"])
        except (BrokenPipeError, ConnectionResetError):
            pass  # the server may close the socket while the body is still being sent
        c.close()
        self.assertTrue(s.healthy())

    def test_path_traversal_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            web = os.path.join(d, "web")
            os.makedirs(web)
            with open(os.path.join(web, "index.html"), "w") as f:
                f.write("<!doctype html><title>viewer</title>")
            with open(os.path.join(d, "secret.txt"), "w") as f:
                f.write("TOPSECRET-CONTENT")
            srv = Server("--web", web)
            try:
                st, body = srv.get("/")
                self.assertEqual(st, 200)
                self.assertIn(b"viewer", body)
                for path in ("/../secret.txt", "/%2e%2e/secret.txt", "/..%2fsecret.txt", "/a/../../secret.txt",
                             "/%2e%2e%2f%2e%2e%2fetc/passwd", "/../../../../etc/passwd"):
                    st, body = srv.request("GET", path)
                    self.assertIn(st, (400, 404), path)
                    self.assertNotIn(b"TOPSECRET", body if isinstance(body, bytes) else json.dumps(body).encode())
                    self.assertNotIn(b"root:", body if isinstance(body, bytes) else b"")
                sid = srv.create()
                self.assertEqual(srv.get(f"/api/sessions/{sid}/meshes/0")[0], 404)
                self.assertEqual(srv.get(f"/api/sessions/{sid}/meshes/99999")[0], 404)
                self.assertTrue(srv.healthy())
            finally:
                self.assertEqual(srv.close(), 0)

    def test_client_disconnecting_mid_stream(self):
        s = self.server
        sid = s.create()
        for _ in range(5):
            ev = Stream(s, sid)
            s.post(f"/api/sessions/{sid}/run")
            ev.next()
            ev.close()  # gone while the solver streams
            wait_state(s, sid, {"converged", "stopped", "paused"})
            s.post(f"/api/sessions/{sid}/reset")
            wait_state(s, sid, {"idle"})
        self.assertTrue(s.healthy())
        # the stream slots come back once the server notices the closed sockets
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and s.get("/api/health")[1]["streams"] != 0:
            time.sleep(0.05)
        self.assertEqual(s.get("/api/health")[1]["streams"], 0)

    def test_a_client_that_never_reads_does_not_block_the_solver(self):
        s = self.server
        sid = s.create()
        # A stream whose reader never reads, with a tiny receive buffer: the server's writes to it
        # fill the socket and block (then time out), while the solver must carry on.
        stuck = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        stuck.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
        stuck.connect(("127.0.0.1", s.port))
        stuck.sendall(f"GET /api/sessions/{sid}/events HTTP/1.1\r\nHost: 127.0.0.1:{s.port}\r\n\r\n".encode())
        t0 = time.monotonic()
        self.assertEqual(s.post(f"/api/sessions/{sid}/run")[0], 202)
        j = wait_state(s, sid, {"converged", "stopped", "failed"}, timeout=60)
        self.assertEqual(j["state"], "converged")
        self.assertLess(time.monotonic() - t0, 20.0, "the solve waited for the stuck client")
        # a reading client gets the whole log meanwhile
        ev = Stream(s, sid)
        kinds = [e[1] for e in ev.until("checks")]
        self.assertEqual(kinds[0], "model")
        ev.close()
        stuck.close()
        self.assertTrue(s.healthy())

    def test_divergence_is_reported_and_the_session_stays_usable(self):
        s = self.server
        pendulum = inline_pendulum()
        wild = re.sub(r"initial_state:.*\n", "initial_state: {q: [0.0], v: [1.0e200]}\n", pendulum)
        self.assertNotEqual(wild, pendulum)
        st, j = s.post("/api/sessions", {"problem": wild})
        self.assertEqual(st, 201, j)
        sid = j["id"]
        ev = Stream(s, sid)
        status = ev.until("status")[-1][2]
        self.assertEqual(status["state"], "diverged", status)
        s.post(f"/api/sessions/{sid}/run")
        status = ev.until("status", lambda d: d["state"] != "running")[-1][2]
        self.assertEqual(status["state"], "diverged")
        self.assertEqual(s.post(f"/api/sessions/{sid}/reset")[0], 202)
        wait_state(s, sid, {"idle"})
        st, j = s.get(f"/api/sessions/{sid}/trajectory.json")
        self.assertEqual(st, 200)
        self.assertTrue(s.healthy())
        ev.close()

    def test_session_cap_and_expiry(self):
        self.server.close()
        s = self.server = Server("--max-sessions", "2", "--session-ttl", "3")
        a, b = s.create(), s.create()
        st, j = s.post("/api/sessions", {"lesson": LESSON})
        self.assertEqual(st, 429, j)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and s.get("/api/sessions")[1]["sessions"]:
            time.sleep(0.1)
        self.assertEqual(s.get("/api/sessions")[1]["sessions"], [], "idle sessions expire")
        self.assertEqual(s.get(f"/api/sessions/{a}")[0], 404)
        st, j = s.post("/api/sessions", {"lesson": LESSON})
        self.assertEqual(st, 201)
        self.assertEqual(s.request("DELETE", f"/api/sessions/{j['id']}")[0], 200)

    def test_requests_are_logged_one_line_each_unless_quiet(self):
        s = self.server
        s.get("/api/health")
        s.post("/api/sessions", {"lesson": "no-such-lesson"})
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and not any("no-such-lesson" in l for l in s.log):
            time.sleep(0.02)
        self.assertTrue(any(re.search(r"GET /api/health 200 ", l) for l in s.log), s.log)
        err = [l for l in s.log if "POST /api/sessions 404" in l]
        self.assertEqual(len(err), 1, s.log)
        self.assertIn("error: no lesson 'no-such-lesson'", err[0])
        quiet = Server("--quiet")
        self.addCleanup(quiet.close)
        quiet.get("/api/health")
        quiet.post("/api/sessions", {"lesson": "no-such-lesson"})
        quiet.close()
        self.assertEqual([l for l in quiet.log if "/api/" in l], [], quiet.log)

    def test_shipped_problems_open_as_inline_problems(self):
        st, j = self.server.get("/api/problems")
        self.assertEqual(st, 200)
        names = [p["name"] for p in j["problems"]]
        self.assertIn("quadruped_touchdown.yaml", names)
        self.assertIn("hopper_hop.yaml", names)
        for p in j["problems"]:
            self.assertTrue(p["title"], p["name"])
            st, body = self.server.post("/api/sessions", {"problem": p["yaml"]})
            self.assertEqual(st, 201, (p["name"], body))
            self.server.request("DELETE", f"/api/sessions/{body['id']}")

    def test_matrices_a_lesson_refers_to_are_kept(self):
        # lesson 03 step 1 keeps iterations 0 and 3 (its text compares them) beside the latest 8
        s = self.server
        sid = s.create(lesson="03-forward-pass", step=1)
        ev = Stream(s, sid)
        s.post(f"/api/sessions/{sid}/run")
        ev.until("checks")
        n = s.get(f"/api/sessions/{sid}")[1]["iteration"]
        self.assertGreater(n, 12, "enough iterations for the latest 8 to have moved on")
        for it in (0, 3, n - 1):
            st, m = s.get(f"/api/sessions/{sid}/iterations/{it}")
            self.assertEqual(st, 200, (it, m))
            self.assertEqual(m["iteration"], it)
        st, m = s.get(f"/api/sessions/{sid}/iterations/1")
        self.assertEqual(st, 404, "an iteration the lesson does not refer to is not kept")
        self.assertIn("kept: 0, 3,", m["error"])
        ev.close()

    def check_figures(self, prefixes):
        # Every figure a lesson text quotes is stored in lesson.yaml; a session at the figure's
        # parameter values measures it on the iterate the learner sees, and it matches the text.
        # Returns how many figures were compared.
        s = self.server
        seen = 0
        ids = [l["id"] for l in s.get("/api/lessons")[1]["lessons"]]
        chosen = [i for i in ids if i.startswith(prefixes)]
        self.assertTrue(chosen, (prefixes, ids))
        for lesson in chosen:
            st, L = s.get(f"/api/lessons/{lesson}")
            self.assertEqual(st, 200)
            for step in L["steps"]:
                sets = []
                for f in step["figures"]:
                    self.assertIn(f["text"], step["text"], (lesson, step["number"], f["name"]))
                    if f["params"] not in sets:
                        sets.append(f["params"])
                for params in sets:
                    sid = s.create(lesson, step=step["number"], params=params)
                    ev = Stream(s, sid)
                    s.post(f"/api/sessions/{sid}/run")
                    checks = ev.until("checks")[-1][2]
                    ev.close()
                    s.request("DELETE", f"/api/sessions/{sid}")
                    mine = [f for f in checks["figures"] if f["applies"]]
                    want = [f["name"] for f in step["figures"] if f["params"] == params]
                    self.assertEqual(sorted(f["name"] for f in mine), sorted(want), (lesson, params))
                    for f in mine:
                        seen += 1
                        self.assertTrue(f["passed"], (lesson, step["number"], params, f["name"], f["detail"]))
                    for f in checks["figures"]:
                        if not f["applies"]:
                            self.assertIsNone(f["measured"], f)
        return seen

    def test_figures_of_lessons_01_to_03_are_what_the_server_measures(self):
        self.assertGreater(self.check_figures(("01-", "02-", "03-")), 60, "the texts quote their figures as data")

    def test_figures_of_lesson_04_are_what_the_server_measures(self):
        self.assertGreater(self.check_figures(("04-",)), 15)

    def test_figures_of_lesson_05_are_what_the_server_measures(self):
        self.assertGreater(self.check_figures(("05-",)), 15)

    def test_figures_of_lesson_06_are_what_the_server_measures(self):
        self.assertGreater(self.check_figures(("06-",)), 30)

    def test_figures_of_lesson_07_are_what_the_server_measures(self):
        self.assertGreater(self.check_figures(("07-",)), 20)

    def test_figures_of_lesson_08_are_what_the_server_measures(self):
        self.assertGreater(self.check_figures(("08-",)), 15)

    def test_single_formulation_streams_its_rounds(self):
        # Lesson 08 step 2 solves the squat in the single formulation: the augmented Lagrangian's
        # rounds arrive as `outer` events (API.md), each followed by a backward pass of the same
        # iteration; every iterate carries its physical consistency, which is far off early and
        # within single.tolerance (0.1 mm) at the end; the KKT of a knot is of kind "forces".
        s = self.server
        ex = api_examples()
        sid = s.create("08-formulations", step=2)
        ev = Stream(s, sid)
        s.post(f"/api/sessions/{sid}/run")
        seen = ev.until("checks")
        ev.close()
        kinds = [k for _, k, _ in seen]
        model = [d for _, k, d in seen if k == "model"][0]
        self.assertEqual(model["nu"], 5, "three torques, then the foot's (f_x, f_z)")
        self.assertEqual(model["controlNames"][3:], ["λ:foot_contact.x", "λ:foot_contact.z"])
        outers = [(i, d) for i, (_, k, d) in enumerate(seen) if k == "outer"]
        self.assertGreaterEqual(len(outers), 2, kinds)
        for i, d in outers:
            self.assertEqual(same_shape(ex["outer"], d, "outer"), [])
            nxt = seen[i + 1]
            self.assertEqual((nxt[1], nxt[2]["iteration"]), ("backward", d["iteration"]), "the next pass is on the updated problem")
            self.assertGreater(d["violation"], 1e-4)
        self.assertEqual([d["round"] for _, d in outers], list(range(1, len(outers) + 1)))
        its = [d for _, k, d in seen if k == "iteration"]
        for d in its:
            self.assertEqual(same_shape(ex["iteration"], d, "iteration"), [])
            self.assertIsInstance(d["consistencyAfter"], float)
        self.assertGreater(max(d["consistencyAfter"] for d in its), 1e-2, "early iterates let the foot slide")
        self.assertLess(its[-1]["consistencyAfter"], 1e-4)
        checks = seen[-1][2]
        self.assertTrue(checks["passed"], [r for r in checks["results"] if not r["passed"]])
        self.assertEqual(s.get(f"/api/sessions/{sid}")[1]["state"], "converged")
        st, k = s.get(f"/api/sessions/{sid}/kkt?knot=5")
        self.assertEqual(st, 200, k)
        self.assertEqual(k["kind"], "forces")
        self.assertGreater(k["forces"][1], 0.0, "the decided force pushes")
        # a hierarchical session of the same file: consistent at every iterate, no outer rounds
        hid = s.create("08-formulations", step=1)
        ev = Stream(s, hid)
        s.post(f"/api/sessions/{hid}/run")
        seen = ev.until("checks")
        ev.close()
        self.assertNotIn("outer", [k for _, k, _ in seen])
        self.assertLess(max(d["consistencyAfter"] for _, k, d in seen if k == "iteration"), 2e-4)
        self.assertEqual(s.get(f"/api/sessions/{hid}/kkt?knot=5")[1]["kind"], "contact")
        # a lesson without contacts has no consistency
        pid = s.create()
        ev = Stream(s, pid)
        s.post(f"/api/sessions/{pid}/iterate")
        it = ev.until("iteration")[-1][2]
        ev.close()
        self.assertIsNone(it["consistencyAfter"])

    def test_figures_of_lesson_09_are_what_the_server_measures(self):
        self.assertGreater(self.check_figures(("09-",)), 12)

    def test_figures_of_lesson_10_are_what_the_server_measures(self):
        self.assertGreater(self.check_figures(("10-",)), 10)

    def test_figures_of_lesson_11_are_what_the_server_measures(self):
        self.assertGreater(self.check_figures(("11-",)), 15)

    def test_figures_of_lesson_12_are_what_the_server_measures(self):
        self.assertGreater(self.check_figures(("12-",)), 15)

    def test_trajectories_carry_the_momentum_and_soles_push_at_their_centre_of_pressure(self):
        # The humanoid shifts its CoM over two soles (6d contacts with wrench cones). In its solved
        # trajectory: `momentum` = [m ċ; L_G] per state, whose linear part over the robot's mass
        # (summed here from the URDF) is the CoM's velocity, (c_k+1 − c_k)/dt for the semi-implicit
        # Euler step; and each sole's force arrow sits at its centre of pressure: on the sole (same
        # height, within its ±0.11 × ±0.06 m), and not all at the sole's origin.
        s = self.server
        urdf = open(os.path.join(CFG["source"], "assets", "robots", "humanoid.urdf")).read()
        mass = sum(float(v) for v in re.findall(r'<mass value="([0-9.eE+-]+)"', urdf))
        cone = "{type: wrench_cone, frame: %s, mu: 0.7, half_lengths: [0.1, 0.05], weight: 10.0}"
        problem = ("robot: {urdf: robots/humanoid.urdf, srdf: robots/humanoid.srdf, root: free}\n"
                   "horizon: {knots: 10, dt: 0.02}\ninitial_state: {q: half_sitting, v: zero}\n"
                   "phases:\n  - knots: 10\n    dynamics: contact\n"
                   "    contacts: [{frame: left_sole, type: 6d, gains: [0, 30]}, {frame: right_sole, type: 6d, gains: [0, 30]}]\n"
                   "    costs: [" + cone % "left_sole" + ", " + cone % "right_sole" + "]\n"
                   "costs:\n  - {type: state, reference: half_sitting}\n  - {type: control, weight: 1.0e-3}\n"
                   "  - {type: com_position, target: [0.03, 0.03, 0.7], weights: [1, 1, 0], weight: 1000.0, stage: terminal}\n"
                   "solver: {name: fddp, max_iterations: 50, initial_guess: quasi_static}\n"
                   "output: {frames: [left_sole, right_sole]}\n")
        st, j = s.post("/api/sessions", {"problem": problem})
        self.assertEqual(st, 201, j)
        sid = j["id"]
        s.post(f"/api/sessions/{sid}/run")
        wait_state(s, sid, {"converged"})
        st, tr = s.get(f"/api/sessions/{sid}/trajectory.json")
        self.assertEqual(st, 200, tr)
        n, dt = tr["knots"], tr["dt"]
        h, com = tr["momentum"], tr["com"]
        self.assertEqual((len(h), len(h[0])), (n, 6))
        worst, scale = 0.0, 0.0
        for k in range(n - 1):
            for a in range(3):
                cdot = (com[k + 1][a] - com[k][a]) / dt
                worst = max(worst, abs(h[k + 1][a] - mass * cdot))
                scale = max(scale, abs(h[k + 1][a]))
        self.assertGreater(scale, 0.05, "the CoM moves: the linear momentum is not zero")
        self.assertLess(worst, 0.02 * scale, (worst, scale))
        moved = 0
        for k in range(n - 1):
            for c in tr["contacts"][k]:
                sole = tr["frames"][c["frame"]][k]
                d = [c["position"][a] - sole[a] for a in range(3)]
                self.assertLess(abs(d[2]), 1e-6, (k, c, sole))
                self.assertLessEqual(abs(d[0]), 0.11, (k, c))
                self.assertLessEqual(abs(d[1]), 0.06, (k, c))
                moved += math.hypot(d[0], d[1]) > 1e-3
        self.assertGreater(moved, 0, "every arrow at the sole's origin: no centre of pressure")

    def test_a_parameter_change_sends_the_new_phases(self):
        # Lesson 11's mu slider: the `initial` event after the change carries the phases with the
        # friction coefficient the cones are drawn with.
        s = self.server
        sid = s.create("11-quadruped-gaits", step=1)
        ev = Stream(s, sid)
        first = ev.until("initial")
        mus = {m for ph in first[-1][2]["phases"] for m in ph["friction"].values()}
        self.assertEqual(mus, {0.7})
        st, j = s.request("PATCH", f"/api/sessions/{sid}/params", {"params": {"mu": 0.2}})
        self.assertIn(st, (200, 202), j)
        again = ev.until("initial")
        ev.close()
        data = again[-1][2]
        self.assertEqual(data["reason"], "params")
        mus = {m for ph in data["phases"] for m in ph["friction"].values()}
        self.assertEqual(mus, {0.2})
        self.assertEqual(sum(ph["knots"] for ph in data["phases"]), 70)

    def kkt_after_solve(self, step, knot):
        s = self.server
        sid = s.create("06-gauss-kkt", step=step)
        s.post(f"/api/sessions/{sid}/run")
        wait_state(s, sid, {"converged", "stopped"})
        st, k = s.get(f"/api/sessions/{sid}/kkt?knot={knot}")
        self.assertEqual(st, 200, k)
        return sid, k

    def assert_kkt_consistent(self, k):
        # The block structure [M Jᵀ; J 0] and K · unknown = rhs, recomputed here from the numbers sent.
        nv, nc = k["nv"], k["nc"]
        K, x, b = k["K"], k["unknown"], k["rhs"]
        self.assertEqual((len(K), len(K[0]), len(x), len(b)), (nv + nc,) * 4)
        for i in range(nv + nc):
            for j in range(nv + nc):
                self.assertAlmostEqual(K[i][j], K[j][i], delta=1e-9 * (1 + abs(K[i][j])))
                if i >= nv and j >= nv:
                    self.assertEqual(K[i][j], 0.0)
        for i in range(nv + nc):
            r = sum(K[i][j] * x[j] for j in range(nv + nc)) - b[i]
            self.assertLess(abs(r), 1e-6 * (1 + abs(b[i])), (i, r))
        self.assertEqual(len(k["unknownNames"]), nv + nc)
        self.assertEqual(len(k["rhsNames"]), nv + nc)
        self.assertEqual(len(k["rowNames"]), nc)

    def test_kkt_of_a_knot_is_the_system_lesson_06_draws(self):
        s = self.server
        sid, k = self.kkt_after_solve(1, 20)
        self.assertEqual((k["kind"], k["knot"], k["nv"], k["nc"], k["rank"], k["ok"]), ("contact", 20, 6, 2, 2, True))
        self.assert_kkt_consistent(k)
        self.assertEqual(k["rowNames"], ["foot_contact.x", "foot_contact.z"])
        self.assertTrue(k["unknownNames"][0].startswith("v̇:") and k["unknownNames"][6].startswith("−λ:"), k["unknownNames"])
        # −λ in the unknown: the floor pushes up with the weight (7.8 kg · 9.81 m/s²).
        self.assertAlmostEqual(-k["unknown"][7], 7.8 * 9.81, delta=0.05)
        self.assertAlmostEqual(k["forces"][1], 7.8 * 9.81, delta=0.05)
        self.assertEqual(s.get("/api/lessons/06-gauss-kkt")[1]["steps"][0]["view"], {"panel": "kkt", "knot": 20})
        # Bad knots are clear errors.
        for q, code in (("knot=abc", 400), ("knot=-1", 400), ("knot=40", 404), ("knot=99999999999999999999", 400), ("", 400)):
            st, j = s.get(f"/api/sessions/{sid}/kkt?{q}")
            self.assertEqual(st, code, (q, j))
            self.assertIn("knot", j["error"])
        self.assertEqual(s.get("/api/sessions/nope/kkt?knot=0")[0], 404)

    def test_kkt_of_a_redundant_foot_and_of_a_loop_closure(self):
        _, k = self.kkt_after_solve(2, 20)
        self.assertEqual((k["nc"], k["rank"], k["damping"]), (4, 3, 1e-6))
        self.assertLess(abs(k["delassusEigenvalues"][0]), 1e-12)
        self.assertGreater(k["delassusEigenvalues"][1], 1e-6)
        _, k = self.kkt_after_solve(3, 50)
        self.assertEqual((k["nv"], k["nc"], k["rank"]), (3, 2, 2))
        self.assertEqual(k["contacts"], [{"name": "coupler_end–rocker_end", "type": "planar", "loop": True, "row": 0, "dim": 2}])
        self.assert_kkt_consistent(k)

    def test_kkt_of_a_free_knot_and_of_an_impulse_knot(self):
        # Lesson 07's drop: knot 5 falls freely (no rows: K = M), knot 10 is the impact.
        s = self.server
        sid = s.create("07-nonsmooth", step=1)
        s.post(f"/api/sessions/{sid}/run")
        wait_state(s, sid, {"converged", "stopped"})
        st, k = s.get(f"/api/sessions/{sid}/kkt?knot=5")
        self.assertEqual(st, 200, k)
        self.assertEqual((k["kind"], k["nc"], k["rank"], k["delassus"], k["rowNames"]), ("free", 0, 0, [], []))
        self.assert_kkt_consistent(k)
        st, k = s.get(f"/api/sessions/{sid}/kkt?knot=10")
        self.assertEqual(st, 200, k)
        self.assertEqual((k["kind"], k["nc"]), ("impulse", 2))
        self.assertTrue(k["unknownNames"][0].startswith("v⁺:") and k["unknownNames"][-1].startswith("−Λ:"), k["unknownNames"])
        self.assert_kkt_consistent(k)
        # the impulse pushes up (Λ_z > 0) and the foot's velocity after it is zero: J v⁺ = 0
        self.assertGreater(k["forces"][1], 0.5)

    def test_every_lesson_has_its_figures_test(self):
        ids = [l["id"] for l in self.server.get("/api/lessons")[1]["lessons"]]
        covered = ("01-", "02-", "03-", "04-", "05-", "06-", "07-", "08-", "09-", "10-", "11-", "12-")
        self.assertEqual([i for i in ids if not i.startswith(covered)], [],
                         "a new lesson needs a test_figures_of_lesson_NN case here")

    def test_a_closed_tab_ends_its_session_after_the_grace_period(self):
        self.server.close()
        s = self.server = Server("--session-grace", "1.5", "--session-ttl", "600")
        never = s.create()      # commands before any stream: kept (the TTL applies)
        s.post(f"/api/sessions/{never}/iterate")
        tab = s.create()
        ev = Stream(s, tab)
        ev.until("status")
        time.sleep(2.5)         # an open stream keeps it however long
        self.assertEqual(s.get(f"/api/sessions/{tab}")[0], 200)
        ev.close()              # the tab closes
        back = s.create()       # a stream that reconnects within the grace resumes
        ev2 = Stream(s, back)
        first = ev2.until("status")
        last_id = first[-1][0]
        ev2.close()
        time.sleep(0.5)
        ev3 = Stream(s, back, last=last_id)
        s.post(f"/api/sessions/{back}/iterate")
        got = ev3.until("iteration")
        self.assertGreater(int(got[0][0]), int(last_id), "resumed after the last event seen")
        # (the list does not count as a request to the sessions; a GET of one would)
        listed = lambda: [x["id"] for x in s.get("/api/sessions")[1]["sessions"]]
        deadline = time.monotonic() + 20
        while time.monotonic() < deadline and tab in listed():
            time.sleep(0.1)
        self.assertNotIn(tab, listed(), "the closed tab's session ended")
        self.assertEqual(s.get(f"/api/sessions/{tab}")[0], 404)
        self.assertEqual(s.get(f"/api/sessions/{back}")[0], 200, "the reconnected stream keeps its session")
        self.assertEqual(s.get(f"/api/sessions/{never}")[0], 200, "a session without a stream yet is kept")
        ev3.close()

    def test_goals_names_impulses_and_kept_matrices_for_the_viewer(self):
        s = self.server
        # the two-link pendulum's tip target; lesson 01's point-mass target moves with its parameter
        sid = s.create("03-forward-pass", step=2)
        ev = Stream(s, sid)
        model = ev.until("model")[-1][2]
        self.assertEqual(model["stateNames"], ["q:joint1", "q:joint2", "v:joint1", "v:joint2"])
        self.assertEqual(model["controlNames"], ["u:joint1", "u:joint2"])
        points = [g for g in model["goals"] if g["kind"] == "point"]
        self.assertEqual([(g["frame"], g["stage"], g["position"]) for g in points],
                         [("tip", "running", [0.0, 0.0, 2.0]), ("tip", "terminal", [0.0, 0.0, 2.0])])
        s.post(f"/api/sessions/{sid}/run")
        backs = ev.until("checks")
        kept = [d["matricesKept"] for _, k, d in backs if k == "backward"]
        ev.close()
        last = kept[-1]
        self.assertEqual(last, sorted(last))
        for it in last:
            self.assertEqual(s.get(f"/api/sessions/{sid}/iterations/{it}?knot=0")[0], 200, it)
        sid = s.create("01-bellman")
        ev = Stream(s, sid)
        g0 = [g for g in ev.until("model")[-1][2]["goals"] if g["stage"] == "terminal"][0]
        self.assertEqual(g0["kind"], "posture")
        self.assertAlmostEqual(g0["placements"][0][0], 1.0)
        st, _ = s.request("PATCH", f"/api/sessions/{sid}/params", {"params": {"target": 2.0}})
        self.assertEqual(st, 200)
        init = ev.until("initial", lambda d: d.get("reason") == "params")[-1][2]
        g1 = [g for g in init["goals"] if g["stage"] == "terminal"][0]
        self.assertAlmostEqual(g1["placements"][0][0], 2.0, msg="the goal follows the target parameter")
        ev.close()
        # a goal's frame is in the trajectories even when it is not an output frame (the hopper's
        # apex target is on the torso)
        st, probs = s.get("/api/problems")
        hop = [p["yaml"] for p in probs["problems"] if p["name"] == "hopper_hop.yaml"][0]
        st, j = s.post("/api/sessions", {"problem": hop})
        ev = Stream(s, j["id"])
        m = ev.until("model")[-1][2]
        init = ev.until("initial")[-1][2]
        ev.close()
        self.assertIn("torso", m["frames"])
        self.assertEqual(len(init["trajectory"]["frames"]["torso"]), init["trajectory"]["knots"])
        # impulses at the quadruped's touch-down knot, with the impulse's vertical part pushing up
        yaml = [p["yaml"] for p in probs["problems"] if p["name"] == "quadruped_touchdown.yaml"][0]
        st, j = s.post("/api/sessions", {"problem": yaml})
        ev = Stream(s, j["id"])
        s.post(f"/api/sessions/{j['id']}/run")
        it = [d for _, k, d in ev.until("checks") if k == "iteration" and d["accepted"]][-1]
        imp = [c for k in it["trajectory"]["contacts"] for c in k if "impulse" in c]
        self.assertTrue(imp, "an impulse knot carries impulses")
        for c in imp:
            self.assertNotIn("force", c)
            self.assertGreater(c["impulse"][2], 0.0, c)
        ev.close()

    def test_choice_parameters_take_names_or_indices(self):
        s = self.server
        st, L = s.get("/api/lessons/04-underactuation")
        self.assertEqual(st, 200)
        solver = [p for p in L["steps"][1]["parameters"] if p["name"] == "solver"][0]
        self.assertEqual(solver["choices"], ["box-fddp", "fddp"])
        self.assertEqual((solver["default"], solver["min"], solver["max"]), (0, 0, 1))
        st, j = s.post("/api/sessions", {"lesson": "04-underactuation", "step": 2, "params": {"solver": "fddp"}})
        self.assertEqual(st, 201, j)
        self.assertEqual(j["params"]["solver"], 1)
        ev = Stream(s, j["id"])
        self.assertEqual(ev.until("model")[-1][2]["solver"], "fddp")
        ev.close()
        st, e = s.post("/api/sessions", {"lesson": "04-underactuation", "step": 2, "params": {"solver": "ilqr"}})
        self.assertEqual(st, 400, e)
        self.assertEqual(e["field"], "params.solver")
        self.assertIn("box-fddp, fddp", e["error"])
        st, e = s.request("PATCH", f"/api/sessions/{j['id']}/params", {"params": {"solver": "box-fddp"}})
        self.assertEqual(st, 200, e)
        self.assertEqual(e["params"]["solver"], 0)
        st, e = s.request("PATCH", f"/api/sessions/{j['id']}/params", {"params": {"solver": 0.5}})
        self.assertEqual(st, 400, e)

    def test_trajectory_budget_drops_the_oldest_iteration_trajectories(self):
        # With a 0.05 MiB budget a 100-knot pendulum keeps only its latest few trajectories; the
        # newest iteration always has its own, initial keeps its, and the count of events is whole.
        self.server.close()
        s = self.server = Server("--trajectory-budget", "0.05")
        sid = s.create(LESSON, step=1)
        ev = Stream(s, sid)
        s.post(f"/api/sessions/{sid}/run")
        seen = ev.until("checks")
        ev.close()
        its = [d for _, k, d in seen if k == "iteration"]
        self.assertGreater(len(its), 100)
        self.assertIsNotNone(its[-1]["trajectory"], "the newest iteration keeps its trajectory")
        # a client that connects now reads the log as it is stored
        late = Stream(s, sid)
        stored = late.until("checks")
        late.close()
        sits = [d for _, k, d in stored if k == "iteration"]
        self.assertEqual([d["iteration"] for d in sits], [d["iteration"] for d in its])
        kept = [d["iteration"] for d in sits if d["trajectory"] is not None]
        self.assertIn(sits[-1]["iteration"], kept)
        self.assertLess(len(kept), 20, "the budget holds only the latest few")
        self.assertEqual(kept, list(range(kept[0], kept[0] + len(kept))), "the oldest lose theirs first")
        init = [d for _, k, d in stored if k == "initial"][0]
        self.assertIsNotNone(init["trajectory"])
        trials = [d for _, k, d in stored if k == "trial" and d["trajectory"] is not None]
        self.assertLess(len(trials), 20)

    def test_paths_outside_the_servers_folders_are_refused_unopened(self):
        s = self.server
        for urdf in ("/etc/passwd", "/etc/no-such-file.urdf", "../../../etc/passwd", "robots/../../README.md"):
            y = (f"robot: {{urdf: {urdf}}}\nhorizon: {{knots: 10, dt: 0.01}}\n"
                 "initial_state: {q: [0.0], v: [0.0]}\ncosts: [{type: control, weight: 1.0}]\n")
            st, e = s.post("/api/sessions", {"problem": y})
            self.assertEqual(st, 400, (urdf, e))
            self.assertEqual(e["field"], "robot.urdf")
            self.assertIn("only under its asset, lesson and --allow folders", e["error"])
        # the same answer whether the file exists or not: nothing tells a client what is there
        a = s.post("/api/sessions", {"problem": "robot: {urdf: /etc/passwd}\nhorizon: {knots: 10, dt: 0.01}\n"
                                                "initial_state: {q: [0.0], v: [0.0]}\ncosts: [{type: control}]\n"})[1]
        b = s.post("/api/sessions", {"problem": "robot: {urdf: /etc/nothing-here}\nhorizon: {knots: 10, dt: 0.01}\n"
                                                "initial_state: {q: [0.0], v: [0.0]}\ncosts: [{type: control}]\n"})[1]
        self.assertEqual(a, b)
        # --allow adds a folder
        with tempfile.TemporaryDirectory() as d:
            shutil.copy(os.path.join(CFG["source"], "assets", "robots", "pendulum.urdf"), d)
            y = (f"robot: {{urdf: {d}/pendulum.urdf}}\nhorizon: {{knots: 10, dt: 0.01}}\n"
                 "initial_state: {q: [0.0], v: [0.0]}\ncosts: [{type: control, weight: 1.0}]\n")
            self.assertEqual(s.post("/api/sessions", {"problem": y})[0], 400)
            other = Server("--allow", d)
            try:
                st, j = other.post("/api/sessions", {"problem": y})
                self.assertEqual(st, 201, j)
            finally:
                other.close()

    def test_dns_rebinding_and_foreign_origins_are_refused_on_loopback(self):
        s = self.server
        st, e = s.request("GET", "/api/health", headers={"Host": "evil.example:%d" % s.port})
        self.assertEqual(st, 403, e)
        self.assertEqual(e["field"], "Host")
        st, e = s.request("GET", "/api/health", headers={"Host": "127.0.0.1:1"})
        self.assertEqual(st, 403, "another port is another origin")
        for host in ("127.0.0.1:%d" % s.port, "localhost:%d" % s.port):
            self.assertEqual(s.request("GET", "/api/health", headers={"Host": host})[0], 200, host)
        st, e = s.request("POST", "/api/sessions", {"lesson": LESSON}, headers={"Origin": "https://evil.example"})
        self.assertEqual(st, 403, e)
        self.assertEqual(e["field"], "Origin")
        st, j = s.request("POST", "/api/sessions", {"lesson": LESSON},
                          headers={"Origin": "http://127.0.0.1:%d" % s.port})
        self.assertEqual(st, 201, j)
        self.assertEqual(s.request("GET", "/", headers={"Host": "evil.example"})[0], 403, "the viewer's files too")

    def test_off_loopback_every_api_request_needs_the_token(self):
        self.server.close()
        s = self.server = Server("--host", "0.0.0.0", "--token", "0123456789abcdef0123")
        self.assertTrue(s.wait_log("?token=0123456789abcdef0123"), s.log)
        st, e = s.get("/api/health")
        self.assertEqual(st, 401, e)
        self.assertEqual(e["field"], "token")
        self.assertEqual(s.request("GET", "/api/health", headers={"Authorization": "Bearer wrong-token-000000"})[0], 401)
        auth = {"Authorization": "Bearer 0123456789abcdef0123"}
        self.assertEqual(s.request("GET", "/api/health", headers=auth)[0], 200)
        st, j = s.request("POST", "/api/sessions", {"lesson": LESSON}, headers=auth)
        self.assertEqual(st, 201, j)
        self.assertEqual(s.get("/api/lessons?token=0123456789abcdef0123")[0], 200, "?token= for an EventSource")
        self.assertEqual(s.get(f"/api/sessions/{j['id']}/events")[0], 401, "streams too")
        self.assertIn(s.get("/")[0], (200, 404), "the viewer's files need no token")
        # a generated token when none is given
        other = Server("--host", "0.0.0.0")
        try:
            line = [other.wait_log("?token=")]
            self.assertTrue(line[0], other.log)
            token = re.search(r"token=([0-9a-f]{32})", line[0]).group(1)
            self.assertEqual(other.request("GET", "/api/health", headers={"Authorization": "Bearer " + token})[0], 200)
        finally:
            other.close()

    def test_off_loopback_each_client_holds_a_bounded_number_of_sessions(self):
        # A classroom server: one client (one address) may hold --max-sessions-per-client sessions;
        # the next is a 429 naming the flag, and deleting one frees its place.
        self.server.close()
        token = "0123456789abcdef0123"
        s = self.server = Server("--host", "0.0.0.0", "--token", token, "--max-sessions-per-client", "2")
        auth = {"Authorization": "Bearer " + token}
        made = []
        for _ in range(2):
            st, j = s.request("POST", "/api/sessions", {"lesson": LESSON}, headers=auth)
            self.assertEqual(st, 201, j)
            made.append(j["id"])
        st, j = s.request("POST", "/api/sessions", {"lesson": LESSON}, headers=auth)
        self.assertEqual(st, 429, j)
        self.assertIn("--max-sessions-per-client", j["error"])
        self.assertEqual(s.request("DELETE", f"/api/sessions/{made[0]}", headers=auth)[0], 200)
        st, j = s.request("POST", "/api/sessions", {"lesson": LESSON}, headers=auth)
        self.assertEqual(st, 201, j)
        # on loopback the per-client cap does not apply (one user's tabs share 127.0.0.1)
        local = Server("--max-sessions-per-client", "1")
        try:
            for _ in range(3):
                self.assertEqual(local.post("/api/sessions", {"lesson": LESSON})[0], 201)
        finally:
            local.close()

    def test_nesting_is_bounded_while_parsing(self):
        s = self.server
        for body in ('{"lesson": ' + "[" * 500000 + "]" * 500000 + "}",
                     '{"lesson": "02-backward-pass", "params": ' + '{"a": ' * 100000 + "1" + "}" * 100000 + "}",
                     "[" * 500000):
            t0 = time.monotonic()
            st, e = s.request("POST", "/api/sessions", raw=body)
            self.assertEqual(st, 400, e)
            self.assertEqual(e["field"], "body")
            self.assertIn("more than 64 levels", e["error"])
            self.assertLess(time.monotonic() - t0, 5.0)
        y = "robot: " + "{a: " * 200 + "1" + "}" * 200 + "\n"
        st, e = s.post("/api/sessions", {"problem": y})
        self.assertEqual(st, 400, e)
        self.assertIn("may nest at most 64", e["error"])
        self.assertEqual(e["field"], "problem", "an error of the file as a whole names the problem")
        st, e = s.post("/api/sessions", {"problem": "robot: {urdf: robots/pendulum.urdf}\n---\nhorizon: {knots: 5}\n"})
        self.assertEqual(st, 400, e)
        self.assertIn("a second YAML document", e["error"])
        # found by fuzz_problem: yaml-cpp's LoadAll looped for ever (and ate the memory) on a
        # document that starts with a ','; the inline problem of one request took a worker for good
        for text in (",", "# a comment\n,", '"x"\n,'):
            t0 = time.monotonic()
            st, e = s.post("/api/sessions", {"problem": text})
            self.assertEqual(st, 400, e)
            self.assertIn("stray ','", e["error"])
            self.assertLess(time.monotonic() - t0, 5.0)
        st, e = s.post("/api/sessions", {"lesson": "02-backward-pass", "params": {"tip_weight": [1] * 100000}})
        self.assertEqual(st, 400, e)
        self.assertLess(len(e["error"]), 300, "an echo of the input is bounded")
        self.assertTrue(s.healthy())

    def test_a_session_that_would_take_gigabytes_is_refused_before_it_is_built(self):
        s = self.server
        hum = (f"robot: {{urdf: robots/humanoid.urdf, srdf: robots/humanoid.srdf, root: free}}\n"
               "horizon: {knots: KNOTS, dt: 0.01}\ninitial_state: {q: half_sitting, v: zero}\n"
               "costs: [{type: control, weight: 0.001}]\nsolver: {name: fddp, max_iterations: 1}\n")
        t0 = time.monotonic()
        st, e = s.post("/api/sessions", {"problem": hum.replace("KNOTS", "5000")})
        self.assertEqual(st, 400, e)
        self.assertEqual(e["field"], "horizon.knots")
        self.assertIn("nv = 25", e["error"])
        self.assertIn("--max-session-mb", e["error"])
        self.assertLess(time.monotonic() - t0, 5.0, "refused before anything of size nv² per knot")
        st, j = s.post("/api/sessions", {"problem": hum.replace("KNOTS", "200")})
        self.assertEqual(st, 201, j)
        s.request("DELETE", f"/api/sessions/{j['id']}")

    def test_session_cap_holds_under_concurrent_creation(self):
        # 80 creations at once against a cap of 32: exactly 32 sessions, the others 429
        self.server.close()
        s = self.server = Server("--max-sessions", "32", "--threads", "128", "--max-streams", "8")
        results = []
        lock = threading.Lock()

        def create():
            st, _ = s.post("/api/sessions", {"lesson": LESSON})
            with lock:
                results.append(st)

        threads = [threading.Thread(target=create) for _ in range(80)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(sorted(set(results)), [201, 429], results)
        self.assertEqual(results.count(201), 32)
        self.assertEqual(len(s.get("/api/sessions")[1]["sessions"]), 32)

    def test_problem_file_is_a_session(self):
        self.server.close()
        problem = os.path.join(CFG["source"], "assets", "problems", "arm_reach.yaml")
        s = self.server = Server("--problem", problem)
        lessons = s.get("/api/lessons")[1]["lessons"]
        self.assertIn("problem", [l["id"] for l in lessons])
        sessions = s.get("/api/sessions")[1]["sessions"]
        self.assertEqual([x["lesson"] for x in sessions], ["problem"])
        sid = sessions[0]["id"]
        ev = Stream(s, sid)
        s.post(f"/api/sessions/{sid}/run")
        ev.until("checks")
        j = s.get(f"/api/sessions/{sid}")[1]
        self.assertEqual(j["state"], "converged")
        ev.close()
        # a broken problem file stops the server before it listens, with exit code 2
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("robot: {urdf: nowhere.urdf}\n")
        p = subprocess.run([CFG["sandbox"], "serve", "--port", "0", "--problem", f.name],
                           capture_output=True, text=True, timeout=30)
        os.unlink(f.name)
        self.assertEqual(p.returncode, 2)
        self.assertIn("horizon", p.stderr + p.stdout)

    def test_meshes_are_served_from_the_package_path(self):
        shared = os.path.abspath(os.path.join(CFG["source"], "..", "shared"))
        urdf = os.path.join(shared, "robots", "solo_description", "robots", "solo12.urdf")
        if not os.path.exists(urdf):
            self.skipTest("../shared/robots is absent")
        self.server.close()
        os.environ["MCOP_PACKAGE_DIRS"] = f"example-robot-data={shared}"
        try:
            s = self.server = Server()
        finally:
            del os.environ["MCOP_PACKAGE_DIRS"]
        problem = (f"robot: {{urdf: {urdf}, root: free}}\n"
                   "horizon: {knots: 5, dt: 0.01}\n"
                   "initial_state: {q: neutral, v: zero}\n"
                   "costs:\n  - {type: control, weight: 0.001, stage: running}\n"
                   "solver: {name: fddp, max_iterations: 2}\n")
        st, j = s.post("/api/sessions", {"problem": problem})
        self.assertEqual(st, 201, j)
        ev = Stream(s, j["id"])
        model = ev.next()[2]
        ev.close()
        meshes = [v for v in model["visuals"] if v["shape"] == "mesh"]
        self.assertTrue(meshes, "solo12's visuals are meshes")
        self.assertTrue(all(v["meshUrl"] for v in meshes), "every resolved mesh has a URL")
        st, body = s.get(meshes[0]["meshUrl"])
        self.assertEqual(st, 200)
        stls = []
        for root, _, files in os.walk(os.path.join(shared, "robots", "solo_description", "meshes")):
            stls += [os.path.join(root, f) for f in files if f.endswith(".stl")]
        self.assertIn(body, [open(f, "rb").read() for f in stls], "the bytes of one of solo12's mesh files")

    def test_help_and_bad_flags(self):
        for cmd in ("inspect", "solve", "list", "run"):
            p = subprocess.run([CFG["sandbox"], cmd, "--help"], capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, cmd)
            self.assertIn("usage: sandbox " + cmd, p.stdout)
        p = subprocess.run([CFG["sandbox"], "serve", "--help"], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0)
        self.assertIn("--port", p.stdout)
        p = subprocess.run([CFG["sandbox"], "serve", "--port", "70000"], capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("--port", p.stderr)


def main():
    return run_cases(ServerTest, CFG, ('sandbox', 'source'))


if __name__ == "__main__":
    sys.exit(main())
