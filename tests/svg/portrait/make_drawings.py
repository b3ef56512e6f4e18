#!/usr/bin/env python3
"""Draws the portrait corpus (front.svg, three_quarter.svg, top.svg).

The drawings are constructed as a careful artist constructs views: from a
rough 3D sketch of the head (ellipsoids for the skull, ears, nose, neck and
hair, regions on them for the eyes, brows, locks of hair), each view is the
visible outline of every piece, traced with a few smooth Bézier nodes, then
laid out as Inkscape saves a file (layers and nested groups, ids it
numbered, a layer transform, relative path data, CSS styles). The artist's
habits are kept on purpose: the locks of hair have no names, only the ids
Inkscape gave them (the views were made by duplicating the front file, so
the ids agree); the parting is off-centre, with three locks on one side and
two on the other; two side locks are near mirror images of each other, but
not exactly; the three-quarter view is at yaw -42 and the top view at pitch
35, not a clean profile and plan; the far ear is not drawn in the
three-quarter view; the nose is an open line at the front and from above and
a filled shape in the three-quarter view; the skin, the mouth and a brow are
painted a little differently per view; node counts and start points differ
between views.

Needs numpy and shapely (`pip install numpy shapely`); the SVG files are
committed, so the tests do not run this.
"""

import math
import os

import numpy as np
from shapely.geometry import Polygon
from shapely.ops import unary_union

HERE = os.path.dirname(os.path.abspath(__file__))


# --- Views -----------------------------------------------------------------


def basis(pitch_deg, yaw_deg):
    """Relief's camera frame (src/math/orientation.rs): right, up, back."""
    p, y = math.radians(pitch_deg), math.radians(yaw_deg)
    sp, cp, sy, cy = math.sin(p), math.cos(p), math.sin(y), math.cos(y)
    right = np.array([cy, 0.0, -sy])
    up = np.array([-sp * sy, cp, -sp * cy])
    back = np.array([sy * cp, sp, cy * cp])
    return right, up, back


class View:
    def __init__(self, name, pitch, yaw, page, origin, layer_shift):
        self.name = name
        self.right, self.up, self.back = basis(pitch, yaw)
        self.page = page
        # Where the model origin lands on the page, before the layer's
        # transform (which moves everything by `layer_shift`).
        self.origin = np.array(origin, dtype=float)
        self.layer_shift = np.array(layer_shift, dtype=float)

    def page_point(self, p):
        """Page coordinates (y down) of model point p, inside the layer."""
        return np.array(
            [self.origin[0] + p @ self.right, self.origin[1] - p @ self.up]
        )


# --- Surfaces ----------------------------------------------------------------


class Ellipsoid:
    """centre + (a.x cos v sin u, a.y sin v, a.z cos v cos u); u = 0 faces +z."""

    def __init__(self, centre, radii, squash_below=0.0):
        self.c = np.array(centre, dtype=float)
        self.a = np.array(radii, dtype=float)
        # The jaw: x narrows below the middle by this share at the bottom.
        self.squash_below = squash_below

    def point(self, u, v):
        x = self.a[0] * math.cos(v) * math.sin(u)
        y = self.a[1] * math.sin(v)
        z = self.a[2] * math.cos(v) * math.cos(u)
        if y < 0.0 and self.squash_below:
            k = 1.0 - self.squash_below * (-y / self.a[1]) ** 1.5
            x *= k
            z = z * (0.5 + 0.5 * k)
        return self.c + np.array([x, y, z])

    def scaled(self, factor):
        return Ellipsoid(self.c, self.a * factor, self.squash_below)


def normal(surface, u, v, h=1e-4):
    du = surface.point(u + h, v) - surface.point(u - h, v)
    dv = surface.point(u, v + h) - surface.point(u, v - h)
    n = np.cross(du, dv)
    length = np.linalg.norm(n)
    if length < 1e-12:
        return surface.point(u, v) - surface.c
    return n / length


# --- Outlines ----------------------------------------------------------------


