#!/usr/bin/env bash
# Fuzzes the parsers of user input (tests/fuzz): builds each target as a libFuzzer executable with clang++
# (-fsanitize=fuzzer,address,undefined) in build-fuzz/, then runs it for FUZZ_SECONDS (default 20) on a scratch
# corpus grown from the seeds in tests/fuzz/corpus/<target>/ (the seeds themselves are never modified).
# Exits non-zero when a target crashes, leaks, trips a sanitizer or breaks its contract; the input that did it is
# kept as build-fuzz/artifacts/<target>-crash-* (replay it: build-fuzz/fuzz/fuzz_<target> <that file>).
# Usage: tools/fuzz.sh [target ...]        targets: pfm scene_index calib golden_cli (default: all)
# Environment: FUZZ_SECONDS, STEREO_FUZZ_BUILD (build folder), CXX (default clang++).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${STEREO_FUZZ_BUILD:-$root/build-fuzz}"
seconds="${FUZZ_SECONDS:-20}"
all_targets=(pfm scene_index calib golden_cli)
targets=("$@")
((${#targets[@]})) || targets=("${all_targets[@]}")

compiler="${CXX:-clang++}"
if ! command -v "$compiler" >/dev/null; then
  echo "fuzz: $compiler not found; libFuzzer comes with clang (Debian: apt-get install clang libclang-rt-14-dev)" >&2
  exit 2
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$compiler" \
  -DSTEREO_FUZZ=ON >/dev/null
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}" >/dev/null

mkdir -p "$build/artifacts" "$build/logs"
failed=()
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  mkdir -p "$corpus"
  dict=()
  [[ -f "$root/tests/fuzz/dict/$t.dict" ]] && dict=(-dict="$root/tests/fuzz/dict/$t.dict")
  log="$build/logs/$t.log"
  # The scratch corpus comes first: libFuzzer adds the inputs it finds to the first folder only. An input that
  # takes over 10 s is a finding too (these parsers read a few kilobytes).
  if "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$t-" \
      "${dict[@]}" "$corpus" "$root/tests/fuzz/corpus/$t" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz: $t: clean, $runs runs in ${seconds} s, corpus $(find "$corpus" -type f | wc -l) inputs"
  else
    echo "fuzz: $t: FAILED (log: $log)" >&2
    grep -m1 -B2 -A20 'ERROR\|runtime error\|fuzz contract broken\|deadly signal' "$log" >&2 || tail -30 "$log" >&2
    failed+=("$t")
  fi
done

if ((${#failed[@]})); then
  echo "fuzz: failing targets: ${failed[*]}" >&2
  exit 1
fi
