#!/usr/bin/env bash
# Installs what is missing (with the GUI's packages and Xvfb), builds (Release) and runs every
# test with ctest, the editor's under Xvfb among them; then proves core builds and passes its
# tests with the GUI packages out of sight (tools/check-core-without-gui.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh" --gui
"$root/tools/build.sh"
"$root/tools/seed-ctest-costs.sh" "$root/build" release
# Under a display of its own: the editor's layer tests draw in this process's GL context and skip
# without one (the end-to-end ones start their own Xvfb beside it).
(cd "$root/build" && xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j"$(nproc)" --timeout 900)
"$root/tools/check-core-without-gui.sh"
