"""Shared helpers of the template generators (make_windup_template.py, make_tapping_template.py)."""
import math


def rounded(v, digits=9):
    """Coordinates rounded the way the templates store them."""
    return [round(float(c), digits) for c in v]


# How far a template may shrink or grow as one, for the automatic fit. At 0.6 the links' layers,
# 0.7 mm apart at full size, still keep the printer's 0.4 mm gap.
SHRINK, GROW = 0.6, 2.5


def scalable(v):
    """Bounds for a size that follows the template's scale."""
    return [round(SHRINK * v, 6), round(GROW * v, 6)]


def scale_as_one(components, scalars, leave_out=(), ground_links=()):
    """A `proportional` spec over every component but leave_out: each named scalar it has keeps
    its ratio to the others, and so does each ground link (a part's distance from another's axis,
    such as a rocker's pivot from the crank axle), so the mechanism grows or shrinks as a whole
    (its motion keeps its shape); those scalars get bounds for that range."""
    members = []
    for c in components:
        if c["id"] in leave_out:
            continue
        named = [k for k in scalars if k in c]
        if not named:
            continue
        members.append(c["id"])
        for k in named:
            c["bounds"][k] = scalable(c[k])
    spec = {"type": "proportional", "parts": members, "scalars": list(scalars)}
    if ground_links:
        spec["axis_distances"] = [list(pair) for pair in ground_links]
    return spec


def phase_towards(axis, direction):
    """The phase (rad) at which a crank pin or a periapsis points along `direction`, for a part
    turning about the unit `axis`: the angle from u towards v in the axis frame FORMAT.md defines
    (u: world down made perpendicular to the axis, or axis x world x for a near-vertical axis;
    v = axis x u), the frame of PerpendicularFrame in core/util/vec3.h."""
    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    if abs(axis[2]) > 0.9:
        u = cross(axis, [1, 0, 0])
    else:
        u = [axis[i] * axis[2] - (1.0 if i == 2 else 0.0) for i in range(3)]
    n = math.sqrt(sum(c * c for c in u))
    u = [c / n for c in u]
    v = cross(axis, u)
    return math.atan2(sum(a * b for a, b in zip(direction, v)), sum(a * b for a, b in zip(direction, u)))


def fixed(**kw):
    """Bounds that hold each named scalar at its value."""
    return {k: [v, v] for k, v in kw.items()}


def circle_intersections(p, rp, q, rq):
    """The two points in a plane at distance rp from p and rq from q (2D tuples)."""
    du, dv = q[0] - p[0], q[1] - p[1]
    d = math.hypot(du, dv)
    a = (rp * rp - rq * rq + d * d) / (2 * d)
    h = math.sqrt(rp * rp - a * a)
    mu, mv = p[0] + a * du / d, p[1] + a * dv / d
    return (mu + h * dv / d, mv - h * du / d), (mu - h * dv / d, mv + h * du / d)
