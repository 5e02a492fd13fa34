#!/usr/bin/env bash
# The resource estimator against synthesis across the design space: runs stereo_synth (the Verilog twin through
# Yosys and the carry-aware flow of hdl/synth/, one run at a time) on every configuration below, and prints one
# Markdown table: per configuration and per block, the estimate (StereoTop::estimate()) and the netlist's LEs
# (the upper end of the bracket, as stereo_synth's own comparison), registers / flip-flops and M4K blocks, and
# the LE ratio netlist / estimate. A block outside 10 % or a total outside 5 % (the tolerances the estimator is
# calibrated to, docs/architecture.md) is marked "**out**" and listed after the table.
# The default configurations span what the Verilog twin elaborates: cost SAD and census (c 3, 5, 7, 9), windows 3
# to 9, D 16 and 64, P = D and P < D (1, 2, 4 and 8 disparity groups), the left-right check and the median on and
# off, lines of 640 pixels and of 128, 320 and 1024, and SGM (each kind of path, all four, P = D and P < D, the
# design-space pick at 640 wide).
#
# Usage: tools/synth_sweep.sh [-o DIR] [-c 'LABEL|STEREO_SYNTH OPTIONS' ...]
#   -o DIR   keeps each run's stereo_synth folder (synth.json, synth.md, the Yosys log and netlist) in DIR/LABEL and
#            writes the table to DIR/sweep.md as well (default: a temporary folder, removed at the end)
#   -c       replaces the configurations by the ones given, e.g. -c 'sad_w5_d16_p4|--window 5 --disparities 16
#            --parallel-units 4 --max-width 320'
# Environment: STEREO_BUILD = build folder (default build/); STEREO_SYNTH = an already built stereo_synth to use
#   instead of building it (skips tools/setup.sh).
# Exit status: 0 when every block and total is within its tolerance, 1 when one is not, 2 on bad usage or when a
#   stereo_synth run fails (its one-line reason on stderr).
set -euo pipefail

configs=(
  "sad_w9_d64_p64_mw640|--window 9 --disparities 64 --parallel-units 64 --max-width 640"
  "sad_w9_d64_p16_mw640|--window 9 --disparities 64 --parallel-units 16 --max-width 640"
  "sad_w5_d16_p4_mw320|--window 5 --disparities 16 --parallel-units 4 --max-width 320"
  "sad_w3_d16_p16_lr1_mw640|--window 3 --disparities 16 --parallel-units 16 --max-width 640 --lr-check 1"
  "sad_w7_d64_p32_lr1_med3_mw640|--window 7 --disparities 64 --parallel-units 32 --max-width 640 --lr-check 1 --median 3"
  "sad_w5_d64_p64_med3_mw1024|--window 5 --disparities 64 --parallel-units 64 --max-width 1024 --median 3"
  "census3_w9_d64_p32_mw640|--cost census --census-window 3 --window 9 --disparities 64 --parallel-units 32 --max-width 640"
  "census5_w7_d64_p32_lr1_med3_mw640|--cost census --census-window 5 --window 7 --disparities 64 --parallel-units 32 --max-width 640 --lr-check 1 --median 3"
  "census5_w5_d16_p4_mw128|--cost census --census-window 5 --window 5 --disparities 16 --parallel-units 4 --max-width 128"
  "census5_w3_d64_p64_med3_mw640|--cost census --census-window 5 --window 3 --disparities 64 --parallel-units 64 --max-width 640 --median 3"
  "census7_w3_d16_p16_lr1_mw640|--cost census --census-window 7 --window 3 --disparities 16 --parallel-units 16 --max-width 640 --lr-check 1"
  "census9_w3_d16_p8_mw640|--cost census --census-window 9 --window 3 --disparities 16 --parallel-units 8 --max-width 640"
  "census3_w5_d64_p16_lr1_med3_mw1024|--cost census --census-window 3 --window 5 --disparities 64 --parallel-units 16 --max-width 1024 --lr-check 1 --median 3"
  "census5_w9_d16_p16_mw640|--cost census --census-window 5 --window 9 --disparities 16 --parallel-units 16 --max-width 640"
  "census3_w3_d64_p8_mw640|--cost census --census-window 3 --window 3 --disparities 64 --parallel-units 8 --max-width 640"
  "sgm_all_sad_w5_d16_p4_mw128|--window 5 --disparities 16 --parallel-units 4 --max-width 128 --aggregation sgm --sgm-paths all --sgm-p1 16 --sgm-p2 64"
  "sgm_L_census5_w3_d16_p16_mw320|--cost census --census-window 5 --window 3 --disparities 16 --parallel-units 16 --max-width 320 --aggregation sgm --sgm-paths L --sgm-p1 16 --sgm-p2 64"
  "sgm_TTR_census3_w3_d16_p8_med3_mw640|--cost census --census-window 3 --window 3 --disparities 16 --parallel-units 8 --max-width 640 --median 3 --aggregation sgm --sgm-paths T,TR --sgm-p1 8 --sgm-p2 32"
  "sgm_LTTR_census5_w3_d64_p32_lr2_mw640|--cost census --census-window 5 --window 3 --disparities 64 --parallel-units 32 --max-width 640 --lr-check 2 --aggregation sgm --sgm-paths L,T,TR --sgm-p1 72 --sgm-p2 288"
)
out=""
given=()
while getopts "o:c:h" opt; do
  case $opt in
    o) out="$OPTARG" ;;
    c) [[ $OPTARG == ?*\|* ]] || { echo "synth_sweep: -c needs 'LABEL|OPTIONS', got '$OPTARG'" >&2; exit 2; }
       given+=("$OPTARG") ;;
    h) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
