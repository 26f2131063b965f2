#!/usr/bin/env python3
"""Camera benchmark: vision-strategy success over a sweep of camera seeds, per camera
setting, with everything but the camera as configured by default.

    python3 bench/bench_camera.py [--trials 10] [--objects hexagon,triangle] [--cameras ...]
                                  [--random-seed 1] [--jobs 1]

Camera settings (--cameras, comma separated):
  today-yaw180  CameraConfig's defaults (the ideal profile's camera) with yaw_max_deg = 180
  ideal         the ideal profile's camera (CameraConfig's defaults)
  realistic     the realistic profile's camera (docs/camera.md, "Realism profiles")
  harsh         the harsh profile's camera
Per setting and object, over N trials (vgrasp.simulate; trial i draws its own camera,
placement and noise from the seed): picked up and held (judged from the simulation's
truth), the trials that had to bring a fingertip LED into view at the start, the trials
whose failure names the LEDs, and every failure with its phase and reason. Figures are
printed, never asserted.
"""

from __future__ import annotations

import argparse
import collections
import os
import statistics
import sys
import time

import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_plan import load_average  # noqa: E402  (shared benchmark helpers)
from numpy_ga import import_vgrasp  # noqa: E402


def camera_section(vg, name: str) -> dict:
    if name == "today-yaw180":
        cam = tomllib.loads(vg._core.camera_profile_toml("ideal"))["camera"]
        cam["yaw_max_deg"] = 180.0
        return cam
    return tomllib.loads(vg._core.camera_profile_toml(name))["camera"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--objects", default="hexagon,triangle")
    ap.add_argument("--cameras", default="today-yaw180,realistic,harsh")
    ap.add_argument("--random-seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=1)
    a = ap.parse_args()
    vg = import_vgrasp()
    print(f"bench_camera: vgrasp {vg.__version__}, {a.trials} trials per object and camera, "
          f"load average {load_average()}")
    for cam_name in a.cameras.split(","):
        cfg = {"camera": camera_section(vg, cam_name)}
        print(f"\n== camera: {cam_name}")
        total = collections.Counter()
        failures = []
        rtf = []
        for obj in a.objects.split(","):
            t0 = time.perf_counter()
            trials = vg.simulate(obj, "vision", trials=a.trials, random_seed=a.random_seed, config=cfg, jobs=a.jobs)
            wall = time.perf_counter() - t0
            c = collections.Counter()
            for t in trials:
                r = t.report
                c["trials"] += 1
                c["picked"] += bool(t.outcome.picked_up)
                c["held"] += bool(t.outcome.held)
                c["brought_into_view"] += r.led_search_steps > 0
                c["led_failures"] += "LED" in (r.failure or "")
                if r.failure:
                    failures.append(f"  {obj} trial {t.index}: [{r.failed_phase}] {r.failure}")
                if t.outcome.wall_time_s > 0:
                    rtf.append(t.outcome.sim_time_s / t.outcome.wall_time_s)
            total.update(c)
            print(f"  {obj:10s} picked {c['picked']:3d}/{c['trials']}  held {c['held']:3d}/{c['trials']}  "
                  f"LEDs brought into view {c['brought_into_view']}  LED failures {c['led_failures']}  "
                  f"({wall:.1f} s wall)")
        print(f"  {'all':10s} picked {total['picked']:3d}/{total['trials']}  "
              f"held {total['held']:3d}/{total['trials']}  "
              f"LEDs brought into view {total['brought_into_view']}  LED failures {total['led_failures']}")
        if rtf:
            print(f"  real-time factor per trial: median {statistics.median(rtf):.1f}, smallest {min(rtf):.1f}")
        if failures:
            print("  failures:")
            print("\n".join(failures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
