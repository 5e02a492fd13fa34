#!/usr/bin/env bash
# Mutation testing: applies each mutant of tools/mutants.tsv (a one-line seeded bug: file, literal pattern,
# replacement) to a scratch copy of the sources, rebuilds that copy incrementally, runs the mutant's test set and
# prints one line per mutant: killed (a test failed, or the build did), survived (every test passed) or not
# applicable (the pattern is not in the file exactly once: retarget it after a refactoring).
#
#   tools/mutate.sh [--sample] [--list FILE] [ID ...]
#     --sample    only the mutants marked "ci" (what tools/test.sh runs)
#     ID ...      only these mutants (e.g. R01 B08)
# Environment: MUTATE_DIR (default build-mutate/ in the repository; holds src/, a copy of the sources, and
# src/build-rel/, the one scratch build reused by every mutant), MUTATE_TIMEOUT (per test, default 120 s),
# MUTATE_JOBS (build and ctest parallelism, default 2), MUTATE_ROOT (the repository; default: this script's).
# The work tree itself is never modified.
# Exit status: 0 when no mutant survived, 1 otherwise (2 on a usage or set-up error). Results also go to
# $MUTATE_DIR/results.tsv.
set -uo pipefail
root="${MUTATE_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
list="$root/tools/mutants.tsv"
sample=0
ids=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --sample) sample=1 ;;
    --list) list="$2"; shift ;;
    -h|--help) sed -n '2,14p' "${BASH_SOURCE[0]}"; exit 0 ;;
    -*) echo "mutate.sh: unknown option $1" >&2; exit 2 ;;
    *) ids+=("$1") ;;
  esac
  shift
done
[[ -f "$list" ]] || { echo "mutate.sh: no mutant list $list" >&2; exit 2; }
work="${MUTATE_DIR:-$root/build-mutate}"
src="$work/src"
build="$src/build-rel"
timeout="${MUTATE_TIMEOUT:-120}"
jobs="${MUTATE_JOBS:-2}"
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$root")}"

# Test sets (ctest -R regexes): small, fast, and each able to see its area's bugs.
declare -A sets=(
  [rtl]='^Named/Regression\.BitExactWithGoldenAndTimingAsDocumented/(w3_d16_p16_150x33|w5_d24_p3_99x31|w5_d16_p4_flat_64x17|w5_d16_p16_stripes_64x17|w3_d1_p1_64x9)( |$)|^BlockLatency\.|^M4kRam|^WtaTree|^WtaNode|^WtaLevel|^LineBuffer\.|^Sequence\.TwoFrames'
  [stall]='^Injection/Faults\.BitExactAndSlower/(stalls|stalls_multiplexed)( |$)|^BlockLatency\.DisparityOutput'
  [protocol]='^FrameControllerProtocol\.'
  [opencv]='^Grid/OpenCvMode\.EveryCodeEqualsGoldenAndStereoBM/(w5_d16_t10_u15_cap31_p4_h41|w7_d16_t0_u0_cap31_p4_h33_stripes|w9_d16_t10_u15_cap31_p16_h32_stripes)( |$)|^BlockLatency\.|^SubpixelArithmetic'
  [timing]='^Timing\.|^TopEstimate\.ReferenceConfigurationByHand|^Named/Regression\.BitExactWithGoldenAndTimingAsDocumented/(w3_d16_p16_150x33|w5_d24_p3_99x31)( |$)|^Points/ResetMidRun\.FollowingFramesExact/mid_first_frame( |$)|^Sweep\.'
  [golden]='^Golden(Stages|Ties|KnownShift|Validity|Input|Census|Match|LeftRight|Median)\.|^Census/GoldenMatchVsReference|^OddSizes/GoldenVsBruteForce|^BmStages|^BmLeftRight|^Grid/BmVersusOpenCv\.EveryCodeEqualXSobel/w5_d16( |$)|^RunStereoBM|^Named/Regression\.BitExactWithGoldenAndTimingAsDocumented/w5_d16_p4_flat_64x17( |$)'
  [goldensgm]='^GoldenSgm\.'
  [tb]='^(CheckerFires|InputFaultFires)\.|^FailingRunExitsOne\.'
  [tbcli]='^FailingRunExitsOne\.'
  [common]='^(DisparityMap|ImageIo|Pfm|GroundTruth|Masks|DerivedOcclusion|Metrics|PipelineConfig|Cases/PfmMalformed|LoaderBadInput|GoldenCli)\.|^Cases/PfmMalformed'
  [matching]='^MatchingBlocks\.|^MatchingSim\.'
  [sgm]='^SgmSim\.|^SgmBlocks\.|^SgmPath'
  [fill]='^HoleFillSim\.|^GoldenHoleFill\.|^MatchingBlocks\.HoleFill'
  [bmlr]='^BmLrCheck\.|^(Grid/)?BmLrCheckSim\.|^FrameScorerLeftRight\.'
  [browser]='^ReportBrowser\.'
  [eval]='^(Pictures|Progress)\.'
  # The Verilog twin's mutants: lockstep against the SystemC model (the RTL's assertions on) in the configuration with
  # every block (census, the check, the median, P < D, gaps, stalls and a mid-frame reset); the formal proofs for
  # the controller's FIFO and credit logic (not hdl_assertions_fire: its tamper cases' patterns are some mutants'
  # own lines, so it would fail for the wrong reason); hdlsad: a SAD configuration (P < D,
  # gaps, stalls) for the SAD lanes, which the census configuration does not elaborate. Each mutant Verilates its own
  # plugin (the plugin cache is keyed by the sources' contents, so a mutant never gets the unmutated model).
  [hdl]='^Configs/Lockstep\.NoDivergenceAndBitExact/census_c3_w3_d8_p4_lr0_median_gaps_stalls_reset( |$)'
  [hdlformal]='^formal_proofs$'
  [hdlsad]='^Configs/Lockstep\.NoDivergenceAndBitExact/w3_d16_p4_gaps_stalls( |$)'
)

