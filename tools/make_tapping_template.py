#!/usr/bin/env python3
"""Writes templates/tapping.json: the TAPPING mechanism of the paper's Fig. 11 (our layout).

An input shaft from the wrist turns, through a bevel pair, the first of five elliptic gears in a
chain across the palm; each later elliptic axle carries a driving disk whose crank works one
finger's crank-rocker four-bar, and the second axle also the thumb's at its other end, so the
five fingers tap one after another, each with the quick, uneven stroke of its elliptic stage.
Generated because every initial pose must close exactly.
Usage: tools/make_tapping_template.py > templates/tapping.json
"""
import json
import math

from template_geometry import GROW, circle_intersections, fixed, phase_towards, rounded, scale_as_one

Z = 36.0              # height of the shafts (mm)
SEMI_MAJOR = 6.0      # elliptic gears: a; foci 2a apart
ECC = 0.4
X_ELLIPSE = -22.0     # plane of the elliptic chain (the thumb side of the palm)
Y_FIRST = -50.0       # the first elliptic axle; the chain runs towards the fingers
BEVEL_R = 6.0         # 12 teeth, module 1: a 1:1 right-angle drive
X_APEX = -8.0
FINGERS_X = [20.0, 8.0, -5.0, -16.0]  # driven by elliptic axles 2..5 (the back one drives the far finger)
Y_KNUCKLE = 8.0       # the fingers' frame pivots
CRANK_R = 4.0
ROCKER = 10.0
PLATE = 2.5
PIN_R = 1.2
THUMB_SHAFT = 2       # the thumb's crank sits on this elliptic axle's other end
X_THUMB = -29.0       # its disk's plane; its layers go towards -x, into the thenar
THUMB_KNUCKLE = (-33.0, Z + 10.0)




components, connections = [], []


def add(c):
    components.append(c)
    return c


def fix(a, b, at=None):
    c = {"type": "FIX", "a": a, "b": b}
    if at:
        c["at"] = at
    connections.append(c)


def axle(cid, x_lo, x_hi, y, z, axis=(1, 0, 0), inside=True):
    length = round(x_hi - x_lo, 6)
    centre = [(x_lo + x_hi) / 2, y, z] if axis[0] else [x_lo, (y[0] + y[1]) / 2, z]
    add({"id": cid, "type": "axle", "position": rounded(centre), "axis": list(axis), "radius": 1.5, "length": length,
         "inside": inside, "bounds": fixed(radius=1.5, length=length)})


# Each finger: (name, elliptic shaft, disk plane x, side the linkage layers go (+1: +x), knuckle
# (y, z), the crank's side-view angle at rest from +y towards +z). The four fingers sit on the
# +x ends of shafts 2..5; the thumb on the -x end of shaft 2, under the thenar, its crank half a
# turn from the little finger's on the same shaft so the two tap at opposite ends of the cycle.
FINGERS = [(name, k + 2, x, +1, (Y_KNUCKLE, Z + 4.0), -0.6)
           for k, (name, x) in enumerate(zip(["little", "ring", "middle", "index"], FINGERS_X))]
FINGERS.append(("thumb", THUMB_SHAFT, X_THUMB, -1, THUMB_KNUCKLE, -0.6 + math.pi))


def shaft_span(k):
    """x range of elliptic shaft k (1..5): from the chain's plane (or the thumb's disk) to its finger's disk."""
    x_lo = X_ELLIPSE - 3 if k != THUMB_SHAFT else X_THUMB - 1.5
    # Shaft 1 runs on past its bevel gear; the others end flush with their finger's disk.
    x_hi = X_APEX - BEVEL_R + 3.5 if k == 1 else FINGERS_X[k - 2] + 1.5
    return x_lo, x_hi


# Input: a shaft from the wrist along +y, its bevel gear meeting the first elliptic axle's at the apex.
apex = (X_APEX, Y_FIRST, Z)
add({"id": "input_shaft", "type": "axle", "position": rounded([X_APEX, Y_FIRST - BEVEL_R - 19, Z]), "axis": [0, 1, 0],
     "radius": 1.5, "length": 42, "inside": True, "bounds": fixed(radius=1.5, length=42)})
