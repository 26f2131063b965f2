#!/usr/bin/env python3
"""Vision accuracy and speed, before and after the photograph steps, measured in one run
(figures printed, not asserted; the tests assert the bounds).

"before" is the paper's segmentation (vision.seed_window_px = 1, fill_holes = false,
edge_reach_px = 0); "after" is the default configuration. Both run on the same build, so
the speed-ups of the build itself (the mask's median filter as a majority filter) are in
both columns; the figures of the previous build are in bench/README.md.

  accuracy  on the nine paper objects (dark on light and light on dark) and on the shape
            corpus (tests/shape_corpus.py): contour mean / max distance from the true
            outline (px), normals median / p95 angle to the true outward normal (deg, more
            than 5 px from a corner), centroid distance (px) from the outline's area
            centroid (holes filled: the centre of mass of the outline's area)
  photos    the coins of scikit-image's coins.png against tests/data/coins_reference.json,
            13 seeds per coin: worst region-area ratio and centroid distance
  speed     Planner.analyse (segmentation + contour + normals + centroid) on a decoded
            640x480 grey render, median of >= 20 runs each, interleaved; the decode step
            vgrasp.read_image of a 640x480 PNG alone; and the hexagon and square scenes
            rendered at 640x480 and at 3840x2880 (six times the resolution): vision and
            vgrasp.plan(array) times and their ratios, measured in one run

    .venv/bin/python bench/bench_vision.py [--runs 30] [--large-only]
"""

import argparse
import json
import os
import sys
import tempfile
import time

import numpy as np
import vgrasp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests"))


def configs():
    before = vgrasp.Config()
    before.vision.seed_window_px = 1
    before.vision.fill_holes = False
    before.vision.edge_reach_px = 0
    return {"before": before, "after": vgrasp.Config()}


def nearest_edge(points, poly):
    """Distance of each point to the closed polyline, and the index of the nearest edge."""
    a = poly
    ab = np.roll(poly, -1, axis=0) - a
    ap = points[:, None, :] - a[None]
    t = np.clip(np.einsum("nij,ij->ni", ap, ab) / np.einsum("ij,ij->i", ab, ab), 0.0, 1.0)
    d = np.linalg.norm(ap - t[..., None] * ab[None], axis=2)
    return d.min(axis=1), d.argmin(axis=1), ab


def area_centroid(p):
    x, y = p[:, 0], p[:, 1]
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    cr = x * y1 - x1 * y
    a = cr.sum() / 2
    return abs(a), np.array([((x + x1) * cr).sum() / (6 * a), ((y + y1) * cr).sum() / (6 * a)])


def accuracy(contour, poly, circle_centre=None):
    pts, nrm = contour.points, contour.normals
    d, edge, ab = nearest_edge(pts, poly)
    t = ab[edge] / np.linalg.norm(ab[edge], axis=1)[:, None]
    true_n = np.stack([-t[:, 1], t[:, 0]], axis=1)  # outward, counter-clockwise as displayed (y down)
    if np.sum(np.cross(poly, np.roll(poly, -1, axis=0))) > 0:  # clockwise outline: flip
        true_n = -true_n
    if circle_centre is not None:
        true_n = pts - np.asarray(circle_centre)
        true_n /= np.linalg.norm(true_n, axis=1)[:, None]
        far = np.ones(len(pts), bool)
    else:
        e = ab / np.linalg.norm(ab, axis=1)[:, None]
        turn = np.abs(e[:, 0] * np.roll(e, 1, axis=0)[:, 1] - e[:, 1] * np.roll(e, 1, axis=0)[:, 0])
        corners = poly[turn > np.sin(np.deg2rad(10))]
        far = (np.linalg.norm(pts[:, None] - corners[None], axis=2).min(axis=1) > 5 if len(corners)
               else np.ones(len(pts), bool))
    ang = np.degrees(np.arccos(np.clip(np.einsum("ij,ij->i", nrm, true_n), -1, 1)))[far]
    _, c = area_centroid(poly)
    cerr = float(np.hypot(*(np.asarray(contour.centroid) - c)))
    return d.mean(), d.max(), np.median(ang), np.percentile(ang, 95), cerr


