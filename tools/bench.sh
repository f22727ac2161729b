#!/usr/bin/env bash
# The speed suite (issue 15): one table of drag-step medians, printed as markdown.
#  1. Each template's documented edit script: the fast projection's median drag step, the paper's
#     BFGS on the same script, and their ratio (`cogform profile --method both`); the Newton limit
#     (one Jacobian evaluation and one sparse Cholesky of the hard problem at the final state) and
#     the median step as a multiple of it.
#  2. Drags the scripts do not contain: tools/make_drag_script.py (seed 1) pushes each of the first
#     COMPONENTS draggable parts (default 8) along a random direction, into its nearest neighbour,
#     and every fourth part in one long jump; offsets ("by"), so they apply wherever the part is.
#  3. Scaling: generated gear trains (tools/make_gear_train.py) of 11, 101, 1001 and 10,001
#     components, fast only, with the growth exponent of the median step between sizes and the
#     peak memory (LARGE=0 leaves out the 10,001-part one: about 30 s and 1 GB).
#  4. The editor (build/gui/cogform-gui under xvfb-run) on each documented script: its median
#     frame interval and work during drags, and its worker's drag step against the CLI's.
#  5. Shape edits to a valid state on car_sports and on a 586k-triangle subdivision of it.
# (Printed in the order 1, 2, 4, 5, 3.)
# Medians are over the steps of one run; the machine is shared, so compare builds in one run of
# each, side by side. Needs a Release build (tools/build.sh) and python3. The shared meshes
# (../shared/meshes) are used when present; rows whose mesh is absent are skipped.
# Usage: [PAPER=0] [COMPONENTS=K] [LARGE=0] [CLI=path] tools/bench.sh
#   PAPER=0 skips the paper's method in part 2 (its releases take seconds each).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cli=${CLI:-$root/build/tools/cogform}
components=${COMPONENTS:-8}
paper=${PAPER:-1}
[[ -x $cli ]] || { echo "bench: build first (tools/build.sh): $cli is missing" >&2; exit 2; }
command -v python3 > /dev/null || { echo "bench: needs python3" >&2; exit 2; }
meshes=$root/../shared/meshes
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name|template|mesh|shape options|documented script
cases=(
  "DRIVETRAIN car|drivetrain|$root/assets/car.obj||drivetrain_car"
  "DRIVETRAIN car_sports|drivetrain|$meshes/car_sports.obj|--shape-size 200 --shape-up y|drivetrain_car_sports"
  "ROTORS car_sports|rotors|$meshes/car_sports.obj|--shape-size 200 --shape-up y|rotors_car_sports"
  "WIND-UP penguin|windup|$meshes/penguin.obj|--shape-size 250 --shape-up y --offset 20,0,0 --segmentation $root/templates/segmentations/windup_penguin.json|windup_penguin"
  "TAPPING hand|tapping|$meshes/hand.obj|--shape-size 220 --shape-up z --shape-yaw 0 --offset 2.234,-40.835,0|tapping_hand"
  "GEAR-TRAIN gearbox|gear_train|$root/assets/gearbox.obj||gear_train_gearbox"
)

# Prints one table row from a profile's JSON: steps, medians, ratio, iterations a step, halvings, rejected.
row() {
  python3 - "$@" << 'EOF'
import json, sys
label, path = sys.argv[1], sys.argv[2]
p = json.load(open(path))
fast = p.get("fast", {}).get("drag_steps")
paper = p.get("paper", {}).get("drag_steps")
def ms(s): return "%.2f" % s["median_ms"] if s else "-"
ratio = "%.1fx" % p["median_ratio_paper_over_fast"] if "median_ratio_paper_over_fast" in p else "-"
s = fast or paper
limit = "%.3f | %.1fx" % (p["newton_limit_ms"], p["median_step_over_newton_limit"]) if "newton_limit_ms" in p else "- | -"
print("| %s | %d | %s | %s | %s | %s | %.1f | %d | %d |" % (label, s["count"], ms(fast), ms(paper), ratio, limit,
      s["iterations"] / max(1, s["count"]), s["halvings"], s["rejected"]))
EOF
}