add({"id": "bevel_in", "type": "bevel_gear", "position": rounded([X_APEX, Y_FIRST - BEVEL_R, Z]), "axis": [0, 1, 0],
     "pitch_radius": BEVEL_R, "thickness": 3, "teeth": 12, "module": 1, "inside": True,
     "bounds": {"pitch_radius": [0.6 * BEVEL_R, GROW * BEVEL_R], "teeth": [12, 12], "module": [0.6, GROW]}})
fix("bevel_in", "input_shaft")
add({"id": "bevel_out", "type": "bevel_gear", "position": rounded([X_APEX - BEVEL_R, Y_FIRST, Z]), "axis": [1, 0, 0],
     "pitch_radius": BEVEL_R, "thickness": 3, "teeth": 12, "module": 1, "inside": True,
     "bounds": {"pitch_radius": [0.6 * BEVEL_R, GROW * BEVEL_R], "teeth": [12, 12], "module": [0.6, GROW]}})
connections.append({"type": "TOUCH", "a": "bevel_in", "b": "bevel_out"})

# The elliptic chain: identical gears, all periapses towards +y (towards the next), so each
# pair starts with a's periapsis facing b's apoapsis.
for k in range(5):
    y = Y_FIRST + 2 * SEMI_MAJOR * k
    axle("shaft_%d" % (k + 1), *shaft_span(k + 1), y, Z)
    periapsis = round(phase_towards([1, 0, 0], [0, 1, 0]), 9)
    add({"id": "ellipse_%d" % (k + 1), "type": "elliptic_gear", "position": [X_ELLIPSE, y, Z], "axis": [1, 0, 0],
         "semi_major": SEMI_MAJOR, "thickness": 3, "eccentricity": ECC, "phase": periapsis, "inside": True,
         "bounds": {"semi_major": [SEMI_MAJOR, SEMI_MAJOR], "thickness": [3, 3], "eccentricity": [ECC, ECC],
                    "phase": [periapsis] * 2}})
    fix("ellipse_%d" % (k + 1), "shaft_%d" % (k + 1))
    if k == 0:
        fix("bevel_out", "shaft_1")
    else:
        connections.append({"type": "TOUCH", "a": "ellipse_%d" % k, "b": "ellipse_%d" % (k + 1)})

