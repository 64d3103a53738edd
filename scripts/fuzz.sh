#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang++-14, ASan and UBSan
# into ${FUZZ_BUILD_DIR:-build-fuzz} and runs each one from its seed corpus
# (tests/fuzz/corpus/<target>/; new inputs go to <build>/corpus/<target>/).
#   scripts/fuzz.sh                  every target for ${FUZZ_SECONDS:-600} s
#   scripts/fuzz.sh --smoke          every target for ${FUZZ_SECONDS:-15} s (scripts/test.sh)
#   scripts/fuzz.sh [--smoke] T...   only the named targets
# A finding stops the script with status 1; the input is saved as
# <build>/artifacts/<target>-crash-<sha1> (rerun: <build>/tests/fuzz/<target> <file>).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
seconds=600
if [ "${1:-}" = "--smoke" ]; then
  seconds=15
  shift
fi
seconds=${FUZZ_SECONDS:-$seconds}
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(scenario_json_fuzzer scenario_binary_fuzzer sweep_plan_fuzzer field_paths_fuzzer)
fi

launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# -O1 with assertions (Eigen's index checks stay on); only the targets and the
# libraries they link are built.
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DSWINGPLATE_FUZZ=ON \
  -DSWINGPLATE_BUILD_TESTS=OFF -DSWINGPLATE_BUILD_BENCHMARKS=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  "${launcher[@]}" >/dev/null
cmake --build "$BUILD" -j2 --target "${targets[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
mkdir -p "$BUILD/artifacts"
for t in "${targets[@]}"; do
  mkdir -p "$BUILD/corpus/$t"
  echo "fuzz: $t for ${seconds} s"
  # -rss_limit_mb: an input that makes the code allocate beyond it (a request
  # whose cost was not bounded first) is a finding. -timeout: one input > 10 s.
  log="$BUILD/artifacts/$t.log"
  if ! "$BUILD/tests/fuzz/$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$BUILD/artifacts/$t-" \
    "$BUILD/corpus/$t" "tests/fuzz/corpus/$t" >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    echo "fuzz: $t FAILED (log and input in $BUILD/artifacts)" >&2
    exit 1
  fi
  grep -E '^(stat::|#[0-9]+.*DONE|Done)' "$log" || tail -n 3 "$log"
done
echo "fuzz: ${#targets[@]} targets clean for ${seconds} s each"
