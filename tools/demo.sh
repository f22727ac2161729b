#!/usr/bin/env bash
# The main job on embedded defaults: installs what is missing, builds (Release), retargets the
# DRIVETRAIN template into the project's own car shape with a scripted drag sequence, exports the
# printable parts (shell, cutaways, fixations, gears, wheels ...) and writes everything to a
# folder it prints. Extra arguments go to `cogform retarget`.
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
"$root/build/tools/cogform" export \
  --template "$root/templates/drivetrain.json" \
  --shape "$root/assets/car.obj" \
  --design "$out/design.json" \
  --out "$out/print"
echo "demo: results in $out (design.json) and $out/print (one STL per part, parts.3mf, fabrication.vdb,"
echo "      fabrication.json with every check, preview.png)"
