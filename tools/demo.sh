#!/usr/bin/env bash
# The main job on embedded defaults: installs what is missing, builds (Release), retargets the
# DRIVETRAIN template into the project's own car shape with a scripted drag sequence, and writes
# the results to a folder it prints. Extra arguments go to `cogform retarget`.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
out=${COGFORM_DEMO_OUT:-$root/out/demo}
mkdir -p "$out"
"$root/build/tools/cogform" retarget \
  --template "$root/templates/drivetrain.json" \
  --shape "$root/assets/car.obj" \
  --edits "$root/templates/edits/drivetrain_car.json" \
  --out "$out" "$@"
echo "demo: results in $out (design.json)"