def nine_objects(cfgs):
    print("nine paper objects (before -> after)")
    print(f"{'object':10s} {'':6s} {'contour mean px':>17s} {'max px':>13s} {'normals med deg':>17s} "
          f"{'p95 deg':>13s} {'centroid px':>13s}")
    worst = {k: np.zeros(5) for k in cfgs}
    for name in vgrasp.object_names():
        for dark in (True, False):
            image, poly, c = vgrasp.render_paper_object(name, dark_object=dark)
            row = {}
            for k, cfg in cfgs.items():
                contour = vgrasp.Planner(cfg).analyse(image, c)
                row[k] = np.array(accuracy(contour, np.asarray(poly), c if name == "circle" else None))
                worst[k] = np.maximum(worst[k], row[k])
            cells = " ".join(f"{row['before'][i]:6.3f}->{row['after'][i]:6.3f}" for i in range(5))
            print(f"{name:10s} {'dark' if dark else 'light':6s} {cells}")
    for k in cfgs:
        w = worst[k]
        print(f"worst {k:6s}: contour mean {w[0]:.3f} px, max {w[1]:.3f} px, normals median {w[2]:.2f} deg, "
              f"p95 {w[3]:.2f} deg, centroid {w[4]:.3f} px")


def corpus(cfgs):
    try:
        import shape_corpus
    except ImportError:
        print("\nshape corpus: tests/shape_corpus.py not found, skipped")
        return
    shapes = shape_corpus.corpus()
    print(f"\nshape corpus ({len(shapes)} shapes, rendered 640x480): median and worst over the shapes")
    res = {k: [] for k in cfgs}
    failed = {k: [] for k in cfgs}
    for i, sh in enumerate(shapes):
        img, seed, out_px = shape_corpus.render(sh, rng=np.random.default_rng(i))
        for k, cfg in cfgs.items():
            try:
                contour = vgrasp.Planner(cfg).analyse(img, seed)
            except vgrasp.InputError:
                failed[k].append(sh.name)
                continue
            res[k].append(accuracy(contour, np.asarray(out_px, float)))
    for k in cfgs:
        r = np.array(res[k])
        print(f"{k:6s}: contour mean {np.median(r[:, 0]):.3f} / worst {r[:, 0].max():.3f} px; max "
              f"{np.median(r[:, 1]):.3f} / {r[:, 1].max():.3f} px; normals median {np.median(r[:, 2]):.2f} / "
              f"{r[:, 2].max():.2f} deg; centroid (outline's area) {np.median(r[:, 4]):.3f} / {r[:, 4].max():.3f} px"
              + (f"; failed: {', '.join(failed[k])}" if failed[k] else ""))


def photos(cfgs):
    try:
        import skimage.data
    except ImportError:
        print("\nphotographs: scikit-image (test extra) not installed, skipped")
        return
    img = vgrasp.read_image(os.path.join(os.path.dirname(skimage.data.__file__), "coins.png"))
    with open(os.path.join(HERE, "..", "tests", "data", "coins_reference.json")) as f:
        objs = json.load(f)["objects"]
    print("\nphotograph coins.png, 13 seeds per coin: worst |area / reference - 1| and centroid distance "
          "(region | contour); 'fail' counts seeds refused")
    for o in objs:
        ref_a, ref_c = area_centroid(np.asarray(o["polygon"], float))
        rad = np.sqrt(ref_a / np.pi)
        seeds = [tuple(ref_c)] + [(ref_c[0] + f * rad * np.cos(2 * np.pi * k / 6 + f),
                                   ref_c[1] + f * rad * np.sin(2 * np.pi * k / 6 + f))
                                  for f in (0.3, 0.55) for k in range(6)]
        cells = []
        for k, cfg in cfgs.items():
            wa = wc = wca = 0.0
            fails = 0
            for s in seeds:
                try:
                    seg = vgrasp.segment(img, s, cfg.vision)
                    con = vgrasp.extract_contour(img, seg, cfg.vision)
                except vgrasp.InputError:
                    fails += 1
                    continue
                ca, _ = area_centroid(con.points)
                wa = max(wa, abs(seg.area_px / ref_a - 1))
                wca = max(wca, abs(ca / ref_a - 1))
                wc = max(wc, float(np.hypot(*(np.asarray(seg.centroid) - ref_c))))
            cells.append(f"{k}: area {100 * wa:5.1f} % | {100 * wca:5.1f} %, centroid {wc:5.2f} px, fail {fails}")
        print(f"  {o['name'][:40]:40s} " + "; ".join(cells))


def timed(fn, runs):
    ts = []
    for _ in range(runs):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return 1e3 * float(np.median(ts))


