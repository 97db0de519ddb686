#!/usr/bin/env bash
# Renders docs/img/scenario-<name>.png: frame 45 of each built-in scenario (seed 1, 320x240, walking camera,
# sensor effects on). Usage: docs/img/make-scenario-images.sh [path/to/ers]
set -euo pipefail
ERS=${1:-build/bin/ers}
cd "$(dirname "$0")/../.."
tmp=$(mktemp -d)
for name in open-floor people-crossing wall-ahead stairs-ahead slope-ahead mixed-walk corridor rolling-objects; do
  "$ERS" simulate --scenario "$name" --frames 46 --seed 1 --size 320x240 --camera walking --png --out "$tmp/$name" >/dev/null
  cp "$tmp/$name/frames/000045.png" "docs/img/scenario-$name.png"
done
rm -rf "$tmp"
echo "wrote docs/img/scenario-*.png"