echo "Machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo), $(uname -r); $(date -u +%F)"
echo
echo "| case | drag steps | fast median ms | paper median ms | paper / fast | Newton limit ms | fast / limit | iterations a step (fast) | halvings | rejected |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for entry in "${cases[@]}"; do
  IFS='|' read -r name template mesh options script <<< "$entry"
  [[ -f $mesh ]] || { echo "bench: skipping $name ($mesh is absent)" >&2; continue; }
  read -r -a opts <<< "$options"
  common=(--template "$root/templates/$template.json" --shape "$mesh" "${opts[@]}")
  key=$(echo "$name" | tr ' ' '_')
  if "$cli" profile "${common[@]}" --edits "$root/templates/edits/$script.json" --method both --json "$work/$key.doc.json" > "$work/$key.doc.log" 2>&1; then
    row "$name, documented script" "$work/$key.doc.json"
  else
    echo "| $name, documented script | failed: $(tail -1 "$work/$key.doc.log" | cut -c1-150) |"
  fi
  python3 "$root/tools/make_drag_script.py" "$root/templates/$template.json" 1 "$components" > "$work/$key.gen_edits.json"
  method=both
  [[ $paper == 0 ]] && method=fast
  if "$cli" profile "${common[@]}" --edits "$work/$key.gen_edits.json" --method "$method" --json "$work/$key.gen.json" > "$work/$key.gen.log" 2>&1; then
    row "$name, generated drags" "$work/$key.gen.json"
  else
    echo "| $name, generated drags | failed: $(tail -1 "$work/$key.gen.log" | cut -c1-150) |"
  fi
done

# 4. The editor on the same documented scripts, under Xvfb (llvmpipe): its median frame interval
#    and frame work during drags, and its worker's drag step against the CLI's median above.
gui=$root/build/gui/cogform-gui
if [[ -x $gui ]] && command -v xvfb-run > /dev/null; then
  echo
  echo "| editor (Xvfb, llvmpipe) | frames during drags | median frame interval ms | median frame work ms | worker drag step median ms | CLI fast median ms | worker / CLI |"
  echo "|---|---|---|---|---|---|---|"
  for entry in "${cases[@]}"; do
    IFS='|' read -r name template mesh options script <<< "$entry"
    [[ -f $mesh ]] || continue
    read -r -a opts <<< "$options"
    key=$(echo "$name" | tr ' ' '_')
    log=$work/$key.gui.log
    if xvfb-run -a -s "-screen 0 1280x800x24" "$gui" --template "$root/templates/$template.json" --shape "$mesh" "${opts[@]}" \
        --script "$root/templates/edits/$script.json" --exit --cache none > "$log" 2>&1; then
      python3 - "$name" "$log" "$work/$key.doc.json" << 'EOF'
import json, os, re, sys
name, log, cli = sys.argv[1:4]
m = re.search(r"during drags (\d+) frames, median interval ([0-9.]+) ms, work ([0-9.]+) ms; (\d+) solver drag steps "
              r"\(worker thread\), median ([0-9.]+) ms", open(log).read())
if not m:
    print("| %s | no figures in the editor's output |" % name)
    sys.exit()
frames, interval, work, steps, worker = m.groups()
fast = json.load(open(cli))["fast"]["drag_steps"]["median_ms"] if os.path.exists(cli) else None
ratio = "%.2fx" % (float(worker) / fast) if fast else "-"
print("| %s | %s | %s | %s | %s | %s | %s |" % (name, frames, interval, work, worker, "%.2f" % fast if fast else "-", ratio))
EOF
    else
      echo "| $name | failed: $(tail -1 "$log" | cut -c1-150) |"
    fi
  done
else
  echo "bench: skipping the editor rows (no build/gui/cogform-gui or no xvfb-run)" >&2
fi

