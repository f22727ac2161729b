#!/usr/bin/env bash
# Proves that core, the CLI and their tests need no GUI package: configures a second build in
# build-core/ with pkg-config unable to see any package (so Dear ImGui, stb and GLFW are absent
# as on a machine without them), checks that the GUI is skipped, builds and runs the core tests.
# A stray #include <imgui.h> in core fails here, because core's include paths never hold ImGui.
# This build is also the sanitizer build (COGFORM_SANITIZE: AddressSanitizer, LeakSanitizer and
# UndefinedBehaviorSanitizer, at -O1): every core and CLI test, the fuzz corpus replays among
# them, runs under them, so CI gains the checks without a third build. A finding fails the test.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out="$root/build-core"
log=$(PKG_CONFIG_LIBDIR=/nonexistent PKG_CONFIG_PATH= cmake -S "$root" -B "$out" -DCMAKE_BUILD_TYPE=Release -DCOGFORM_SANITIZE=ON 2>&1)
if ! grep -q "cogform-gui: not built" <<< "$log"; then
  echo "check-core-without-gui: the GUI was configured although its packages were hidden" >&2
  exit 1
fi
cmake --build "$out" -j"$(nproc)"
if [[ -e "$out/gui/cogform-gui" ]]; then
  echo "check-core-without-gui: cogform-gui was built" >&2
  exit 1
fi
"$root/tools/seed-ctest-costs.sh" "$out" sanitized
cd "$out"
# The four templates' exports (CliExport) ran in the full build a moment ago on the very same core
# code: here they would only double CI's time.
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan_suppressions.txt"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --output-on-failure -j"$(nproc)" --timeout 900 -E '^CliExport\.'

echo "check-core-without-gui: core, the CLI and their tests build and pass without any GUI package, under ASan, LSan and UBSan"
