"""The C++ steps through the bindings: types, conventions, errors."""

import os
import subprocess
import sys

import numpy as np
import pytest
import vgrasp
from conftest import circle_outline


def polygon_area(p):
    x, y = p[:, 0], p[:, 1]
    return 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)


def test_segment_and_contour_conventions(hexagon):
    image, outline, centroid = hexagon
    seg = vgrasp.segment(image, centroid)
    assert seg.mask.shape == image.shape[:2] and seg.mask.dtype == np.uint8
    assert abs(seg.centroid[0] - centroid[0]) < 0.5 and abs(seg.centroid[1] - centroid[1]) < 0.5
    c = vgrasp.extract_contour(image, seg)
    pts, nrm = c.points, c.normals
    assert pts.shape == nrm.shape and pts.shape[1] == 2 and len(c) == len(pts)
    # s = 0 at the smallest y; counter-clockwise as displayed (negative shoelace in y-down)
    assert pts[0, 1] <= pts[:, 1].min() + 1e-9
    assert polygon_area(pts) < 0
    # normals are unit and point outward (away from the centroid for this convex shape)
    assert np.allclose(np.linalg.norm(nrm, axis=1), 1.0)
    assert np.all(np.einsum("ij,ij->i", nrm, pts - np.asarray(c.centroid)) > 0)
    # alpha(s) is periodic and interpolates the samples
    assert c.point_at(0.25) == pytest.approx(c.point_at(1.25))
    assert c.point_at(0.0) == pytest.approx(tuple(pts[0]))


def test_returned_images_own_their_pixels(hexagon, tmp_path):
    # Each image the core returns (read_image, to_grey of an RGB or a grey array) must be
    # the caller's alone: writable, outliving everything else, never aliasing an input.
    import gc

    image, _, _ = hexagon
    path = str(tmp_path / "h.png")
    vgrasp.write_image(path, image)
    a, b = vgrasp.read_image(path), vgrasp.read_image(path)
    assert a.dtype == np.uint8 and a.shape == image.shape[:2] and a.flags.writeable and a.flags.c_contiguous
    assert not np.shares_memory(a, b) and np.array_equal(a, b)
    keep = a.copy()
    a[:10] = 7  # the caller's to change
    assert np.array_equal(b, keep)
    del b
    gc.collect()
    assert np.array_equal(a[10:], keep[10:])
    g = vgrasp.to_grey(image)
    assert not np.shares_memory(g, image) and g.flags.writeable
    g_was = g.copy()
    g2 = vgrasp.to_grey(g)
    assert not np.shares_memory(g2, g) and np.array_equal(g2, g_was)
    g[:] = 0
    assert np.array_equal(g2, g_was)
    view = a[:, ::1]
    del a
    gc.collect()
    assert view[:10].max() == 7 and np.array_equal(view[10:], keep[10:])  # the pixels live while a view does


def test_grey_and_colour_input_agree(hexagon):
    image, _, centroid = hexagon
    grey = vgrasp.to_grey(image)
    assert grey.ndim == 2
    a = vgrasp.Planner().analyse(image, centroid)
    b = vgrasp.Planner().analyse(grey, centroid)
    assert np.allclose(a.points, b.points)


def test_light_object_on_dark_background():
    image, outline, centroid = vgrasp.render_paper_object("square", dark_object=False, colour=False)
    c = vgrasp.Planner().analyse(image, centroid)
    assert abs(c.centroid[0] - centroid[0]) < 0.5
    # area from the contour matches the true area within 1 %
    assert abs(abs(polygon_area(c.points)) - abs(polygon_area(outline))) / abs(polygon_area(outline)) < 0.01


@pytest.mark.parametrize(
    "bad, fragment",
    [
        (np.zeros((0, 0), np.uint8), "empty"),
        (np.zeros((10, 10), np.float32), "uint8"),
        (np.zeros((10, 10, 2), np.uint8), "shape"),
    ],
)
def test_bad_images_raise_input_error(bad, fragment):
    with pytest.raises(vgrasp.InputError, match=fragment):
        vgrasp.segment(bad, (1, 1))


