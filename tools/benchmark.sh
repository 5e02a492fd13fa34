#!/usr/bin/env bash
# The simulation-speed benchmark: builds the project (tools/setup.sh), runs stereo_bench RUNS times for each
# configuration, and prints a Markdown table of the medians across the runs (docs/performance.md explains each
# figure). Every stereo_bench run times the golden model, cv::StereoBM and cv::StereoSGBM in the same process as the
# simulation, so the ratios compare runs made under the same machine load. With -p it profiles instead: one stereo_bench run
# per configuration under valgrind's callgrind, counting only the simulation (inside sc_start), and prints where
# its instructions go.
#
# Usage: tools/benchmark.sh [-n RUNS] [-p] [CONFIG ...]
#   CONFIG = SCENE[,WINDOW,DISPARITIES,PARALLEL_UNITS[,STAGES]]; SCENE = synthetic640, teddy or a scene folder;
#   STAGES = stereo_bench's matching options, space-separated, e.g.
#   'synthetic640,3,64,64,--cost census --aggregation sgm --sgm-paths all --sgm-p1 16 --sgm-p2 128' (the SGM
#   reference configuration).
#   Default: synthetic640 and teddy (when ../shared/middlebury exists) at 9,64,64, then a few other
#   configurations on synthetic640, the SGM reference configuration last; with -p, the embedded scene
#   data/scenes/default at 9,64,64.
# Environment: BENCH_CPU (default 0) = the core every run is pinned to with taskset (when taskset exists; set it
#   to "" to leave runs unpinned); BENCH_OUT = folder for each run's JSON and profile (default
#   $STEREO_BUILD/bench); STEREO_BUILD = build folder (default build/).
# Exit status: 0 when every simulation passed, 1 when one did not (its row says how many passed), 2 on bad usage.
set -euo pipefail

original_args=("$@")
runs=5
profile=0
while getopts "n:ph" opt; do
  case $opt in
    n) runs=$OPTARG ;;
    p) profile=1 ;;
    h) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if ! [[ $runs =~ ^[1-9][0-9]*$ ]]; then
  echo "benchmark: -n needs a positive whole number, got '$runs'" >&2
  exit 2
fi
if ((profile)) && ! command -v valgrind >/dev/null; then
  echo "benchmark: -p needs valgrind (apt-get install valgrind)" >&2
  exit 2
fi

source "$(dirname "${BASH_SOURCE[0]}")/setup.sh" >&2
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
bench="$STEREO_BUILD/bin/stereo_bench"
out="${BENCH_OUT:-$STEREO_BUILD/bench}"
mkdir -p "$out"

