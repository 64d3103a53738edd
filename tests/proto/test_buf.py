"""The API's hygiene (issue 11.9): `buf lint` passes with the exceptions that
proto/buf.yaml lists, and `buf breaking` finds no wire or JSON change against
the last release's image (proto/releases/). Both checks can fail: a copy of
the proto with a renumbered field breaks, one with a badly named field does
not lint."""
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

BUF = os.environ.get("SWINGPLATE_BUF", "buf")
PROTO = Path(os.environ.get("SWINGPLATE_PROTO_DIR", Path(__file__).resolve().parents[2] / "proto"))
RELEASE = PROTO / "releases" / "swingplate-v1-0.1.0.binpb"


def buf(*args, cwd):
    # buf writes a cache: into the test's folder, not ~/.cache.
    env = dict(os.environ, BUF_CACHE_DIR=str(Path(cwd) / ".buf-cache"))
    return subprocess.run([BUF, *map(str, args)], capture_output=True, text=True, cwd=cwd, env=env,
                          timeout=60)


def copy_of_proto(tmp_path):
    target = tmp_path / "proto"
    shutil.copytree(PROTO, target, ignore=shutil.ignore_patterns("*.cmake", "CMakeLists.txt"))
    return target


def test_lint_passes(tmp_path):
    done = buf("lint", copy_of_proto(tmp_path), cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr


def test_no_breaking_change_against_the_last_release(tmp_path):
    assert RELEASE.is_file()
    done = buf("breaking", copy_of_proto(tmp_path), "--against", RELEASE, cwd=tmp_path)
    assert done.returncode == 0, done.stdout + done.stderr


def test_breaking_detects_a_renumbered_field(tmp_path):
    proto = copy_of_proto(tmp_path)
    scenario = proto / "swingplate" / "v1" / "scenario.proto"
    text = scenario.read_text()
    changed = re.sub(r"(double stiffness_n_per_m = )(\d+);", lambda m: f"{m[1]}{int(m[2]) + 100};", text, count=1)
    assert changed != text
    scenario.write_text(changed)
    done = buf("breaking", proto, "--against", RELEASE, cwd=tmp_path)
    assert done.returncode != 0 and "stiffness_n_per_m" in done.stdout + done.stderr


def test_lint_detects_a_bad_field_name(tmp_path):
    proto = copy_of_proto(tmp_path)
    service = proto / "swingplate" / "v1" / "service.proto"
    service.write_text(service.read_text() + "\nmessage LintProbe {\n  string BadName = 1;\n}\n")
    done = buf("lint", proto, cwd=tmp_path)
    assert done.returncode != 0 and "BadName" in done.stdout + done.stderr
