#!/usr/bin/env bash
# Installs what is missing, builds ERS and runs the operator console on the simulated robot.
# With no display (no $DISPLAY / $WAYLAND_DISPLAY) it falls back to a headless run and says so.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
BIN=${BUILD_DIR:-build}/bin
if [ -x "$BIN/ers-console" ]; then
  # With no display the console runs its pipeline and robot link headless, says so, and prints a summary.
  exec "$BIN/ers-console" "$@"
fi
echo "run: the console was not built (Qt 6 missing?); rendering a simulated walk headless instead"
OUT=${OUT:-out/walk}
"$BIN/ers" simulate --scenario mixed-walk --frames 300 --seed 1 --camera walking --out "$OUT"
echo "run: wrote $OUT/video.avi and $OUT/gt.jsonl"