configs=("$@")
if ((${#configs[@]} == 0 && profile)); then
  configs=("$STEREO_ROOT/data/scenes/default,9,64,64")
elif ((${#configs[@]} == 0)); then
  configs=("synthetic640,9,64,64")
  if [[ -f "${STEREO_MIDDLEBURY_DIR:-$STEREO_ROOT/../shared/middlebury}/scenes.tsv" ]]; then
    configs+=("teddy,9,64,64")
  else
    echo "benchmark: ../shared/middlebury not found: teddy skipped" >&2
  fi
  configs+=("synthetic640,9,64,32" "synthetic640,9,64,16" "synthetic640,9,64,8" "synthetic640,5,16,16"
    "synthetic640,3,64,64,--cost census --aggregation sgm --sgm-paths all --sgm-p1 16 --sgm-p2 128")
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
  sort -g | awk '{ v[NR] = $1 }
    END { if (NR == 0) exit 1; print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

# Smallest and largest, as "min-max".
spread() {
  sort -g | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%.0f-%.0f", lo, hi }'
}

# Splits CONFIG (SCENE[,WINDOW,DISPARITIES,PARALLEL_UNITS[,STAGES]]) into scene, window, disparities, units, the
# stage options (an array) and a file tag.
parse_config() {
  local extra
  IFS=, read -r scene window disparities units extra <<<"$1"
  window=${window:-9}
  disparities=${disparities:-64}
  units=${units:-$disparities}
  read -r -a stages <<<"${extra:-}"
  tag="$(basename "$scene")_w${window}_d${disparities}_p${units}"
  if ((${#stages[@]})); then tag+="_$(printf '%s' "${stages[*]}" | tr -c 'A-Za-z0-9' '_')"; fi
  stage_text="${extra:--}"
}

# Every configuration RUNS times; two Markdown tables of medians across the runs, one row per configuration:
# wall-clock figures, then the same figures by CPU time (which leaves out the time other programs held the core).
benchmark_table() {
  echo "Runs per configuration: $runs; pinned to core: ${cpu:-none (taskset absent or BENCH_CPU empty)};" \
    "stereo_bench --repeats 5"
  local config scene window disparities units tag passed i json status first stage_text
  local stages=()
  local wall_rows=() cpu_rows=()
  for config in "${configs[@]}"; do
    parse_config "$config"
    passed=0
    jsons=()
    for ((i = 1; i <= runs; ++i)); do
      json="$out/${tag}_run$i.json"
      rm -f "$json"
      status=0
      "${pin[@]}" "$bench" --scene "$scene" --window "$window" --disparities "$disparities" \
        --parallel-units "$units" ${stages[@]+"${stages[@]}"} --repeats 5 --json "$json" >&2 || status=$?
      if ((status == 2)); then
        echo "benchmark: stereo_bench refused configuration '$config'" >&2
        exit 2
      fi
      [[ -f $json ]] || continue
      jsons+=("$json")
      if [[ $(figure "$json" simulation.passed) == true ]]; then passed=$((passed + 1)); fi
    done
    ((passed == runs)) || all_passed=0
    if ((${#jsons[@]} == 0)); then
      wall_rows+=("| $scene | - | $window | $disparities | $units | $stage_text | 0/$runs | - | - | - | - | - | - | - | - | - |")
      cpu_rows+=("| $scene | - | $window | $disparities | $units | $stage_text | - | - | - | - | - | - | - | - |")
      continue
    fi
    first="${jsons[0]}"
    local label size
    label="$(basename "$(figure "$first" scene)")"
    size="$(figure "$first" width)x$(figure "$first" height)"
    wall_rows+=("$(printf '| %s | %s | %s | %s | %s | %s | %d/%d | %s | %.0f (%s) | %.3f | %.4f | %.4f | %.4f | %.1f | %.1f | %.1f |' \
      "$label" "$size" "$window" "$disparities" "$units" "$stage_text" "$passed" "$runs" \
      "$(figure "$first" simulation.cycles_per_frame)" \
      "$(column simulation.cycles_per_second | median)" "$(column simulation.cycles_per_second | spread)" \
      "$(column simulation.wall_seconds | median)" "$(column golden.median_seconds | median)" \
      "$(column opencv_bm.median_seconds | median)" "$(column opencv_sgbm.median_seconds | median)" \
      "$(column ratios.sim_over_golden | median)" "$(column ratios.sim_over_opencv_bm | median)" \
      "$(column ratios.sim_over_opencv_sgbm | median)")")
    cpu_rows+=("$(printf '| %s | %s | %s | %s | %s | %s | %.0f (%s) | %.3f | %.4f | %.4f | %.4f | %.1f | %.1f | %.1f |' \
      "$label" "$size" "$window" "$disparities" "$units" "$stage_text" \
      "$(column simulation.cycles_per_cpu_second | median)" "$(column simulation.cycles_per_cpu_second | spread)" \
      "$(column simulation.cpu_seconds | median)" "$(column golden.median_cpu_seconds | median)" \
      "$(column opencv_bm.median_cpu_seconds | median)" "$(column opencv_sgbm.median_cpu_seconds | median)" \
      "$(column ratios.sim_cpu_over_golden_cpu | median)" "$(column ratios.sim_cpu_over_opencv_bm_cpu | median)" \
      "$(column ratios.sim_cpu_over_opencv_sgbm_cpu | median)")")
  done
  echo
  echo "Wall-clock time:"
  echo
  echo "| scene | size | w | D | P | stages | runs passed | cycles/frame | sim cycles/s (median, min-max) |" \
    "sim s/frame | golden s | StereoBM s | StereoSGBM s | sim / golden | sim / StereoBM | sim / StereoSGBM |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  printf '%s\n' "${wall_rows[@]}"
  echo
  echo "CPU time:"
  echo
  echo "| scene | size | w | D | P | stages | sim cycles/CPU-s (median, min-max) | sim CPU s | golden CPU s |" \
    "StereoBM CPU s | StereoSGBM CPU s | sim / golden | sim / StereoBM | sim / StereoSGBM |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  printf '%s\n' "${cpu_rows[@]}"
}

# From callgrind_annotate's function summary (sorted by self instructions, callgrind's Ir): the instructions summed
# by part of the design, then the top functions. Inlined code counts with the function it was inlined into;
# SystemC calls that stay out of line count as SystemC.
breakdown() {
  awk -v cycles="$2" '
    /^ *[0-9,]+ \( *[0-9.]+%\) / && !/PROGRAM TOTALS/ {
      ir = $1; gsub(/,/, "", ir)
      name = $0
      sub(/^ *[0-9,]+ \( *[0-9.]+%\) +/, "", name)
      sub(/ \[[^]]*\]$/, "", name)
      sub(/^[^:]*:/, "", name)
      sub(/^non-virtual thunk to /, "", name)
      if (name ~ /^sc_core::/ && name ~ /sc_signal|sc_port|sc_in|sc_out|check_write|prim_channel|update\(/)
        part = "SystemC signals and ports (read, write, update)"
      else if (name ~ /^sc_core::/) part = "SystemC scheduler, events and clock"
      else if (name ~ /^tb::EdgeClock::/) part = "SystemC scheduler, events and clock"
      else if (name ~ /^rtl::(RegisterBus|BusDomain)/) part = "DUT register buses (write, commit)"
      else if (name ~ /^rtl::(SadArray|SadUnit|WindowRegisters)::/ ||
               name ~ /^rtl::\(anonymous namespace\)::(accumulateUnits|narrowColumnCosts)/)
        part = "SAD array (window registers + P SAD units)"
      else if (name ~ /^rtl::(WtaTree|wta)/) part = "WTA tree"
      else if (name ~ /^rtl::/) part = "other DUT blocks (controller, line buffers, output)"
      else if (name ~ /^tb::/ || name ~ /tb::runSimulation/) part = "testbench (sources, sink, monitors, scoreboard)"
      else if (name ~ /^std::|^__mem|^mem|malloc|^free|^operator (new|delete)/)
        part = "C/C++ library (beat copies, allocation)"
      else part = "other"
      sum[part] += ir; total += ir
      if (++n <= 12) { top_name[n] = name; top_ir[n] = ir }
    }
    END {
      printf "Total: %.0f instructions for %d simulated cycles = %.0f instructions per cycle\n\n", total, cycles,
        total / cycles
      print "| part | instructions | share |"
      print "|---|---|---|"
      for (p in sum) printf "| %s | %.0f | %.1f %% |\n", p, sum[p], 100 * sum[p] / total | "sort -t\"|\" -k3 -rn"
      close("sort -t\"|\" -k3 -rn")
      print "\nTop functions (self instructions):\n"
      print "| function | share |"
      print "|---|---|"
      for (i = 1; i <= n && i <= 12; i++) printf "| `%s` | %.1f %% |\n", top_name[i], 100 * top_ir[i] / total
    }' "$1"
}

# One stereo_bench run per configuration under callgrind, collecting only inside sc_start (what the simulation's
# wall-clock timer covers: no elaboration, no baselines).
profile_table() {
  local config scene window disparities units tag cg json status stage_text
  local stages=()
  for config in "${configs[@]}"; do
    parse_config "$config"
    cg="$out/${tag}.callgrind"
    json="$out/${tag}_profile.json"
    rm -f "$cg" "$json"
    status=0
    valgrind --tool=callgrind --toggle-collect='sc_core::sc_start*' --callgrind-out-file="$cg" \
      "$bench" --scene "$scene" --window "$window" --disparities "$disparities" --parallel-units "$units" \
      ${stages[@]+"${stages[@]}"} --repeats 1 --json "$json" >&2 2>"$out/${tag}.valgrind.log" || status=$?
    if ((status == 2)); then
      echo "benchmark: stereo_bench refused configuration '$config'" >&2
      exit 2
    fi
    ((status == 0)) || all_passed=0
    [[ -f $json ]] || continue
    echo "### $(basename "$scene"), w=$window D=$disparities P=$units${stages[*]:+ ${stages[*]}} (callgrind: $cg)"
    echo
    callgrind_annotate --auto=no --threshold=100 "$cg" >"$cg.txt"
    breakdown "$cg.txt" "$(figure "$json" simulation.simulated_cycles)"
    echo
  done
}

cpu_model=$(awk -F': ' '/^model name/ { print $2; exit }' /proc/cpuinfo 2>/dev/null || true)
commit=$(git -C "$STEREO_ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)
if [[ -n $(git -C "$STEREO_ROOT" status --porcelain --untracked-files=no 2>/dev/null) ]]; then commit+=" (with uncommitted changes)"; fi
echo "Command: tools/benchmark.sh ${original_args[*]}"
echo "Commit: $commit; $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "Machine: $(nproc) cores, ${cpu_model:-unknown CPU}; load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
all_passed=1
if ((profile)); then profile_table; else benchmark_table; fi
echo
echo "Load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
((all_passed)) || exit 1
