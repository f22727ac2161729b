"""Shared helpers of the template generators (make_windup_template.py, make_tapping_template.py)."""
import math


def rounded(v, digits=9):
    """Coordinates rounded the way the templates store them."""
    return [round(float(c), digits) for c in v]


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
