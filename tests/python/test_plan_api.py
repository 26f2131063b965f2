"""vgrasp.plan / plan_contour and the JSON they produce (docs/plan-json.md)."""

import json

import numpy as np
import pytest
import vgrasp
from conftest import circle_outline

TOP_KEYS = {"version", "input", "object", "hand", "quality", "ga", "feasible", "grasp", "trajectories", "timing_ms"}


def check_plan_dict(d):
    assert TOP_KEYS <= set(d)
    assert {"centroid", "area_px", "contour_length_px", "contour_points"} <= set(d["object"])
    assert len(d["hand"]["fingers"]) == 4
    assert [f["name"] for f in d["hand"]["fingers"]] == ["thumb", "index", "middle", "ring"]
    for f in d["hand"]["fingers"]:
        assert {"start", "range_centre", "range_polygon", "tip_radius"} <= set(f)
    assert {"population", "generations", "random_seed"} <= set(d["ga"])
    assert d["ga"]["ga_quality"] <= d["ga"]["best_quality"]  # the polish only improves
    assert d["ga"]["best_quality"] == d["grasp"]["quality"]  # the GA's fitness and evaluate() agree to the bit
    assert len(d["ga"]["history_best"]) == d["ga"]["generations"] + 1
    assert {"eps", "force_model"} <= set(d["quality"])
    g = d["grasp"]
    assert {"s", "contacts", "inward_normals", "forces", "quality", "g"} <= set(g)
    assert len(g["s"]) == 4 and len(g["g"]) == 5 and g["forces"][0] == 1
    assert g["quality"] == pytest.approx(np.prod(g["g"]))
    assert {"vision", "plan", "total"} <= set(d["timing_ms"])
    json.dumps(d)  # serialisable
    if d["feasible"]:
        assert len(d["trajectories"]) == 4 and len(d["precontact_index"]) == 4
        for traj, k in zip(d["trajectories"], d["precontact_index"]):
            assert 0 < k < len(traj) - 1


def test_plan_from_path_and_array(objects_dir, manifest):
    m = manifest["square"]
    path = str(objects_dir / m["image"])
    a = vgrasp.plan(path, seed=m["seed"], random_seed=3)
    image = vgrasp.read_image(path)
    b = vgrasp.plan(image, seed=m["seed"], random_seed=3)
    assert a.feasible and a.quality > 0.3
    assert a.quality == pytest.approx(b.quality)
    d = a.to_dict()
    check_plan_dict(d)
    assert d["input"] == {"image": path, "seed": [float(m["seed"][0]), float(m["seed"][1])]}
    assert b.to_dict()["input"]["image"] is None
    assert "contour" not in d["object"]
    full = a.to_dict(include_contour=True)
    assert len(full["object"]["contour"]) == full["object"]["contour_points"] == len(full["object"]["normals"])


def test_same_seed_same_plan_different_seed_runs(hexagon):
    image, _, c = hexagon
    a = vgrasp.plan(image, seed=c, random_seed=11).to_dict()
    b = vgrasp.plan(image, seed=c, random_seed=11).to_dict()
    assert a["grasp"] == b["grasp"]