def region_outline(surface, inside, box, view, cull, cells=70):
    """The outline on the page of the part of `surface` whose (u, v) lies
    in `inside` (a predicate) within `box` = (u0, u1, v0, v1): its grid
    cells projected and merged; with `cull`, only cells facing the view."""
    u0, u1, v0, v1 = box
    us = np.linspace(u0, u1, cells + 1)
    vs = np.linspace(v0, v1, cells + 1)
    quads = []
    for i in range(cells):
        for j in range(cells):
            um, vm = 0.5 * (us[i] + us[i + 1]), 0.5 * (vs[j] + vs[j + 1])
            if not inside(um, vm):
                continue
            if cull and normal(surface, um, vm) @ view.back < 0.02:
                continue
            corners = [
                view.page_point(surface.point(us[a], vs[b]))
                for a, b in ((i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1))
            ]
            q = Polygon(corners)
            if q.is_valid and q.area > 1e-9:
                quads.append(q.buffer(0.05))
    if not quads:
        return None
    merged = unary_union(quads)
    if merged.geom_type == "MultiPolygon":
        merged = max(merged.geoms, key=lambda g: g.area)
    if merged.area < 4.0:
        return None
    return list(merged.exterior.coords)[:-1]


def solid(surface, view, v_min=-math.pi / 2, v_max=math.pi / 2):
    """The silhouette of a solid (the whole surface, or a cap of it)."""
    return region_outline(
        surface,
        lambda u, v: True,
        (-math.pi, math.pi, v_min, v_max),
        view,
        cull=False,
        cells=60,
    )


def ellipse_region(cu, cv, ru, rv, tilt=0.0):
    def inside(u, v):
        du, dv = u - cu, v - cv
        c, s = math.cos(tilt), math.sin(tilt)
        x, y = c * du + s * dv, -s * du + c * dv
        return (x / ru) ** 2 + (y / rv) ** 2 <= 1.0

    r = max(ru, rv) * 1.05
    return inside, (cu - r, cu + r, cv - r, cv + r)


def lock_region(start, control, end, width, bulge=0.6):
    """A lock of hair: a leaf of half-width `width` (radians) around the
    quadratic curve start → control → end on the (u, v) plane."""
    a, b, c = (np.array(p, dtype=float) for p in (start, control, end))
    ts = np.linspace(0.0, 1.0, 80)
    centre = [(1 - t) ** 2 * a + 2 * t * (1 - t) * b + t * t * c for t in ts]
    left, right = [], []
    for k, t in enumerate(ts):
        d = centre[min(k + 1, len(ts) - 1)] - centre[max(k - 1, 0)]
        n = np.array([-d[1], d[0]]) / (np.linalg.norm(d) + 1e-12)
        w = width * math.sin(math.pi * min(max(t, 0.0), 1.0)) ** bulge
        w = max(w, 0.004)
        left.append(centre[k] + w * n)
        right.append(centre[k] - w * n)
    outline = Polygon(left + right[::-1]).buffer(0)

    from shapely.geometry import Point

    def inside(u, v):
        return outline.contains(Point(u, v))

    minx, miny, maxx, maxy = outline.bounds
    return inside, (minx - 0.01, maxx + 0.01, miny - 0.01, maxy + 0.01)


def mark(surface, region, view):
    inside, box = region
    return region_outline(surface, inside, box, view, cull=True)


def curve(surface, points_uv, view, cull=True):
    """An open stroke along the surface through (u, v) points (Catmull–Rom
    in the parameters); the part facing the view."""
    pts = []
    uv = [np.array(p, dtype=float) for p in points_uv]
    for k in range(len(uv) - 1):
        p0 = uv[max(k - 1, 0)]
        p1, p2 = uv[k], uv[k + 1]
        p3 = uv[min(k + 2, len(uv) - 1)]
        for t in np.linspace(0.0, 1.0, 12, endpoint=False):
            q = 0.5 * (
                2 * p1
                + (-p0 + p2) * t
                + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t
                + (-p0 + 3 * p1 - 3 * p2 + p3) * t**3
            )
            if cull and normal(surface, q[0], q[1]) @ view.back < 0.05:
                continue
            pts.append(view.page_point(surface.point(q[0], q[1])))
    q = uv[-1]
    if not cull or normal(surface, q[0], q[1]) @ view.back >= 0.05:
        pts.append(view.page_point(surface.point(q[0], q[1])))
    return pts if len(pts) >= 3 else None


def polyline3d(points, view):
    return [view.page_point(np.array(p, dtype=float)) for p in points]


# --- Tracing as an artist does: a few smooth Bézier nodes --------------------


