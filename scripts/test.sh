#!/usr/bin/env bash
# Installs what is needed (apt-get), builds (Release, -j2) and runs every test:
# the GoogleTest suites, the CLI tests and the pytest suite, all through ctest;
# clang's thread-safety analysis of the service (scripts/thread_safety.py,
# syntax only, about a minute); then the libFuzzer targets for a short fixed time each (scripts/fuzz.sh
# --smoke: a second, small clang build of the targets and their libraries).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j2 --timeout 900
/usr/bin/python3 scripts/thread_safety.py "${BUILD_DIR:-build}"
bash scripts/fuzz.sh --smoke