def speed(cfgs, runs):
    print(f"\nspeed (medians of {runs} runs, interleaved; the machine is shared, so compare ratios)")
    image, _, c = vgrasp.render_paper_object("square")
    grey = vgrasp.to_grey(image)
    planners = {k: vgrasp.Planner(cfg) for k, cfg in cfgs.items()}
    for p in planners.values():
        p.analyse(grey, c)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "square.png")
        vgrasp.write_image(path, grey)
        t = {k: [] for k in list(cfgs) + ["decode"]}
        for _ in range(runs):
            for k, p in planners.items():
                t[k].append(timed(lambda p=p: p.analyse(grey, c), 1))
            t["decode"].append(timed(lambda: vgrasp.read_image(path), 1))
    for k in t:
        what = "decode 640x480 PNG to grey (vgrasp.read_image)" if k == "decode" else f"vision 640x480, {k}"
        print(f"  {what:50s} {np.median(t[k]):7.3f} ms")
    print(f"  ratio after / before (640x480): {np.median(np.array(t['after']) / np.array(t['before'])):.2f}")
    large_image(runs)


def large_image(runs):
    """The same scene at 640x480 and at 3840x2880 (rendered at six times the resolution,
    24 px/mm): Planner.analyse and vgrasp.plan(array) on the decoded grey image, interleaved,
    medians of `runs` runs each and the median of the per-run ratios."""
    print(f"\nlarge image (vision.working_size_px = {vgrasp.Config().vision.working_size_px}): the same scene at "
          f"3840x2880, medians of {runs} runs, interleaved")
    for name in ("hexagon", "square"):
        scenes = []
        for scale in (1, 6):
            image, _, c = vgrasp.render_paper_object(name, width=640 * scale, height=480 * scale,
                                                     px_per_mm=4.0 * scale, colour=False)
            scenes.append((np.ascontiguousarray(image), c))
        off = vgrasp.Config()
        off.vision.working_size_px = 0  # the image segmented as it is, as before the reduced level
        p, p_off = vgrasp.Planner(vgrasp.Config()), vgrasp.Planner(off)
        n = [len(p.analyse(img, c)) for img, c in scenes]
        n_off = len(p_off.analyse(*scenes[1]))
        for img, c in scenes:  # warm up
            vgrasp.plan(img, c, random_seed=1)
        vgrasp.plan(scenes[1][0], scenes[1][1], off, random_seed=1)
        tv, tp = [[], [], []], [[], [], []]
        for _ in range(runs):
            for i, (img, c) in enumerate(scenes):
                tv[i].append(timed(lambda img=img, c=c, p=p: p.analyse(img, c), 1))
                tp[i].append(timed(lambda img=img, c=c: vgrasp.plan(img, c, random_seed=1), 1))
            img, c = scenes[1]
            tv[2].append(timed(lambda img=img, c=c, p_off=p_off: p_off.analyse(img, c), 1))
            tp[2].append(timed(lambda img=img, c=c, off=off: vgrasp.plan(img, c, off, random_seed=1), 1))
        tv, tp = np.array(tv), np.array(tp)
        print(f"  {name}: vision (Planner.analyse) 640x480 {np.median(tv[0]):6.3f} ms, 3840x2880 "
              f"{np.median(tv[1]):6.3f} ms, ratio {np.median(tv[1] / tv[0]):4.2f} (working_size_px = 0: "
              f"{np.median(tv[2]):6.3f} ms, ratio {np.median(tv[2] / tv[0]):4.2f})")
        print(f"  {name}: vgrasp.plan(array) 640x480 {np.median(tp[0]):6.3f} ms, 3840x2880 {np.median(tp[1]):6.3f} ms, "
              f"ratio {np.median(tp[1] / tp[0]):4.2f}, target <= 2 (working_size_px = 0: {np.median(tp[2]):6.3f} ms, "
              f"ratio {np.median(tp[2] / tp[0]):4.2f}); contour samples {n[1]} vs {n[0]} ({n_off} unreduced)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=30)
    ap.add_argument("--large-only", action="store_true", help="only the 640x480 / 3840x2880 comparison")
    args = ap.parse_args()
    if args.large_only:
        large_image(max(20, args.runs))
        return
    cfgs = configs()
    nine_objects(cfgs)
    corpus(cfgs)
    photos(cfgs)
    speed(cfgs, max(20, args.runs))


if __name__ == "__main__":
    main()
