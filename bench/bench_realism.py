#!/usr/bin/env python3
"""Realism benchmark: how often the vision strategy picks up and holds an object in a
realism profile's world, judged by the truth judge (docs/simulation.md).

    python3 bench/bench_realism.py [--profile realistic] [--trials 30] [--objects a,b] [--jobs 1]
                                   [--corpus] [--random-seed 1] [--out TRIALS.jsonl] [--resume]
                                   [--config FILE] [--json OUT]

Per object: trials picked up, held through the manipulation protocol (and 0.5 s after),
the trials in which the controller's belief disagreed with the truth, and the truth's
reasons for the failures. Then the totals, the acceptance figures of issue 9 (realistic:
picked up >= 93 %, held >= 88 %, no object below 80 % held; on the corpus >= 90 % / 85 %),
the truth oracles' medians (LED to planned image goal at the end of the preshape, px;
true to planned contact point, mm) and the real-time factors of the trials.

--corpus runs the shared shape corpus (tests/shape_corpus.py: corpus(), Shape.outline_mm)
instead of the nine objects, each outline given in millimetres as a new user would.
Trials run on the sweep engine (vgrasp.sweep, a pool of --jobs processes); each record
streams to --out as it finishes, and --resume skips the trials already there, so a long
run can be stopped and picked up again. The machine is shared: run it in the background.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from numpy_ga import import_vgrasp  # noqa: E402

TARGETS = {False: (0.93, 0.88, 0.80), True: (0.90, 0.85, None)}  # picked, held, lowest object held


def finite(xs):
    return [x for x in xs if x is not None and x == x]


def corpus_shapes():
    sys.path.insert(0, os.path.join(HERE, "..", "tests"))
    try:
        import shape_corpus  # type: ignore[import-not-found]
    except ImportError:
        return None
    return [(s.name, [[float(x), float(y)] for x, y in s.outline_mm]) for s in shape_corpus.corpus()]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--profile", default="realistic", choices=["ideal", "realistic", "harsh"])
    ap.add_argument("--trials", type=int, default=30)
    ap.add_argument("--objects", default=None, help="comma-separated object names (default all nine, or the corpus)")
    ap.add_argument("--corpus", action="store_true", help="the shared shape corpus instead of the paper's objects")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--random-seed", type=int, default=1)
    ap.add_argument("--config", default=None, help="TOML file whose keys override the profile's")
    ap.add_argument("--out", default=None, help="JSON-lines file of the trials (default: a temporary one)")
    ap.add_argument("--resume", action="store_true", help="skip the trials already in --out")
    ap.add_argument("--json", default=None, help="write the per-object summary here")
    args = ap.parse_args(argv)
    vgrasp = import_vgrasp()
    from vgrasp import sweep
    from vgrasp.simulate import trial_seed

    if args.corpus:
        shapes = corpus_shapes()
        if shapes is None:
            print("the shape corpus (tests/shape_corpus.py) is not in this checkout")
            return 2
    else:
        shapes = [(n, n) for n in vgrasp.object_names()]
    if args.objects:
        want = [s.strip() for s in args.objects.split(",") if s.strip()]
        known = dict(shapes)
        missing = [w for w in want if w not in known]
        if missing:
            print(f"unknown object(s): {', '.join(missing)}", file=sys.stderr)
            return 2
        shapes = [(w, known[w]) for w in want]
    config = sweep.read_config_file(args.config)
    tasks = {name: [sweep.make_task(obj, "vision", trial_seed(args.random_seed, i), profile=args.profile,
                                    config=config, index=i, random_seed=args.random_seed)
                    for i in range(args.trials)] for name, obj in shapes}
    out = args.out or os.path.join(tempfile.mkdtemp(prefix="bench_realism_"), "trials.jsonl")
    print(f"profile {args.profile}, {args.trials} vision trials per object, random seed {args.random_seed}, "
          f"jobs {args.jobs}, load average {os.getloadavg()[0]:.1f}, trials -> {out}", flush=True)
    t0 = time.perf_counter()
    res = sweep.run_sweep([t for ts in tasks.values() for t in ts], out=out, engine=sweep.LocalEngine(args.jobs),
                          resume=args.resume, progress=True, label="realism", keep_errors=True)
    print(f"{'object':20s} {'picked':>7s} {'held':>7s} {'disagree':>8s}  reasons (truth)")
    rows, led, contact, rtf = [], [], [], []
    for name, _ in shapes:
        ts = res.trials(tasks[name])
        picked = sum(bool(t["outcome"]["picked_up"]) for t in ts)
        held = sum(sweep.is_success(t) for t in ts)
        disagree = sum(not t["outcome"].get("controller_agrees", True) for t in ts)
        reasons = {}
        for t in ts:
            if not sweep.is_success(t):
                r = t["outcome"].get("reason") or t["outcome"].get("failure") or "?"
                reasons[r] = reasons.get(r, 0) + 1
            truth = t.get("truth") or {}
            led += finite(truth.get("preshape_led_error_px") or [])
            contact += finite(truth.get("contact_error_mm") or [])
            f = (t.get("timing") or {}).get("real_time_factor")
            if f:
                rtf.append(f)
        rows.append({"object": name, "trials": len(ts), "picked_up": picked, "held": held, "disagree": disagree,
                     "reasons": reasons})
        why = "; ".join(f"{k} x{v}" for k, v in sorted(reasons.items(), key=lambda kv: -kv[1]))
        print(f"{name:20s} {picked:>3d}/{len(ts):<3d} {held:>3d}/{len(ts):<3d} {disagree:>8d}  {why}", flush=True)
    n = sum(r["trials"] for r in rows)
    picked = sum(r["picked_up"] for r in rows)
    held = sum(r["held"] for r in rows)
    worst = min(rows, key=lambda r: r["held"] / r["trials"])
    print(f"{'total':20s} {picked:>3d}/{n:<3d} {held:>3d}/{n:<3d} {sum(r['disagree'] for r in rows):>8d}")
    lo_p, hi_p = sweep.wilson(picked, n)
    lo_h, hi_h = sweep.wilson(held, n)
    print(f"picked up {100 * picked / n:.1f} % [{100 * lo_p:.0f}-{100 * hi_p:.0f} %], held {100 * held / n:.1f} % "
          f"[{100 * lo_h:.0f}-{100 * hi_h:.0f} %], lowest held: {worst['object']} "
          f"{100 * worst['held'] / worst['trials']:.0f} %  ({time.perf_counter() - t0:.0f} s, {res.ran} run, "
          f"{res.resumed} resumed)")
    t_pick, t_held, t_worst = TARGETS[args.corpus]
    if args.profile == "realistic" and not args.objects:
        met = picked / n >= t_pick and held / n >= t_held
        if t_worst is not None:
            met = met and worst["held"] / worst["trials"] >= t_worst
        floor = "" if t_worst is None else f", every object >= {100 * t_worst:.0f} % held"
        print(f"targets: picked >= {100 * t_pick:.0f} %, held >= {100 * t_held:.0f} %{floor}: "
              f"{'met' if met else 'NOT met'}")
    if led:
        print(f"LED to planned goal at the end of the preshape: median {statistics.median(led):.2f} px, "
              f"max {max(led):.2f} px, {sum(x < 3 for x in led)}/{len(led)} within 3 px")
    if contact:
        print(f"true to planned contact point: median {statistics.median(contact):.2f} mm, max {max(contact):.2f} mm")
    if rtf:
        print(f"real-time factor: median {statistics.median(rtf):.1f}x, slowest {min(rtf):.1f}x over {len(rtf)} "
              f"trials (load average now {os.getloadavg()[0]:.1f}; on a loaded machine it says little about speed)")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"profile": args.profile, "trials": args.trials, "rows": rows}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