def test_default_planner_reuse_changes_no_plan(hexagon, objects_dir, manifest):
    # plan() with the default configuration reuses its thread's Planner with each call's
    # seed; every plan must equal the one of a new Planner, also after a failed call, on
    # another image between, and from other threads at the same time.
    image, _, c = hexagon
    square = vgrasp.read_image(str(objects_dir / manifest["square"]["image"]))

    def fresh(img, seed, k):
        cfg = vgrasp.load_config(None).copy()
        cfg.ga.random_seed = k
        return vgrasp.Planner(cfg).plan_image(img, seed)

    def same(p, r):
        assert p.result.grasp.s == r.grasp.s and p.result.ga.evaluations == r.ga.evaluations
        assert p.result.ga.history_best == r.ga.history_best

    want = {k: fresh(image, c, k) for k in (5, 6)}
    same(vgrasp.plan(image, seed=c, random_seed=5), want[5])
    same(vgrasp.plan(image, seed=c, random_seed=6), want[6])
    same(vgrasp.plan(square, seed=manifest["square"]["seed"], random_seed=5),
         fresh(square, tuple(manifest["square"]["seed"]), 5))
    with pytest.raises(vgrasp.InputError):
        vgrasp.plan(image, seed=(2, 2), random_seed=5)  # on the background: the region reaches the border
    same(vgrasp.plan(image, seed=c, random_seed=5), want[5])
    assert vgrasp.plan(image, seed=c).config.ga.random_seed == vgrasp.load_config(None).ga.random_seed

    import threading

    out = {}

    def worker(k):
        out[k] = [vgrasp.plan(image, seed=c, random_seed=k) for _ in range(3)]

    threads = [threading.Thread(target=worker, args=(k,)) for k in (5, 6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for k in (5, 6):
        for p in out[k]:
            same(p, want[k])
    for bad in (2**63, -1, 1.5, True, "7"):
        with pytest.raises(vgrasp.ConfigError, match="ga.random_seed"):
            vgrasp.Planner().set_random_seed(bad)
    vgrasp.Planner().set_random_seed(np.int64(2**63 - 1))


def test_plan_contour_array_and_file(tmp_path):
    pts = circle_outline()
    p = vgrasp.plan_contour(pts)
    assert p.feasible
    d = p.to_dict()
    check_plan_dict(d)
    assert d["input"] == {"contour": None}
    assert d["object"]["centroid"] == pytest.approx([320, 240], abs=1e-6)
    f = tmp_path / "circle.json"
    f.write_text(json.dumps(pts.tolist()))
    assert vgrasp.plan_contour(str(f)).to_dict()["input"] == {"contour": str(f)}
    csv = tmp_path / "circle.csv"
    csv.write_text("x,y\n" + "\n".join(f"{x},{y}" for x, y in pts))
    assert vgrasp.plan_contour(str(csv)).quality == pytest.approx(p.quality)


def test_plan_contour_frame_is_scale_invariant():
    small = vgrasp.plan_contour(circle_outline(r=50), random_seed=2)
    big = vgrasp.plan_contour(circle_outline(r=150), random_seed=2)
    assert small.quality == pytest.approx(big.quality, rel=0.03)


def test_infeasible_hand_is_reported_not_raised(hexagon):
    image, _, c = hexagon
    far_away = {"range_centre_px": [20, 20], "range_polygon_px": [[10, 10], [30, 10], [30, 30], [10, 30]]}
    cfg = {"hand": {"thumb": far_away}}
    p = vgrasp.plan(image, seed=c, config=cfg)
    assert not p.feasible and p.quality == 0
    d = p.to_dict()
    assert d["feasible"] is False
    assert d["trajectories"] == [[], [], [], []] and d["precontact_index"] == [None] * 4


def test_paper_g5_without_the_fingertip_fit():
    # On the cross the GA's favourite contacts without the fit test are the inner corners,
    # where a 12 px fingertip cannot touch: with the fit test every planned tip fits.
    image, _, c = vgrasp.render_paper_object("cross")
    fitted = vgrasp.plan(image, seed=c)
    assert all(fitted.result.grasp.tip_fits) and all(t.clear for t in fitted.result.trajectories)
    paper = vgrasp.plan(image, seed=c, config={"quality": {"fingertip_fit": False}})
    assert paper.feasible and paper.quality >= fitted.quality  # fewer constraints, at least as high a Q
    assert paper.to_dict()["quality"]["fingertip_fit"] is False


def test_relaxed_force_model_runs(hexagon):
    image, _, c = hexagon
    p = vgrasp.plan(image, seed=c, config={"quality": {"force_model": "relaxed"}})
    assert p.feasible and p.to_dict()["quality"]["force_model"] == "relaxed"


def test_bad_contours():
    with pytest.raises(vgrasp.InputError, match="at least 3"):
        vgrasp.plan_contour([[0, 0], [1, 1]])
    with pytest.raises(vgrasp.InputError, match="not finite"):
        vgrasp.plan_contour([[0, 0], [10, 0], [np.nan, 5], [0, 10]])
    with pytest.raises(vgrasp.InputError, match="N x 2"):
        vgrasp.plan_contour(np.zeros((5, 3)))
    with pytest.raises(vgrasp.InputError, match="no area"):
        vgrasp.plan_contour([[0, 0], [1, 1], [2, 2], [3, 3]])


def test_outline_too_long_for_the_sample_budget_names_the_setting():
    huge = circle_outline(cx=0, cy=0, r=1e5)
    with pytest.raises(vgrasp.InputError, match="vision.sample_spacing_px to at least"):
        vgrasp.plan_contour(huge)
    # the suggested setting works
    p = vgrasp.plan_contour(huge, config={"vision": {"sample_spacing_px": 40.0}})
    assert p.feasible and all(t.clear for t in p.result.trajectories)
