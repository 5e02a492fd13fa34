#!/usr/bin/env bash
# The RTL's assertions (hdl/stereo_assert.vh) under Icarus Verilog: first the unbroken design in three
# configurations must run assertion_tb.v to its end with no assertion failing; then each case copies hdl/ into a
# scratch folder, breaks one line (a literal replacement that must occur exactly once), runs the harness and
# requires exit status 1 with the named rule's message: every assertion is seen failing once.
#   tamper_test.sh IVERILOG VVP HDL_DIR HARNESS SCRATCH_DIR
set -uo pipefail
[[ $# -eq 5 ]] || { echo "usage: tamper_test.sh IVERILOG VVP HDL_DIR HARNESS SCRATCH_DIR" >&2; exit 2; }
iverilog=$1 vvp=$2 hdl=$3 harness=$4 scratch=$5
replace_once="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../../tools" && pwd)/replace_once.py"
rm -rf "$scratch" && mkdir -p "$scratch" || exit 3
failures=0

# run NAME DIR PARAMS...: compiles DIR's design (the files of DIR/files.f) with the harness and runs it; output in $scratch/NAME.log.
run() {
  local name=$1 dir=$2; shift 2
  local params=()
  for p in "$@"; do params+=("-Passertion_tb.$p"); done
  local files=()
  while read -r f; do [[ -z "$f" || "$f" == //* ]] || files+=("$dir/$f"); done <"$dir/files.f"
  if ! "$iverilog" -g2005 -DSTEREO_ASSERTIONS -I"$dir" -s assertion_tb "${params[@]}" -o "$scratch/$name.vvp" \
      "$harness" "${files[@]}" >"$scratch/$name.log" 2>&1; then
    return 3
  fi
  "$vvp" -n "$scratch/$name.vvp" >>"$scratch/$name.log" 2>&1
}

# The unbroken design: no assertion fails (P < D with the check; census with the check and the median; P = D; SGM on
# all four paths at D / P = 4 with a sink slower than the pipeline, so that emitting pixels wait for their credits).
SAD_LR=(LR_CHECK=1)
CENSUS=(WINDOW=3 DISPARITIES=8 PARALLEL_UNITS=4 COST=1 CENSUS_WINDOW=3 LR_CHECK=0 MEDIAN=3 WIDTH=24 HEIGHT=9)
FULL=(PARALLEL_UNITS=16 STALL=160)
SGM=(WINDOW=3 DISPARITIES=8 PARALLEL_UNITS=2 AGGREGATION=1 SGM_PATHS=15 WIDTH=20 HEIGHT=8 STALL=230)
for cfg in SAD_LR CENSUS FULL SGM; do
  declare -n params=$cfg
  run "clean_$cfg" "$hdl" "${params[@]}"
  status=$?
  if [[ $status != 0 ]] || ! grep -q '^harness: done' "$scratch/clean_$cfg.log" ||
      grep -q 'stereo assertion failed' "$scratch/clean_$cfg.log"; then
    echo "FAIL clean $cfg: exit $status"; tail -5 "$scratch/clean_$cfg.log"; failures=$((failures + 1))
  else
    echo "ok   clean $cfg: $(grep '^harness: done' "$scratch/clean_$cfg.log")"
  fi
  unset -n params
done

# tamper ID FILE PATTERN REPLACEMENT MESSAGE [PARAMS...]
tamper() {
  local id=$1 file=$2 pattern=$3 replacement=$4 message=$5; shift 5
  local dir="$scratch/$id"
  cp -r "$hdl" "$dir" || exit 3
  if [[ $(python3 "$replace_once" "$dir/$file" "$pattern" "$replacement") != 1 ]]; then
    echo "FAIL $id: the pattern is not in $file exactly once (retarget it)"; failures=$((failures + 1)); return
  fi
  run "$id" "$dir" "$@"
  local status=$?
  if [[ $status == 1 ]] && grep -q "stereo assertion failed in assertion_tb\.dut\..*: $message" "$scratch/$id.log"; then
    echo "ok   $id: $(grep -m1 'stereo assertion failed' "$scratch/$id.log")"
  else
    echo "FAIL $id: exit $status, expected the assertion \"$message\""; tail -5 "$scratch/$id.log"
    failures=$((failures + 1))
  fi
}

tamper hold_rule disparity_output.v 'wire       popped   = valid_q && disp_ready_i;' 'wire       popped   = valid_q;' \
  'Avalon-ST: disp_' "${SAD_LR[@]}"
tamper output_fifo_full stereo_top.v '  disparity_output #(
    .FIFO_DEPTH    (FIFO_DEPTH),' '  disparity_output #(
    .FIFO_DEPTH    (FIFO_DEPTH - 1),' 'output FIFO: an output pixel arrives while the FIFO is full' "${SAD_LR[@]}" STALL=200
tamper output_fifo_empty disparity_output.v 'wire       popped   = valid_q && disp_ready_i;' \
  'wire       popped   = disp_ready_i;' 'FIFO: pop from an empty FIFO' "${SAD_LR[@]}"
tamper left_fifo_full frame_controller.v "l_ready_q <= l_count_d != 2'd2;" "l_ready_q <= 1'b1;" \
  'FIFO: push into a full FIFO' "${SAD_LR[@]}"
tamper input_fifo_empty frame_controller.v "assign take            = !active_q && l_count != 2'd0 && r_count != 2'd0 && !flushing;" \
  "assign take            = !active_q && l_count != 2'd0 && !flushing;" 'FIFO: pop from an empty FIFO' \
  "${SAD_LR[@]}" GAP=128
tamper credit_bound frame_controller.v 'wire                   credit = in_flight_ret < CREDITS;' \
  "wire                   credit = 1'b1;" 'credits: an output pixel emitted without a credit' "${SAD_LR[@]}" STALL=200
tamper credit_return disparity_output.v 'credit_q <= popped;' "credit_q <= popped || !valid_q;" \
  'credits: a credit returned with no output pixel in flight' "${SAD_LR[@]}"
tamper lr_alignment lr_check.v 'wire [FIN:0] aligned = align_q[(FIN+1)*WTA_LATENCY-1 -: FIN+1];' \
  'wire [FIN:0] aligned = align_q[(FIN+1)*(WTA_LATENCY-1)-1 -: FIN+1];' 'costs and winner out of step' "${SAD_LR[@]}"
tamper status_code frame_controller.v 'else                         new_code = E_NONE;' \
  "else                         new_code = 3'd6;" 'status_code is not one of the documented codes' "${SAD_LR[@]}"
tamper column_counter frame_controller.v "wire row_last = adm_x_wide == frame_w - 1'b1;" "wire row_last = adm_x_wide == frame_w;" \
  "counters: the next pixel's column or row outside the frame" "${SAD_LR[@]}"
tamper group_counter frame_controller.v 'wire pixel_done = issue && cur_group == G_LAST;' \
  "wire pixel_done = issue && cur_group == G_LAST + 1'b1;" 'counters: the disparity group beyond D / P - 1' \
  "${SAD_LR[@]}"
tamper sgm_groups frame_controller.v 'wire gate = SGM != 0 ? have_work' 'wire gate = 1 == 0 ? have_work' \
  "SGM: a pixel's groups are not on consecutive slots" "${SGM[@]}"

if [[ $failures -gt 0 ]]; then echo "tamper_test: $failures failure(s)"; exit 1; fi
echo "tamper_test: every case as expected"