# The executables each set needs: a mutant rebuilds only these (make brings any stale one up to date when its
# set comes round).
declare -A targets=(
  [rtl]='test_tb_regression test_rtl_latency test_rtl_blocks test_rtl_unit test_tb_sequence'
  [stall]='test_tb_faults test_rtl_latency'
  [protocol]='test_rtl_blocks'
  [opencv]='test_tb_opencv_mode test_rtl_latency'
  [timing]='test_rtl_unit test_tb_regression test_tb_faults test_resources_unit'
  [golden]='test_golden_sad test_golden_census test_golden_bm test_golden_opencv_bm test_tb_regression'
  [goldensgm]='test_golden_sgm'
  [tb]='test_tb_checkers test_tb_checker_cli tb_fault_run'
  [tbcli]='test_tb_checker_cli tb_fault_run'
  [common]='test_eval_unit test_rtl_unit test_golden_cli stereo_golden'
  [matching]='test_rtl_latency test_tb_matching'
  [sgm]='test_tb_sgm test_rtl_latency test_rtl_unit'
  [fill]='test_tb_hole_fill test_golden_census test_rtl_latency'
  [bmlr]='test_rtl_latency test_tb_bm_lr_check test_tb_report_content'
  [browser]='test_tb_report_browser stereo_tb'
  [eval]='test_eval_unit'
  [hdl]='test_hdl_lockstep'
  [hdlformal]='test_hdl_lockstep'
  [hdlsad]='test_hdl_lockstep'
)
# The HDL tests must read the scratch copy's hdl/ (compiled into the scratch build) and its own plugin cache.
unset STEREO_HDL_DIR STEREO_HDL_CACHE_DIR

# The scratch copy: every file git knows of (committed or not), plus untracked files not ignored.
echo "mutate.sh: scratch copy in $src"
mkdir -p "$src"
# Only files whose content differs are rewritten, so make rebuilds just what changed since the last run.
(cd "$root" && git ls-files -co --exclude-standard -z) | python3 -c '
import os, shutil, sys
root, dest = sys.argv[1], sys.argv[2]
for name in sys.stdin.buffer.read().decode().split("\0"):
    if not name or not os.path.isfile(os.path.join(root, name)):
        continue
    src, dst = os.path.join(root, name), os.path.join(dest, name)
    if os.path.isfile(dst) and open(src, "rb").read() == open(dst, "rb").read():
        continue
    os.makedirs(os.path.dirname(dst), exist_ok=True)
    shutil.copyfile(src, dst)
    shutil.copymode(src, dst)
