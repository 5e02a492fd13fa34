#!/usr/bin/env bash
# Accuracy on the Middlebury scenes: builds the project (tools/setup.sh), runs stereo_golden on every scene of
# scenes.tsv in sixteen configurations, and prints a Markdown table of bad1, bad2 and coverage over the scene's
# occlusion mask and over all ground-truth pixels, the share the left-right check rejected, and the count of
# pixels where the golden model and cv::StereoBM differ (opencv-bm rows); then the means over the scenes and the
# issue-10 accuracy targets. docs/accuracy.md explains the figures.
#   sad w9                 --mode sad --window 9             (the reference design's plain SAD on raw grey)
#   census c5 w9           --cost census --census-window 5 --window 9   (census 5 x 5, Hamming cost)
#   ... lr1 / med3 / lr1 med3   each of the two with --lr-check 1, --median 3, or both
#   bm w21      --mode opencv-bm                 (cv::StereoBM's defaults: XSOBEL, blockSize 21, texture 10,
#                                                 uniqueness 15)
#   bm w9       --mode opencv-bm --window 9      (the same, with the SAD mode's window)
#   sgm ...     --aggregation sgm on census c5 w3: the default paths (L,T) and penalties without and with
#               --lr-check 2, and with the check all four, L,TL,T and L,T,TR with theirs (docs/accuracy.md)
#   opencv sgbm b5   cv::StereoSGBM as stereo_golden --with-opencv runs it (MODE_SGBM, blockSize 5, P1 200, P2 800,
#                    preFilterCap 31, uniquenessRatio 10, speckle and disp12MaxDiff off)
# Each run uses the scene's suggested disparity count and its published mask (nonocc.png, or mask0nocc.png for
# the 2014 scenes; none for the 2005/2006 scenes, whose mask columns stay empty).
#
# Usage: tools/accuracy.sh [-c 'LABEL|STEREO_GOLDEN OPTIONS' ...] [SCENE ...]   (default: every scene)
#   -c replaces the configurations by the ones given, e.g.
#   -c 'bm w9 t0 u0|--mode opencv-bm --window 9 --texture-threshold 0 --uniqueness-ratio 0'
# Environment: STEREO_MIDDLEBURY_DIR = the scenes folder (default ../shared/middlebury beside the project);
#   ACCURACY_OUT = folder for each run's JSON, log and maps (default $STEREO_BUILD/accuracy);
#   STEREO_BUILD = build folder (default build/);
#   STEREO_GOLDEN = an already built stereo_golden to use instead of building (skips tools/setup.sh).
# Exit status: 0 when every run succeeded and every opencv-bm run equals cv::StereoBM at every pixel, 1 when one
#   did not (its row says which), 2 on bad usage, a missing scenes folder or an unknown scene. The targets are
#   reported, not enforced.
set -euo pipefail

configs=()
for cost in "sad w9|--mode sad --window 9" "census c5 w9|--mode sad --cost census --census-window 5 --window 9"; do
  configs+=("$cost" "${cost%%|*} lr1|${cost#*|} --lr-check 1" "${cost%%|*} med3|${cost#*|} --median 3"
            "${cost%%|*} lr1 med3|${cost#*|} --lr-check 1 --median 3")
done
configs+=("bm w21|--mode opencv-bm" "bm w9|--mode opencv-bm --window 9")
# Semi-global matching with the defaults of SadConfig (paths L,T, P1, P2), without and with the check, and the other
# path subsets with their own tuned penalties (docs/accuracy.md, "Semi-global matching"); then cv::StereoSGBM
# (MODE_SGBM, blockSize 5, P1 8 x 25, P2 32 x 25, preFilterCap 31, uniquenessRatio 10, speckle and disp12MaxDiff
# off): a leading @opencv_sgbm scores the run's opencv_sgbm map instead of the golden one.
sgm="--mode sad --cost census --census-window 5 --window 3 --aggregation sgm --lr-check 2"
configs+=("sgm L,T c5 w3|${sgm% --lr-check 2}" "sgm L,T c5 w3 lr2|$sgm"
          "sgm all c5 w3 lr2|$sgm --sgm-paths L,TL,T,TR --sgm-p1 72 --sgm-p2 216"
          "sgm L,TL,T c5 w3 lr2|$sgm --sgm-paths L,TL,T --sgm-p1 54 --sgm-p2 288"
          "sgm L,T,TR c5 w3 lr2|$sgm --sgm-paths L,T,TR --sgm-p1 54 --sgm-p2 216")
