#!/usr/bin/env bash
# The simulation-speed benchmark: builds the project (tools/setup.sh), runs stereo_bench RUNS times for each
# configuration, and prints a Markdown table of the medians across the runs (docs/performance.md explains each
# figure). Every stereo_bench run times the golden model and cv::StereoBM in the same process as the simulation,
# so the ratios compare runs made under the same machine load.
#
# Usage: tools/benchmark.sh [-n RUNS] [CONFIG ...]
#   CONFIG = SCENE[,WINDOW,DISPARITIES,PARALLEL_UNITS]; SCENE = synthetic640, teddy or a scene folder.
#   Default: synthetic640 and teddy (when ../shared/middlebury exists) at 9,64,64, then a few other
#   configurations on synthetic640.
# Environment: BENCH_CPU (default 0) = the core every run is pinned to with taskset (when taskset exists; set it
#   to "" to leave runs unpinned); BENCH_OUT = folder for each run's JSON (default $STEREO_BUILD/bench);
#   STEREO_BUILD = build folder (default build/).
# Exit status: 0 when every simulation passed, 1 when one did not (its row says how many passed), 2 on bad usage.
set -euo pipefail

runs=5
while getopts "n:h" opt; do
  case $opt in
    n) runs=$OPTARG ;;
    h) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if ! [[ $runs =~ ^[1-9][0-9]*$ ]]; then
  echo "benchmark: -n needs a positive whole number, got '$runs'" >&2
  exit 2
fi

source "$(dirname "${BASH_SOURCE[0]}")/setup.sh" >&2
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
bench="$STEREO_BUILD/bin/stereo_bench"
out="${BENCH_OUT:-$STEREO_BUILD/bench}"
mkdir -p "$out"

configs=("$@")
if ((${#configs[@]} == 0)); then
  configs=("synthetic640,9,64,64")
  if [[ -f "${STEREO_MIDDLEBURY_DIR:-$STEREO_ROOT/../shared/middlebury}/scenes.tsv" ]]; then
    configs+=("teddy,9,64,64")
  else
    echo "benchmark: ../shared/middlebury not found: teddy skipped" >&2
  fi
  configs+=("synthetic640,9,64,32" "synthetic640,9,64,16" "synthetic640,9,64,8" "synthetic640,5,16,16")
fi

pin=()
cpu="${BENCH_CPU-0}"
if [[ -n $cpu ]] && command -v taskset >/dev/null; then
  pin=(taskset -c "$cpu")
else
  cpu=""
fi

# One figure from a JSON file that stereo_bench wrote (nlohmann's dump(2): one key per line, nested objects
# indented), addressed by its dotted path, e.g. simulation.cycles_per_second.
figure() {
  awk -v want="$2" '
    /^ *"[^"]*": [{[]$/ { key = $1; gsub(/[":]/, "", key); path[++depth] = key; next }
    /^ *[]}],?$/ { if (depth > 0) depth--; next }
    /^ *"[^"]*": / {
      key = $1; gsub(/[":]/, "", key)
      full = key
      for (i = depth; i >= 1; i--) full = path[i] "." full
      if (full == want) {
        value = $0; sub(/^ *"[^"]*": /, "", value); sub(/,$/, "", value); gsub(/"/, "", value)
        print value; exit
      }
    }' "$1"
}

# One figure from every JSON file of the current configuration (the array jsons), one a line.
column() {
  local j
  for j in "${jsons[@]}"; do figure "$j" "$1"; done
}

# Median of the numbers on standard input, one a line.
median() {
  sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) exit 1; print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

# Smallest and largest, as "min-max".
spread() {
  sort -g | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%.0f-%.0f", lo, hi }'
}

cpu_model=$(awk -F': ' '/^model name/ { print $2; exit }' /proc/cpuinfo 2>/dev/null || true)
echo "Machine: $(nproc) cores, ${cpu_model:-unknown CPU}; load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "Runs per configuration: $runs; pinned to core: ${cpu:-none (taskset absent or BENCH_CPU empty)}; stereo_bench --repeats 5"
echo
echo "| scene | size | w | D | P | runs passed | cycles/frame | sim cycles/s (median, min-max) | sim s/frame | golden s | StereoBM s | sim / golden | sim / StereoBM |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"

all_passed=1
for config in "${configs[@]}"; do
  IFS=, read -r scene window disparities units <<<"$config"
  window=${window:-9}
  disparities=${disparities:-64}
  units=${units:-$disparities}
  tag="$(basename "$scene")_w${window}_d${disparities}_p${units}"
  passed=0
  jsons=()
  for ((i = 1; i <= runs; ++i)); do
    json="$out/${tag}_run$i.json"
    rm -f "$json"
    status=0
    "${pin[@]}" "$bench" --scene "$scene" --window "$window" --disparities "$disparities" \
      --parallel-units "$units" --repeats 5 --json "$json" >&2 || status=$?
    if ((status == 2)); then
      echo "benchmark: stereo_bench refused configuration '$config'" >&2
      exit 2
    fi
    [[ -f $json ]] || continue
    jsons+=("$json")
    [[ $(figure "$json" simulation.passed) == true ]] && passed=$((passed + 1))
  done
  ((passed == runs)) || all_passed=0
  if ((${#jsons[@]} == 0)); then
    echo "| $scene | - | $window | $disparities | $units | 0/$runs | - | - | - | - | - | - | - |"
    continue
  fi
  first="${jsons[0]}"
  printf '| %s | %sx%s | %s | %s | %s | %d/%d | %s | %.0f (%s) | %.3f | %.4f | %.4f | %.1f | %.0f |\n' \
    "$(figure "$first" scene)" "$(figure "$first" width)" "$(figure "$first" height)" "$window" "$disparities" \
    "$units" "$passed" "$runs" "$(figure "$first" simulation.cycles_per_frame)" \
    "$(column simulation.cycles_per_second | median)" "$(column simulation.cycles_per_second | spread)" \
    "$(column simulation.wall_seconds | median)" "$(column golden.median_seconds | median)" \
    "$(column opencv_bm.median_seconds | median)" "$(column ratios.sim_over_golden | median)" \
    "$(column ratios.sim_over_opencv_bm | median)"
done
echo
echo "Load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
((all_passed)) || exit 1
