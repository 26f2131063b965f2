"""A seeded corpus of planar outlines of the kinds users bring, for tests and benchmarks.

Not part of the library: tests (tests/python) and benchmarks (bench/) import it through
``sys.path``. Plain Python and NumPy.

    from shape_corpus import corpus, render, outline_px, write_outline
    for shape in corpus(seed=0):
        image, seed_xy, true_outline_px = render(shape)

Conventions (those of the paper's nine objects, docs/objects.md): outlines in millimetres,
x right and y down as imaged from below the table, counter-clockwise as displayed (a
negative shoelace area in the y-down frame), centred on the area centroid of the region
(holes excluded), closed implicitly (the last vertex is not repeated). Holes run the other
way (clockwise as displayed).

Sizes. The simulated hand (docs/hand.md) has fingertips of radius 6 mm whose ranges reach
from about the hand's centre out to about 54 mm from it, so the corpus spans objects from
about 20 mm across (the smallest around which four such fingertips fit, every finger's
range still holding part of the rim) to about 90 mm across (the largest whose rim stays
inside every finger's range). Each shape also carries an ``offset_mm``: where it lies
relative to the hand's centre (several lie off-centre); ``render`` places it there.

Rendering mimics ``vgrasp objects`` (cpp/sim/objects.cpp): exact area coverage (4 sub-rows
per pixel, exact in x), a table at grey 200 lit with an 18 % vignette and a slight
gradient, the footprint at grey 55, optical blur sigma 0.8 px, sensor noise sigma 3 grey
levels.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field

import numpy as np

#: Fingertip radius of the simulated hand (docs/hand.md), mm: gear teeth are sized against it.
TIP_RADIUS_MM = 6.0
#: Object sizes spanned by the corpus: largest extent across, mm.
SMALLEST_MM = 20.0
LARGEST_MM = 90.0


@dataclass
class Shape:
    name: str
    kind: str
    outline_mm: np.ndarray                     # N x 2, float64, CCW as displayed, centred on the area centroid
    holes_mm: list[np.ndarray] = field(default_factory=list)  # each M x 2, clockwise as displayed
    offset_mm: tuple[float, float] = (0.0, 0.0)  # placement relative to the hand's / image's centre

    @property
    def size_mm(self) -> float:
        """Largest extent across (the outline's diameter), mm."""
        p = self.outline_mm
        d = p[:, None, :] - p[None, :, :]
        return float(np.sqrt((d ** 2).sum(-1)).max())


# ----------------------------------------------------------------------------- geometry

def signed_area(p: np.ndarray) -> float:
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _centroid_and_area(p: np.ndarray) -> tuple[np.ndarray, float]:
    x, y = p[:, 0], p[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cr = x * yn - xn * y
    a = 0.5 * cr.sum()
    return np.array([((x + xn) * cr).sum(), ((y + yn) * cr).sum()]) / (6.0 * a), a


def region_centroid(outline: np.ndarray, holes: list[np.ndarray]) -> np.ndarray:
    """Area centroid of the outline minus its holes."""
    c, a = _centroid_and_area(outline)
    a = abs(a)
    m = c * a
    for h in holes:
        ch, ah = _centroid_and_area(h)
        m -= ch * abs(ah)
        a -= abs(ah)
    return m / a


def _ccw(p: np.ndarray) -> np.ndarray:
    """Counter-clockwise as displayed (y down): negative shoelace area."""
    return p[::-1].copy() if signed_area(p) > 0 else p


def _cw(p: np.ndarray) -> np.ndarray:
    return p[::-1].copy() if signed_area(p) < 0 else p


def _rotate(p: np.ndarray, angle_rad: float) -> np.ndarray:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return p @ np.array([[c, s], [-s, c]])


def _segments_cross(a, b, c, d) -> bool:
    def orient(p, q, r):
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    return (orient(a, b, c) * orient(a, b, d) < 0) and (orient(c, d, a) * orient(c, d, b) < 0)


def is_simple(p: np.ndarray) -> bool:
    n = len(p)
    for i in range(n):
        for j in range(i + 1, n):
            if abs(i - j) <= 1 or (i == 0 and j == n - 1):
                continue
            if _segments_cross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]):
                return False
    return True


