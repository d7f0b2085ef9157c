"""exact_geometry.py - the exact predicates and the number format that
make_inputs.py and make_real_inputs.py share.

Coordinates are ints, Fractions or doubles (a double is a rational number, and
products and sums of them are exact in Python's ints and Fractions when the
callers pass exact values), so every sign computed here is exact.
"""


def orient(a, b, c):
    """Twice the signed area of triangle abc: > 0 when a, b, c turn counter-clockwise."""
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def on_closed_segment(p, a, b):
    """p lies on the closed segment ab (a != b): collinear and inside its bounding box."""
    return (orient(a, b, p) == 0
            and min(a[0], b[0]) <= p[0] <= max(a[0], b[0])
            and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]))


def closed_segments_meet(a, b, c, d):
    """The closed segments ab and cd share at least one point."""
    o1, o2 = orient(a, b, c), orient(a, b, d)
    o3, o4 = orient(c, d, a), orient(c, d, b)
    if ((o1 > 0 and o2 < 0) or (o1 < 0 and o2 > 0)) and ((o3 > 0 and o4 < 0) or (o3 < 0 and o4 > 0)):
        return True  # a proper crossing: each segment separates the other's endpoints
    return (on_closed_segment(c, a, b) or on_closed_segment(d, a, b)
            or on_closed_segment(a, c, d) or on_closed_segment(b, c, d))


def strictly_inside(p, polygon):
    """p is inside the simple polygon and not on its boundary (crossing-number rule:
    a horizontal ray from p to +x crosses the boundary an odd number of times; an
    edge counts when one endpoint is strictly above p and the other is not)."""
    n = len(polygon)
    inside = False
    for i in range(n):
        a, b = polygon[i], polygon[(i + 1) % n]
        if on_closed_segment(p, a, b):
            return False
        if (a[1] > p[1]) != (b[1] > p[1]):
            # x of the edge at height p.y, compared without dividing.
            lhs = (p[0] - a[0]) * (b[1] - a[1])
            rhs = (b[0] - a[0]) * (p[1] - a[1])
            if (lhs < rhs) == (b[1] > a[1]):
                inside = not inside
    return inside


def fmt(value):
    """Shortest text that reads back as the same double (Python's repr)."""
    return repr(float(value))