def resample(points, count, closed):
    pts = np.array(points, dtype=float)
    if closed:
        pts = np.vstack([pts, pts[:1]])
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    total = seg.sum()
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    targets = np.linspace(0.0, total, count, endpoint=not closed)
    out = []
    for t in targets:
        k = min(np.searchsorted(cum, t, side="right") - 1, len(seg) - 1)
        f = 0.0 if seg[k] == 0 else (t - cum[k]) / seg[k]
        out.append(pts[k] + f * (pts[k + 1] - pts[k]))
    return np.array(out)


def fmt(x):
    s = f"{x:.3f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def bezier_path(points, closed, nodes, start=0, reverse=False, relative=True):
    """Smooth cubic path data through `nodes` nodes of the outline
    (Catmull–Rom tangents), from node `start`, optionally reversed."""
    if points is None:
        return None
    if closed:
        simple = Polygon(points).simplify(0.15)
        points = list(simple.exterior.coords)[:-1]
    p = resample(points, nodes, closed)
    if reverse:
        p = p[::-1]
    if closed:
        p = np.roll(p, -start, axis=0)
    n = len(p)

    def at(i):
        if closed:
            return p[i % n]
        return p[min(max(i, 0), n - 1)]

    cmds = []
    current = p[0]
    cmds.append(("m" if relative else "M", [p[0]]))
    count = n if closed else n - 1
    for i in range(count):
        a, b = at(i), at(i + 1)
        ta = (at(i + 1) - at(i - 1)) / 6.0
        tb = (at(i + 2) - at(i)) / 6.0
        if not closed and i == 0:
            ta = (b - a) / 3.0
        if not closed and i == n - 2:
            tb = (b - a) / 3.0
        c1, c2 = a + ta, b - tb
        cmds.append(("c", [c1, c2, b]))
    out = []
    for name, pts in cmds:
        if name in ("m", "M"):
            out.append(f"{name} {fmt(pts[0][0])},{fmt(pts[0][1])}")
            continue
        if relative:
            rel = [q - current for q in pts]
            out.append("c " + " ".join(f"{fmt(q[0])},{fmt(q[1])}" for q in rel))
        else:
            out.append("C " + " ".join(f"{fmt(q[0])},{fmt(q[1])}" for q in pts))
        current = pts[-1]
    if closed:
        out.append("z")
    return " ".join(out)


# --- The head ----------------------------------------------------------------

SKULL = Ellipsoid((0, 0, 0), (57, 71, 60), squash_below=0.32)
HAIR = Ellipsoid((0, 9, -5), (63, 78, 68))
CAP = HAIR.scaled(1.012)
LOCKS = HAIR.scaled(1.03)
NECK = Ellipsoid((0, -80, -14), (27, 32, 24))
SHIRT = Ellipsoid((0, -132, -12), (72, 40, 44))
NOSE = Ellipsoid((0, -13, 54), (6.5, 13, 10))


def ear(side):
    return Ellipsoid((side * 59, -3, -8), (6, 16, 10))


PARTING = 0.32  # the parting, azimuth in radians towards the character's left

# Locks from the parting: (id, start, control, end, half-width).
LOCKS_RIGHT = [
    ("path1042", (PARTING - 0.04, 1.02), (-0.02, 0.86), (-0.30, 0.43), 0.085),
    ("path1044", (PARTING - 0.10, 0.98), (-0.35, 0.80), (-0.80, 0.33), 0.095),
    ("path1046", (PARTING - 0.16, 0.92), (-0.70, 0.72), (-1.22, 0.08), 0.085),
]
LOCKS_LEFT = [
    ("path1048", (PARTING + 0.05, 1.00), (0.62, 0.82), (0.86, 0.36), 0.075),
    ("path1050", (PARTING + 0.12, 0.93), (0.95, 0.72), (1.26, 0.05), 0.07),
]
# Side locks in front of the ears: near mirror images (drawn by hand twice).
SIDE_LOCKS = [
    ("path2201", (-1.16, 0.30), (-1.30, 0.02), (-1.30, -0.38), 0.055),
    ("path2203", (1.15, 0.31), (1.31, 0.0), (1.31, -0.36), 0.057),
]


def hair_cap_inside(u, v):
    # The hairline: 0.44 at the forehead, 0.10 at the temples, −0.3 at the back.
    line = 0.44 - 0.34 * (1 - math.cos(u)) / 2 * 2.0
    line = max(line, -0.3)
    if abs(u) > 2.2:
        line = -0.3
    return v >= line