def _make(name: str, kind: str, outline: np.ndarray, holes: list[np.ndarray] | None = None,
          angle_deg: float = 0.0, offset_mm=(0.0, 0.0)) -> Shape:
    outline = np.asarray(outline, dtype=np.float64)
    holes = [np.asarray(h, dtype=np.float64) for h in (holes or [])]
    if angle_deg:
        a = math.radians(angle_deg)
        outline = _rotate(outline, a)
        holes = [_rotate(h, a) for h in holes]
    c = region_centroid(outline, holes)
    outline = _ccw(outline - c)
    holes = [_cw(h - c) for h in holes]
    return Shape(name, kind, outline, holes, (float(offset_mm[0]), float(offset_mm[1])))


def _ellipse(a: float, b: float, n: int = 180) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.stack([a * np.cos(t), b * np.sin(t)], 1)


def _rect(w: float, h: float) -> np.ndarray:
    return np.array([[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]])


def _union_of_rects(cells: list[tuple[int, int]], unit: float) -> np.ndarray:
    """Outline of a union of unit squares on a grid (a polyomino without holes), traced along its boundary."""
    cellset = set(cells)
    edges = {}
    for (i, j) in cells:
        # square corners (i, j) .. (i+1, j+1); directed edges with the inside on the same side
        for (a, b, nb) in (((i, j), (i + 1, j), (i, j - 1)), ((i + 1, j), (i + 1, j + 1), (i + 1, j)),
                           ((i + 1, j + 1), (i, j + 1), (i, j + 1)), ((i, j + 1), (i, j), (i - 1, j))):
            if nb not in cellset:
                edges[a] = b
    start = next(iter(edges))
    pts = [start]
    cur = edges[start]
    while cur != start:
        pts.append(cur)
        cur = edges[cur]
    # drop collinear vertices
    p = np.array(pts, dtype=np.float64)
    keep = []
    n = len(p)
    for k in range(n):
        a, b, c = p[k - 1], p[k], p[(k + 1) % n]
        if abs((b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])) > 1e-12:
            keep.append(k)
    return p[keep] * unit


def _letter(cells: list[tuple[int, int]], width_mm: float) -> np.ndarray:
    p = _union_of_rects(cells, 1.0)
    span = max(p[:, 0].max() - p[:, 0].min(), p[:, 1].max() - p[:, 1].min())
    return p * (width_mm / span)


def _gear(r_root: float, r_tip: float, teeth: int, tooth_frac: float = 0.5, per_flank: int = 6) -> np.ndarray:
    """A gear: `teeth` rectangular-ish teeth; tooth_frac of each pitch is tooth (at r_tip), the rest gap (at r_root)."""
    pts = []
    pitch = 2 * np.pi / teeth
    for k in range(teeth):
        a0 = k * pitch
        a1 = a0 + tooth_frac * pitch
        for t in np.linspace(a0, a1, per_flank):
            pts.append((r_tip * math.cos(t), r_tip * math.sin(t)))
        for t in np.linspace(a1, a0 + pitch, per_flank + 1)[:-1]:
            pts.append((r_root * math.cos(t), r_root * math.sin(t)))
    # radial flanks come from consecutive vertices at the two radii
    return np.array(pts)


def _star_convex(rng: np.random.Generator, mean_r: float, roughness: float, harmonics: int, n: int = 160) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = np.ones_like(t)
    for h in range(2, harmonics + 1):
        amp = roughness * rng.uniform(0.3, 1.0) / h
        r += amp * np.cos(h * t + rng.uniform(0, 2 * np.pi))
    r = np.clip(r, 0.45, None)
    return np.stack([mean_r * r * np.cos(t), mean_r * r * np.sin(t)], 1)


def _random_polygon(rng: np.random.Generator, nv: int, mean_r: float) -> np.ndarray:
    """A random simple polygon: sorted random angles with random radii (star-shaped, so simple)."""
    while True:
        gaps = rng.uniform(0.4, 1.0, nv)
        ang = np.cumsum(gaps) / gaps.sum() * 2 * np.pi + rng.uniform(0, 2 * np.pi)
        r = mean_r * rng.uniform(0.55, 1.0, nv)
        p = np.stack([r * np.cos(ang), r * np.sin(ang)], 1)
        # reject slivers: every interior angle above ~12 degrees and the polygon simple
        ok = is_simple(p)
        for k in range(nv):
            a, b, c = p[k - 1], p[k], p[(k + 1) % nv]
            u, v = a - b, c - b
            cosang = float(u @ v / (np.linalg.norm(u) * np.linalg.norm(v)))
            if cosang > math.cos(math.radians(12)):
                ok = False
        if ok:
            return p