configs+=("opencv sgbm b5|@opencv_sgbm --mode sad --window 5")
given=()
while getopts "c:h" opt; do
  case $opt in
    c) [[ $OPTARG == ?*\|* ]] || { echo "accuracy: -c needs 'LABEL|OPTIONS', got '$OPTARG'" >&2; exit 2; }
       given+=("$OPTARG") ;;
    h) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
((${#given[@]} == 0)) || configs=("${given[@]}")

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scenes_dir="${STEREO_MIDDLEBURY_DIR:-$root/../shared/middlebury}"
index="$scenes_dir/scenes.tsv"
if [[ ! -f $index ]]; then
  echo "accuracy: no scene index at $index (set STEREO_MIDDLEBURY_DIR)" >&2
  exit 2
fi

# Every leaf of a JSON file as one "dotted.path<TAB>value" line (strings unquoted, array elements by index).
# A small tokenizer rather than line matching, so it does not depend on how the file is indented.
flatten_json() {
  awk '
    { text = text $0 "\n" }
    function emit(value) { print path_of(depth) "\t" value; pending = 0 }
    function path_of(d,   p, i) {
      p = ""
      for (i = 1; i <= d; i++) p = p (p == "" ? "" : ".") name[i]
      return p
    }
    function next_index() { if (is_array[depth]) name[depth] = count[depth]++ }
    END {
      n = length(text); depth = 0; pending = 0
      for (i = 1; i <= n; i++) {
        c = substr(text, i, 1)
        if (c ~ /[ \t\r\n,:]/) continue
        if (c == "{" || c == "[") {
          if (depth > 0 && !pending) next_index()
          depth++; is_array[depth] = (c == "["); count[depth] = 0; pending = 0
          if (!is_array[depth]) name[depth] = ""
          continue
        }
        if (c == "}" || c == "]") { depth--; pending = 0; continue }
        if (c == "\"") {
          s = ""
          for (i++; i <= n; i++) {
            c = substr(text, i, 1)
            if (c == "\\") { i++; s = s substr(text, i, 1); continue }
            if (c == "\"") break
            s = s c
          }
          # A string followed by ":" is a key; otherwise it is a value.
          j = i + 1
          while (substr(text, j, 1) ~ /[ \t\r\n]/) j++
          if (substr(text, j, 1) == ":") { name[depth] = s; pending = 1 }
          else { if (!pending) next_index(); emit(s) }
          continue
        }
        s = c
        while (i < n && substr(text, i + 1, 1) !~ /[ \t\r\n,:}\]]/) s = s substr(text, ++i, 1)
        if (!pending) next_index()
        emit(s)
      }
    }' "$1"
}

# The value at a dotted path in flatten_json's output ("" when absent).
field() { awk -F '\t' -v want="$2" '$1 == want { print $2; exit }' "$1"; }

# A fraction as a percentage with two decimals; "" stays "".
percent() { [[ -z $1 ]] || awk -v f="$1" 'BEGIN { printf "%.2f %%", 100 * f }'; }

# Columns of scenes.tsv by header name, so a reordered index still reads right.
read -r -a header < "$index"
column_of() {
  local i
  for i in "${!header[@]}"; do [[ ${header[i]} == "$1" ]] && { echo "$i"; return; }; done
  echo "accuracy: $index has no column '$1'" >&2
  exit 2
}
c_scene=$(column_of scene); c_left=$(column_of left); c_right=$(column_of right); c_gt=$(column_of gt)
c_scale=$(column_of gt_scale); c_ndisp=$(column_of num_disparities); c_mask=$(column_of nonocc_mask)

wanted=("$@")
for w in "${wanted[@]}"; do
  if ! awk -F '\t' -v want="$w" -v col=$((c_scene + 1)) 'NR > 1 && $col == want { found = 1 } END { exit !found }' \
      "$index"; then
    echo "accuracy: $index has no scene '$w'" >&2
    exit 2
  fi
done

# Build only once the arguments are known to be good.
if [[ -n ${STEREO_GOLDEN:-} ]]; then
  golden=$STEREO_GOLDEN
  [[ -x $golden ]] || { echo "accuracy: STEREO_GOLDEN '$golden' is not an executable" >&2; exit 2; }
  STEREO_BUILD="${STEREO_BUILD:-$root/build}"
else
  source "$root/tools/setup.sh" >&2
  golden="$STEREO_BUILD/bin/stereo_golden"
fi
out="${ACCURACY_OUT:-$STEREO_BUILD/accuracy}"
mkdir -p "$out"

status=0
rows=()     # Markdown rows of the main table
sums=()     # per configuration: "scenes all_bad1 all_cov mask_scenes mask_bad1 mask_cov all_bad2 mask_bad2 lr_rejected"
for k in "${!configs[@]}"; do sums[k]="0 0 0 0 0 0 0 0 0"; done

while IFS=$'\t' read -r -a f; do
  scene=${f[c_scene]}
  if ((${#wanted[@]})); then
    match=0
    for w in "${wanted[@]}"; do [[ $w == "$scene" ]] && match=1; done
    ((match)) || continue
  fi
  dir="$scenes_dir/$scene"
  mask_args=()
  mask_kind=""
  if [[ ${f[c_mask]} != - && -n ${f[c_mask]} ]]; then
    mask_kind=nonocc
    [[ ${f[c_mask]} == mask0nocc* ]] && mask_kind=mask0nocc
    mask_args=(--mask "$dir/${f[c_mask]}" --mask-kind "$mask_kind")
  fi
  for k in "${!configs[@]}"; do
    label=${configs[k]%%|*}
    read -r -a mode_args <<< "${configs[k]#*|}"
    scored=golden  # the JSON object whose metrics the row shows
    if [[ ${mode_args[0]} == @opencv_sgbm ]]; then
      scored=opencv_sgbm
      mode_args=("${mode_args[@]:1}")
    fi
    run="$out/$scene/${label// /_}"
    mkdir -p "$run"
    echo "accuracy: $scene, $label" >&2
    if ! "$golden" --left "$dir/${f[c_left]}" --right "$dir/${f[c_right]}" --gt "$dir/${f[c_gt]}" \
        --gt-scale "${f[c_scale]}" --disparities "${f[c_ndisp]}" "${mask_args[@]}" "${mode_args[@]}" \
        --with-opencv --out-dir "$run" --json result.json > "$run/log.txt" 2>&1; then
      echo "accuracy: $scene, $label failed (see $run/log.txt)" >&2
      rows+=("| $scene | $label | ${f[c_ndisp]} | ${mask_kind:-—} | failed | | | | | | | |")
      status=1
      continue
    fi
    flatten_json "$run/result.json" > "$run/result.tsv"
    all_bad1=$(field "$run/result.tsv" "$scored.metrics.all.bad1")
    all_bad2=$(field "$run/result.tsv" "$scored.metrics.all.bad2")
    all_cov=$(field "$run/result.tsv" "$scored.metrics.all.coverage")
    mask_bad1=$(field "$run/result.tsv" "$scored.metrics.mask.bad1")
    mask_bad2=$(field "$run/result.tsv" "$scored.metrics.mask.bad2")
    mask_cov=$(field "$run/result.tsv" "$scored.metrics.mask.coverage")
    lr_rejected=$(field "$run/result.tsv" accuracy.lr_rejected)
    [[ -n $lr_rejected ]] || lr_rejected=0
    lr_cell=—  # only runs with --lr-check have a rejected share
    [[ $(field "$run/result.tsv" config.lr_check) == -1 ]] || lr_cell=$(percent "$lr_rejected")
    mismatches="—"
    if [[ $(field "$run/result.tsv" mode) == opencv-bm ]]; then
      mismatches=$(field "$run/result.tsv" opencv.mismatches)
      if [[ $mismatches != 0 ]]; then
        echo "accuracy: $scene, $label differs from cv::StereoBM at '${mismatches:-?}' pixels" >&2
        status=1
      fi
    fi
    if [[ -z $all_bad1 || -z $all_cov || ( -n $mask_kind && -z $mask_bad1 ) ]]; then
      echo "accuracy: $scene, $label: $run/result.json lacks the metrics" >&2
      status=1
    fi
    rows+=("| $scene | $label | ${f[c_ndisp]} | ${mask_kind:-—} | $(percent "$mask_bad1") | $(percent "$mask_bad2") \
| $(percent "$mask_cov") | $(percent "$all_bad1") | $(percent "$all_bad2") | $(percent "$all_cov") \
| $lr_cell | $mismatches |")
    sums[k]=$(awk -v s="${sums[k]}" -v b="$all_bad1" -v c="$all_cov" -v mb="$mask_bad1" -v mc="$mask_cov" \
      -v b2="$all_bad2" -v mb2="$mask_bad2" -v lr="$lr_rejected" \
      'BEGIN { split(s, a, " "); a[1]++; a[2] += b; a[3] += c; a[7] += b2; a[9] += lr
               if (mb != "") { a[4]++; a[5] += mb; a[6] += mc; a[8] += mb2 }
               printf "%d %.17g %.17g %d %.17g %.17g %.17g %.17g %.17g\n", a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], a[9] }')
  done
done < <(tail -n +2 "$index")


echo "| scene | configuration | D | mask | mask bad1 | mask bad2 | mask coverage | all bad1 | all bad2 | all coverage | LR rejected | OpenCV mismatches |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
echo
echo "| configuration | scenes | mean all bad1 | mean all bad2 | mean all coverage | mean LR rejected | scenes with a mask | mean mask bad1 | mean mask bad2 | mean mask coverage |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for k in "${!configs[@]}"; do
  awk -v label="${configs[k]%%|*}" -v s="${sums[k]}" 'BEGIN {
    split(s, a, " ")
    if (a[1] == 0) { printf "| %s | 0 | | | | | | | | |\n", label; exit }
    printf "| %s | %d | %.2f %% | %.2f %% | %.2f %% | %.2f %% | %d | ", label, a[1], 100 * a[2] / a[1], 100 * a[7] / a[1],
           100 * a[3] / a[1], 100 * a[9] / a[1], a[4]
    if (a[4] > 0) printf "%.2f %% | %.2f %% | %.2f %% |\n", 100 * a[5] / a[4], 100 * a[8] / a[4], 100 * a[6] / a[4]
    else print "| | |"
  }'
done

# The issue-10 targets over the scenes run (all ground-truth pixels), when their configurations were among them.
mean_of() {  # label, field (2 = bad1, 3 = coverage): the mean over the scenes, or "" when the label was not run
  local k
  for k in "${!configs[@]}"; do
    if [[ ${configs[k]%%|*} == "$1" ]]; then
      awk -v s="${sums[k]}" -v f="$2" 'BEGIN { split(s, a, " "); if (a[1] > 0) printf "%.17g", a[f] / a[1] }'
      return
    fi
  done
}
sad_b=$(mean_of "sad w9" 2); sad_c=$(mean_of "sad w9" 3)
cen_b=$(mean_of "census c5 w9" 2); cen_c=$(mean_of "census c5 w9" 3)
lr_b=$(mean_of "census c5 w9 lr1" 2); lr_c=$(mean_of "census c5 w9 lr1" 3)
bm_b=$(mean_of "bm w9" 2); bm_c=$(mean_of "bm w9" 3)
if [[ -n $sad_b && -n $cen_b ]] || [[ -n $lr_b && -n $bm_b ]]; then
  echo
  echo "| target | measured | holds |"
  echo "|---|---|---|"
fi
if [[ -n $sad_b && -n $cen_b ]]; then
  awk -v sb="$sad_b" -v sc="$sad_c" -v cb="$cen_b" -v cc="$cen_c" 'BEGIN {
    printf "| census c5 w9 mean all bad1 <= 0.6 x sad w9 | %.2f %% vs 0.6 x %.2f %% = %.2f %% (ratio %.3f); coverage %.2f %% vs %.2f %% | %s |\n",
           100 * cb, 100 * sb, 60 * sb, cb / sb, 100 * cc, 100 * sc, cb <= 0.6 * sb ? "yes" : "no" }'
fi
if [[ -n $lr_b && -n $bm_b ]]; then
  awk -v lb="$lr_b" -v lc="$lr_c" -v bb="$bm_b" -v bc="$bm_c" 'BEGIN {
    printf "| census c5 w9 lr1 mean all bad1 < bm w9, coverage >= | bad1 %.2f %% vs %.2f %%; coverage %.2f %% vs %.2f %% | %s |\n",
           100 * lb, 100 * bb, 100 * lc, 100 * bc, (lb < bb && lc >= bc) ? "yes" : "no" }'
fi
exit "$status"
