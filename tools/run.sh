#!/usr/bin/env bash
# The main job: builds stereo_tb alone (no test executables; stereo_tb builds a --model hdl plugin itself when
# asked), then streams the embedded default scene through the SystemC model and writes out/report.html,
# out/report.json, out/disparity.pfm and the pictures (disparity.png, gt.png, error.png, stereobm.png,
# stereosgbm.png). Extra arguments go to stereo_tb.
set -euo pipefail
STEREO_BUILD_TARGETS=stereo_tb source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
exec "$STEREO_BUILD/bin/stereo_tb" --out-dir "${STEREO_OUT:-$STEREO_ROOT/out}" "$@"