def _scale_to(p: np.ndarray, size_mm: float, holes: list[np.ndarray] | None = None):
    d = p[:, None, :] - p[None, :, :]
    f = size_mm / float(np.sqrt((d ** 2).sum(-1)).max())
    return (p * f, [h * f for h in (holes or [])])


# ----------------------------------------------------------------------------- the corpus

def corpus(seed: int = 0) -> list[Shape]:
    """The corpus: at least 30 shapes, the same for the same seed. Names are unique."""
    rng = np.random.default_rng(seed)
    out: list[Shape] = []

    def ang() -> float:
        return float(rng.uniform(-30, 30))

    # Random simple polygons, 3 to 12 vertices.
    for nv in (3, 4, 5, 6, 7, 8, 10, 12):
        size = float(rng.uniform(35, 70))
        p, _ = _scale_to(_random_polygon(rng, nv, 1.0), size)
        out.append(_make(f"polygon{nv}", "polygon", p, angle_deg=ang()))

    # Star-convex blobs.
    for k, (rough, harm) in enumerate(((0.25, 3), (0.4, 5), (0.5, 7), (0.35, 4))):
        size = float(rng.uniform(40, 70))
        p, _ = _scale_to(_star_convex(rng, 1.0, rough, harm), size)
        out.append(_make(f"blob{k}", "blob", p, angle_deg=ang()))

    # Ellipses of several eccentricities (b/a = 1, 0.8, 0.6, 0.4, 0.25).
    for ratio in (1.0, 0.8, 0.6, 0.4, 0.25):
        a = 27.0 if ratio >= 0.6 else 32.0
        out.append(_make(f"ellipse_{int(round(ratio * 100)):03d}", "ellipse", _ellipse(a, a * ratio), angle_deg=ang()))

    # Thin bars at several aspect ratios (length / width 3, 5, 8).
    for length, width in ((60.0, 20.0), (65.0, 13.0), (72.0, 9.0)):
        out.append(_make(f"bar_{int(length / width)}to1", "bar", _rect(length, width), angle_deg=ang()))

    # L, T, U and cross shapes (polyominoes on a grid).
    letters = {
        "L": [(0, 0), (0, 1), (0, 2), (1, 2)],
        "T": [(0, 0), (1, 0), (2, 0), (1, 1), (1, 2)],
        "U": [(0, 0), (0, 1), (0, 2), (1, 2), (2, 2), (2, 1), (2, 0)],
        "cross": [(1, 0), (0, 1), (1, 1), (2, 1), (1, 2)],
    }
    for name, cells in letters.items():
        size = float(rng.uniform(50, 65))
        out.append(_make(f"letter_{name}", "letter", _letter(cells, size), angle_deg=ang()))

    # Gears: gaps between teeth narrower than the fingertip (a 12 mm tip cannot enter) and wider.
    # gap width at the root circle = (1 - tooth_frac) * 2 pi r_root / teeth
    out.append(_make("gear_fine", "gear", _gear(24.0, 30.0, 16), angle_deg=ang()))       # gaps ~4.7 mm
    out.append(_make("gear_medium", "gear", _gear(26.0, 34.0, 10), angle_deg=ang()))     # gaps ~8.2 mm
    out.append(_make("gear_coarse", "gear", _gear(28.0, 40.0, 6, 0.45), angle_deg=ang()))  # gaps ~16 mm

    # Shapes with holes (the outline is the grasp's; holes move the centre of mass).
    ring_hole = _ellipse(10.0, 10.0, 90)
    out.append(_make("washer", "holed", _ellipse(26.0, 26.0), [ring_hole + np.array([0.0, 0.0])], angle_deg=0.0))
    out.append(_make("plate_offset_hole", "holed", _rect(55.0, 40.0), [_ellipse(9.0, 9.0, 90) + np.array([12.0, 5.0])],
                     angle_deg=ang()))
    out.append(_make("frame_two_holes", "holed", _rect(60.0, 30.0),
                     [_rect(14.0, 12.0) + np.array([-14.0, 0.0]), _ellipse(6.0, 6.0, 60) + np.array([15.0, 2.0])],
                     angle_deg=ang()))

    # Sizes: the smallest graspable and the largest in range.
    out.append(_make("small_disc", "size", _ellipse(SMALLEST_MM / 2, SMALLEST_MM / 2, 120)))
    out.append(_make("small_square", "size", _rect(SMALLEST_MM * 0.72, SMALLEST_MM * 0.72), angle_deg=ang()))
    out.append(_make("large_disc", "size", _ellipse(LARGEST_MM / 2, LARGEST_MM / 2, 240)))
    p, _ = _scale_to(_random_polygon(rng, 6, 1.0), LARGEST_MM * 0.95)
    out.append(_make("large_polygon", "size", p, angle_deg=ang()))

    # Off-centre placements (the hand's centre is not the object's).
    out.append(_make("offcentre_hexagon", "offcentre", _ellipse(24.0, 24.0, 6), angle_deg=ang(), offset_mm=(9.0, -6.0)))
    out.append(_make("offcentre_ellipse", "offcentre", _ellipse(28.0, 17.0), angle_deg=ang(), offset_mm=(-10.0, 7.0)))
    p, _ = _scale_to(_random_polygon(rng, 5, 1.0), 50.0)
    out.append(_make("offcentre_polygon", "offcentre", p, angle_deg=ang(), offset_mm=(6.0, 9.0)))
    return out


