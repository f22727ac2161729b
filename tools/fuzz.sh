#!/usr/bin/env bash
# Fuzzes one loader with libFuzzer (clang, -fsanitize=fuzzer,address,undefined) for SECONDS.
# Targets: template edit_script design segmentation session mesh_obj mesh_stl mesh_ply mesh_off
# (tests/fuzz/fuzz_target.cc).
# Only the loaders and what they need are compiled, so a build takes a minute or two. The corpus starts
# from the repository's own files (as the ctest replay FuzzReplay.TARGET does) and grows in
# build-fuzz/corpus/TARGET; a crash, a leak or a timeout is written to build-fuzz/findings/TARGET/
# (copy it into tests/fuzz/regressions/TARGET/ once fixed: ctest then replays it).
# Usage: tools/fuzz.sh TARGET SECONDS [extra libFuzzer options]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
target=${1:?usage: tools/fuzz.sh TARGET SECONDS}
seconds=${2:?usage: tools/fuzz.sh TARGET SECONDS}
shift 2
case $target in
  template) seeds=("$root"/templates/*.json "$root"/tests/data/*.json) ;;
  edit_script|design) seeds=("$root"/templates/edits/*.json) ;;
  segmentation) seeds=("$root"/templates/segmentations/*.json) ;;
  session) seeds=() ;;
  mesh_obj) seeds=("$root"/assets/*.obj "$root"/tests/data/*.obj) ;;
  mesh_stl|mesh_ply|mesh_off) seeds=() ;;
  *) echo "fuzz: unknown target '$target' (template edit_script design segmentation session mesh_obj mesh_stl mesh_ply mesh_off)" >&2; exit 2 ;;
esac
command -v clang++ > /dev/null || { echo "fuzz: needs clang++ (apt-get install clang libfuzzer-14-dev)" >&2; exit 2; }
out=$root/build-fuzz
mkdir -p "$out/corpus/$target" "$out/findings/$target"
binary=$out/fuzz_$target
# The loaders and what they need, compiled once into one library for every target; the target's
# entry point is compiled on its own (it is chosen at compile time).
sources=("$root"/core/io/{template_json,json_field,json_util,mesh_io,edit_script,design_reader,component_ref}.cc
         "$root"/core/io/{segmentation_json,session_file_reader,shape_edit_json}.cc "$root"/core/model/*.cc
         "$root"/core/geometry/{surface_samples,mesh,shape_segmentation,exact_shape,up_axis}.cc)
flags=(-std=c++17 -O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
       -I"$root/core" -I"$root/tests" -I/usr/include/eigen3)
library=$out/libloaders.a
if [[ ! -f $library || -n $(find "$root/core" -newer "$library" -name '*.[ch]*' -print -quit) ]]; then
  echo "fuzz: building $library" >&2
  rm -rf "$out/obj" && mkdir -p "$out/obj"
  printf '%s\n' "${sources[@]}" | xargs -P "$(nproc)" -I{} sh -c \
    'clang++ "$@" -c "{}" -o "'"$out"'/obj/$(basename "{}" .cc)_$(basename "$(dirname "{}")").o"' _ "${flags[@]}"
  rm -f "$library" && ar rcs "$library" "$out"/obj/*.o
fi
if [[ ! -x $binary || $library -nt $binary || "$root/tests/fuzz/fuzz_target.cc" -nt $binary ]]; then
  echo "fuzz: building $binary" >&2
  clang++ "${flags[@]}" -fsanitize=fuzzer -DCOGFORM_FUZZ_TARGET="\"$target\"" -DCOGFORM_SOURCE_DIR="\"$root\"" \
    "$root/tests/fuzz/fuzz_target.cc" "$library" -lembree3 -o "$binary"
fi
for s in "${seeds[@]}" "$root"/tests/fuzz/seeds/"$target"/*; do
  [[ -f $s ]] && cp -n "$s" "$out/corpus/$target/" 2>/dev/null || true
done
"$binary" "$out/corpus/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -artifact_prefix="$out/findings/$target/" -print_final_stats=1 "$@"
