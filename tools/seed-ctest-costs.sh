#!/usr/bin/env bash
# Usage: tools/seed-ctest-costs.sh BUILD_DIR release|sanitized
# ctest -j starts the tests it knows to be slow first, from BUILD_DIR/Testing/Temporary/
# CTestCostData.txt, which it writes after every run. A fresh build has none, and ran its slowest
# tests in the order they are numbered: the windup's retarget (107 s under the sanitizers) came
# near the end, with one core idle beside it. This gives such a build the seconds CI measured
# (tests/ctest_costs/, tests of 3 s and more); from its first run on, ctest keeps its own.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=$1/Testing/Temporary
if [[ ! -f $dir/CTestCostData.txt ]]; then
  mkdir -p "$dir"
  cp "$root/tests/ctest_costs/$2.txt" "$dir/CTestCostData.txt"
fi