def by_name(seed: int = 0) -> dict:
    return {s.name: s for s in corpus(seed)}


# ----------------------------------------------------------------------------- rendering

def outline_px(shape: Shape, width: int = 640, height: int = 480, px_per_mm: float = 3.2,
               centre_px: tuple[float, float] | None = None) -> np.ndarray:
    """The outline in image pixels (pixel centres are integers). The area centroid lies at
    centre_px, by default the image's centre plus the shape's offset_mm."""
    return _to_px(shape.outline_mm, shape, width, height, px_per_mm, centre_px)


def _centre(shape, width, height, px_per_mm, centre_px):
    if centre_px is not None:
        return np.array(centre_px, dtype=np.float64)
    return np.array([0.5 * (width - 1), 0.5 * (height - 1)]) + px_per_mm * np.asarray(shape.offset_mm)


def _to_px(p, shape, width, height, px_per_mm, centre_px):
    return _centre(shape, width, height, px_per_mm, centre_px) + px_per_mm * np.asarray(p, dtype=np.float64)


def coverage(polygons: list[np.ndarray], width: int, height: int, sub: int = 4) -> np.ndarray:
    """Exact-in-x area coverage of the region bounded by `polygons` (outline and holes,
    px; nonzero winding, so holes must run opposite to the outline). `sub` sub-rows per pixel."""
    rows = height * sub
    diff = np.zeros((rows, width + 2))
    ys = (np.arange(rows) + 0.5) / sub - 0.5  # sub-row centres, pixel centres at integers
    for p in polygons:
        a = np.asarray(p, dtype=np.float64)
        b = np.roll(a, -1, axis=0)
        y0, y1 = a[:, 1], b[:, 1]
        lo, hi = np.minimum(y0, y1), np.maximum(y0, y1)
        # rows crossed by each edge: lo <= y < hi
        r_lo = np.clip(np.ceil((lo + 0.5) * sub - 0.5), 0, rows).astype(int)
        r_hi = np.clip(np.ceil((hi + 0.5) * sub - 0.5), 0, rows).astype(int)
        counts = np.maximum(r_hi - r_lo, 0)
        if counts.sum() == 0:
            continue
        e = np.repeat(np.arange(len(a)), counts)
        starts = np.repeat(r_lo, counts)
        offs = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
        r = starts + offs
        y = ys[r]
        t = (y - y0[e]) / (y1[e] - y0[e])
        x = a[e, 0] + t * (b[e, 0] - a[e, 0])
        sign = np.where(y1[e] > y0[e], 1.0, -1.0)
        # a crossing at x adds `sign` to every pixel right of it; pixel j spans [j-1/2, j+1/2)
        xx = np.clip(x + 0.5, 0.0, width)
        fl = np.floor(xx).astype(int)
        frac = xx - fl
        np.add.at(diff, (r, fl), sign * (1.0 - frac))
        np.add.at(diff, (r, fl + 1), sign * frac)
    cov = np.abs(np.cumsum(diff, axis=1)[:, :width])
    return np.clip(cov.reshape(height, sub, width).mean(axis=1), 0.0, 1.0)


