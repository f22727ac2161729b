#!/usr/bin/env bash
# Benchmark of `cogform export` (issue 11, item 11): the DRIVETRAIN car_sports design at the
# default 0.25 mm voxel, RUNS times with an empty shape cache (cold) and RUNS times with it
# filled (warm), run one after the other on this machine. Prints the median seconds of every
# step, the median total and peak memory of each kind, and their ratio to the budget (10 s warm,
# 20 s cold, 4 GiB). Needs a Release build (tools/build.sh) and ../shared/meshes/car_sports.obj
# or a shape given as SHAPE=path; CLI=path benchmarks another build of cogform (an older version,
# side by side). "total" is the export's own steps; "wall" is the whole command, the opening of
# the session (the shape's distance field, cached after the first run) included.
# Usage: tools/bench_export.sh [RUNS]   (default 3)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-3}
cli=${CLI:-$root/build/tools/cogform}
shape=${SHAPE:-$root/../shared/meshes/car_sports.obj}
[[ -x $cli ]] || { echo "bench_export: build first (tools/build.sh): $cli is missing" >&2; exit 2; }
[[ -f $shape ]] || { echo "bench_export: the shape $shape is missing (set SHAPE=...)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "bench_export: GNU time is needed for peak memory (apt-get install time)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
shape_options=(--shape "$shape" --shape-size 200 --shape-up y)
"$cli" retarget --template "$root/templates/drivetrain.json" "${shape_options[@]}" \
  --edits "$root/templates/edits/drivetrain_car_sports.json" --out "$work/design" > /dev/null

one() {  # kind index
  local cache=$work/cache-$1-$2
  [[ $1 == warm ]] && cache=$work/cache-warm
  /usr/bin/time -f "peak_kib %M wall_s %e" -o "$work/$1-$2.mem" \
    "$cli" export --template "$root/templates/drivetrain.json" "${shape_options[@]}" \
    --design "$work/design/design.json" --out "$work/out-$1-$2" --cache "$cache" > "$work/$1-$2.log" 2>/dev/null
}
one warm 0  # fills the warm cache; not counted
for ((i = 1; i <= runs; ++i)); do
  one cold "$i"
  one warm "$i"
done

python3 - "$work" "$runs" <<'EOF'
import re, statistics, sys
work, runs = sys.argv[1], int(sys.argv[2])
budget = {"cold": (20.0, 4 * 1024 * 1024), "warm": (10.0, 4 * 1024 * 1024)}
steps, order = {}, []
for kind in ("cold", "warm"):
    for i in range(1, runs + 1):
        for line in open(f"{work}/{kind}-{i}.log"):
            m = re.match(r"^  (\S.*?)\s+(\d+\.\d+) s$", line)
            if not m:
                continue
            name = m.group(1).replace(" (cached)", "")
            if name not in order:
                order.append(name)
            steps.setdefault((kind, name), []).append(float(m.group(2)))
        mem = open(f"{work}/{kind}-{i}.mem").read()
        steps.setdefault((kind, "peak memory"), []).append(float(re.search(r"peak_kib (\d+)", mem).group(1)))
        steps.setdefault((kind, "wall"), []).append(float(re.search(r"wall_s ([\d.]+)", mem).group(1)))
print(f"cogform export, DRIVETRAIN car_sports, 0.25 mm voxels: medians of {runs} runs (seconds)")
print(f"  {'step':40s} {'cold':>8s} {'warm':>8s}")
for name in order:
    c, w = (statistics.median(steps.get((k, name), [0])) for k in ("cold", "warm"))
    print(f"  {name:40s} {c:8.2f} {w:8.2f}")
for kind in ("cold", "warm"):
    total = statistics.median(steps[(kind, "total")])
    wall = statistics.median(steps[(kind, "wall")])
    peak = statistics.median(steps[(kind, "peak memory")])
    t_budget, m_budget = budget[kind]
    print(f"  {kind}: total {total:.2f} s = {total / t_budget:.2f} x the {t_budget:.0f} s budget, "
          f"wall {wall:.2f} s = {wall / t_budget:.2f} x; "
          f"peak {peak / 1024 / 1024:.2f} GiB = {peak / m_budget:.2f} x the 4 GiB budget")
EOF
