#!/usr/bin/env python3
"""Writes templates/windup.json: the WIND-UP mechanism of the paper's Fig. 11.

The template is generated because its 44 parts are laid out by a few numbers (layer spacing,
crank radius, link lengths) and each initial pose must close its linkages exactly; editing the
numbers here and re-running keeps the JSON consistent. Usage: tools/make_windup_template.py > templates/windup.json
"""
import json
import math

from template_geometry import circle_intersections, fixed, phase_towards, rounded, scalable, scale_as_one

CRANK_Z = 114.0      # crank axle height (mm): the penguin's belly
CRANK_R = 6.0        # crank radius
THIGH = 30.0         # crank pin to knee
SHIN = 62.0          # knee down through the hip board to the foot
ARM_COUPLER = 28.0   # crank pin to elbow
ROCKER = 14.0        # elbow to shoulder
SHOULDER = (-16.0, 29.0)  # shoulder pivot relative to the crank axle (x, z)
DISK_Y = 6.0         # disks' centres at y = +-DISK_Y
PLATE = 2.5          # link width
LAYER = 3.2          # spacing of the link layers along y
PIN_R = 1.5
PHASE_LEFT = 0.3     # the left crank's side-view angle (rad); the right one is half a turn on




def layer(k, sign):
    # Layer 1 is next to the disk; 9 is outermost. The leg takes layers 1-4 (thigh, two shins,
    # thigh), so the hip board stays small; the arm takes 5-9, nearest the flippers.
    # Past the disk and the axle end (its end ball reaches 1.5 mm beyond it), with 2 mm to spare
    # for the links sliding along their pins as they move.
    return sign * (DISK_Y + 1.5 + 5.5 + (k - 1) * LAYER)


components = [
    {"id": "crank_axle", "type": "axle", "position": [0, 0, CRANK_Z], "axis": [0, 1, 0], "radius": 1.5,
     "length": 2 * DISK_Y + 3, "inside": True, "bounds": fixed(radius=1.5, length=2 * DISK_Y + 3)},
]
connections = []


def link(cid, kind, a, b, width=PLATE, length_range=None, inside=True):
    """A bar or rod from point a (its end-) to b (its end+), both (x, y, z)."""
    d = [b[i] - a[i] for i in range(3)]
    n = math.sqrt(sum(c * c for c in d))
    length = round(n, 6)
    c = {"id": cid, "type": kind, "position": rounded([(a[i] + b[i]) / 2 for i in range(3)]),
         "axis": rounded([x / n for x in d]), "length": length, "width": width, "inside": inside,
         "bounds": {"length": length_range or [length, length], "width": [width, width]}}
    components.append(c)
    return c


def pin(cid, x, z, y_lo, y_hi, from_disk=False):
    """A pin through the link layers y_lo..y_hi, half a plate and 0.5 mm past each; a crank pin
    starts inside its disk instead (1 mm short of the disk's mid-plane), so that it sticks out of
    the disk's outer face only."""
    end = 0.5 * PLATE + 0.5
    lo, hi = y_lo - math.copysign(end, y_hi - y_lo), y_hi + math.copysign(end, y_hi - y_lo)
    if from_disk:
        lo = math.copysign(DISK_Y - 1.0, y_hi)
    y_lo, y_hi = lo, hi
    length = round(abs(y_hi - y_lo), 6)
    components.append({"id": cid, "type": "pin", "position": rounded([x, (y_lo + y_hi) / 2, z]), "axis": [0, 1, 0],
                       "radius": PIN_R, "length": round(length, 6), "inside": True,
                       "bounds": {"radius": [PIN_R, PIN_R], "length": [length, length + 4]}})


def handle(cid, link_id, end, where, inside=False):
    components.append({"id": cid, "type": "handle", "position": rounded(where), "axis": [0, 1, 0],
                       "radius": 2.5, "length": PLATE, "inside": inside, "bounds": fixed(radius=2.5, length=PLATE)})
    connections.append({"type": "FIX", "a": cid, "b": link_id, "at": end})


def fix(a, b, at):
    connections.append({"type": "FIX", "a": a, "b": b, "at": at})