STYLES = {
    "back": "fill:#4e301a",
    "cap": "fill:#6b4426;stroke:#2e1a0e;stroke-width:1.2",
    "lock": "fill:#5c3920;stroke:#2e1a0e;stroke-width:1",
    "skin": "fill:#f2c9a0;stroke:#6a4630;stroke-width:1.5",
    "skin_34": "fill:#eec096;stroke:#6a4630;stroke-width:1.5",
    "ear": "fill:#f2c9a0;stroke:#6a4630;stroke-width:1.2",
    "neck": "fill:#e6b88e;stroke:#6a4630;stroke-width:1.2",
    "shirt": "fill:#3f6f8f;stroke:#223a4a;stroke-width:1.2",
    "collar": "fill:#f4f4f0;stroke:#223a4a;stroke-width:1",
    "white": "fill:#ffffff;stroke:#6a4630;stroke-width:0.9",
    "iris": "fill:#4d8a5a",
    "pupil": "fill:#141414",
    "highlight": "fill:#ffffff",
    "lid": "fill:none;stroke:#3b2418;stroke-width:1.8;stroke-linecap:round",
    "brow": "fill:#3b2418",
    "brow_top": "fill:#3b2418;stroke:#3b2418;stroke-width:0.6",
    "nose_line": "fill:none;stroke:#8a5a40;stroke-width:1.4;stroke-linecap:round",
    "nose_filled": "fill:#e8b088;stroke:#8a5a40;stroke-width:1.2",
    "mouth": "fill:none;stroke:#8a3030;stroke-width:2.2;stroke-linecap:round",
    "mouth_34": "fill:none;stroke:#8a3030;stroke-width:1.8;stroke-linecap:round",
}


def eye_regions(side):
    cu = side * 0.39
    return {
        "white": ellipse_region(cu, 0.07, 0.205, 0.095, tilt=side * 0.08),
        "iris": ellipse_region(cu - side * 0.01, 0.065, 0.085, 0.085),
        "pupil": ellipse_region(cu - side * 0.01, 0.065, 0.04, 0.04),
    }


