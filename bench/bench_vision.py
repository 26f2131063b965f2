#!/usr/bin/env python3
"""Vision accuracy on the rendered paper objects (figures printed, not asserted; the
tests assert the bounds): for each object, dark on light and light on dark,

  contour  mean and max distance of the contour samples from the true outline (px)
  normals  median and 95th percentile angle to the true outward normal (degrees),
           over samples more than 5 px from a corner of the true outline
  centroid distance of the centre of mass from the true area centroid (px)

    .venv/bin/python bench/bench_vision.py
"""

import numpy as np

import vgrasp


def nearest_edge(points, poly):
    """Distance of each point to the closed polyline, and the index of the nearest edge."""
    a = poly
    ab = np.roll(poly, -1, axis=0) - a
    ap = points[:, None, :] - a[None]
    t = np.clip(np.einsum("nij,ij->ni", ap, ab) / np.einsum("ij,ij->i", ab, ab), 0.0, 1.0)
    d = np.linalg.norm(ap - t[..., None] * ab[None], axis=2)
    return d.min(axis=1), d.argmin(axis=1), ab


def main():
    print(f"{'object':10s} {'object':6s} {'contour mean':>12s} {'max':>6s} {'normals med':>11s} {'p95':>6s} "
          f"{'centroid':>8s}")
    print(f"{'':10s} {'':6s} {'px':>12s} {'px':>6s} {'deg':>11s} {'deg':>6s} {'px':>8s}")
    worst = [0.0, 0.0, 0.0]
    for name in vgrasp.object_names():
        for dark in (True, False):
            image, poly, c = vgrasp.render_paper_object(name, dark_object=dark)
            contour = vgrasp.Planner().analyse(image, c)
            pts, nrm = contour.points, contour.normals
            d, edge, ab = nearest_edge(pts, poly)
            t = ab[edge] / np.linalg.norm(ab[edge], axis=1)[:, None]
            true_n = np.stack([-t[:, 1], t[:, 0]], axis=1)  # outward, counter-clockwise as displayed (y down)
            if name == "circle":
                true_n = pts - np.asarray(c)
                true_n /= np.linalg.norm(true_n, axis=1)[:, None]
                far = np.ones(len(pts), bool)
            else:
                e = ab / np.linalg.norm(ab, axis=1)[:, None]
                turn = np.abs(np.cross(np.roll(e, 1, axis=0), e))
                corners = poly[turn > np.sin(np.deg2rad(10))]
                far = np.linalg.norm(pts[:, None] - corners[None], axis=2).min(axis=1) > 5
            ang = np.degrees(np.arccos(np.clip(np.einsum("ij,ij->i", nrm, true_n), -1, 1)))[far]
            cerr = float(np.hypot(contour.centroid[0] - c[0], contour.centroid[1] - c[1]))
            worst = [max(worst[0], d.mean()), max(worst[1], np.median(ang)), max(worst[2], cerr)]
            print(f"{name:10s} {'dark' if dark else 'light':6s} {d.mean():12.3f} {d.max():6.3f} {np.median(ang):11.2f} "
                  f"{np.percentile(ang, 95):6.2f} {cerr:8.3f}")
    print(f"\nworst over the objects: contour mean {worst[0]:.3f} px (target <= 0.5), normals median "
          f"{worst[1]:.2f} deg (target <= 3), centroid {worst[2]:.3f} px (target <= 0.5)")


if __name__ == "__main__":
    main()
