#!/usr/bin/env python3
"""Generate maps/cave.yaml, the cave-like environment (paper, Fig. 9).

The paper publishes no coordinates, so this rebuilds "a more natural cave-like
environment ... with non-uniform features" from its caption: spacious chambers
(5-8 m across) joined by narrower winding passages (>= 1.2 m), an irregular outline
and a few irregular rock holes.

Method (standard library only, deterministic: fixed seed, no dependency on dict or
set ordering):
  1. An implicit field f(x, y) on a 0.1 m grid: f > 0 is free space.
     Chambers are perturbed disks (r(theta) with a few random Fourier terms), passages
     are wiggly polylines thickened to a varying half-width; they are merged with a
     smooth maximum (rounded junctions); a low-amplitude sum of sinusoids roughens the
     walls; one rock is carved out of the central chamber with a smooth minimum.
     The ring of chambers leaves two big rock pillars between them: two more holes.
  2. Marching squares extracts the zero contour as closed, oriented loops
     (free space on the left: outer ring counter-clockwise, holes clockwise).
  3. Douglas-Peucker simplification, then removal of edges shorter than MIN_EDGE.
  4. Checks: exactly one outer ring, holes strictly inside it and apart from each
     other, no self-intersection, no edge shorter than MIN_EDGE, no vertex angle
     sharper than MIN_ANGLE_DEG (no spikes), clearance between rings. If shapely is
     importable it is also asked for is_valid. Any failure aborts without writing.

Usage: python3 maps/tools/make_cave.py [output.yaml]   (default: maps/cave.yaml)
"""

import math
import os
import random
import sys

SEED = 20180901
GRID = 0.1            # m, marching squares spacing
X0, X1, Y0, Y1 = -1.0, 26.0, -1.0, 19.0
SMOOTH = 0.3          # m, smooth max/min radius
DP_EPS = 0.13         # m, Douglas-Peucker tolerance
MIN_EDGE = 0.15       # m, shortest edge kept (requirement: >= 0.05)
MIN_ANGLE_DEG = 60.0  # free-space angle at a vertex must lie in [MIN, 360 - MIN]

# Chambers: name, centre x, centre y, mean radius (m). Five spacious chambers and two
# small ones that widen the long bottom and top passages.
CHAMBERS = [
    ("A", 4.4, 4.2, 3.6),
    ("B", 20.6, 4.1, 3.5),
    ("C", 12.6, 9.2, 3.7),
    ("D", 4.4, 13.9, 3.4),
    ("E", 20.4, 13.6, 3.7),
    ("s", 12.4, 2.2, 1.6),
    ("n", 12.9, 16.0, 1.5),
]
# Passages: from, to, mean half-width (m).
PASSAGES = [
    ("A", "s", 0.85),
    ("s", "B", 0.90),
    ("A", "D", 0.95),
    ("D", "n", 0.85),
    ("n", "E", 0.90),
    ("B", "E", 1.00),
    ("A", "C", 0.85),
    ("C", "E", 0.90),
]
# Rocks carved out of a chamber: chamber, offset x, offset y, mean radius (m).
ROCKS = [("C", 0.5, -0.3, 1.2)]


def smax(a, b, k=SMOOTH):
    m = a if a > b else b
    return m + k * math.log1p(math.exp(-abs(a - b) / k))


def smin(a, b, k=SMOOTH):
    return -smax(-a, -b, k)