def draw(view, kind, near=-1):
    """Every element of the view: (layer path, id, label, style, data,
    closed), in document order (back to front). A three-quarter view sees
    the side `near` (-1: the character's right, at negative yaw) near."""
    out = []

    def put(groups, ident, label, style, points, closed, nodes, start=0, reverse=False):
        data = bezier_path(points, closed, nodes, start, reverse)
        if data is None:
            return
        out.append((groups, ident, label, style, data))

    three_quarter = kind == "three_quarter"
    top = kind == "top"
    # Hair behind everything.
    put(["Hair back"], "path980", "back", STYLES["back"],
        solid(HAIR, view, v_min=-0.33), True, 14, start=3)
    # The body.
    put(["Body", "Shirt"], "path990", "shirt", STYLES["shirt"],
        solid(SHIRT, view, v_min=0.0), True, 12, start=2 if three_quarter else 0)
    for side, label in ((-1, "collar_R"), (1, "collar_L")):
        region = ellipse_region(side * 0.42, 0.55, 0.32, 0.22, tilt=side * 0.5)
        put(["Body", "Shirt"], f"path99{2 if side < 0 else 4}", label, STYLES["collar"],
            mark(SHIRT, region, view), True, 8, start=1)
    put(["Body"], "path996", "neck", STYLES["neck"],
        solid(NECK, view), True, 10, start=1 if top else 0)
    # Ears: behind the face at the front and from above; the far ear is not
    # drawn at three-quarter, the near one over the face's edge.
    ears = []
    for side, name in ((-1, "RightEar"), (1, "LeftEar")):
        if three_quarter and side != near:
            continue
        ears.append((side, name))
    if not three_quarter:
        for side, name in ears:
            put(["Head", "Ears", name], f"ellipse10{1 if side < 0 else 2}0", "ear", STYLES["ear"],
                solid(ear(side), view), True, 8)
    skin = STYLES["skin_34"] if three_quarter else STYLES["skin"]
    put(["Head"], "path1000", "face", skin, solid(SKULL, view), True,
        16 if three_quarter else 14, start=5 if top else 0, reverse=three_quarter)
    if three_quarter:
        for side, name in ears:
            put(["Head", "Ears", name], "ellipse1010", "ear", STYLES["ear"],
                solid(ear(side), view), True, 9, start=2)
    # Eyes: the far eye first at three-quarter (yaw < 0 sees the right side near).
    sides = [(-1, "RightEye"), (1, "LeftEye")]
    if three_quarter and near > 0:
        sides = sides[::-1]
    sides = sides[::-1] if three_quarter else sides
    for side, name in sides:
        regions = eye_regions(side)
        base = 1100 if side < 0 else 1200
        put(["Head", "Eyes", name], f"ellipse{base}", "white", STYLES["white"],
            mark(SKULL, regions["white"], view), True, 8, start=2)
        put(["Head", "Eyes", name, "Iris"], f"ellipse{base + 2}", "iris", STYLES["iris"],
            mark(SKULL.scaled(1.003), regions["iris"], view), True, 8)
        put(["Head", "Eyes", name, "Iris"], f"ellipse{base + 4}", "pupil", STYLES["pupil"],
            mark(SKULL.scaled(1.006), regions["pupil"], view), True, 6)
        centre = view.page_point(SKULL.point(side * 0.38, 0.068))
        out.append((["Head", "Eyes", name, "Iris"], f"circle{base + 6}", "highlight",
                    STYLES["highlight"], ("circle", centre + np.array([-2.0, -2.2]), 1.5)))
        lid = [(side * 0.39 + side * k * 0.2, 0.13 + 0.045 * (1 - k * k)) for k in (-1.05, -0.5, 0.0, 0.5, 1.05)]
        put(["Head", "Eyes", name], f"path{base + 8}", "lid", STYLES["lid"],
            curve(SKULL.scaled(1.004), lid, view), False, 5, reverse=side > 0)
    for side, name in ((-1, "RightBrow"), (1, "LeftBrow")):
        region = lock_region((side * 0.20, 0.255), (side * 0.40, 0.33), (side * 0.62, 0.25), 0.032, bulge=0.5)
        style = STYLES["brow_top"] if top and side > 0 else STYLES["brow"]
        put(["Head", "Brows", name], f"path13{0 if side < 0 else 1}0", "brow", style,
            mark(SKULL.scaled(1.004), region, view), True, 8)
    # The nose: a line at the front and from above, a filled shape at three-quarter.
    if three_quarter:
        put(["Head", "Nose"], "path1400", "nose", STYLES["nose_filled"],
            solid(NOSE, view), True, 9, start=4)
    else:
        line = [(-3.5, 3.0, 58.5), (-6.5, -8.0, 63.5), (-6.0, -17.0, 66.5), (-1.0, -22.5, 67.5), (5.0, -21.0, 64.5)]
        put(["Head", "Nose"], "path1400", "nose", STYLES["nose_line"],
            polyline3d(line, view), False, 5)
    mouth = [(-0.33, -0.5), (-0.15, -0.545), (0.0, -0.555), (0.15, -0.545), (0.33, -0.5)]
    put(["Head"], "path1500", "mouth", STYLES["mouth_34"] if three_quarter else STYLES["mouth"],
        curve(SKULL.scaled(1.003), mouth, view), False, 5, reverse=three_quarter)
    # Hair in front: the cap, the locks from the parting, the side locks.
    put(["Hair front"], "path1600", "cap", STYLES["cap"],
        mark(CAP, (hair_cap_inside, (-math.pi, math.pi, -0.35, math.pi / 2)), view), True,
        18 if top else 15, start=6)
    for k, (ident, a, b, c, w) in enumerate(LOCKS_RIGHT + LOCKS_LEFT + SIDE_LOCKS):
        put(["Hair front"], ident, None, STYLES["lock"],
            mark(LOCKS, lock_region(a, b, c, w), view), True, 7 + (k % 3), start=k % 4)
    return out


HEADER = """<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<!-- {comment} -->
<svg
   width="{width}"
   height="{height}"
   viewBox="0 0 {vw} {vh}"
   version="1.1"
   id="svg5"
   inkscape:version="1.3.2 (091e20ef0f, 2023-11-25)"
   sodipodi:docname="portrait_{name}.svg"
   xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"
   xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd"
   xmlns="http://www.w3.org/2000/svg"
   xmlns:svg="http://www.w3.org/2000/svg">
  <sodipodi:namedview
     id="namedview7"
     pagecolor="#ffffff"
     bordercolor="#666666"
     inkscape:document-units="{units}"
     inkscape:zoom="2.2"
     inkscape:current-layer="layer4" />
  <defs
     id="defs2" />
"""

