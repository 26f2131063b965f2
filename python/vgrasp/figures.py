"""Figures in the manner of the paper's figures 4-12: the image, the contour, each
finger's range, the planned contacts with inward normals and force arrows (length
proportional to the force), the fingertips at contact and the approach trajectories."""

from __future__ import annotations

import os

import numpy as np

from ._atomic import write_atomic

FINGER_COLOURS = ("#d62728", "#1f77b4", "#2ca02c", "#9467bd")  # thumb, index, middle, ring


def _pyplot():
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def draw_plan(ax, plan, title: str | None = None, show_ranges: bool = True) -> None:
    """Draws a :class:`vgrasp.Plan` on a matplotlib axis (image frame: y down)."""
    from matplotlib import patheffects
    from matplotlib.patches import Circle
    from matplotlib.patches import Polygon as MplPolygon

    r = plan.result
    if plan.image is not None:
        img = plan.image
        ax.imshow(img, cmap="gray" if img.ndim == 2 else None, vmin=0, vmax=255, interpolation="nearest")
        ax.set_xlim(-0.5, img.shape[1] - 0.5)
        ax.set_ylim(img.shape[0] - 0.5, -0.5)
    else:
        x0, y0, w, h = r.frame
        ax.set_facecolor("#f4f4f4")
        ax.set_xlim(x0, x0 + w)
        ax.set_ylim(y0 + h, y0)
    ax.set_aspect("equal")
    pts = r.contour.points
    closed = np.vstack([pts, pts[:1]])
    ax.plot(closed[:, 0], closed[:, 1], "-", color="#ffbf00", lw=1.4, label="contour")
    c = r.contour.centroid
    ax.plot([c[0]], [c[1]], "+", color="#ffbf00", ms=10, mew=1.5)
    g = r.grasp
    scale = 0.18 * max(r.contour.max_radius, 1.0)
    for i, f in enumerate(r.hand.fingers):
        col = FINGER_COLOURS[i]
        if show_ranges:
            ax.add_patch(MplPolygon(f.range_polygon, closed=True, fill=False, ls="--", lw=0.8, ec=col, alpha=0.7))
            d = f.range_centre
            ax.plot([d[0]], [d[1]], "x", color=col, ms=5, alpha=0.8)
        s = f.start
        ax.plot([s[0]], [s[1]], "o", color=col, ms=6, mec="white", mew=0.8)
        if r.feasible:
            tr = r.trajectories[i]
            p = tr.points
            k = tr.precontact_index
            ax.plot(p[: k + 1, 0], p[: k + 1, 1], "-", color=col, lw=1.3)
            ax.plot(p[k:, 0], p[k:, 1], "-", color=col, lw=2.2)
            ax.plot([p[k, 0]], [p[k, 1]], "s", color=col, ms=3.5)
            tip = p[-1]
            ax.add_patch(Circle(tip, f.tip_radius, fill=False, ec=col, lw=1.2))
        cp = g.contacts[i]
        n = g.inward_normals[i]
        ax.plot([cp[0]], [cp[1]], "o", color=col, ms=4)
        if r.feasible:
            u = np.asarray(c) - cp
            u = u / (np.linalg.norm(u) or 1.0)
            m = g.forces[i]
            arrow = ax.annotate("", xy=cp + u * scale * m * 1.6, xytext=cp,
                                arrowprops=dict(arrowstyle="-|>", color=col, lw=2.0, shrinkA=0, shrinkB=0))
            arrow.arrow_patch.set_path_effects([patheffects.withStroke(linewidth=3.6, foreground="white")])
            ax.annotate("", xy=cp + n * scale * 0.8, xytext=cp,
                        arrowprops=dict(arrowstyle="-", color="white", lw=1.0, ls=":", shrinkA=0, shrinkB=0))
    gs = " ".join(f"{x:.2f}" for x in g.g)
    head = title + "  " if title else ""
    title = f"{head}Q={g.Q:.3f}  eps={g.epsilon:.3f}  g=[{gs}]" if r.feasible else f"{head}no feasible grasp"
    ax.set_title(title, fontsize=8)
    ax.set_xticks([])
    ax.set_yticks([])


def save_plan_figure(plan, path: str, title: str | None = None, dpi: int = 110) -> None:
    """Writes one plan's figure to a PNG (written beside, then moved into place)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    draw_plan(ax, plan, title)
    fig.tight_layout()
    _save(fig, path, dpi)


def save_mosaic(plans: dict, path: str, dpi: int = 90) -> None:
    """The nine objects side by side (the paper's figures 4-12 on one page)."""
    plt = _pyplot()
    n = len(plans)
    cols = 3
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.3 * rows))
    axes = np.atleast_1d(axes).ravel()
    for ax, (name, plan) in zip(axes, plans.items()):
        draw_plan(ax, plan, name)
    for ax in axes[n:]:
        ax.axis("off")
    fig.tight_layout()
    _save(fig, path, dpi)


def _save(fig, path: str, dpi: int) -> None:
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    root, ext = os.path.splitext(path)
    try:
        write_atomic(path, lambda tmp: fig.savefig(tmp, dpi=dpi), tmp=f"{root}.part{ext or '.png'}")
    finally:
        _pyplot().close(fig)