def build_field(rng):
    centres = {n: (x, y) for n, x, y, _ in CHAMBERS}
    chambers = []
    for _, cx, cy, r in CHAMBERS:
        terms = [(k, rng.uniform(0.03, 0.09) * 3.0 / k, rng.uniform(0, 2 * math.pi))
                 for k in range(2, 7)]
        chambers.append((cx, cy, r, terms))
    passages = []
    for a, b, w in PASSAGES:
        (ax, ay), (bx, by) = centres[a], centres[b]
        dx, dy = bx - ax, by - ay
        length = math.hypot(dx, dy)
        nx, ny = -dy / length, dx / length
        pts = [(ax, ay)]
        for t in (0.38, 0.62):
            off = rng.uniform(-0.9, 0.9)
            pts.append((ax + t * dx + off * nx, ay + t * dy + off * ny))
        pts.append((bx, by))
        wobble = (rng.uniform(0.05, 0.12), rng.uniform(1.5, 3.0), rng.uniform(0, 6.3))
        passages.append((pts, w, wobble))
    rocks = []
    for c, ox, oy, r in ROCKS:
        cx, cy = centres[c]
        terms = [(k, rng.uniform(0.05, 0.12) * 2.0 / k, rng.uniform(0, 2 * math.pi))
                 for k in range(2, 6)]
        rocks.append((cx + ox, cy + oy, r, terms))
    # wall roughness: (amplitude, phase, wave number, direction); long then short waves
    noise = [(rng.uniform(0.03, 0.05), rng.uniform(0, 2 * math.pi),
              2 * math.pi / rng.uniform(2.5, 5.0), rng.uniform(0, 2 * math.pi))
             for _ in range(3)]
    noise += [(rng.uniform(0.04, 0.06), rng.uniform(0, 2 * math.pi),
               2 * math.pi / rng.uniform(0.9, 1.6), rng.uniform(0, 2 * math.pi))
              for _ in range(3)]

    def radial(r, terms, th):
        return r * (1.0 + sum(a * math.cos(k * th + ph) for k, a, ph in terms))

    def seg_dist(px, py, ax, ay, bx, by):
        vx, vy = bx - ax, by - ay
        t = ((px - ax) * vx + (py - ay) * vy) / (vx * vx + vy * vy)
        t = 0.0 if t < 0 else 1.0 if t > 1 else t
        return math.hypot(px - ax - t * vx, py - ay - t * vy)

    def f(x, y):
        val = -1e9
        for cx, cy, r, terms in chambers:
            th = math.atan2(y - cy, x - cx)
            val = smax(val, radial(r, terms, th) - math.hypot(x - cx, y - cy))
        for pts, w, (wa, wl, wp) in passages:
            d = min(seg_dist(x, y, *pts[i], *pts[i + 1]) for i in range(len(pts) - 1))
            hw = w * (1.0 + wa * math.sin(2 * math.pi * (x + y) / wl + wp))
            val = smax(val, hw - d)
        for a, ph, kk, dirn in noise:
            val += a * math.sin(kk * (x * math.cos(dirn) + y * math.sin(dirn)) + ph)
        for cx, cy, r, terms in rocks:
            th = math.atan2(y - cy, x - cx)
            val = smin(val, math.hypot(x - cx, y - cy) - radial(r, terms, th))
        return val

    return f


def marching_squares(f):
    nx = int(round((X1 - X0) / GRID)) + 1
    ny = int(round((Y1 - Y0) / GRID)) + 1
    xs = [X0 + i * GRID for i in range(nx)]
    ys = [Y0 + j * GRID for j in range(ny)]
    v = [[f(xs[i], ys[j]) for j in range(ny)] for i in range(nx)]
    for i in range(nx):
        for j in range(ny):
            if v[i][j] == 0.0:
                v[i][j] = 1e-12
            if i in (0, nx - 1) or j in (0, ny - 1):
                assert v[i][j] < 0, "free space reaches the grid border"

    def point(edge):
        kind, i, j = edge
        if kind == "h":      # node (i, j) - node (i+1, j)
            a, b = v[i][j], v[i + 1][j]
            t = a / (a - b)
            return (xs[i] + t * GRID, ys[j])
        a, b = v[i][j], v[i][j + 1]   # node (i, j) - node (i, j+1)
        t = a / (a - b)
        return (xs[i], ys[j] + t * GRID)

    nxt = {}
    for i in range(nx - 1):
        for j in range(ny - 1):
            # cell boundary counter-clockwise: bottom, right, top, left
            corners = [v[i][j], v[i + 1][j], v[i + 1][j + 1], v[i][j + 1]]
            edges = [("h", i, j), ("v", i + 1, j), ("h", i, j + 1), ("v", i, j)]
            cross = []   # (edge, in_to_out) in counter-clockwise order
            for e in range(4):
                a, b = corners[e], corners[(e + 1) % 4]
                if (a > 0) != (b > 0):
                    cross.append((edges[e], a > 0))
            if not cross:
                continue
            centre_in = sum(corners) / 4.0 > 0
            n = len(cross)
            for k in range(n):
                e, out = cross[k]
                if out:   # free space on the left: from an in->out crossing ...
                    other = cross[(k + 1) % n] if centre_in or n == 2 else cross[k - 1]
                    nxt[e] = other[0]
    loops = []
    seen = set()
    for start in sorted(nxt):
        if start in seen:
            continue
        loop, e = [], start
        while e not in seen:
            seen.add(e)
            loop.append(point(e))
            e = nxt[e]
        assert e == start, "open contour"
        loops.append(loop)
    return loops


