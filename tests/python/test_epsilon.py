"""Force closure beside Q: the core's Ferrari-Canny epsilon against an independent
implementation (Qhull through scipy.spatial.ConvexHull), the plan's JSON, the presets and
the force-closure requirement; and the shape corpus's conventions."""

import math
import os
import sys

import numpy as np
import pytest
import vgrasp

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
import shape_corpus  # noqa: E402
from scipy import spatial  # noqa: E402  (test extra: the independent hull)


def epsilon_qhull(contacts, inward_normals, centre, mu, rho):
    """The L1 Ferrari-Canny epsilon from the facets Qhull finds (independent of the core)."""
    w = []
    for p, n in zip(np.asarray(contacts, float), np.asarray(inward_normals, float)):
        n = n / np.linalg.norm(n)
        t = np.array([-n[1], n[0]])
        r = p - np.asarray(centre, float)
        for f in ([n] if mu == 0 else [n + mu * t, n - mu * t]):
            w.append([f[0], f[1], (r[0] * f[1] - r[1] * f[0]) / rho])
    w = np.array(w)
    if len(w) < 4 or np.linalg.matrix_rank(w - w[0]) < 3:
        return 0.0
    hull = spatial.ConvexHull(w)
    # facets: a . x + b <= 0 inside; the origin's distance to each facet is -b (unit a)
    d = -hull.equations[:, 3]
    return float(max(0.0, d.min()))


def test_epsilon_matches_qhull_on_random_grasps():
    rng = np.random.default_rng(3)
    checked = positive = 0
    for _ in range(400):
        k = int(rng.integers(2, 5))
        ang = np.sort(rng.uniform(0, 2 * np.pi, k))
        rad = rng.uniform(5, 20, k)
        contacts = np.stack([rad * np.cos(ang), rad * np.sin(ang)], 1)
        tilt = rng.normal(0, 0.4, k)  # normals off the radial direction
        normals = -np.stack([np.cos(ang + tilt), np.sin(ang + tilt)], 1) * rng.uniform(0.5, 2, (k, 1))
        mu = float(rng.choice([0.0, 0.2, 0.5, 0.9]))
        rho = float(rad.max())
        e = vgrasp.ferrari_canny_epsilon(contacts, normals, (0.0, 0.0), mu, rho)
        ref = epsilon_qhull(contacts, normals, (0, 0), mu, rho)
        assert e == pytest.approx(ref, abs=1e-9), (k, mu)
        checked += 1
        positive += ref > 0
    assert positive > 50 and checked - positive > 50  # both outcomes exercised


@pytest.mark.parametrize("mu", [0.0, 0.5])
def test_symmetric_grasps_analytic(mu):
    # circle, two antipodal fingers: mu / sqrt(mu^2 + 2); four at 90 degrees: mu
    for k, want in ((2, mu / math.sqrt(mu * mu + 2)), (4, mu)):
        a = 2 * np.pi * np.arange(k) / k
        p = 10 * np.stack([np.cos(a), np.sin(a)], 1)
        e = vgrasp.ferrari_canny_epsilon(p, -p / 10, (0, 0), mu, 10.0)
        assert e == pytest.approx(want, abs=1e-12)
        assert e == pytest.approx(epsilon_qhull(p, -p / 10, (0, 0), mu, 10.0), abs=1e-12)
    # square of side 2a, four fingers at the side midpoints: mu / sqrt 2 (rho = a sqrt 2)
    p = np.array([[3.0, 0], [0, 3], [-3, 0], [0, -3]])
    e = vgrasp.ferrari_canny_epsilon(p, -p, (0, 0), mu, 3 * math.sqrt(2))
    assert e == pytest.approx(mu / math.sqrt(2), abs=1e-12)


def test_epsilon_bad_input():
    with pytest.raises(vgrasp.InputError):
        vgrasp.ferrari_canny_epsilon([[1, 0]] * 5, [[-1, 0]] * 5, (0, 0), 0.5, 1.0)
    with pytest.raises(vgrasp.InputError):
        vgrasp.ferrari_canny_epsilon([[1, 0]], [[-1, 0]], (0, 0), -1.0, 1.0)


