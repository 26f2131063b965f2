#!/usr/bin/env python3
"""Realism benchmark: how often the vision strategy picks up and holds an object in a
realism profile's world, judged by the truth judge (docs/simulation.md).

    python3 bench/bench_realism.py [--profile realistic] [--trials 30] [--objects a,b] [--jobs 2]
                                   [--corpus] [--random-seed 1] [--json OUT]

Per object: trials picked up, held through the manipulation protocol (and 0.5 s after),
the trials in which the controller's belief disagreed with the truth, and the truth's
reasons for the failures. Then the totals, the acceptance figures of issue 9 (realistic:
picked up >= 93 %, held >= 88 %, no object below 80 % held; on the corpus >= 90 % / 85 %),
and the truth oracles' medians (LED to planned image goal at the end of the preshape, px;
true to planned contact point, mm).

--corpus runs the shared shape corpus (tests/shape_corpus.py: corpus(), Shape.outline_mm)
instead of the nine objects, each outline given in millimetres as a new user would.
Trials run in `--jobs` threads; the machine is shared, so run it in the background.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from numpy_ga import import_vgrasp  # noqa: E402


def finite(xs):
    return [x for x in xs if x is not None and x == x]


def corpus_shapes():
    sys.path.insert(0, os.path.join(HERE, "..", "tests"))
    try:
        import shape_corpus  # type: ignore[import-not-found]
    except ImportError:
        return None
    return [(getattr(s, "name", f"shape{i}"), s.outline_mm) for i, s in enumerate(shape_corpus.corpus())]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--profile", default="realistic", choices=["ideal", "realistic", "harsh"])
    ap.add_argument("--trials", type=int, default=30)
    ap.add_argument("--objects", default=None, help="comma-separated paper objects (default all nine)")
    ap.add_argument("--corpus", action="store_true", help="the shared shape corpus instead of the paper's objects")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--random-seed", type=int, default=1)
    ap.add_argument("--json", default=None)
    args = ap.parse_args(argv)
    vgrasp = import_vgrasp()
    if args.corpus:
        shapes = corpus_shapes()
        if shapes is None:
            print("the shape corpus (tests/shape_corpus.py) is not in this checkout")
            return 2
    else:
        names = list(vgrasp.object_names())
        if args.objects:
            names = [s.strip() for s in args.objects.split(",") if s.strip()]
        shapes = [(n, n) for n in names]
    print(f"profile {args.profile}, {args.trials} vision trials per object, random seed {args.random_seed}, "
          f"jobs {args.jobs}, load average {os.getloadavg()[0]:.1f}")
    print(f"{'object':14s} {'picked':>7s} {'held':>7s} {'disagree':>8s}  reasons (truth)")
    rows, led, contact = [], [], []
    t0 = time.perf_counter()
    for name, obj in shapes:
        ts = vgrasp.simulate(obj, strategy="vision", trials=args.trials, random_seed=args.random_seed,
                             jobs=args.jobs, profile=args.profile)
        picked = sum(bool(t.outcome.picked_up) for t in ts)
        held = sum(t.result == "success" for t in ts)
        disagree = sum(t.controller_result != t.result for t in ts)
        reasons = {}
        for t in ts:
            if t.result != "success":
                reasons[t.outcome.reason] = reasons.get(t.outcome.reason, 0) + 1
            led += finite(t.outcome.preshape_led_error_px)
            contact += finite(t.outcome.contact_error_mm)
        rows.append({"object": name, "trials": len(ts), "picked_up": picked, "held": held, "disagree": disagree,
                     "reasons": reasons})
        why = "; ".join(f"{k} x{v}" for k, v in sorted(reasons.items(), key=lambda kv: -kv[1]))
        print(f"{name:14s} {picked:>3d}/{len(ts):<3d} {held:>3d}/{len(ts):<3d} {disagree:>8d}  {why}", flush=True)
    n = sum(r["trials"] for r in rows)
    picked = sum(r["picked_up"] for r in rows)
    held = sum(r["held"] for r in rows)
    worst = min(rows, key=lambda r: r["held"] / r["trials"])
    print(f"{'total':14s} {picked:>3d}/{n:<3d} {held:>3d}/{n:<3d} {sum(r['disagree'] for r in rows):>8d}")
    print(f"picked up {100 * picked / n:.1f} %, held {100 * held / n:.1f} %, lowest held: {worst['object']} "
          f"{100 * worst['held'] / worst['trials']:.0f} %  ({time.perf_counter() - t0:.0f} s)")
    if led:
        print(f"LED to planned goal at the end of the preshape: median {statistics.median(led):.2f} px, "
              f"max {max(led):.2f} px, {sum(x < 3 for x in led)}/{len(led)} within 3 px")
    if contact:
        print(f"true to planned contact point: median {statistics.median(contact):.2f} mm, max {max(contact):.2f} mm")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"profile": args.profile, "trials": args.trials, "rows": rows}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