def signed_area(ring):
    return 0.5 * sum(ring[i - 1][0] * ring[i][1] - ring[i][0] * ring[i - 1][1]
                     for i in range(len(ring)))


def dp(pts, eps):
    """Douglas-Peucker on an open polyline, keeps both ends."""
    keep = [False] * len(pts)
    keep[0] = keep[-1] = True
    stack = [(0, len(pts) - 1)]
    while stack:
        a, b = stack.pop()
        (ax, ay), (bx, by) = pts[a], pts[b]
        L = math.hypot(bx - ax, by - ay)
        best, bi = -1.0, -1
        for k in range(a + 1, b):
            px, py = pts[k]
            d = abs((bx - ax) * (ay - py) - (ax - px) * (by - ay)) / L if L > 0 else \
                math.hypot(px - ax, py - ay)
            if d > best:
                best, bi = d, k
        if bi >= 0 and best > eps:
            keep[bi] = True
            stack += [(a, bi), (bi, b)]
    return [p for p, k in zip(pts, keep) if k]


def simplify_ring(ring, eps):
    # split the closed ring at its two mutually far points (deterministic)
    i0 = min(range(len(ring)), key=lambda k: (ring[k][0], ring[k][1]))
    ring = ring[i0:] + ring[:i0]
    i1 = max(range(len(ring)), key=lambda k: math.dist(ring[0], ring[k]))
    a = dp(ring[:i1 + 1], eps)
    b = dp(ring[i1:] + [ring[0]], eps)
    out = a[:-1] + b[:-1]
    # drop vertices that make an edge shorter than MIN_EDGE
    changed = True
    while changed:
        changed = False
        for k in range(len(out)):
            if math.dist(out[k], out[(k + 1) % len(out)]) < MIN_EDGE:
                del out[(k + 1) % len(out)]
                changed = True
                break
    return out


def segs_intersect(p1, p2, p3, p4):
    def orient(a, b, c):
        v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        return (v > 1e-12) - (v < -1e-12)

    def on_seg(a, b, c):
        return (min(a[0], b[0]) - 1e-12 <= c[0] <= max(a[0], b[0]) + 1e-12 and
                min(a[1], b[1]) - 1e-12 <= c[1] <= max(a[1], b[1]) + 1e-12)
    o1, o2 = orient(p1, p2, p3), orient(p1, p2, p4)
    o3, o4 = orient(p3, p4, p1), orient(p3, p4, p2)
    if o1 != o2 and o3 != o4:
        return True
    return ((o1 == 0 and on_seg(p1, p2, p3)) or (o2 == 0 and on_seg(p1, p2, p4)) or
            (o3 == 0 and on_seg(p3, p4, p1)) or (o4 == 0 and on_seg(p3, p4, p2)))


def seg_seg_dist(a, b, c, d):
    def pd(p, u, w):
        vx, vy = w[0] - u[0], w[1] - u[1]
        t = ((p[0] - u[0]) * vx + (p[1] - u[1]) * vy) / (vx * vx + vy * vy)
        t = max(0.0, min(1.0, t))
        return math.hypot(p[0] - u[0] - t * vx, p[1] - u[1] - t * vy)
    if segs_intersect(a, b, c, d):
        return 0.0
    return min(pd(a, c, d), pd(b, c, d), pd(c, a, b), pd(d, a, b))


def point_in_ring(p, ring):
    x, y = p
    inside = False
    for i in range(len(ring)):
        (ax, ay), (bx, by) = ring[i - 1], ring[i]
        if (ay > y) != (by > y):
            if x < ax + (y - ay) * (bx - ax) / (by - ay):
                inside = not inside
    return inside