' "$root" "$src" || { echo "mutate.sh: cannot copy the sources" >&2; exit 2; }
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
    -DSTEREO_FUZZ_TESTS=OFF >"$work/configure.log" 2>&1 || { echo "mutate.sh: configure failed ($work/configure.log)" >&2; exit 2; }
fi
echo "mutate.sh: building the unmutated copy"
cmake --build "$build" -j "$jobs" >"$work/build.log" 2>&1 || { echo "mutate.sh: the unmutated copy does not build ($work/build.log)" >&2; exit 2; }

results="$work/results.tsv"
printf 'id\tresult\tseconds\tbug\n' >"$results"
killed=0 survived=0 na=0
started=$SECONDS
while IFS=$'\t' read -r id file pattern replacement tests ci bug; do
  [[ -z "$id" || "$id" == \#* ]] && continue
  if [[ ${#ids[@]} -gt 0 ]]; then
    hit=0; for want in "${ids[@]}"; do [[ "$want" == "$id" ]] && hit=1; done
    [[ $hit == 1 ]] || continue
  elif [[ $sample == 1 && "$ci" != ci ]]; then
    continue
  fi
  t0=$SECONDS
  target="$src/$file"
  # Apply: the literal pattern must occur exactly once.
  count=$(python3 "$root/tools/replace_once.py" --escapes "$target" "$pattern" "$replacement")
  if [[ "$count" != 1 ]]; then
    result="not applicable (pattern found ${count/missing/in no file} times)"
    [[ "$count" == missing ]] && result="not applicable (no file $file)"
    na=$((na + 1))
  else
    regex="$tests"
    build_targets=()
    if [[ "$tests" == @* ]]; then
      regex="${sets[${tests#@}]:-}"
      read -r -a build_targets <<<"${targets[${tests#@}]:-}"
    fi
    target_args=()
    [[ ${#build_targets[@]} -gt 0 ]] && target_args=(--target "${build_targets[@]}")
    if [[ -z "$regex" ]]; then
      result="not applicable (no test set $tests)"; na=$((na + 1))
    elif ! cmake --build "$build" -j "$jobs" "${target_args[@]}" >"$work/$id.build.log" 2>&1; then
      result="killed (build fails)"; killed=$((killed + 1))
    else
      if ctest --test-dir "$build" -R "$regex" -j "$jobs" --timeout "$timeout" --stop-on-failure \
          >"$work/$id.test.log" 2>&1; then
        if grep -q "No tests were found" "$work/$id.test.log"; then
          result="not applicable (no test matches $tests)"; na=$((na + 1))
        else
          result="survived"; survived=$((survived + 1))
        fi
      else
        # The first failed test of ctest's summary ("  12 - Name # GetParam() = ... (Failed)"): name and reason.
        first=$(grep -m1 -E '^[[:space:]]*[0-9]+ - .*\(' "$work/$id.test.log" |
          sed -E 's/^[[:space:]]*[0-9]+ - ([^ ]+).*\(([^)]*)\)[[:space:]]*$/\1 (\2)/')
        result="killed (${first:-a test failed})"; killed=$((killed + 1))
      fi
    fi
    # Restore the original (a fresh timestamp, so the next build recompiles it).
    cp "$root/$file" "$target"
  fi
  printf '%-4s %-70s %4ss  %s\n' "$id" "$result" "$((SECONDS - t0))" "$bug"
  printf '%s\t%s\t%s\t%s\n' "$id" "$result" "$((SECONDS - t0))" "$bug" >>"$results"
done <"$list"
cmake --build "$build" -j "$jobs" >"$work/build.log" 2>&1 || true  # back to the unmutated copy
echo "mutate.sh: $killed killed, $survived survived, $na not applicable in $((SECONDS - started)) s (results: $results)"
[[ $survived == 0 ]]
