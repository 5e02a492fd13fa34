#!/usr/bin/env bash
# The test suite, in three steps; the script stops at the first that fails.
#  1. build/ (Release, configured and built by setup.sh): every CTest test (labels unit, sim, middlebury, hdl, browser; the
#     middlebury tests read ../shared/middlebury or $STEREO_MIDDLEBURY_DIR and skip cleanly without it; the hdl
#     tests Verilate each configuration once into build/hdl-cache/, reused by later runs).
#  2. build-asan/ (STEREO_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer, -O1): the tests labelled
#     $STEREO_ASAN_LABELS (default unit|sim), so a memory error or undefined behaviour fails the suite; only their
#     executables are built there (STEREO_TEST_LABELS). Not hdl: the Verilated plugins are built without the
#     sanitizers. Not middlebury by default: those tests run the same code as the sim tests on larger frames, and
#     at about 150 s of test time (75 s of wall time at -j2) they did not fit CI's budget; STEREO_ASAN_LABELS='unit|sim|middlebury'
#     adds them (the loaders' handling of odd files is the fuzzers' and the unit tests' job).
#  3. tools/fuzz.sh: each fuzz target of tests/fuzz for $FUZZ_SECONDS (default 20) with libFuzzer (clang).
#  4. (only with STEREO_TEST_MUTATE=1) tools/mutate.sh --sample: the seeded bugs marked "ci" in tools/mutants.tsv
#     must each fail a test. Off by default: its scratch build alone takes longer than CI's budget allows on two
#     cores without a warm ccache (docs/verification.md, "Mutation testing").
# Arguments go to the first ctest (e.g. tools/test.sh -L unit). STEREO_TEST_ASAN=0 or STEREO_TEST_FUZZ=0 skips
# step 2 or 3 (for a quick local run; CI runs all three).
set -euo pipefail
started=$SECONDS
step_done() { echo "test.sh: $1 done after $((SECONDS - started)) s"; }
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
ctest --test-dir "$STEREO_BUILD" -j "$(nproc)" --output-on-failure "$@"
step_done "release build and tests"

if [[ "${STEREO_TEST_ASAN:-1}" != 0 ]]; then
  asan_build="${STEREO_ASAN_BUILD:-$STEREO_ROOT/build-asan}"
  # -O1 without NDEBUG: assertions stay on, the sanitizers' reports stay readable, and it builds faster than -O2.
  # -g1 (line tables only): file:line in the reports, for next to no compile time.
  asan_labels="${STEREO_ASAN_LABELS:-unit|sim}"
  cmake -S "$STEREO_ROOT" -B "$asan_build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DSTEREO_SANITIZE=ON -DSTEREO_TEST_LABELS="$asan_labels" >/dev/null
  cmake --build "$asan_build" -j "$(nproc)"
  # print_stacktrace: UBSan's one-line reports say where, not how we got there, without it.
  UBSAN_OPTIONS="print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}" \
    ctest --test-dir "$asan_build" -j "$(nproc)" --output-on-failure -L "$asan_labels"
  step_done "sanitizer build and tests"
fi

if [[ "${STEREO_TEST_FUZZ:-1}" != 0 ]]; then
  FUZZ_SECONDS="${FUZZ_SECONDS:-20}" "$STEREO_ROOT/tools/fuzz.sh"
  step_done "fuzzing"
fi

if [[ "${STEREO_TEST_MUTATE:-0}" != 0 ]]; then
  "$STEREO_ROOT/tools/mutate.sh" --sample
  step_done "mutation sample"
fi