def test_plan_reports_epsilon_and_presets(hexagon):
    image, _, centroid = hexagon
    p = vgrasp.plan(image, seed=centroid)
    d = p.to_dict()
    assert d["grasp"]["epsilon"] == pytest.approx(p.epsilon) and p.epsilon > 0
    assert d["grasp"]["force_closure"] is True and d["warning"] is None
    e = p.result.grasp
    assert p.epsilon == pytest.approx(epsilon_qhull(e.contacts, e.inward_normals, p.result.contour.centroid,
                                                    0.5, p.result.contour.max_radius), abs=1e-9)
    for k in ("vision", "plan", "total", "decode", "setup", "ga", "polish", "epsilon", "trajectories"):
        assert d["timing_ms"][k] >= 0
    assert d["quality"]["friction"] == 0.5 and d["quality"]["require_force_closure"] is True
    paper = vgrasp.plan(image, seed=centroid, config={"quality": {"preset": "paper"}, "ga": {"preset": "paper"}})
    assert paper.to_dict()["ga"]["islands"] == 1 and paper.config.quality.require_force_closure is False
    # a preset then a key that overrides it, and an unknown preset
    cfg = vgrasp.load_config({"ga": {"islands": 2, "preset": "paper"}})
    assert cfg.ga.islands == 2 and cfg.ga.polish_elites == 1
    with pytest.raises(vgrasp.ConfigError, match="ga.preset"):
        vgrasp.load_config({"ga": {"preset": "fast"}})


def test_no_force_closure_gives_the_best_q_and_a_warning(hexagon):
    image, _, centroid = hexagon
    # friction 0 and the contact normals of a hexagon's flat sides: force closure is possible
    # only with torques from off-centre normals; with the fingertips kept off the corners by a
    # large tip radius none remains. Whatever the shape, the contract: epsilon 0 comes with
    # the warning, Q > 0 stays feasible (exit code 0).
    p = vgrasp.plan(image, seed=centroid, config={"quality": {"friction": 0.0}})
    if p.epsilon > 0:
        assert p.warning is None
    else:
        assert p.feasible and p.warning and "force-closure" in p.warning


def test_corpus_conventions():
    shapes = shape_corpus.corpus(0)
    assert len(shapes) >= 30 and len({s.name for s in shapes}) == len(shapes)
    kinds = {s.kind for s in shapes}
    assert {"polygon", "blob", "ellipse", "bar", "letter", "gear", "holed", "size", "offcentre"} <= kinds
    for s in shapes:
        assert s.outline_mm.dtype == np.float64 and s.outline_mm.shape[1] == 2
        assert shape_corpus.signed_area(s.outline_mm) < 0  # counter-clockwise as displayed (y down)
        assert np.abs(shape_corpus.region_centroid(s.outline_mm, s.holes_mm)).max() < 1e-9
        assert shape_corpus.SMALLEST_MM - 1 <= s.size_mm <= shape_corpus.LARGEST_MM + 1
    again = shape_corpus.corpus(0)
    assert all(np.array_equal(a.outline_mm, b.outline_mm) for a, b in zip(shapes, again))
    assert not all(np.array_equal(a.outline_mm, b.outline_mm) for a, b in zip(shapes, shape_corpus.corpus(1)))


def test_corpus_render_segments_to_the_outline(tmp_path):
    s = shape_corpus.by_name(0)["plate_offset_hole"]
    img, seed, outline = shape_corpus.render(s, rng=np.random.default_rng(1))
    assert img.dtype == np.uint8 and img.shape == (480, 640)
    assert img[seed[1], seed[0]] < 100 and img[5, 5] > 150  # dark object on a light table
    contour = vgrasp.Planner().analyse(img, seed)
    pts = contour.points
    # the found contour lies on the true outline: area within 1 %
    area = abs(shape_corpus.signed_area(pts))
    assert area == pytest.approx(abs(shape_corpus.signed_area(outline)), rel=0.01)
    path = tmp_path / "o.json"
    shape_corpus.write_outline(s, str(path))
    p = vgrasp.plan_contour(str(path))
    assert p.feasible