def _gauss_blur(img: np.ndarray, sigma: float) -> np.ndarray:
    if sigma <= 0:
        return img
    r = max(1, int(math.ceil(3 * sigma)))
    k = np.exp(-0.5 * (np.arange(-r, r + 1) / sigma) ** 2)
    k /= k.sum()
    pad = np.pad(img, r, mode="edge")
    tmp = sum(k[i] * pad[:, i:i + img.shape[1]] for i in range(2 * r + 1))
    return sum(k[i] * tmp[i:i + img.shape[0], :] for i in range(2 * r + 1))


def render(shape: Shape, width: int = 640, height: int = 480, px_per_mm: float = 3.2,
           centre_px: tuple[float, float] | None = None, rng: np.random.Generator | None = None,
           noise_sigma: float = 3.0, blur_sigma: float = 0.8, object_level: float = 55.0,
           background_level: float = 200.0, vignette: float = 0.18):
    """A camera-like grey image of the shape: (image uint8 HxW, seed_xy, outline_px N x 2).

    seed_xy is a pixel well inside the region (not in a hole): the inside point farthest
    from the boundary among the region's pixels, so a click there segments the object."""
    if rng is None:
        rng = np.random.default_rng(0)
    out_px = _to_px(shape.outline_mm, shape, width, height, px_per_mm, centre_px)
    holes_px = [_to_px(h, shape, width, height, px_per_mm, centre_px) for h in shape.holes_mm]
    cov = coverage([out_px] + holes_px, width, height)
    yy, xx = np.mgrid[0:height, 0:width].astype(np.float64)
    dx, dy = xx - 0.5 * width, yy - 0.5 * height
    rmax2 = 0.25 * (width * width + height * height)
    light = (1.0 - vignette * (dx * dx + dy * dy) / rmax2) * (1.0 + 0.04 * dx / width)
    lum = light * (background_level + (object_level - background_level) * cov)
    lum = _gauss_blur(lum, blur_sigma)
    img = np.clip(np.rint(lum + rng.normal(0.0, noise_sigma, lum.shape)), 0, 255).astype(np.uint8)
    return img, _seed_point(out_px, holes_px, cov), out_px


def _seed_point(out_px, holes_px, cov) -> tuple[int, int]:
    """The fully covered pixel farthest from every boundary edge (a few candidates checked exactly)."""
    ys, xs = np.nonzero(cov > 0.999)
    if len(xs) == 0:
        c = out_px.mean(axis=0)
        return (int(round(c[0])), int(round(c[1])))
    step = max(1, len(xs) // 4000)
    pts = np.stack([xs[::step], ys[::step]], 1).astype(np.float64)
    best = np.full(len(pts), np.inf)
    for poly in [out_px] + holes_px:
        a = poly
        b = np.roll(poly, -1, axis=0)
        ab = b - a
        L2 = np.maximum((ab ** 2).sum(1), 1e-12)
        t = np.clip(((pts[:, None, :] - a[None]) * ab[None]).sum(-1) / L2[None], 0, 1)
        proj = a[None] + t[..., None] * ab[None]
        d = np.sqrt(((pts[:, None, :] - proj) ** 2).sum(-1)).min(1)
        best = np.minimum(best, d)
    k = int(np.argmax(best))
    return (int(pts[k, 0]), int(pts[k, 1]))


# ----------------------------------------------------------------------------- files

def write_outline(shape: Shape, path: str) -> None:
    """Writes the outline as JSON [[x, y], ...] in mm (the format `vgrasp plan --outline` and
    `vgrasp simulate` read), atomically (a temporary file renamed into place)."""
    data = [[round(float(x), 6), round(float(y), 6)] for x, y in shape.outline_mm]
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w") as f:
        json.dump(data, f)
        f.write("\n")
    os.replace(tmp, path)


def write_corpus(outdir: str, seed: int = 0) -> list[str]:
    """Writes every outline as <name>.json into outdir; returns the paths."""
    os.makedirs(outdir, exist_ok=True)
    paths = []
    for s in corpus(seed):
        p = os.path.join(outdir, f"{s.name}.json")
        write_outline(s, p)
        paths.append(p)
    return paths


if __name__ == "__main__":  # python tests/shape_corpus.py [outdir]: list, and optionally write, the corpus
    import sys
    shapes = corpus()
    for s in shapes:
        print(f"{s.name:22s} {s.kind:10s} {len(s.outline_mm):4d} vertices {s.size_mm:6.1f} mm across"
              f" holes {len(s.holes_mm)} offset {s.offset_mm}")
    print(len(shapes), "shapes")
    if len(sys.argv) > 1:
        write_corpus(sys.argv[1])