# 5. Shape edits (paper 6.2) to a valid state: each of a scale, a second scale, a slab stretch
#    and back, as an edit script's "shape" steps; the time from the edit to a valid state
#    (edited mesh, its Embree scene, the loaded field read through the edit, the solve) and, in
#    the same run, to the edited mesh's own distance field and the re-solve in it (what an edit
#    took before it had the warped field), on car_sports (97k triangles) and on a copy with every
#    triangle split in six (tools/subdivide_mesh.py, 586k).
if [[ -f $meshes/car_sports.obj ]]; then
  echo
  echo "| shape edit, DRIVETRAIN | triangles | edits | median ms to a valid state | median ms to its own field, re-solved | ratio | rejected |"
  echo "|---|---|---|---|---|---|---|"
  cat > "$work/shape_edits.json" << 'EOF'
{"note": "tools/bench.sh: shape edits of the loaded shape",
 "edits": [{"shape": {"scale": [1.1, 1, 1]}}, {"shape": {"scale": [1.1, 1.1, 1]}},
           {"shape": {"scale": [1.1, 1.1, 1], "slabs": [{"axis": "x", "cut": 0, "amount": 10}]}},
           {"shape": {"scale": [1, 1, 1]}}]}
EOF
  python3 "$root/tools/subdivide_mesh.py" "$meshes/car_sports.obj" "$work/car_sports_x6.obj" 2> /dev/null
  for mesh in "$meshes/car_sports.obj" "$work/car_sports_x6.obj"; do
    key=$(basename "$mesh" .obj)
    if "$cli" profile --template "$root/templates/drivetrain.json" --shape "$mesh" --shape-size 200 --shape-up y \
        --edits "$work/shape_edits.json" --json "$work/$key.shape.json" > "$work/$key.shape.log" 2>&1; then
      python3 - "$key" "$mesh" "$work/$key.shape.json" << 'EOF'
import json, sys
key, mesh, path = sys.argv[1:4]
triangles = sum(1 for line in open(mesh) if line.startswith("f "))
fast = json.load(open(path))["fast"]
s, own = fast["shape_edits"], fast.get("shape_own_fields")
own_ms = "%.0f" % own["median_ms"] if own else "-"
ratio = "%.0fx" % (own["median_ms"] / s["median_ms"]) if own and s["median_ms"] > 0 else "-"
print("| %s | %d | %d | %.1f | %s | %s | %d |" % (key, triangles, s["count"], s["median_ms"], own_ms, ratio, s["rejected"]))
EOF
    else
      echo "| $key | failed: $(tail -1 "$work/$key.shape.log" | cut -c1-150) |"
    fi
  done
fi

echo
echo "| gear train | components | drag steps | fast median ms | growth exponent from the row above | Newton limit ms | fast / limit | peak memory MB |"
echo "|---|---|---|---|---|---|---|---|"
previous_n=0
previous_ms=0
sizes=(11 101 1001)
[[ ${LARGE:-1} == 0 ]] || sizes+=(10001)
for n in "${sizes[@]}"; do
  python3 "$root/tools/make_gear_train.py" "$n" "$work/family"
  log=$work/family/profile_$n.log
  if /usr/bin/env time -f "%M" -o "$work/family/rss_$n" "$cli" profile --template "$work/family/gear_train_$n.json" \
      --shape "$work/family/box_$n.obj" --edits "$work/family/drag_$n.json" --method fast --json "$work/family/$n.json" > "$log" 2>&1; then
    python3 - "$n" "$work/family/$n.json" "$work/family/rss_$n" "$previous_n" "$previous_ms" << 'EOF'
import json, math, sys
n, path, rss, pn, pms = int(sys.argv[1]), sys.argv[2], sys.argv[3], int(sys.argv[4]), float(sys.argv[5])
p = json.load(open(path))
s = p["fast"]["drag_steps"]
mb = int(open(rss).read().split()[-1]) / 1024
growth = "%.2f" % (math.log(s["median_ms"] / pms) / math.log(n / pn)) if pn > 0 and pms > 0 else "-"
limit = "%.3f | %.1fx" % (p["newton_limit_ms"], p["median_step_over_newton_limit"]) if "newton_limit_ms" in p else "- | -"
print("| GEAR-TRAIN-%d | %d | %d | %.2f | %s | %s | %.0f |" % (n, n, s["count"], s["median_ms"], growth, limit, mb))
EOF
    previous_n=$n
    previous_ms=$(python3 -c "import json; print(json.load(open('$work/family/$n.json'))['fast']['drag_steps']['median_ms'])")
  else
    echo "| GEAR-TRAIN-$n | $n | refused | $(grep -m1 'cogform' "$log" | cut -c1-120) | - | - | - | - |"
  fi
done