# The fingers: a crank on an elliptic shaft's end, a coupler up to the joint pin, a rocker rod
# from the joint to the knuckle pin (fixed in the frame), and a handle on the rocker's joint end.
for f, k, x, side, knuckle, theta in FINGERS:
    shaft, y0 = "shaft_%d" % k, Y_FIRST + 2 * SEMI_MAJOR * (k - 1)
    # The crank points at theta in the finger's plane (y forward, z up).
    phi = phase_towards([1, 0, 0], [0, math.cos(theta), math.sin(theta)])
    crank = (y0 + CRANK_R * math.cos(theta), Z + CRANK_R * math.sin(theta))
    ground = math.hypot(knuckle[0] - y0, knuckle[1] - Z)
    coupler = ground - 1.0
    joint = min(circle_intersections(crank, coupler, knuckle, ROCKER), key=lambda c: c[1])
    lx = {"disk": x, "coupler": x + side * 5.5, "rocker": x + side * 9.5}
    add({"id": "disk_" + f, "type": "driving_disk", "position": [x, y0, Z], "axis": [1, 0, 0], "radius": 6,
         "thickness": 3, "crank_radius": CRANK_R, "phase": round(phi, 9), "inside": True,
         "bounds": {"radius": [6, 6], "thickness": [3, 3], "crank_radius": [CRANK_R, CRANK_R], "phase": [round(phi, 9)] * 2}})
    fix("disk_" + f, shaft, "end+" if side > 0 else "end-")

    def pin(cid, p, x_a, x_b, from_disk=False):
        """A pin through the layers x_a..x_b, half a plate and 0.5 mm past each; a crank pin
        starts at x_a, inside its disk, so that it sticks out of the disk's outer face only."""
        end = 0.5 * PLATE + 0.5
        x_lo, x_hi = min(x_a, x_b) - end, max(x_a, x_b) + end
        if from_disk:
            x_lo, x_hi = (x_a, x_hi) if x_b > x_a else (x_lo, x_a)
        length = round(x_hi - x_lo, 6)
        add({"id": cid, "type": "pin", "position": rounded([(x_lo + x_hi) / 2, p[0], p[1]]), "axis": [1, 0, 0],
             "radius": PIN_R, "length": length, "inside": True,
             "bounds": {"radius": [PIN_R, PIN_R], "length": [length, length]}})

    pin("crank_pin_" + f, crank, x - side * 1.0, lx["coupler"], from_disk=True)
    fix("crank_pin_" + f, "disk_" + f, "crank")
    pin("joint_" + f, joint, lx["coupler"], lx["rocker"])
    pin("knuckle_" + f, knuckle, lx["rocker"], lx["rocker"])

    def link(cid, kind, a, b, xl):
        d = (b[0] - a[0], b[1] - a[1])
        n = math.hypot(*d)
        length = round(n, 9)
        add({"id": cid, "type": kind, "position": rounded([xl, (a[0] + b[0]) / 2, (a[1] + b[1]) / 2]),
             "axis": rounded([0, d[0] / n, d[1] / n]), "length": length, "width": PLATE, "inside": True,
             "bounds": {"length": [length, length], "width": [PLATE, PLATE]}})

    link("coupler_" + f, "bar", crank, joint, lx["coupler"])
    fix("coupler_" + f, "crank_pin_" + f, "end-")
    fix("coupler_" + f, "joint_" + f, "end+")
    link("finger_" + f, "rod", joint, knuckle, lx["rocker"])
    fix("finger_" + f, "joint_" + f, "end-")
    fix("finger_" + f, "knuckle_" + f, "end+")
    # The tips sit in the finger roots of the hand, which is not segmented: they must stay inside it.
    add({"id": "tip_" + f, "type": "handle", "position": rounded([lx["rocker"], joint[0], joint[1]]), "axis": [1, 0, 0],
         "radius": 2, "length": PLATE, "inside": True, "bounds": fixed(radius=2, length=PLATE)})
    fix("tip_" + f, "finger_" + f, "end-")

# The mechanism scales as one, so a larger hand gets a larger mechanism with the same taps: every
# size but the bevel pair's, whose free module follows (its teeth fix the 1:1 ratio, and the
# whole-teeth step moves its module to a preferred one).
# Each finger's four-bar keeps its shape with its ground link: the knuckle pin's distance from the
# crank's shaft.
proportional = scale_as_one(components, ("radius", "length", "width", "thickness", "crank_radius", "semi_major"),
                            leave_out=("bevel_in", "bevel_out"),
                            ground_links=[("shaft_%d" % k, "knuckle_" + f) for f, k, *_ in FINGERS])

template = {
    "name": "TAPPING",
    "note": ("TAPPING of the paper's Fig. 11, our layout: the input shaft from the wrist turns, through a 1:1 bevel "
             "pair, the first of five identical elliptic gears in a chain across the palm; the four later elliptic "
             "shafts each end in a driving disk whose crank works a finger's crank-rocker four-bar (coupler bar, "
             "finger rod pivoted at its knuckle pin), and the second also drives the thumb's from its other end. "
             "Each elliptic stage turns one turn per input turn, unevenly, "
             "so the fingers tap one after another with a quick stroke. Generated by tools/make_tapping_template.py."),
    "fabrication": {"shell_thickness": 1.2, "min_gap": 0.4, "min_teeth": 10, "gear_module": 1.0},
    "components": components,
    # Each finger's pins stay parallel so its motion is planar: a mechanical orientation
    # constraint, as in the paper, which lists no functional constraints for TAPPING (ours has the
    # proportions above, for the fit).
    "connections": connections + [{"type": "PARALLEL", "a": p + "_" + f, "b": "crank_pin_" + f}
                                  for f, *_ in FINGERS for p in ("joint", "knuckle")],
    "functional": [proportional],
    "drivers": [{"component": "input_shaft", "role": "drive"}],
}
print(json.dumps(template, indent=1))