lowest_knee = 1e9
shin_holes = []
for side, sign, theta in (("l", 1, PHASE_LEFT), ("r", -1, PHASE_LEFT + math.pi)):
    disk = "disk_" + side
    # The crank points at theta in the side view (x forward, z up).
    phase = round(phase_towards([0, 1, 0], [math.cos(theta), 0, math.sin(theta)]), 9)
    components.append({"id": disk, "type": "driving_disk", "position": [0, sign * DISK_Y, CRANK_Z],
                       "axis": [0, 1, 0], "radius": 10, "thickness": 3, "crank_radius": CRANK_R,
                       "phase": phase, "inside": True,
                       "bounds": {"radius": [10, 14], "thickness": [3, 3], "crank_radius": [CRANK_R, CRANK_R],
                                  "phase": [phase] * 2}})
    fix(disk, "crank_axle", "end+" if sign > 0 else "end-")
    L = {k: layer(k, sign) for k in range(1, 10)}
    crank = (CRANK_R * math.cos(theta), CRANK_R * math.sin(theta))
    # The knee slides on the vertical line under the axle (x = 0).
    knee_z = crank[1] - math.sqrt(THIGH ** 2 - crank[0] ** 2)
    lowest_knee = min(lowest_knee, -CRANK_R - THIGH)
    elbow = max(circle_intersections(crank, ARM_COUPLER, SHOULDER, ROCKER))

    def at(p, y):
        return (p[0], y, CRANK_Z + p[1])

    pin("crank_pin_" + side, crank[0], CRANK_Z + crank[1], L[1], L[9], from_disk=True)
    fix("crank_pin_" + side, disk, "crank")
    pin("knee_" + side, 0.0, CRANK_Z + knee_z, L[1], L[4])
    pin("elbow_" + side, elbow[0], CRANK_Z + elbow[1], L[5], L[9])
    pin("shoulder_" + side, SHOULDER[0], CRANK_Z + SHOULDER[1], L[6], L[8])
    for name, k in (("thigh_front_", 1), ("thigh_back_", 4)):
        link(name + side, "bar", at(crank, L[k]), at((0.0, knee_z), L[k]))
        fix(name + side, "crank_pin_" + side, "end-")
        fix(name + side, "knee_" + side, "end+")
    for name, k in (("arm_link_front_", 5), ("arm_link_back_", 9)):
        link(name + side, "bar", at(crank, L[k]), at(elbow, L[k]))
        fix(name + side, "crank_pin_" + side, "end-")
        fix(name + side, "elbow_" + side, "end+")
    for name, kind, k in (("rocker_front_", "rod", 6), ("rocker_mid_", "bar", 7), ("rocker_back_", "rod", 8)):
        link(name + side, kind, at(elbow, L[k]), at(SHOULDER, L[k]))
        fix(name + side, "elbow_" + side, "end-")
        fix(name + side, "shoulder_" + side, "end+")
    for name, k in (("shin_front_", 2), ("shin_back_", 3)):
        top = at((0.0, knee_z), L[k])
        # The shins leave the body for the feet, so they are not held inside the shape.
        link(name + side, "rod", top, (top[0], top[1], top[2] - SHIN), length_range=scalable(SHIN), inside=False)
        fix(name + side, "knee_" + side, "end-")
        connections.append({"type": "SLIDE", "a": name + side, "b": "hip_board"})
        shin_holes.append(abs(L[k]))
    for name in ("rocker_front_", "rocker_back_"):
        c = next(c for c in components if c["id"] == name + side)
        for end, s in (("end+", 1), ("end-", -1)):
            p = [c["position"][i] + s * 0.5 * c["length"] * c["axis"][i] for i in range(3)]
            handle("hand_" + name.split("_")[1] + ("_shoulder_" if s > 0 else "_elbow_") + side, name + side, end, p,
                   inside=True)
    c = next(c for c in components if c["id"] == "rocker_mid_" + side)
    handle("hand_mid_shoulder_" + side, "rocker_mid_" + side, "end+",
           [c["position"][i] + 0.5 * c["length"] * c["axis"][i] for i in range(3)], inside=True)
    for name in ("shin_front_", "shin_back_"):
        c = next(c for c in components if c["id"] == name + side)
        p = [c["position"][i] + 0.5 * c["length"] * c["axis"][i] for i in range(3)]
        handle("foot_" + name.split("_")[1] + "_" + side, name + side, "end+", p)

board_z = CRANK_Z + lowest_knee - PIN_R - 6.0
board_r = round(max(shin_holes) + PLATE / 2 + 2.0, 6)
components.append({"id": "hip_board", "type": "split_board", "position": [0, 0, round(board_z, 6)], "axis": [0, 0, 1],
                   "radius": board_r, "thickness": 3, "inside": True,
                   "bounds": {"radius": [board_r, board_r + 10], "thickness": [3, 3]}})

# The walker scales as one, so a larger shape gets a larger walker with the same gait: every
# size but the shins' lengths, which reach down to the feet wherever they are (their widths keep
# the thighs' in a second group, so the layers they share stay apart).
shins = ["shin_%s_%s" % (p, side) for side in ("l", "r") for p in ("front", "back")]
# The arms' four-bars keep their shape with their ground links: each shoulder pivot's distance
# from the crank axle.
arms_ground = [("crank_axle", "shoulder_" + side) for side in ("l", "r")]
proportional = [scale_as_one(components, ("radius", "length", "width", "thickness", "crank_radius"), leave_out=shins,
                             ground_links=arms_ground),
                {"type": "proportional", "parts": ["thigh_front_l"] + shins, "scalars": ["width"]}]
for shin in shins:
    next(c for c in components if c["id"] == shin)["bounds"]["width"] = scalable(PLATE)

template = {
    "name": "WIND-UP",
    "note": ("WIND-UP of the paper's Fig. 11: turning the crank axle (the wind-up spring's output) turns two "
             "driving disks half a turn apart. On each side a slider-crank (two thigh bars, the knee pin, two "
             "shin rods through the hip board) stamps the foot up and down by twice the crank radius, and a "
             "crank-rocker four-bar (two arm links, the elbow pin, a rocker of three plates on the shoulder "
             "pin) swings the arm. Links are doubled in layers along the pins, as in printed toys, so no two "
             "of them share a plane. Generated by tools/make_windup_template.py."),
    "fabrication": {"shell_thickness": 1.2, "min_gap": 0.4, "min_teeth": 10, "gear_module": 1.0},
    "components": components,
    # A planar linkage needs parallel pins (a pin on a pair of parallel links could otherwise tilt
    # about them): a mechanical orientation constraint, as in the paper, which lists no
    # functional constraints for WIND-UP (ours has the proportions above, for the fit).
    "connections": connections + [{"type": "PARALLEL", "a": p + "_" + side, "b": "crank_pin_" + side}
                                  for side in ("l", "r") for p in ("knee", "elbow", "shoulder")],
    "functional": proportional,
    "drivers": [{"component": "crank_axle", "role": "drive"}],
}
print(json.dumps(template, indent=1))
