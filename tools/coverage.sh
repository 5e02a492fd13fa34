#!/usr/bin/env bash
# Line and branch coverage of the project's own code by the unit and sim tests (the middlebury tests are left out:
# they take long and add little). Builds in build-coverage/ (GCC --coverage, -O1), runs the tests, and prints one
# line per folder (rtl_model, golden, testbench, common, ...) with gcovr's line and branch figures; the per-file
# table goes to build-coverage/coverage.txt and gcovr's JSON summary to build-coverage/coverage.json.
#
#   tools/coverage.sh [ctest arguments...]     (default: -L 'unit|sim')
# Environment: COVERAGE_BUILD (default build-coverage), COVERAGE_JOBS (default 2).
# Branch figures count every branch GCC emits, including those of exceptions' clean-up paths and of inlined
# library code; gcovr's --exclude-throw-branches and --exclude-unreachable-branches drop the first kind.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${COVERAGE_BUILD:-$root/build-coverage}"
jobs="${COVERAGE_JOBS:-2}"
[[ $# -gt 0 ]] || set -- -L 'unit|sim'
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Coverage -DCMAKE_CXX_FLAGS_COVERAGE="-O1 --coverage" \
  -DCMAKE_EXE_LINKER_FLAGS_COVERAGE="--coverage" -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
cmake --build "$build" -j "$jobs"
find "$build" -name '*.gcda' -delete
ctest --test-dir "$build" -j "$jobs" --output-on-failure "$@" || echo "coverage.sh: some tests failed (figures below still count them)" >&2
gcov_filters=(--filter "$root/rtl_model/" --filter "$root/golden/" --filter "$root/testbench/" --filter "$root/common/")
gcovr -r "$root" --object-directory "$build" "${gcov_filters[@]}" --exclude-throw-branches \
  --exclude-unreachable-branches --json-summary-pretty -o "$build/coverage.json" >/dev/null
gcovr -r "$root" --object-directory "$build" "${gcov_filters[@]}" --exclude-throw-branches \
  --exclude-unreachable-branches -o "$build/coverage.txt" >/dev/null
python3 - "$build/coverage.json" <<'PY'
import json, sys
from collections import defaultdict
data = json.load(open(sys.argv[1]))
folders = defaultdict(lambda: [0, 0, 0, 0])
for f in data["files"]:
    top = f["filename"].split("/")[0]
    acc = folders[top]
    acc[0] += f["line_covered"]; acc[1] += f["line_total"]
    acc[2] += f["branch_covered"]; acc[3] += f["branch_total"]
print(f"{'folder':<12} {'lines':>17} {'':>7} {'branches':>17} {'':>7}")
for name in sorted(folders):
    lc, lt, bc, bt = folders[name]
    pl = 100.0 * lc / lt if lt else 100.0
    pb = 100.0 * bc / bt if bt else 100.0
    print(f"{name:<12} {lc:>8} / {lt:<6} {pl:6.1f} % {bc:>8} / {bt:<6} {pb:6.1f} %")
print(f"{'total':<12} {data['line_covered']:>8} / {data['line_total']:<6} {data['line_percent']:6.1f} % "
      f"{data['branch_covered']:>8} / {data['branch_total']:<6} {data['branch_percent']:6.1f} %")
PY
echo "coverage.sh: per-file table in $build/coverage.txt"
