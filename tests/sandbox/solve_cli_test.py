#!/usr/bin/env python3
"""CLI tests of `sandbox solve`, run as a subprocess (standard library only).

usage: solve_cli_test.py --sandbox BIN --source DIR [CASE ...]
       solve_cli_test.py --list

Each CASE is a test method name without its `test_` prefix; CTest registers one test per case
(tests/sandbox/CMakeLists.txt reads them with --list).
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from python_cases import run_cases  # noqa: E402

CFG = {}


def run(*args):
    """Runs `sandbox solve ARGS`; returns (exit code, stdout, stderr)."""
    p = subprocess.run([CFG["sandbox"], "solve", *args], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def problem(name):
    return os.path.join(CFG["source"], "assets", "problems", name)


def arm7():
    return os.path.join(CFG["source"], "assets", "robots", "arm7.urdf")


class SolveCli(unittest.TestCase):
    def write(self, text):
        f = tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False)
        f.write(text)
        f.close()
        self.addCleanup(os.unlink, f.name)
        return f.name

    def test_non_finite_values_are_reported_with_their_knot(self):
        src = open(problem("offset_pendulum_swingup.yaml")).read().replace("../robots", os.path.join(CFG["source"], "assets", "robots"))
        # v0 = 1e200 overflows at the first knot: exit 1, the knot and the quantity on stderr
        bad = self.write(src.replace("v: [0.0, 0.0]", "v: [1e200, 0.0]"))
        code, out, err = run(bad)
        self.assertEqual(code, 1, err)
        self.assertRegex(err, r"not converged: a value is not finite: knot \d+: \w[\w, ()]* is not finite")
        code, out, err = run(bad, "--json")
        self.assertEqual(code, 1, err)
        st = json.loads(out)["status"]
        self.assertFalse(st["finite"])
        self.assertIsInstance(st["knot"], int)
        self.assertTrue(st["quantity"])
        # an absurd time step is refused up front (exit 2, the key and the limit)
        code, out, err = run(self.write(src.replace("dt: 0.02", "dt: 1e308")))
        self.assertEqual(code, 2, err)
        self.assertIn("horizon.dt: must be at most 1 s", err)
        code, out, err = run(self.write(src.replace("weight: 0.01, stage: running}", "weight: 1e300, stage: running}", 1)))
        self.assertEqual(code, 2, err)
        self.assertIn("at most 1e12", err)
        # a converged solve says so, and exits 0
        code, out, err = run(problem("offset_pendulum_swingup.yaml"), "--json")
        self.assertEqual(code, 0, err)
        self.assertEqual(json.loads(out)["status"], {"converged": True, "finite": True, "reason": ""})

    def test_limits_of_what_is_read(self):
        # nesting refused by a scan before the YAML parser, quickly, with the limit named
        deep = self.write("robot: " + "[" * 400000 + "]" * 400000 + "\n")
        t0 = time.monotonic()
        code, out, err = run(deep)
        self.assertEqual(code, 2, err)
        self.assertIn("may nest at most 64", err)
        self.assertLess(time.monotonic() - t0, 5.0)
        block = self.write("a:\n" + "".join(" " * i + "b:\n" for i in range(1, 100)))
        code, out, err = run(block)
        self.assertEqual(code, 2, err)
        self.assertIn("may nest at most 64", err)
        # only regular files: a device, a folder
        for path in ("/dev/zero", tempfile.gettempdir()):
            code, out, err = run(path)
            self.assertEqual(code, 2, (path, err))
            self.assertIn("not a regular file", err)
        # a URDF path that is a device, named in the problem
        dev = self.write("robot: {urdf: /dev/zero}\nhorizon: {knots: 5, dt: 0.01}\n"
                         "initial_state: {q: neutral, v: zero}\ncosts: [{type: control}]\n")
        code, out, err = run(dev)
        self.assertEqual(code, 2, err)
        self.assertIn("not a regular file", err)

    def test_a_gait_expands_to_a_problem_file_that_solves_bit_for_bit_alike(self):
        # The gait block written out as phases (--expand) is a problem file; solving it gives the
        # same JSON (xs, us, cost, frames) to the last digit as solving the file with the gait.
        src = problem("quadruped_trot.yaml")
        code, expanded, err = run(src, "--expand")
        self.assertEqual(code, 0, err)
        self.assertNotIn("gait:", expanded)
        self.assertEqual(expanded.count("  - knots:"), 69)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "trot_expanded.yaml")
            with open(path, "w") as f:
                f.write(expanded)
            a = run(src, "--json")
            b = run(path, "--json")
        self.assertEqual((a[0], b[0]), (0, 0), a[2] + b[2])
        self.assertEqual(a[1], b[1], "the expanded file solves differently")
        r = json.loads(a[1])
        self.assertTrue(r["converged"])
        self.assertGreater(r["xs"][-1][0], 0.09, "the base advances by the steps taken")
        # a gait that ends in the air is refused with its key
        text = open(src).read().replace("name: trot", "sequence: [{knots: 90, swing: [LF]}]").replace(
            "../robots", os.path.join(CFG["source"], "assets", "robots"))
        for k in ("steps:", "step_knots:", "support_knots:", "step_length:", "step_height:"):
            text = "\n".join(l for l in text.split("\n") if not l.strip().startswith(k))
        code, _, err = run(self.write(text), "--expand")
        self.assertEqual(code, 2, err)
        self.assertIn("gait.sequence", err)
        self.assertIn("support step", err)

    def test_lesson_11s_gait_expands_with_its_com_and_landing_costs_bit_for_bit(self):
        # Lesson 11's trot: com_weight, impulse_weight and no horizon.knots (the gait's sum). The
        # expanded file carries a com_position cost per phase and a `stage: impulse` contact_force
        # per landing frame, and solves to the same JSON.
        src = os.path.join(CFG["source"], "lessons", "11-quadruped-gaits", "gait.yaml")
        code, expanded, err = run(src, "--expand")
        self.assertEqual(code, 0, err)
        self.assertIn("knots: 70,", expanded.replace("knots: 70}", "knots: 70,"))
        self.assertEqual(expanded.count("type: com_position"), expanded.count("  - knots:"))
        self.assertEqual(expanded.count("stage: impulse"), 8)  # 4 touch-downs of 2 feet
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "gait_expanded.yaml")
            with open(path, "w") as f:
                f.write(expanded)
            a = run(src, "--json")
            b = run(path, "--json")
        self.assertEqual((a[0], b[0]), (0, 0), a[2] + b[2])
        self.assertEqual(a[1], b[1], "the expanded file solves differently")
        self.assertTrue(json.loads(a[1])["converged"])

    def test_arm_reach_converges_within_1cm(self):
        code, out, err = run(problem("arm_reach.yaml"), "--json")
        self.assertEqual(code, 0, err)
        r = json.loads(out)  # exactly one JSON object on stdout
        for key in ("converged", "iterations", "cost", "stop", "xs", "us", "frames"):
            self.assertIn(key, r)
        self.assertTrue(r["converged"], err)
        self.assertEqual(len(r["xs"]), 101)
        self.assertEqual(len(r["us"]), 100)
        self.assertEqual(len(r["frames"]["tool"]), 101)
        self.assertLess(math.dist(r["frames"]["tool"][-1], [0.4, 0.0, 0.4]), 0.01)
        self.assertIn("iter", err)  # the verbose table went to stderr

    def test_quadruped_touchdown_with_impulse(self):
        code, out, err = run(problem("quadruped_touchdown.yaml"), "--json")
        self.assertEqual(code, 0, err)
        r = json.loads(out)
        self.assertTrue(r["converged"], err)
        # 50 knots + 1 impulse knot where the four feet touch down (nu 0: an empty control).
        self.assertEqual(len(r["us"]), 51)
        self.assertEqual(len(r["xs"]), 52)
        self.assertEqual(len(r["frames"]["FL_FOOT"]), 52)
        self.assertEqual(r["us"][10], [])
        # Plastic impact: the state after the impulse knot has zero foot velocity, so from then on
        # the foot stays where it touched down (up to the Euler drift of the contact constraint).
        foot = r["frames"]["FL_FOOT"]
        self.assertLess(math.dist(foot[11], foot[-1]), 0.01)
        self.assertGreater(foot[0][2] - foot[10][2], 0.03)  # it fell before touching down

    def test_every_solver_reaches_the_target(self):
        text = open(problem("arm_reach.yaml")).read().replace(
            "../robots/arm7.urdf", arm7())
        for name in ("ddp", "box-fddp"):
            path = self.write(text.replace("name: fddp", "name: " + name))
            code, out, err = run(path, "--json")
            self.assertEqual(code, 0, err)
            r = json.loads(out)
            self.assertTrue(r["converged"], name)
            self.assertLess(math.dist(r["frames"]["tool"][-1], [0.4, 0.0, 0.4]), 0.01, name)

    def test_max_iter_limits_iterations(self):
        code, out, err = run(problem("arm_reach.yaml"), "--json", "--max-iter", "2")
        self.assertEqual(code, 0, err)
        r = json.loads(out)
        self.assertFalse(r["converged"])
        self.assertLessEqual(r["iterations"], 2)

    def test_table_on_stdout_without_json(self):
        code, out, err = run(problem("arm_reach.yaml"), "--max-iter", "1")
        self.assertEqual(code, 0, err)
        self.assertIn("iter", out)

    def test_unknown_frame_exits_2_with_key_and_line(self):
        path = self.write("robot: {urdf: %s}\nhorizon: {knots: 10, dt: 0.01}\ncosts:\n"
                          "  - {type: state}\n"
                          "  - {type: frame_translation, frame: tol, target: [0, 0, 1]}\n" % arm7())
        code, out, err = run(path, "--json")
        self.assertEqual(code, 2)
        self.assertEqual(out, "")
        self.assertIn("costs[1].frame: no frame 'tol' in arm7.urdf (line 5)", err)

    def test_unknown_key_exits_2(self):
        path = self.write("robot: {urdf: %s}\nhorizon: {knots: 10, dt: 0.01, dtt: 1}\n" % arm7())
        code, _, err = run(path)
        self.assertEqual(code, 2)
        self.assertIn("horizon.dtt", err)
        self.assertIn("line 2", err)

    def test_missing_file_exits_2(self):
        code, _, err = run("/nonexistent/problem.yaml")
        self.assertEqual(code, 2)
        self.assertIn("cannot read", err)

    def test_bad_max_iter_exits_2(self):
        code, _, err = run(problem("arm_reach.yaml"), "--max-iter", "many")
        self.assertEqual(code, 2)
        self.assertIn("--max-iter", err)

    def test_threads_give_the_same_solve_to_the_last_bit(self):
        # the knots on 2 threads (OpenMP): the same JSON, every state and control printed to the
        # shortest exact decimal of its double
        code1, one, err = run(problem("arm_reach.yaml"), "--json", "--max-iter", "5")
        self.assertEqual(code1, 0, err)
        code2, two, err = run(problem("arm_reach.yaml"), "--json", "--max-iter", "5", "--threads", "2")
        if code2 == 2 and "no OpenMP" in err:
            self.skipTest("this build has no OpenMP")
        self.assertEqual(code2, 0, err)
        self.assertEqual(json.loads(one)["iterations"], 5)
        self.assertEqual(one, two)

    def test_bad_threads_exit_2(self):
        for bad in ["0", "-1", "two", "100000"]:
            code, out, err = run(problem("arm_reach.yaml"), "--threads", bad)
            self.assertEqual(code, 2, bad)
            self.assertEqual(out, "", bad)
            self.assertIn("--threads", err, bad)

    # ---- --box2d: the replays in Box2D ----------------------------------------------------------
    def pendulum(self):
        return os.path.join(CFG["source"], "lessons", "02-backward-pass", "pendulum.yaml")

    def test_box2d_json_has_both_replays(self):
        code, out, err = run(self.pendulum(), "--json", "--box2d")
        self.assertEqual(code, 0, err)
        r = json.loads(out)  # still exactly one JSON object on stdout
        b = r["box2d"]
        self.assertEqual(b["dt"], 0.001)
        for mode in ("open_loop", "closed_loop"):
            for key in ("max_joint_error", "final_joint_error", "max_translation_error", "max_frame_error"):
                self.assertIn(key, b[mode])
            self.assertIn("joint1", b[mode]["coordinates"])
            self.assertIn("tip", b[mode]["frames"])
            self.assertIsNone(b[mode]["max_force_error"])  # no contacts to compare
        # the swing-up replayed closed loop ends within 0.1 rad of ours (which is upright)
        self.assertLess(b["closed_loop"]["final_joint_error"], 0.1)
        self.assertLess(abs(r["xs"][-1][0] - math.pi), 0.02)
        self.assertGreater(b["open_loop"]["max_joint_error"], b["closed_loop"]["max_joint_error"])
        self.assertIn("Box2D replay", err)
        self.assertIn("closed_loop: max joint error", err)

    def test_box2d_text_goes_to_stderr(self):
        code, out, err = run(self.pendulum(), "--box2d")
        self.assertEqual(code, 0, err)
        self.assertIn("converged:", out)
        self.assertNotIn("Box2D", out)
        self.assertIn("open_loop: max joint error", err)
        self.assertIn("per coordinate (max / final): joint1", err)

    def test_box2d_refuses_a_model_that_is_not_planar(self):
        code, out, err = run(problem("arm_reach.yaml"), "--box2d")
        self.assertEqual(code, 2, err)
        self.assertEqual(out, "")
        self.assertIn("not planar", err)
        self.assertIn("arm_joint1", err)
        code, _, err = run(problem("quadruped_touchdown.yaml"), "--box2d", "--json")
        self.assertEqual(code, 2, err)
        self.assertIn("free flyer", err)

    def test_box2d_block_is_checked(self):
        base = open(self.pendulum()).read().replace("../../assets/", os.path.join(CFG["source"], "assets") + "/")
        for bad, key in (("box2d: {mu: -1}", "box2d.mu"), ("box2d: {ground: maybe}", "box2d.ground"),
                         ("box2d: {dt: 1}", "box2d.dt"), ("box2d: {restitution: 2}", "box2d.restitution"),
                         ("box2d: {gravity: 0}", "box2d.gravity")):
            code, _, err = run(self.write(base + bad + "\n"), "--box2d")
            self.assertEqual(code, 2, bad)
            self.assertIn(key, err)
        code, out, err = run(self.write(base + "box2d: {dt: 0.0005, ground: false}\n"), "--box2d", "--json")
        self.assertEqual(code, 0, err)
        self.assertEqual(json.loads(out)["box2d"]["dt"], 0.0005)

    def test_list_of_a_missing_lessons_folder_exits_2(self):
        p = subprocess.run([CFG["sandbox"], "list", "--lessons", "/no/such/folder"], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("no folder '/no/such/folder'", p.stderr)

    def test_run_lesson_with_box2d(self):
        p = subprocess.run([CFG["sandbox"], "run", "02-backward-pass", "--step", "1", "--box2d", "--json",
                            "--lessons", os.path.join(CFG["source"], "lessons")],
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(p.returncode, 0, p.stderr)
        r = json.loads(p.stdout)
        self.assertEqual(len(r["steps"]), 1)
        self.assertLess(r["steps"][0]["box2d"]["closed_loop"]["final_joint_error"], 0.1)
        self.assertIn("Box2D replay", p.stderr)


def main():
    return run_cases(SolveCli, CFG, ('sandbox', 'source'))


if __name__ == "__main__":
    sys.exit(main())
