"""Vision on a real photograph: the coins of scikit-image's sample image ``coins.png``
(Greek coins from Pompeii, Brooklyn Museum Collection; "no known copyright
restrictions" per the ``skimage.data.coins`` docstring; scikit-image is BSD-3-Clause).

Each coin has a reference outline drawn for these tests (tests/data/coins_reference.json,
which says how). The segmented region (holes filled) must cover the reference area to
within 5 % and have its centre of mass within 1 px of the reference's area centroid,
for seeds all over the coin, not only at its centre; so must the contour's enclosed area.
"""

import json
import os

import numpy as np
import pytest
import vgrasp

skimage_data = pytest.importorskip("skimage.data", reason="scikit-image (test extra) ships the photograph")

HERE = os.path.dirname(__file__)
REFERENCE = os.path.join(HERE, "..", "data", "coins_reference.json")


def _photo():
    path = os.path.join(os.path.dirname(skimage_data.__file__), "coins.png")
    return path, vgrasp.read_image(path)


def _area_centroid(p):
    x, y = p[:, 0], p[:, 1]
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    cr = x * y1 - x1 * y
    a = cr.sum() / 2
    return abs(a), np.array([((x + x1) * cr).sum() / (6 * a), ((y + y1) * cr).sum() / (6 * a)])


def _objects():
    with open(REFERENCE) as f:
        return json.load(f)["objects"]


def _seeds(centre, radius):
    """The centre and 12 points on two rings (0.3 and 0.55 of the radius) around it."""
    out = [tuple(centre)]
    for frac in (0.3, 0.55):
        for k in range(6):
            a = 2 * np.pi * k / 6 + frac
            out.append((centre[0] + frac * radius * np.cos(a), centre[1] + frac * radius * np.sin(a)))
    return out


@pytest.mark.parametrize("obj", _objects(), ids=lambda o: o["name"])
def test_coin_region_and_contour_match_the_reference(obj):
    _, img = _photo()
    poly = np.asarray(obj["polygon"], float)
    ref_area, ref_c = _area_centroid(poly)
    radius = np.sqrt(ref_area / np.pi)
    for seed in _seeds(ref_c, radius):
        seg = vgrasp.segment(img, seed)
        contour = vgrasp.extract_contour(img, seg)
        assert abs(seg.area_px / ref_area - 1) <= 0.05, (seed, seg.area_px, ref_area)
        assert np.hypot(*(np.asarray(seg.centroid) - ref_c)) <= 1.0, (seed, seg.centroid, ref_c)
        c_area, c_centroid = _area_centroid(contour.points)
        assert abs(c_area / ref_area - 1) <= 0.05, (seed, c_area, ref_area)
        assert np.hypot(*(c_centroid - ref_c)) <= 1.0, (seed, c_centroid, ref_c)
        assert np.hypot(*(np.asarray(contour.centroid) - ref_c)) <= 1.0


def test_without_the_photograph_steps_the_textured_coin_fails():
    """The same seeds with the paper's plain flood fill (seed pixel as reference, holes kept,
    no growth to the edge): the print makes holes and moves the centre of mass, which is why
    the steps are on by default. Guards against a reference that any segmentation would meet."""
    _, img = _photo()
    obj = next(o for o in _objects() if o["name"].startswith("standing-figure"))
    ref_area, ref_c = _area_centroid(np.asarray(obj["polygon"], float))
    cfg = vgrasp.Config()
    cfg.vision.fill_holes = False
    cfg.vision.edge_reach_px = 0
    cfg.vision.seed_window_px = 1
    worst_area, worst_c = 0.0, 0.0
    for seed in _seeds(ref_c, np.sqrt(ref_area / np.pi)):
        try:
            seg = vgrasp.segment(img, seed, cfg.vision)
        except vgrasp.InputError:
            continue
        worst_area = max(worst_area, abs(seg.area_px / ref_area - 1))
        worst_c = max(worst_c, float(np.hypot(*(np.asarray(seg.centroid) - ref_c))))
    assert worst_area > 0.05 and worst_c > 1.0


def test_plan_on_the_photograph_file():
    """The file goes through the core's decoder and the whole pipeline (the default hand's
    ranges are laid out for objects of the paper's size, so this coin need not be graspable)."""
    path, img = _photo()
    obj = _objects()[0]
    _, ref_c = _area_centroid(np.asarray(obj["polygon"], float))
    plan = vgrasp.plan(path, seed=tuple(ref_c), random_seed=1)
    assert (plan.result.image_width, plan.result.image_height) == (img.shape[1], img.shape[0])
    assert np.hypot(*(np.asarray(plan.result.contour.centroid) - ref_c)) <= 1.0