def test_bad_seeds(hexagon):
    image, _, _ = hexagon
    with pytest.raises(vgrasp.InputError, match="outside"):
        vgrasp.segment(image, (1000, 10))
    with pytest.raises(vgrasp.InputError, match="background"):
        vgrasp.segment(image, (5, 5))
    with pytest.raises(vgrasp.InputError, match="pair"):
        vgrasp.segment(image, "12")
    cfg = vgrasp.VisionConfig()
    cfg.min_area_px = 10**7
    with pytest.raises(vgrasp.InputError, match="too small"):
        vgrasp.segment(image, (320, 240), cfg)


def test_errors_share_a_root():
    assert issubclass(vgrasp.InputError, vgrasp.Error)
    assert issubclass(vgrasp.ConfigError, vgrasp.Error)
    assert issubclass(vgrasp.Error, RuntimeError)


def test_quality_call_matches_evaluate():
    contour = vgrasp.Contour.from_outline(circle_outline(), (320, 240))
    hand = vgrasp.Hand.for_image(640, 480)
    q = vgrasp.GraspQuality(contour, hand)
    rng = np.random.default_rng(0)
    for _ in range(300):
        s = tuple(rng.random(4))
        e = q.evaluate(s)
        assert q(s) == pytest.approx(e.Q, abs=1e-12)
        assert e.Q == pytest.approx(np.prod(e.g), abs=1e-12)
        assert 0.0 <= e.Q <= 1.0


def test_symmetric_circle_grasp_forces():
    # thumb below the centre, middle above, index and ring 60 degrees either side of the top
    u = np.array([[0, 1], [np.sin(np.pi / 3), -0.5], [0, -1], [-np.sin(np.pi / 3), -0.5]])
    ok, m = vgrasp.solve_forces(u, "paper", 1.0)
    assert ok and m == pytest.approx([1, 0.5, 0.5, 0.5], abs=1e-12)
    ok, m = vgrasp.solve_forces(u, "relaxed", 1.0)
    assert ok and m == pytest.approx([1, 0.5, 0.5, 0.5], abs=1e-9)
    # all on one side: a tension force would be needed
    ok, _ = vgrasp.solve_forces(np.array([[1, 0], [1, 0.1], [1, -0.1], [0.9, 0.2]]), "paper", 1.0)
    assert not ok


def test_ga_is_deterministic_and_exhaustive_is_an_upper_reference(hexagon):
    image, _, centroid = hexagon
    contour = vgrasp.Planner().analyse(image, centroid)
    q = vgrasp.GraspQuality(contour, vgrasp.Hand.for_image(640, 480))
    ga = vgrasp.GeneticAlgorithm()
    a = ga.run(q, seed=7)
    b = vgrasp.GeneticAlgorithm().run(q, seed=7)
    assert a.best_s == b.best_s and a.history_best == b.history_best
    assert vgrasp.GeneticAlgorithm().run(q, seed=np.uint32(7)).best_s == a.best_s
    for bad in (-1, 2**63, 7.0, True, "7"):
        with pytest.raises(vgrasp.ConfigError, match="ga.random_seed: expected an integer"):
            ga.run(q, seed=bad)
    assert len(a.history_best) == 101
    assert all(x <= y + 1e-15 for x, y in zip(a.history_best, a.history_best[1:]))  # elitism
    assert a.best_q == pytest.approx(q(a.best_s))
    ref = vgrasp.exhaustive_search(q, 64)
    assert ref.samples == 64 and ref.best_q > 0
    assert a.best_q >= 0.98 * ref.best_q


def test_every_simd_path_gives_the_same_plan(hexagon):
    # The batched Q's instruction set is reported, can be capped (as VGRASP_SIMD does), and
    # does not change a plan: the same grasp and Q to the bit on each path the processor has.
    image, _, centroid = hexagon
    paths = ("scalar", "avx2", "avx512")
    widest = vgrasp.simd_path()
    assert widest in paths
    before = vgrasp.limit_simd_path("avx512")
    try:
        plans = {}
        for p in paths[: paths.index(widest) + 1]:
            vgrasp.limit_simd_path(p)
            assert vgrasp.simd_path() == p
            plans[p] = vgrasp.plan(image, seed=centroid, random_seed=3)
        first = plans["scalar"]
        for p, r in plans.items():
            assert r.quality == first.quality and r.forces == first.forces, p
            assert np.array_equal(r.contacts, first.contacts), p
        with pytest.raises(vgrasp.ConfigError, match="simd path: expected"):
            vgrasp.limit_simd_path("sse9")
    finally:
        vgrasp.limit_simd_path(before)
    assert vgrasp.simd_path() == widest


