#!/usr/bin/env python3
"""clang's thread-safety analysis (-Wthread-safety, as errors) of the files
that use the annotated locks (common/sync/mutex.h): every service source,
compiled syntax-only by clang++-14 with the main build's own compile commands
(BUILD_DIR/compile_commands.json, default build/). No objects, no second
build tree: about a minute on two cores, so scripts/test.sh runs it.

Usage: scripts/thread_safety.py [BUILD_DIR]
"""
import json
import shlex
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

FLAGS = ["-fsyntax-only", "-Wthread-safety", "-Werror=thread-safety", "-Wno-unknown-warning-option"]


def clang_command(entry):
    words = shlex.split(entry["command"])
    out = ["clang++-14"]
    skip = False
    for w in words[1:]:
        if skip:
            skip = False
            continue
        if w == "-o":  # syntax only: no object
            skip = True
            continue
        out.append(w)
    return out + FLAGS, entry["directory"]


def main():
    build = Path(sys.argv[1] if len(sys.argv) > 1 else "build")
    entries = [e for e in json.loads((build / "compile_commands.json").read_text())
               if "/server/service/" in e["file"]]
    if not entries:
        print(f"thread-safety: no service sources in {build}/compile_commands.json", file=sys.stderr)
        return 1

    def check(entry):
        command, directory = clang_command(entry)
        result = subprocess.run(command, cwd=directory, capture_output=True, text=True)
        return entry["file"], result.returncode, result.stderr

    failed = 0
    with ThreadPoolExecutor(max_workers=2) as pool:
        for path, code, stderr in pool.map(check, entries):
            if code != 0:
                failed += 1
                print(f"thread-safety: {path}\n{stderr}", file=sys.stderr)
    print(f"thread-safety: {len(entries)} service sources checked, {failed} with findings")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