def check(outer, holes):
    rings = [outer] + holes
    assert signed_area(outer) > 0 and all(signed_area(h) < 0 for h in holes)
    edges = []
    for r, ring in enumerate(rings):
        n = len(ring)
        for k in range(n):
            a, b = ring[k], ring[(k + 1) % n]
            assert math.dist(a, b) >= MIN_EDGE - 1e-9, f"short edge at {a}"
            edges.append((r, k, n, a, b))
            # free-space angle at vertex b (free space on the left of each ring)
            c = ring[(k + 2) % n]
            t_in = math.atan2(b[1] - a[1], b[0] - a[0])
            t_out = math.atan2(c[1] - b[1], c[0] - b[0])
            turn = math.degrees((t_out - t_in + math.pi) % (2 * math.pi) - math.pi)
            angle = 180.0 - turn
            assert MIN_ANGLE_DEG <= angle <= 360.0 - MIN_ANGLE_DEG, \
                f"spike at {b}: angle {angle:.1f}"
    min_gap = {}
    for i in range(len(edges)):
        ri, ki, ni, a, b = edges[i]
        for j in range(i + 1, len(edges)):
            rj, kj, nj, c, d = edges[j]
            if ri == rj and (kj - ki) % ni in (1, ni - 1, 0):
                continue
            if ri == rj:
                assert not segs_intersect(a, b, c, d), f"self-intersection near {a}"
            else:
                g = seg_seg_dist(a, b, c, d)
                assert g > 0, f"rings {ri} and {rj} touch near {a}"
                key = (ri, rj)
                min_gap[key] = min(min_gap.get(key, 1e9), g)
    for h, hole in enumerate(holes):
        assert point_in_ring(hole[0], outer), f"hole {h} outside"
        for g, other in enumerate(holes):
            if g != h:
                assert not point_in_ring(hole[0], other), f"hole {h} inside hole {g}"
    return min(min_gap.values()) if min_gap else None


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out_path = sys.argv[1] if len(sys.argv) > 1 else \
        os.path.normpath(os.path.join(here, "..", "cave.yaml"))
    rng = random.Random(SEED)
    f = build_field(rng)
    loops = marching_squares(f)
    loops = [l for l in loops if abs(signed_area(l)) > 0.5]   # drop noise specks
    outers = [l for l in loops if signed_area(l) > 0]
    holes = [l for l in loops if signed_area(l) < 0]
    assert len(outers) == 1, f"{len(outers)} free-space components"
    outer = [(round(x, 3), round(y, 3)) for x, y in simplify_ring(outers[0], DP_EPS)]
    holes = sorted(([(round(x, 3), round(y, 3)) for x, y in simplify_ring(h, DP_EPS)]
                    for h in holes), key=lambda h: min(h))
    gap = check(outer, holes)
    area = signed_area(outer) + sum(signed_area(h) for h in holes)
    nv = len(outer) + sum(len(h) for h in holes)
    try:
        from shapely.geometry import Polygon
        poly = Polygon(outer, holes)
        assert poly.is_valid, "shapely: invalid polygon"
        note = "shapely is_valid: True"
    except ImportError:
        note = "shapely not available, built-in checks only"
    xs = [p[0] for p in outer]
    ys = [p[1] for p in outer]

    def fmt(p):
        return f"[{p[0]:.3f}, {p[1]:.3f}]"
    lines = [
        "# \"A more natural cave-like environment\" (paper, Fig. 9): chambers 5-8 m across",
        "# joined by narrower winding passages, irregular outline, irregular rock holes.",
        "# Approximation rebuilt from the caption: the paper publishes no coordinates.",
        f"# GENERATED by maps/tools/make_cave.py (seed {SEED}); do not edit by hand,",
        "# change the script and re-run it. See maps/README.md.",
        f"# {len(outer)} outer vertices, {len(holes)} holes, {nv} vertices in all, "
        f"area {area:.2f} m^2,",
        f"# extent x {min(xs):.2f} .. {max(xs):.2f}, y {min(ys):.2f} .. {max(ys):.2f}; "
        f"smallest gap between rings {gap:.2f} m.",
        "# Outer ring counter-clockwise, holes clockwise.",
        "name: cave",
        "units: m",
        "outer:",
    ]
    lines += [f"  - {fmt(p)}" for p in outer]
    lines.append("holes:")
    for h in holes:
        # one hole per list item, wrapped at 4 points per line
        pts = [fmt(p) for p in h]
        chunks = [", ".join(pts[i:i + 4]) for i in range(0, len(pts), 4)]
        lines.append("  - [" + (",\n     ".join(chunks)) + "]")
    with open(out_path, "w") as fh:
        fh.write("\n".join(lines) + "\n")
    print(f"wrote {out_path}: {len(outer)} outer vertices, {len(holes)} holes, "
          f"{nv} vertices, area {area:.2f}, extent {min(xs):.2f}..{max(xs):.2f} x "
          f"{min(ys):.2f}..{max(ys):.2f}, min ring gap {gap:.2f}; {note}")


if __name__ == "__main__":
    main()
