#!/usr/bin/env bash
# Drives a running cogform-gui with real X input events (XTEST through xdotool), under the display
# xvfb-run gives us: hover a wheel, drag it with the left button, save the session with Ctrl+S,
# undo with Ctrl+Z, redo with Ctrl+Shift+Z, quit with Ctrl+Q. After each stage it copies the
# window's probe (where every part is on screen and in space) so the test can check what changed.
# usage: drive_with_xdotool.sh GUI OUT_DIR COMPONENT
set -euo pipefail
gui=$1 out=$2 part=$3
cd "$out"
rm -f probe.json report.json final.png session.cogform.json session.cogform.json.autosave.json stage_*.json
"$gui" --probe probe.json --report report.json --screenshot final.png --size 1280x800 > gui.log 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT

frame() { jq -r '.frame' probe.json 2>/dev/null || echo 0; }
# Waits until the window has drawn at least 20 more frames and the solver is idle.
settle() {
  local start; start=$(frame)
  for _ in $(seq 1 1200); do
    if [ -f probe.json ] && jq -e --argjson f "$start" '.ready and .frame > $f + 20' probe.json > /dev/null 2>&1; then return 0; fi
    sleep 0.05
  done
  echo "drive_with_xdotool: the window did not settle (last probe: $(cat probe.json 2>/dev/null))" >&2
  exit 1
}

for _ in $(seq 1 600); do [ -f probe.json ] && break; sleep 0.1; done
settle
wid=$(xdotool search --sync --name '^cogform$' | head -1)
xdotool windowfocus --sync "$wid" || true
cp probe.json stage_start.json
read -r x y < <(jq -r --arg p "$part" '.components[$p] | "\(.[0] | floor) \(.[1] | floor)"' probe.json)
xdotool mousemove --window "$wid" "$x" "$y"
settle
cp probe.json stage_hover.json
xdotool mousedown 1
for i in $(seq 1 25); do
  xdotool mousemove --window "$wid" $((x - 2 * i)) $((y + i / 2))
  sleep 0.02
done
xdotool mouseup 1
xdotool mousemove --window "$wid" 700 40   # off the part, so nothing stays hovered
settle
cp probe.json stage_dragged.json
xdotool key ctrl+s
for _ in $(seq 1 200); do [ -f session.cogform.json ] && break; sleep 0.05; done
settle
xdotool key ctrl+z
settle
cp probe.json stage_undone.json
xdotool key ctrl+shift+z
settle
cp probe.json stage_redone.json
xdotool key ctrl+q
wait $pid
trap - EXIT
