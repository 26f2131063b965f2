"""The paper's nine objects (figures 4-12) as camera-like images, for the demo and tests."""

from __future__ import annotations

import os

import numpy as np

from ._atomic import write_json_atomic
from ._core import RenderParams, object_names, object_spec, render_object, write_image

# Poses used for the built-in images: each object a little rotated, as it would lie.
DEFAULT_ANGLES_DEG = {
    "cross": 10.0,
    "circle": 0.0,
    "hexagon": 8.0,
    "pentagon": -6.0,
    "pie_slice": 5.0,
    "square": 12.0,
    "star": -4.0,
    "trapezoid": 3.0,
    "triangle": -7.0,
}


def render_paper_object(name: str, width: int = 640, height: int = 480, px_per_mm: float = 4.0,
                        angle_deg: float | None = None, noise_sigma: float = 3.0, seed: int = 1,
                        colour: bool = True, dark_object: bool = True) -> tuple[np.ndarray, np.ndarray, tuple]:
    """Renders one of the nine objects; returns (image, true outline px, true centroid px)."""
    spec = object_spec(name)
    p = RenderParams()
    p.width, p.height, p.px_per_mm = int(width), int(height), float(px_per_mm)
    p.angle_rad = np.deg2rad(DEFAULT_ANGLES_DEG.get(name, 0.0) if angle_deg is None else angle_deg)
    p.noise_sigma = float(noise_sigma)
    p.seed = int(seed)
    p.colour = bool(colour)
    p.dark_object = bool(dark_object)
    return render_object(spec.outline_mm, p)


def write_paper_objects(outdir: str, **render_kwargs) -> dict:
    """Writes the nine images as PNG plus objects.json (seed point and true outline of each)."""
    os.makedirs(outdir, exist_ok=True)
    manifest = {}
    for name in object_names():
        image, outline, centroid = render_paper_object(name, **render_kwargs)
        path = os.path.join(outdir, f"{name}.png")
        write_image(path, image)
        spec = object_spec(name)
        manifest[name] = {
            "image": f"{name}.png",
            "seed": [round(float(centroid[0])), round(float(centroid[1]))],
            "true_centroid": [float(centroid[0]), float(centroid[1])],
            "true_outline": outline.tolist(),
            "size_mm": {"height": spec.height_mm},
            "mass_g": spec.mass_g,
            "friction": spec.friction,
        }
    write_json_atomic(os.path.join(outdir, "objects.json"), manifest)
    return manifest
