#!/usr/bin/env bash
# Line and branch coverage of the project's own code by the unit and sim tests (the middlebury tests are left out:
# they take long and add little). Builds in build-coverage/ (GCC --coverage, -O1), runs the tests, and prints one
# line per folder (rtl_model, golden, testbench, common) with the line and branch figures, merged from gcov's JSON
# over every test executable; the per-file figures and the uncovered line numbers go to build-coverage/coverage.txt,
# and gcovr's (Debian's gcovr) per-file table to build-coverage/coverage-gcovr.txt.
#
#   tools/coverage.sh [ctest arguments...]     (default: -L 'unit|sim')
# Environment: COVERAGE_BUILD (default build-coverage), COVERAGE_JOBS (default 2), COVERAGE_REUSE=1 (report on
# the counts of the last run, without running the tests again).
# Branch figures count the branches GCC emits in the project's own lines (inlined library code is in other
# files), except those of exception paths.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${COVERAGE_BUILD:-$root/build-coverage}"
jobs="${COVERAGE_JOBS:-2}"
[[ $# -gt 0 ]] || set -- -L 'unit|sim'
# ccache with CCACHE_BASEDIR would record relative source paths, which gcovr cannot resolve: none here.
unset CCACHE_BASEDIR
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Coverage -DCMAKE_CXX_FLAGS_COVERAGE="-O1 --coverage" \
  -DCMAKE_EXE_LINKER_FLAGS_COVERAGE="--coverage" -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
cmake --build "$build" -j "$jobs"
if [[ "${COVERAGE_REUSE:-0}" == 0 ]]; then
find "$build" -name '*.gcda' -delete
ctest --test-dir "$build" -j "$jobs" --output-on-failure "$@" || echo "coverage.sh: some tests failed (figures below still count them)" >&2
fi
# gcov runs in each object's compile directory (where the paths it recorded start), its JSON is merged over every
# test executable: a line counts as covered when any executable ran it, a branch when any took it; branches of
# exception paths (gcov's "throw") are left out. Then gcovr's own per-file report, when it can resolve the paths.
python3 - "$root" "$build" <<'PY'
import json, os, subprocess, sys
from collections import defaultdict
root, build = sys.argv[1], sys.argv[2]
folders = ("rtl_model", "golden", "testbench", "common")
lines, branches = {}, {}
for objdir, _, names in os.walk(build):
    for name in names:
        if not name.endswith(".gcda") or "/CMakeFiles/" not in objdir + "/":
            continue
        cwd = objdir[: objdir.rfind("/CMakeFiles/")] if "/CMakeFiles/" in objdir else objdir
        run = subprocess.run(["gcov", "-j", "-b", "-t", "-o", objdir, os.path.join(objdir, name)], cwd=cwd,
                             capture_output=True, text=True)
        for doc in run.stdout.splitlines():
            if not doc.startswith("{"):
                continue
            for f in json.loads(doc)["files"]:
                path = os.path.normpath(os.path.join(cwd, f["file"]))
                if not path.startswith(root + "/"):
                    continue
                rel = path[len(root) + 1:]
                if rel.split("/")[0] not in folders:
                    continue
                for l in f["lines"]:
                    key = (rel, l["line_number"])
                    lines[key] = lines.get(key, False) or l["count"] > 0
                    taken = [b["count"] > 0 for b in l["branches"] if not b.get("throw")]
                    if taken:
                        bkey = (rel, l["line_number"], l.get("function_name", ""))
                        old = branches.get(bkey)
                        branches[bkey] = taken if old is None or len(old) != len(taken) else [a or b for a, b in zip(old, taken)]
per_file = defaultdict(lambda: [0, 0, 0, 0, []])
for (rel, n), hit in lines.items():
    e = per_file[rel]; e[1] += 1; e[0] += hit
    if not hit: e[4].append(n)
for (rel, n, fn), taken in branches.items():
    e = per_file[rel]; e[3] += len(taken); e[2] += sum(taken)
per_folder = defaultdict(lambda: [0, 0, 0, 0])
with open(os.path.join(build, "coverage.txt"), "w") as out:
    out.write("file  lines covered/total  branches taken/total  uncovered lines\n")
    for rel in sorted(per_file):
        lc, lt, bc, bt, missed = per_file[rel]
        acc = per_folder[rel.split("/")[0]]
        acc[0] += lc; acc[1] += lt; acc[2] += bc; acc[3] += bt
        out.write(f"{rel}  {lc}/{lt}  {bc}/{bt}  {','.join(map(str, sorted(missed)))}\n")
def pct(a, b): return 100.0 * a / b if b else 100.0
print(f"{'folder':<10} {'lines':>15} {'':>8} {'branches':>15} {'':>8}")
tot = [0, 0, 0, 0]
for name in folders:
    lc, lt, bc, bt = per_folder[name]
    tot = [x + y for x, y in zip(tot, per_folder[name])]
    print(f"{name:<10} {lc:>7} / {lt:<6} {pct(lc, lt):6.1f} % {bc:>7} / {bt:<6} {pct(bc, bt):6.1f} %")
lc, lt, bc, bt = tot
print(f"{'total':<10} {lc:>7} / {lt:<6} {pct(lc, lt):6.1f} % {bc:>7} / {bt:<6} {pct(bc, bt):6.1f} %")
PY
echo "coverage.sh: per-file figures and uncovered lines in $build/coverage.txt"
if command -v gcovr >/dev/null; then
  filters=()
  for f in rtl_model golden testbench common; do filters+=(--filter "$root/$f/"); done
  gcovr -r "$root" --object-directory "$build" "${filters[@]}" --exclude-throw-branches \
    -o "$build/coverage-gcovr.txt" >/dev/null 2>"$build/gcovr.log" &&
    echo "coverage.sh: gcovr's per-file table in $build/coverage-gcovr.txt"
fi
