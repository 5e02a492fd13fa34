#!/usr/bin/env bash
# CPU seconds (user + system) of every object a build compiles, to see where the suite's build time goes.
#   tools/compile_cpu.sh BUILD_DIR [cmake options...]   configures BUILD_DIR with this script as the compiler
#                                                       launcher (no ccache), builds it at -j2 and prints the
#                                                       CPU per target, largest first, and the total
# As a launcher (CMAKE_CXX_COMPILER_LAUNCHER) it runs the compiler and appends "seconds object" to $COMPILE_CPU_LOG.
set -euo pipefail
if [[ -n "${COMPILE_CPU_LOG:-}" && $# -gt 0 && "$1" != -* && ! -d "$1" ]]; then
  out=""; prev=""
  for a in "$@"; do [[ "$prev" == "-o" ]] && out="$a"; prev="$a"; done
  times=$(mktemp)
  rc=0; /usr/bin/time -f "%U %S" -o "$times" "$@" || rc=$?
  read -r user sys < "$times"; rm -f "$times"
  awk -v u="$user" -v s="$sys" -v o="$out" 'BEGIN { printf "%.2f %s\n", u + s, o }' >> "$COMPILE_CPU_LOG"
  exit "$rc"
fi
[[ $# -ge 1 ]] || { echo "usage: tools/compile_cpu.sh BUILD_DIR [cmake options...]" >&2; exit 2; }
build=$1; shift
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export COMPILE_CPU_LOG="$(cd "$(dirname "$build")" 2>/dev/null && pwd)/$(basename "$build").compile_cpu.log"
rm -f "$COMPILE_CPU_LOG"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER="$root/tools/compile_cpu.sh" "$@" >/dev/null
cmake --build "$build" --clean-first -j 2 >/dev/null
awk '{ match($2, /CMakeFiles\/[^\/]+\.dir/); t = substr($2, RSTART + 11, RLENGTH - 15); cpu[t] += $1; n[t]++ }
     END { for (t in cpu) printf "%8.1f s %3d files  %s\n", cpu[t], n[t], t }' "$COMPILE_CPU_LOG" | sort -rn
awk '{ all += $1 } END { printf "%8.1f s total, %d objects (%s)\n", all, NR, ENVIRON["COMPILE_CPU_LOG"] }' "$COMPILE_CPU_LOG"
