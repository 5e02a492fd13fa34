#!/usr/bin/env bash
# The test suite: builds what is needed, then runs every CTest test (labels unit, sim, middlebury; the middlebury
# tests read ../shared/middlebury or $STEREO_MIDDLEBURY_DIR and skip cleanly without it).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
ctest --test-dir "$STEREO_BUILD" -j "$(nproc)" --output-on-failure "$@"
