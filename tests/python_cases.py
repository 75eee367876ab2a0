"""The command line shared by the python test scripts that ctest runs case by case
(cmake/McopPythonCases.cmake): `SCRIPT --list` prints the case names ';'-separated, and
`SCRIPT --KEY VALUE ... [CASE ...]` runs the named cases (all when none) with the options stored
in the script's CFG dictionary."""
import argparse
import unittest


def run_cases(case_class, cfg, keys, required=(), all_skipped_code=None):
    """Parse --list / --KEY for KEY in keys / case names, fill cfg and run the cases of
    case_class. Returns the exit code: 0 passed, 1 failed, all_skipped_code (when given) if
    every case that ran was skipped."""
    ap = argparse.ArgumentParser()
    for k in keys:
        ap.add_argument("--" + k)
    ap.add_argument("--list", action="store_true")
    ap.add_argument("cases", nargs="*")
    a = ap.parse_args()
    names = sorted(n[len("test_"):] for n in dir(case_class) if n.startswith("test_"))
    if a.list:
        print(";".join(names), end="")
        return 0
    missing = [k for k in required if not getattr(a, k)]
    if missing:
        ap.error(", ".join("--" + k for k in missing) + " required")
    unknown = [c for c in a.cases if c not in names]
    if unknown:
        ap.error(f"unknown case(s) {unknown}; known: {names}")
    cfg.update({k: getattr(a, k) for k in keys})
    suite = unittest.TestSuite(case_class("test_" + c) for c in (a.cases or names))
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    if not result.wasSuccessful():
        return 1
    if all_skipped_code is not None and result.testsRun and len(result.skipped) == result.testsRun:
        return all_skipped_code
    return 0
