#!/usr/bin/python3
"""End-to-end check of swingplate-reproduce: runs it with 13 stiffnesses and
checks that every figure with a stated agreement is within it under the
paper-reproduction preset, except item 6 (the documented discrepancy), and
that every output file is written.

Usage: reproduce_tool_test.py PATH/TO/swingplate-reproduce
"""
import json
import os
import subprocess
import sys
import tempfile


def main(tool):
    with tempfile.TemporaryDirectory() as out:
        run = subprocess.run([tool, "--out", out, "--points", "13"], capture_output=True, text=True, timeout=300)
        assert run.returncode == 0, run.stderr
        for name in ("reproduction.json", "reproduction.md", "figure4.csv", "figure4.png"):
            assert os.path.getsize(os.path.join(out, name)) > 0, name
        with open(os.path.join(out, "reproduction.json")) as f:
            rep = json.load(f)
        assert len(rep["figure4"]) == 5 and all(len(c["stiffness_n_per_m"]) == 13 for c in rep["figure4"])
        checked = 0
        for row in rep["rows"]:
            if row["tolerance"] <= 0:
                continue
            verdict = row["paper_reproduction"]["verdict"]
            if row["item"] == "6":
                assert verdict == "DIFFERS", row  # the paper's M0 shift is not reproducible (README)
            else:
                assert verdict == "ok", row
                checked += 1
        assert checked >= 40, checked
        # The as-printed preset reproduces item 1.
        for row in rep["rows"]:
            if row["item"] == "1":
                assert row["as_printed"]["verdict"] == "ok", row
    print(f"1 passed, 0 failed ({checked} figures within the stated agreement)")


if __name__ == "__main__":
    main(sys.argv[1])
