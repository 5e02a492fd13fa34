#!/usr/bin/env bash
# The main job: builds what is needed, then runs the golden model on the embedded default scene and writes
# out/disparity.pfm (until the SystemC testbench lands). Extra arguments go to stereo_golden.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
scene="$STEREO_ROOT/data/scenes/default"
exec "$STEREO_BUILD/bin/stereo_golden" --left "$scene/im0.png" --right "$scene/im1.png" --gt "$scene/disp0GT.pfm" \
  --with-opencv --out-dir "${STEREO_OUT:-$STEREO_ROOT/out}" "$@"
