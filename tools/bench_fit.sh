#!/usr/bin/env bash
# How often a template fits a shape with no drags at all (issue 12): every template of templates/
# named below, in every mesh of ../shared/meshes/ and the project's assets, at the size and up
# axis of the table below. For each pair: the retarget's verdict (valid and contained), whole
# teeth, the simulated motion's worst clearance against d_gap, and the fit's time; then the share
# of pairs that pass everything, per template. "outside": the template's parts kept outside the
# shape are (n/a: it has none). Needs a Release build (tools/build.sh).
# The fit stops at its wall-clock budget (8 s), so a pair near it can pass or fail with the
# machine's load: FIT_SECONDS=inf bounds the fit by its counts alone, the same work on every run
# (for comparing two versions; the default is what a user gets). CLI=path runs another build.
# Usage: [FIT_SECONDS=S|inf] [CLI=path] tools/bench_fit.sh [TEMPLATE ...]
#        (default: drivetrain rotors windup tapping)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cli=${CLI:-$root/build/tools/cogform}
fit_options=()
[[ -n ${FIT_SECONDS:-} ]] && fit_options=(--fit-seconds "$FIT_SECONDS")
[[ -x $cli ]] || { echo "bench_fit: build first (tools/build.sh): $cli is missing" >&2; exit 2; }
templates=("$@")
[[ ${#templates[@]} -gt 0 ]] || templates=(drivetrain rotors windup tapping)

# file, then the shape options that put it upright at a model's size (SOURCES.md gives the axes);
# for the four whose upright pose no car or rotor mechanism fits (a plane, a standing man, an
# octopus, a sitting monkey), the axis is left to `--shape-up auto`, as a user would. The size is
# the toy's longest side, 200 mm unless the shape is slender: at 200 mm the airplane's fuselage
# (about 1/8 of its span), the man's trunk and the scorpion's body are thinner than the smallest
# mechanism the templates' bounds allow (gear modules down to 0.6 mm, 10 teeth): the fit says so
# ("the shape is small for the template's smallest parts"), and a user gives such a toy the size
# where it has room.
shapes=(
  "$root/assets/car.obj|"
  "$root/assets/pickup.obj|"
  "$root/../shared/meshes/car_sports.obj|--shape-size 200 --shape-up y"
  "$root/../shared/meshes/airplane.obj|--shape-size 400 --shape-up auto"
  "$root/../shared/meshes/hand.obj|--shape-size 220 --shape-up z"
  "$root/../shared/meshes/human_man.obj|--shape-size 300 --shape-up auto"
  "$root/../shared/meshes/octopus.obj|--shape-size 200 --shape-up auto"
  "$root/../shared/meshes/penguin.obj|--shape-size 250 --shape-up y"
  "$root/../shared/meshes/spot_cow.obj|--shape-size 200 --shape-up y"
  "$root/../shared/meshes/koala.obj|--shape-size 200 --shape-up y"
  "$root/../shared/meshes/blub_fish.obj|--shape-size 200 --shape-up y"
  "$root/../shared/meshes/scorpion.obj|--shape-size 250 --shape-up y"
  "$root/../shared/meshes/monkey.obj|--shape-size 200 --shape-up auto"
)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
results=$work/results.tsv
: > "$results"
for t in "${templates[@]}"; do
  for entry in "${shapes[@]}"; do
    mesh=${entry%%|*}
    read -r -a options <<< "${entry#*|}"
    [[ -f $mesh ]] || { echo "bench_fit: skipping $mesh (absent)" >&2; continue; }
    name=$(basename "$mesh" .obj)
    out=$work/$t-$name
    start=$(date +%s.%N)
    set +e
    "$cli" retarget --template "$root/templates/$t.json" --shape "$mesh" "${options[@]}" "${fit_options[@]}" --out "$out" > "$out.retarget" 2>&1
    retarget=$?
    end=$(date +%s.%N)
    simulate=-
    if [[ -f $out/design.json ]]; then
      "$cli" simulate --template "$root/templates/$t.json" --shape "$mesh" "${options[@]}" --design "$out/design.json" \
        --out "$out/sim" > "$out.simulate" 2>&1
      simulate=$?
    fi
    set -e
    echo -e "$t\t$name\t$retarget\t$simulate\t$(python3 -c "print(round($end - $start, 2))")\t$out" >> "$results"
    echo "bench_fit: $t in $name: retarget exit $retarget, simulate exit $simulate" >&2
  done
done

python3 - "$results" <<'EOF'
import json, os, re, sys
rows = [line.rstrip("\n").split("\t") for line in open(sys.argv[1]) if line.strip()]
print("zero-drag fits (valid: retarget exit 0; contained: Embree margin >= 0; teeth: all whole;")
print("clear: simulate's worst clearance >= d_gap; outside: every part kept outside is, n/a: none)")
print(f"  {'template':11s} {'shape':11s} {'valid':>5s} {'contained':>9s} {'teeth':>5s} {'clear':>14s} {'outside':>7s} {'fit s':>6s}  why not")
tally = {}
for t, shape, retarget, simulate, seconds, out in rows:
    log = open(out + ".retarget").read()
    design = os.path.join(out, "design.json")
    d = json.load(open(design)) if os.path.exists(design) else None
    valid = retarget == "0"
    margin = d["summary"].get("min_containment_margin") if d else None
    contained = margin is not None and margin >= 0
    teeth = d is not None and all(abs(c["parameters"]["teeth"] - round(c["parameters"]["teeth"])) < 1e-9
                                  for c in d["components"] if "teeth" in c.get("parameters", {}))
    clear, clear_text = False, "-"
    sim = os.path.join(out, "sim", "simulation.json")
    if os.path.exists(sim):
        s = json.load(open(sim))
        worst, gap = s["worst_clearance"], s["d_gap"]
        clear = worst >= gap - 1e-9 and simulate == "0"
        clear_text = f"{worst:+.3f}/{gap:.2f}"
    out_ok, out_text = True, "n/a"
    if d is not None and "outside" in d["summary"]:
        out_ok = d["summary"]["outside"]["ok"]
        out_text = "yes" if out_ok else "no"
    elif d is None:
        out_ok, out_text = False, "-"
    why = ""
    # The fit's own verdict first ("no placement fits ... held at their bounds: ..."), else the
    # CLI's error line.
    said = [m.group(1) for m in re.finditer(r"^(no placement.*|no combination.*|fitted at .*, but .*)$", log, re.M)]
    said = said or [m.group(1) for m in re.finditer(r"^cogform: (?!warning|fit)(.*)$", log, re.M)]
    if said and not (valid and teeth and clear):
        why = said[-1][:160]
    ok = valid and contained and teeth and clear and out_ok
    tally.setdefault(t, [0, 0])
    tally[t][0] += ok
    tally[t][1] += 1
    yes = lambda b: "yes" if b else "no"
    print(f"  {t:11s} {shape:11s} {yes(valid):>5s} {yes(contained):>9s} {yes(teeth):>5s} {clear_text:>14s} {out_text:>7s} {float(seconds):6.1f}  {why}")
for t, (ok, n) in tally.items():
    print(f"  {t}: {ok} of {n} pass valid, contained, whole teeth, clear and outside ({100.0 * ok / max(n, 1):.0f} %)")
EOF