LAYER_IDS = {"Hair back": "layer1", "Body": "layer2", "Head": "layer3", "Hair front": "layer4"}


def write_svg(view, kind, comment, width, height, units="px", scale=1.0, near=-1, path=None):
    elements = draw(view, kind, near)
    vw, vh = view.page
    lines = [
        HEADER.format(comment=comment, width=width, height=height, vw=fmt(vw), vh=fmt(vh),
                      name=kind, units=units)
    ]
    # Layers in the order their first element appears; groups nested inside.
    open_path = []
    group_counter = [2000]

    def open_group(name, depth):
        indent = "  " * (depth + 1)
        if depth == 0:
            shift = view.layer_shift
            transform = (
                f'\n{indent}   transform="translate({fmt(shift[0])},{fmt(shift[1])})"'
                if np.any(shift != 0)
                else ""
            )
            return (f'{indent}<g\n{indent}   inkscape:label="{name}"\n{indent}   inkscape:groupmode="layer"'
                    f'\n{indent}   id="{LAYER_IDS[name]}"{transform}>')
        group_counter[0] += 1
        return f'{indent}<g\n{indent}   id="g{group_counter[0]}"\n{indent}   inkscape:label="{name}">'

    for groups, ident, label, style, data in elements:
        common = 0
        while common < min(len(open_path), len(groups)) and open_path[common] == groups[common]:
            common += 1
        while len(open_path) > common:
            lines.append("  " * len(open_path) + "</g>")
            open_path.pop()
        for depth in range(common, len(groups)):
            lines.append(open_group(groups[depth], depth))
            open_path.append(groups[depth])
        indent = "  " * (len(groups) + 1)
        label_attr = f'\n{indent}   inkscape:label="{label}"' if label else ""
        if isinstance(data, tuple):
            _, centre, r = data
            lines.append(
                f'{indent}<circle\n{indent}   style="{style}"\n{indent}   id="{ident}"{label_attr}'
                f'\n{indent}   cx="{fmt(centre[0])}"\n{indent}   cy="{fmt(centre[1])}"\n{indent}   r="{fmt(r)}" />'
            )
        else:
            lines.append(
                f'{indent}<path\n{indent}   style="{style}"\n{indent}   d="{data}"\n{indent}   id="{ident}"{label_attr} />'
            )
    while open_path:
        lines.append("  " * len(open_path) + "</g>")
        open_path.pop()
    lines.append("</svg>\n")
    path = path or os.path.join(HERE, f"{kind}.svg")
    with open(path, "w") as f:
        f.write("\n".join(lines))
    print("wrote", path, len(elements), "elements")


def main():
    front = View("front", 0, 0, (220, 260), (110, 112), (0, 0))
    write_svg(front, "front",
              "Relief test portrait, front view (pitch 0, yaw 0).", 220, 260)
    three = View("three_quarter", 0, -42, (240, 260), (112, 110), (6, 4))
    write_svg(three, "three_quarter",
              "Relief test portrait, three-quarter view (pitch 0, yaw -42: from the character's right, "
              "the face turned to the page's right).", 240, 260)
    # The top view at 35 degrees, a document in millimetres (1 px = 0.2646 mm).
    top = View("top", 35, 0, (220, 240), (110, 118), (0, -3))
    write_svg(top, "top",
              "Relief test portrait, view from above (pitch 35, yaw 0), in millimetres.",
              "58.208mm", "63.5mm", units="mm")
    # Beyond the drawings: the 3D sketch seen from where no view was drawn
    # (below the equator, past the last side), to measure the guesses by.
    beyond = os.path.join(HERE, "beyond")
    os.makedirs(beyond, exist_ok=True)
    for pitch, yaw in ((-20, 0), (-20, -30), (-20, 30), (-10, 15), (0, -60), (0, 60), (15, 58)):
        kind = "three_quarter" if abs(yaw) > 42 else "front"
        view = View("beyond", pitch, yaw, (220, 260), (110, 130), (0, 0))
        write_svg(view, kind, f"The portrait's 3D sketch at pitch {pitch}, yaw {yaw} (not a key view).",
                  220, 260, near=1 if yaw > 0 else -1,
                  path=os.path.join(beyond, f"p{pitch}_y{yaw}.svg"))


if __name__ == "__main__":
    main()