(($# == 0)) || { echo "synth_sweep: unexpected argument '$1' (options: -o DIR, -c 'LABEL|OPTIONS')" >&2; exit 2; }
((${#given[@]} == 0)) || configs=("${given[@]}")
command -v jq >/dev/null || { echo "synth_sweep: jq not found (it reads stereo_synth's synth.json)" >&2; exit 2; }

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ -n ${STEREO_SYNTH:-} ]]; then
  synth="$STEREO_SYNTH"
else
  STEREO_BUILD="${STEREO_BUILD:-$root/build}" STEREO_BUILD_TARGETS=stereo_synth "$root/tools/setup.sh" >&2
  synth="${STEREO_BUILD:-$root/build}/bin/stereo_synth"
fi
[[ -x $synth ]] || { echo "synth_sweep: no stereo_synth at $synth" >&2; exit 2; }

if [[ -z $out ]]; then
  out="$(mktemp -d)"
  trap 'rm -rf "$out"' EXIT
else
  mkdir -p "$out"
fi

# One synth.json as table rows: every module with an estimate, then the total (stereo_top). A row is
# "| label | block | est LEs | netlist LEs | ratio | est registers | flip-flops | est M4K | M4K | mark |".
rows_of() {
  jq -r --arg cfg "$1" '
    def ratio($r): ($r * 1000 | round) as $k | ($k / 1000 | floor) as $i
      | "\($i)." + ("00" + ($k - $i * 1000 | tostring))[-3:];
    def row($block; $n; $e):
      ($n.logic_elements / $e.logic_elements) as $r
      | [$cfg, $block, $e.logic_elements, $n.logic_elements, ratio($r), $e.registers,
         $n.flip_flops, $e.m4k_blocks, $n.m4k_blocks,
         (if (($r - 1) | fabs) > (if $block == "total" then 0.05 else 0.10 end) then "**out**" else "" end)]
      | "| " + (map(tostring) | join(" | ")) + " |";
    (.modules | to_entries[] | select(.value.estimate != null and .key != "stereo_top")
     | row(.key; .value; .value.estimate)),
    row("total"; .total; .estimate)' "$2"
}

table="$out/sweep.md"
{
  echo "| configuration | block | estimate LEs | netlist LEs | ratio | estimate registers | flip-flops | estimate M4K | M4K | |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---|"
} > "$table"
for c in "${configs[@]}"; do
  label="${c%%|*}"
  read -r -a options <<< "${c#*|}"
  echo "synth_sweep: $label: stereo_synth ${options[*]}" >&2
  if ! "$synth" "${options[@]}" --out-dir "$out/$label" > "$out/$label.log" 2>&1; then
    echo "synth_sweep: $label: stereo_synth failed: $(grep -m1 'stereo_synth:' "$out/$label.log" || tail -1 "$out/$label.log")" >&2
    exit 2
  fi
  rows_of "$label" "$out/$label/synth.json" >> "$table"
done
cat "$table"
outside="$(grep -c '\*\*out\*\*' "$table" || true)"
if ((outside > 0)); then
  echo >&2
  echo "synth_sweep: $outside block(s) or total(s) outside the tolerance (10 % per block, 5 % in total):" >&2
  grep '\*\*out\*\*' "$table" | awk -F ' [|] ' '{ print "  " $1 " " $2 ": estimate " $3 ", netlist " $4 " (" $5 ")" }' \
    | sed 's/^  | /  /' >&2
  exit 1
fi
