#!/usr/bin/env bash
# Sanitizer builds of the solver, convert and service tests with clang++-14,
# each in its own build directory, and a run of their GoogleTest binaries:
#   scripts/sanitize.sh asan    build-asan/:  ASan + UBSan (incl. float-cast-overflow), LeakSanitizer
#   scripts/sanitize.sh ubsan   build-ubsan/: UBSan alone (incl. float-cast-overflow)
#   scripts/sanitize.sh tsan    build-tsan/:  ThreadSanitizer
#   scripts/sanitize.sh tsa     build-tsa/:   clang's thread-safety analysis of the service
#                                             (-Wthread-safety as errors; compile only, no run)
# Extra arguments are passed to every test binary (e.g. --gtest_filter=...).
# Each binary's output goes to <build>/sanitize-logs/<binary>.log; the script
# ends with status 1 if any binary failed (a finding aborts its binary).
# Too slow for CI (tens of minutes on two cores); scripts/test.sh runs the
# fuzz targets (scripts/fuzz.sh) instead.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-}
shift || true
case "$mode" in
  asan) flags="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all" ;;
  ubsan) flags="-fsanitize=undefined,float-cast-overflow -fno-sanitize-recover=all" ;;
  tsan) flags="-fsanitize=thread" ;;
  tsa) flags="-Wthread-safety -Werror=thread-safety" ;;
  *)
    echo "usage: scripts/sanitize.sh asan|ubsan|tsan|tsa [test arguments]" >&2
    exit 2
    ;;
esac
BUILD=${SANITIZE_BUILD_DIR:-build-$mode}

launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
link_flags=$flags
if [ "$mode" = tsa ]; then link_flags=""; fi
# -O1 with assertions; no benchmarks. The frame pointers give readable stacks.
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 \
  -DSWINGPLATE_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -fno-omit-frame-pointer" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$link_flags" \
  "${launcher[@]}" >/dev/null

if [ "$mode" = tsa ]; then
  # Every library with a lock, and the headers they include (stream_outlet.h),
  # compiled to objects; scripts/thread_safety.py (run by scripts/test.sh)
  # checks the same sources syntax-only from the main build's commands.
  cmake --build "$BUILD" -j2 --target swingplate_service
  echo "sanitize: tsa: the service compiles without thread-safety warnings"
  exit 0
fi

# The GoogleTest binaries of tests/common, solver, convert and service (by
# target name, so tests added later are included), and the server binary that
# the service tests start as a child process.
mapfile -t tests < <(cmake --build "$BUILD" --target help |
  sed -n 's/^\(common_test\|solver_[a-z_]*test\|convert_test\|service_[a-z_]*_test\): .*/\1/p' | sort)
if [ "$mode" = tsan ]; then
  # The allocation test replaces operator new, which TSan's runtime defines
  # too (the link fails); it counts allocations, which has no race to find.
  mapfile -t tests < <(printf '%s\n' "${tests[@]}" | grep -vx solver_allocation_test)
fi
targets=(swingplate-server "${tests[@]}")
cmake --build "$BUILD" -j2 --target "${targets[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/tsan.supp}
logs="$BUILD/sanitize-logs"
mkdir -p "$logs"
failed=()
for name in "${tests[@]}"; do
  start=$SECONDS
  # A finding in a child server halts it; the binary must not wait forever.
  if timeout 900 "$(find "$BUILD/tests" -name "$name" -type f -executable | head -n 1)" "$@" \
    >"$logs/$name.log" 2>&1; then
    echo "sanitize: $mode: $name passed ($((SECONDS - start)) s)"
  else
    echo "sanitize: $mode: $name FAILED ($((SECONDS - start)) s), log $logs/$name.log"
    grep -m 5 -E 'ERROR: |runtime error|WARNING: ThreadSanitizer|\[  FAILED  \]' "$logs/$name.log" || true
    failed+=("$name")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "sanitize: $mode: ${#failed[@]} of ${#tests[@]} binaries failed: ${failed[*]}" >&2
  exit 1
fi
echo "sanitize: $mode: all ${#tests[@]} binaries passed"