def test_the_simd_environment_variable_caps_the_path():
    # VGRASP_SIMD is read once per process: scalar is always available; a value it does not
    # know is ignored with a one-line warning.
    code = "import vgrasp; print(vgrasp.simd_path())"
    for value, want in (("scalar", "scalar"), ("bogus", vgrasp.simd_path())):
        r = subprocess.run([sys.executable, "-c", code], env={**os.environ, "VGRASP_SIMD": value},
                           capture_output=True, text=True, timeout=60)
        assert r.returncode == 0 and r.stdout.strip() == want, (value, r.stdout, r.stderr)
        if value == "bogus":
            assert "VGRASP_SIMD=bogus ignored" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_ga_operators_wrap():
    GA = vgrasp.GeneticAlgorithm
    assert GA.interpolate((0.2, 0.95, 0.0, 0.5), (0.4, 0.05, 0.5, 0.5))[:2] == pytest.approx((0.3, 0.0))
    x = GA.extrapolate((0.02, 0.5, 0.5, 0.5), (0.1, 0.5, 0.5, 0.5), 0.5)
    assert x[0] == pytest.approx(0.98)
    m = GA.mutate((0.999, 0.001, 0.5, 0.5), 0.3, 3)
    assert all(0.0 <= v < 1.0 for v in m)
    c1, c2 = GA.crossover((0.1, 0.2, 0.3, 0.4), (0.5, 0.6, 0.7, 0.8), 0)
    assert c1 == pytest.approx((0.1, 0.6, 0.7, 0.8)) and c2 == pytest.approx((0.5, 0.2, 0.3, 0.4))


def test_trajectories_end_at_the_fingertip_centre(hexagon):
    image, _, centroid = hexagon
    r = vgrasp.Planner().plan_image(image, centroid)
    assert r.feasible
    for f, t, cp, n in zip(r.hand.fingers, r.trajectories, r.grasp.contacts, r.grasp.inward_normals):
        p = t.points
        assert p[0] == pytest.approx(np.asarray(f.start))
        assert p[-1] == pytest.approx(cp - f.tip_radius * n, abs=1e-9)
        assert 0 < t.precontact_index < len(p) - 1
        assert t.clear


def test_objects_and_render():
    assert list(vgrasp.object_names()) == ["cross", "circle", "hexagon", "pentagon", "pie_slice", "square", "star",
                                           "trapezoid", "triangle"]
    with pytest.raises(vgrasp.InputError, match="known"):
        vgrasp.object_spec("teapot")
    img, outline, c = vgrasp.render_paper_object("star", seed=5)
    img2, _, _ = vgrasp.render_paper_object("star", seed=5)
    assert img.shape == (480, 640, 3) and np.array_equal(img, img2)


def test_type_stubs_cover_the_module():
    import ast
    import pathlib

    import vgrasp._core as core

    stub = pathlib.Path(vgrasp.__file__).with_name("_core.pyi")
    assert stub.exists(), "type stubs are not installed"
    tree = ast.parse(stub.read_text())
    declared = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    public = {n for n in dir(core) if not n.startswith("_") and callable(getattr(core, n))}
    assert public <= declared, f"missing from _core.pyi: {sorted(public - declared)}"


def test_non_contiguous_arrays_are_copied_not_dangling(hexagon):
    image, _, centroid = hexagon
    flipped = image[:, ::-1]  # a view with a negative stride: the core needs its own copy
    assert not flipped.flags["C_CONTIGUOUS"]
    c = vgrasp.Planner().analyse(flipped, (639 - centroid[0], centroid[1]))
    ref = vgrasp.Planner().analyse(np.ascontiguousarray(flipped), (639 - centroid[0], centroid[1]))
    assert np.array_equal(c.points, ref.points)
    fortran = np.asfortranarray(vgrasp.to_grey(image))
    r = vgrasp.Planner().plan_image(fortran, centroid)
    assert r.feasible
