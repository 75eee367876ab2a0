#!/usr/bin/env python3
"""CLI tests of `sandbox inspect`, run as a subprocess (standard library only).

usage: inspect_cli_test.py --sandbox BIN --source DIR --shared DIR [CASE ...]
       inspect_cli_test.py --list

Each CASE is a test method name without its `test_` prefix; CTest registers one test per case
(tests/sandbox/CMakeLists.txt reads them with --list). Exit code 77 means every selected case was
skipped (../shared absent), which CTest reports as skipped.
"""
import glob
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from python_cases import run_cases  # noqa: E402

CFG = {}
REL_TOL = 1e-9  # what correct code gets against Pinocchio (../shared/references/README.md)


def run(*args):
    """Runs `sandbox inspect ARGS`; returns (exit code, stdout, stderr)."""
    p = subprocess.run([CFG["sandbox"], "inspect", *args], capture_output=True, text=True,
                       timeout=60)
    return p.returncode, p.stdout, p.stderr


def asset(name):
    return os.path.join(CFG["source"], "assets", "robots", name)


def csv(values):
    return ",".join(repr(float(x)) for x in values)


def max_abs(x):
    if isinstance(x, list):
        return max((max_abs(e) for e in x), default=0.0)
    return abs(x)


class InspectCli(unittest.TestCase):
    def inspect_json(self, *args):
        code, out, err = run(*args, "--json")
        self.assertEqual(code, 0, err)
        return json.loads(out), err

    def assert_close(self, what, ours, ref):
        """Each entry within REL_TOL of the quantity's largest entry (the C++ reference test's
        criterion)."""
        scale = max(max_abs(ref), 1e-300)
        flat_o = ours if not isinstance(ours, list) else sum(
            (r if isinstance(r, list) else [r] for r in ours), [])
        flat_r = ref if not isinstance(ref, list) else sum(
            (r if isinstance(r, list) else [r] for r in ref), [])
        if not isinstance(flat_o, list):
            flat_o, flat_r = [flat_o], [flat_r]
        self.assertEqual(len(flat_o), len(flat_r), what)
        for k, (a, b) in enumerate(zip(flat_o, flat_r)):
            self.assertLessEqual(abs(a - b), REL_TOL * scale,
                                 f"{what}[{k}]: {a!r} vs reference {b!r}")

    def assert_usage_error(self, args, *words):
        code, out, err = run(*args)
        self.assertEqual(code, 2, f"exit code {code} for {args}; stderr: {err}")
        self.assertTrue(err.startswith("sandbox inspect: "), err)
        for w in words:
            self.assertIn(w, err, f"for {args}")
        self.assertEqual(out, "", "nothing on stdout for bad input")
        return err

    def assert_shapes(self, d, nq, nv):
        for key in ("nq", "nv", "mass", "joints", "q", "v", "M", "nle", "gravity", "aba", "com",
                    "kinetic_energy", "potential_energy"):
            self.assertIn(key, d)
        self.assertEqual((d["nq"], d["nv"]), (nq, nv))
        self.assertEqual(len(d["q"]), nq)
        for key in ("v", "nle", "gravity", "aba"):
            self.assertEqual(len(d[key]), nv, key)
        self.assertEqual(len(d["M"]), nv)
        self.assertTrue(all(len(row) == nv for row in d["M"]))
        self.assertEqual(len(d["com"]), 3)
        for i in range(nv):
            for j in range(nv):
                self.assertEqual(d["M"][i][j], d["M"][j][i], f"M symmetric ({i}, {j})")
            self.assertGreater(d["M"][i][i], 0.0)

    # ---- well-formed output ------------------------------------------------------------------

    def test_names_that_are_not_utf8_are_replaced_not_fatal(self):
        with open(os.path.join(CFG["source"], "assets", "robots", "pendulum.urdf"), "rb") as f:
            xml = f.read().replace(b'"joint1"', b'"joint1\xff\xfe"')
        with tempfile.NamedTemporaryFile("wb", suffix=".urdf", delete=False) as f:
            f.write(xml)
        self.addCleanup(os.unlink, f.name)
        out, err = self.inspect_json("--urdf", f.name)
        names = [j if isinstance(j, str) else j["name"] for j in out["joints"]]
        self.assertTrue(any(n.startswith("joint1") and "\ufffd" in n for n in names), names)

    def test_json_double_pendulum(self):
        """Closed-form double pendulum: uniform rods m = 1, l = 1, COM at l/2, inertias from the
        URDF; joints about +y, q = 0 hanging down. The fixed base is welded (no mass)."""
        q1, q2, dq1, dq2, t1, t2 = 0.3, -0.5, 0.7, -1.1, 0.4, -0.2
        d, _ = self.inspect_json("--urdf", asset("two_link_pendulum.urdf"), "--q", csv([q1, q2]),
                                 "--v", csv([dq1, dq2]), "--tau", csv([t1, t2]))
        self.assert_shapes(d, 2, 2)
        self.assertEqual(d["joints"], ["joint1", "joint2"])
        self.assertEqual(d["root"], "fixed")
        m1 = m2 = 1.0
        l1, c1, c2, g = 1.0, 0.5, 0.5, 9.81
        i1, i2 = 0.083489583333, 0.083433333333  # iyy in the URDF
        cq2, sq2 = math.cos(q2), math.sin(q2)
        M = [[i1 + m1 * c1**2 + i2 + m2 * (l1**2 + c2**2 + 2 * l1 * c2 * cq2),
              i2 + m2 * (c2**2 + l1 * c2 * cq2)],
             [i2 + m2 * (c2**2 + l1 * c2 * cq2), i2 + m2 * c2**2]]
        grav = [g * (m1 * c1 + m2 * l1) * math.sin(q1) + m2 * g * c2 * math.sin(q1 + q2),
                m2 * g * c2 * math.sin(q1 + q2)]
        hq = m2 * l1 * c2 * sq2
        nle = [grav[0] - hq * (2 * dq1 * dq2 + dq2**2), grav[1] + hq * dq1**2]
        det = M[0][0] * M[1][1] - M[0][1] ** 2
        r = [t1 - nle[0], t2 - nle[1]]
        aba = [(M[1][1] * r[0] - M[0][1] * r[1]) / det, (M[0][0] * r[1] - M[0][1] * r[0]) / det]
        com = [-(m1 * c1 * math.sin(q1) + m2 * (l1 * math.sin(q1) + c2 * math.sin(q1 + q2))) / 2,
               0.0,
               -(m1 * c1 * math.cos(q1) + m2 * (l1 * math.cos(q1) + c2 * math.cos(q1 + q2))) / 2]
        kin = 0.5 * (M[0][0] * dq1**2 + 2 * M[0][1] * dq1 * dq2 + M[1][1] * dq2**2)
        self.assertAlmostEqual(d["mass"], 2.0, places=12)
        self.assert_close("M", d["M"], M)
        self.assert_close("gravity", d["gravity"], grav)
        self.assert_close("nle", d["nle"], nle)
        self.assert_close("aba", d["aba"], aba)
        self.assertLess(max(abs(a - b) for a, b in zip(d["com"], com)), 1e-12)
        self.assert_close("kinetic_energy", d["kinetic_energy"], kin)
        self.assert_close("potential_energy", d["potential_energy"], 2.0 * g * com[2])
        self.assertEqual(d["q"], [q1, q2])
        self.assertEqual(d["v"], [dq1, dq2])

    def test_json_quadruped_standing(self):
        srdf = asset("quadruped.srdf")
        d, _ = self.inspect_json("--urdf", asset("quadruped.urdf"), "--root", "free", "--srdf",
                                 srdf, "--q", "standing")
        self.assert_shapes(d, 19, 18)
        self.assertEqual(d["root"], "free")
        self.assertEqual(d["joints"][0], "root_joint")
        legs = [f"{leg}_{j}" for leg in ("FL", "FR", "HL", "HR") for j in ("HAA", "HFE", "KFE")]
        self.assertEqual(d["joints"][1:], legs)
        self.assertEqual(d["q"][:7], [0.0, 0.0, 0.2597495, 0.0, 0.0, 0.0, 1.0])
        self.assertEqual(d["q"][7:10], [0.0, 0.7, -1.4])
        self.assertAlmostEqual(d["mass"], 2.5, places=12)
        self.assertEqual(d["v"], [0.0] * 18)
        self.assertEqual(d["kinetic_energy"], 0.0)
        self.assert_close("nle = gravity at rest", d["nle"], d["gravity"])
        # At rest with zero torque the robot falls freely: root linear v̇ = (0, 0, −9.81) (base
        # frame aligned with the world), no angular or joint acceleration.
        self.assert_close("aba", d["aba"], [0.0, 0.0, -9.81] + [0.0] * 15)
        self.assert_close("potential", d["potential_energy"], d["mass"] * 9.81 * d["com"][2])
        self.assertAlmostEqual(d["com"][0], -0.016, places=3)  # README
        # Same posture from the SRDF found beside the URDF.
        d2, _ = self.inspect_json("--urdf", asset("quadruped.urdf"), "--root", "free", "--q",
                                  "standing")
        self.assertEqual(d2["q"], d["q"])

    def test_the_root_used_is_said_on_stderr(self):
        quad = os.path.join(CFG["source"], "assets", "robots", "quadruped.urdf")
        code, out, err = run("--urdf", quad, "--json")
        self.assertEqual(code, 0, err)
        json.loads(out)  # stdout stays the JSON alone
        self.assertIn("root: fixed (the default", err)
        self.assertIn("--root free", err)
        code, out, err = run("--urdf", quad, "--root", "free", "--json")
        self.assertEqual(code, 0, err)
        self.assertEqual(json.loads(out)["root"], "free")
        self.assertIn("root: free (--root)", err)

    def test_table(self):
        code, out, err = run("--urdf", asset("quadruped.urdf"), "--root", "free", "--q",
                             "standing", "--v", csv([0.1] * 18))
        self.assertEqual(code, 0, err)
        for word in ("nq 19", "nv 18", "root_joint", "FL_HAA", "M(q) (18 x 18)", "kinetic energy",
                     "potential energy", "centre of mass"):
            self.assertIn(word, out)
        code, out, err = run("--urdf", asset("two_link_pendulum.urdf"))
        self.assertEqual(code, 0, err)
        self.assertIn("nq 2", out)

    def test_shared_references(self):
        refs = sorted(glob.glob(os.path.join(CFG["shared"], "references", "inspect-*.json")))
        if not refs:
            self.skipTest("../shared/references is absent")
        for path in refs:
            with self.subTest(reference=os.path.basename(path)):
                self.check_reference(path)

    def check_reference(self, path):
        with open(path) as f:
            ref = json.load(f)
        urdf = os.path.join(os.path.dirname(os.path.normpath(CFG["shared"])), ref["urdf"])
        common = ["--urdf", urdf, "--root", ref["root_type"], "--package",
                  f"example-robot-data={CFG['shared']}"]
        first, err = self.inspect_json(*common)
        # meshes resolve with the package mapping (the only warnings left: published inertias that
        # break the triangle inequality by a little)
        for line in err.splitlines():
            if "warning" in line:
                self.assertIn("triangle inequality", line)
        ours = first["joints"]  # our order, root first unless fixed

        def slices(name):
            return ref["root"] if name == "root_joint" else ref["by_joint"][name]

        self.assertEqual(sorted(n for n in ours if n != "root_joint"), sorted(ref["joints"]))
        q = [x for n in ours for x in slices(n)["q"]]
        v = [x for n in ours for x in slices(n)["v"]]
        tau = [x for n in ours for x in slices(n)["tau"]]
        # perm[i] = our dof index of the reference's dof i (joints matched by name).
        offset, start = 0, {}
        for n in ours:
            start[n] = offset
            offset += len(slices(n)["v"])
        ref_order = (["root_joint"] if ref["root_type"] != "fixed" else []) + ref["joints"]
        perm = [start[n] + k for n in ref_order for k in range(len(slices(n)["v"]))]
        d, _ = self.inspect_json(*common, "--q", csv(q), "--v", csv(v), "--tau", csv(tau))
        self.assertEqual((d["nq"], d["nv"]), (ref["nq"], ref["nv"]))

        def vec(key):
            return [d[key][i] for i in perm]

        self.assert_close("M", [[d["M"][i][j] for j in perm] for i in perm], ref["M"])
        for key in ("nle", "gravity", "aba", "v"):
            self.assert_close(key, vec(key), ref[key])
        for key in ("com", "mass", "kinetic_energy", "potential_energy"):
            self.assert_close(key, d[key], ref[key])

    # ---- --contacts --------------------------------------------------------------------------

    def test_contacts_quadruped_and_humanoid(self):
        feet = ",".join(f"{leg}_FOOT" for leg in ("FL", "FR", "HL", "HR"))
        d, _ = self.inspect_json("--urdf", asset("quadruped.urdf"), "--root", "free", "--q",
                                 "standing", "--contacts", feet)
        self.assertEqual(len(d["contact_aba"]), 18)
        self.assertEqual(sorted(d["forces"]), sorted(feet.split(",")))
        for f in d["forces"].values():
            self.assertEqual(len(f), 3)
            self.assertTrue(all(math.isfinite(x) for x in f))
        # Zero torques at rest: the feet hold the robot up (positive normal forces) while the
        # root still accelerates (the knees give way), so the vertical sum is not the weight.
        self.assertGreater(sum(f[2] for f in d["forces"].values()), 0.0)
        d, _ = self.inspect_json("--urdf", asset("humanoid.urdf"), "--root", "free", "--q",
                                 "half_sitting", "--contacts", "left_sole:6d,right_sole:6d")
        self.assertEqual([len(f) for f in d["forces"].values()], [6, 6])
        d, _ = self.inspect_json("--urdf", asset("planar_hopper.urdf"), "--root", "planar",
                                 "--contacts", "foot_contact")
        self.assertEqual(len(d["forces"]["foot_contact"]), 2)  # planar: (x, z)
        self.assertNotIn("forces", self.inspect_json("--urdf", asset("quadruped.urdf"), "--root",
                                                     "free")[0])

    def test_contacts_shared_reference(self):
        refs = sorted(glob.glob(os.path.join(CFG["shared"], "references", "contact-*.json")))
        if not refs:
            self.skipTest("../shared/references is absent")
        for path in refs:
            with open(path) as f:
                ref = json.load(f)
            urdf = os.path.join(os.path.dirname(os.path.normpath(CFG["shared"])), ref["urdf"])
            common = ["--urdf", urdf, "--root", ref["root_type"]]
            ours = self.inspect_json(*common)[0]["joints"]

            def slices(name):
                return ref["root"] if name == "root_joint" else ref["by_joint"][name]

            q = [x for n in ours for x in slices(n)["q"]]
            v = [x for n in ours for x in slices(n)["v"]]
            tau = [x for n in ours for x in slices(n)["tau"]]
            start, offset = {}, 0
            for n in ours:
                start[n] = offset
                offset += len(slices(n)["v"])
            ref_order = ["root_joint"] + ref["joints"]
            perm = [start[n] + k for n in ref_order for k in range(len(slices(n)["v"]))]
            d, _ = self.inspect_json(*common, "--q", csv(q), "--v", csv(v), "--tau", csv(tau),
                                     "--contacts", ",".join(ref["contacts"]))
            self.assert_close("contact_aba", [d["contact_aba"][i] for i in perm],
                              ref["contact_aba"])
            for frame in ref["contacts"]:
                self.assert_close("force " + frame, d["forces"][frame], ref["forces"][frame])

    def test_contacts_bad_input(self):
        base = ["--urdf", asset("quadruped.urdf"), "--root", "free", "--q", "standing"]
        self.assert_usage_error(base + ["--contacts", "nope"], "nope")
        self.assert_usage_error(base + ["--contacts", "FL_FOOT:7d"], "7d")
        self.assert_usage_error(base + ["--contacts", "FL_FOOT,,FR_FOOT"], "empty")
        self.assert_usage_error(base + ["--contacts", "FL_FOOT,FL_FOOT"], "rank deficient")
        self.assert_usage_error(["--urdf", asset("arm7.urdf"), "--contacts", "arm_base"],
                                "fixed world")

    # ---- bad input: exit code 2 and a clear message ------------------------------------------

    def quadruped_standing_q(self):
        d, _ = self.inspect_json("--urdf", asset("quadruped.urdf"), "--root", "free", "--q",
                                 "standing")
        return d["q"]

    def test_bad_q_length(self):
        self.assert_usage_error(["--urdf", asset("two_link_pendulum.urdf"), "--q", "0.1"],
                                "--q", "1 values", "nq = 2")
        self.assert_usage_error(["--urdf", asset("two_link_pendulum.urdf"), "--q", "0.1,0.2,0.3"],
                                "--q", "nq = 2")

    def test_bad_q_nan_inf(self):
        for bad in ("nan", "inf", "-inf", "0.1,nan", "inf,0", "1e999,0"):
            with self.subTest(q=bad):
                self.assert_usage_error(["--urdf", asset("two_link_pendulum.urdf"), "--q", bad],
                                        "--q", "not finite")
        for bad in ("NaN", "Inf"):  # read as posture names, still refused
            with self.subTest(q=bad):
                self.assert_usage_error(["--urdf", asset("two_link_pendulum.urdf"), "--q", bad],
                                        bad)

    def test_tiny_values_accepted(self):
        # 1e-320 is a finite (subnormal) double: strtod flags ERANGE on underflow, which must not
        # make it "not finite".
        d, _ = self.inspect_json("--urdf", asset("two_link_pendulum.urdf"), "--v", "1e-320,0",
                                 "--tau", "0,-1e-310")
        self.assertEqual(d["v"], [1e-320, 0.0])
        self.assertEqual(d["tau"], [0.0, -1e-310])

    def test_bad_v_values(self):
        base = ["--urdf", asset("two_link_pendulum.urdf")]
        self.assert_usage_error(base + ["--v", "1,,2"], "--v", "value 1 is empty")
        self.assert_usage_error(base + ["--v", "abc"], "--v", "'abc'", "not a number")
        self.assert_usage_error(base + ["--v", "1,2x"], "--v", "'2x'", "not a number")
        self.assert_usage_error(base + ["--v", "nan,0"], "--v", "not finite")
        self.assert_usage_error(base + ["--v", "0,1e999"], "--v", "not finite")
        self.assert_usage_error(base + ["--v", "1,2,"], "--v")
        self.assert_usage_error(base + ["--v", "1"], "--v", "nv = 2")
        self.assert_usage_error(base + ["--tau", "1,2,3"], "--tau", "nv = 2")

    def test_quaternion_not_unit(self):
        q = self.quadruped_standing_q()
        q[3:7] = [x * 1.01 for x in q[3:7]]
        self.assert_usage_error(["--urdf", asset("quadruped.urdf"), "--root", "free", "--q",
                                 csv(q)], "--q", "root_joint", "quaternion")

    def test_quaternion_nearly_unit_is_normalised(self):
        q = self.quadruped_standing_q()
        q[3:7] = [0.1, -0.2, 0.3, math.sqrt(1 - 0.14)]
        q[3:7] = [x * (1 + 1e-7) for x in q[3:7]]
        d, _ = self.inspect_json("--urdf", asset("quadruped.urdf"), "--root", "free", "--q",
                                 csv(q))
        self.assertAlmostEqual(math.sqrt(sum(x * x for x in d["q"][3:7])), 1.0, places=14)
        self.assertEqual(d["q"][7:], q[7:])

    def test_unknown_root(self):
        self.assert_usage_error(["--urdf", asset("two_link_pendulum.urdf"), "--root", "banana"],
                                "banana", "fixed, planar or free")

    def test_missing_file(self):
        path = os.path.join(CFG["source"], "no", "such", "robot.urdf")
        self.assert_usage_error(["--urdf", path], path)

    def test_malformed_urdf(self):
        with tempfile.TemporaryDirectory() as tmp:
            for name, text in (("not_xml.urdf", "this is not xml <"),
                               ("not_robot.urdf", "<?xml version='1.0'?><scene/>"),
                               ("bad_joint.urdf", "<robot name='r'><link name='a'/><link name='b'/>"
                                "<joint name='j' type='banana'><parent link='a'/>"
                                "<child link='b'/></joint></robot>")):
                with self.subTest(file=name):
                    path = os.path.join(tmp, name)
                    with open(path, "w") as f:
                        f.write(text)
                    self.assert_usage_error(["--urdf", path], path)

    def test_unknown_flag(self):
        self.assert_usage_error(["--urdf", asset("two_link_pendulum.urdf"), "--frobnicate"],
                                "unknown argument '--frobnicate'")
        self.assert_usage_error(["--urdf", asset("two_link_pendulum.urdf"), "stray"], "'stray'")

    def test_flag_misuse(self):
        pend = asset("two_link_pendulum.urdf")
        self.assert_usage_error([], "--urdf")
        self.assert_usage_error(["--urdf"], "--urdf", "needs a value")
        self.assert_usage_error(["--urdf", pend, "--q", "0,0", "--q", "0,0"], "more than once")
        self.assert_usage_error(["--urdf", pend, "--json=yes"], "--json", "takes no value")

    def test_unknown_posture(self):
        self.assert_usage_error(["--urdf", asset("quadruped.urdf"), "--root", "free", "--srdf",
                                 asset("quadruped.srdf"), "--q", "sitting"],
                                "sitting", "standing", "folded")
        # A posture name without an SRDF (none beside two_link_pendulum.urdf).
        self.assert_usage_error(["--urdf", asset("two_link_pendulum.urdf"), "--q", "standing"],
                                "--srdf")


def main():
    return run_cases(InspectCli, CFG, ('sandbox', 'source', 'shared'), required=('sandbox', 'source', 'shared'), all_skipped_code=77)


if __name__ == "__main__":
    sys.exit(main())
