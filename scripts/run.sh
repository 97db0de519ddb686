#!/usr/bin/env bash
# Installs what is missing, builds ERS and runs the operator console on the simulated robot.
# With no display (no $DISPLAY / $WAYLAND_DISPLAY) it falls back to a headless run and says so.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh
BIN=${BUILD_DIR:-build}/bin
if [ -x "$BIN/ers-console" ] && { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; }; then
  exec "$BIN/ers-console" "$@"
fi
echo "run: no display found; running headless instead (set DISPLAY, or use xvfb-run, for the console)"
OUT=${OUT:-out/walk}
"$BIN/ers" simulate --scenario mixed-walk --frames 300 --seed 1 --camera walking --out "$OUT"
echo "run: wrote $OUT/video.avi and $OUT/gt.jsonl"
