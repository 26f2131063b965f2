#!/usr/bin/env python3
"""Execution benchmark: simulated grasps of the paper's nine objects with the vision
strategy, and of the Table 1 objects (hexagon, triangle) with the tactile baseline.

    python3 bench/bench_execution.py [--trials 10] [--objects hexagon,star] [--random-seed 1] [--json OUT]
                                     [--profile ideal|realistic|harsh]

Per object, over N randomised trials (vgrasp.simulate: placement within +-8 mm at any
yaw, camera pose and intrinsics drawn within the [camera] bounds):
  picked     trials in which the object was picked up (judged from the simulation's truth)
  held       ... and still held at the end of the manipulation protocol (a success)
  servo      visual-servo frames to reach the pre-contact point, per finger (thumb/index/
             middle/ring): median over the trials, then the largest; from the trials whose
             preshape phase finished
  err px     final image error of the preshape (LED to pre-contact point), median over all
             fingers of those trials, largest in brackets
  replan     trials that needed more than one planning attempt (execution.plan_attempts)
  sim s      simulated time of a trial (median); wall s: its wall-clock time (median)
  RTF        real-time factor sim_s / wall_s per trial: median and smallest
Then every failure with its phase and reason, and the tactile baseline's rates on the
Table 1 objects (the same placements and cameras as the vision trials: trial i of an
object uses the same seed for both strategies).

The world is the realism profile's (default "realistic", docs/configuration.md [realism]);
the RTF column is the real-time factor per trial under it.

Trials run one at a time (jobs=1) so that the wall times are not distorted by threads
sharing the cores. Figures are printed, never asserted; timings depend on the machine
and on what else runs on it (the header gives the load average).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_plan import build_info, cpu_name, load_average  # noqa: E402  (shared benchmark helpers)
from numpy_ga import import_vgrasp  # noqa: E402

TABLE1_OBJECTS = ("hexagon", "triangle")


def median(xs):
    xs = list(xs)
    return statistics.median(xs) if xs else float("nan")


def failure_key(t) -> str:
    r = t.report
    truth = f" (truth: {t.outcome.reason})" if t.outcome.reason else ""
    return f"{t.result}: {r.failed_phase or 'judged from the truth'}: {r.failure or 'no controller error'}{truth}"


def summarise(name, strategy, trials) -> dict:
    """The figures of one object and strategy."""
    n = len(trials)
    picked = sum(bool(t.outcome.picked_up) for t in trials)
    held = sum(t.result == "success" for t in trials)
    servoed = [t for t in trials if any(p.name == "preshape" and p.ok for p in t.report.phases)]
    iters = [[int(t.report.fingers[i].servo_iterations) for t in servoed] for i in range(4)]
    errors = [float(f.final_image_error_px) for t in servoed for f in t.report.fingers]
    rtf = [t.outcome.sim_time_s / t.outcome.wall_time_s for t in trials if t.outcome.wall_time_s > 0]
    reasons = {}
    for t in trials:
        if t.result != "success":
            k = failure_key(t)
            reasons[k] = reasons.get(k, 0) + 1
    return {
        "object": name, "strategy": strategy, "trials": n, "picked_up": picked, "held": held,
        "servoed_trials": len(servoed),
        "servo_iterations_median": [median(x) if x else None for x in iters],
        "servo_iterations_max": [max(x) if x else None for x in iters],
        "final_image_error_px_median": median(errors) if errors else None,
        "final_image_error_px_max": max(errors) if errors else None,
        "replanned_trials": sum(int(getattr(t.report, "plan_attempts", 1)) > 1 for t in trials),
        "sim_s_median": median(t.outcome.sim_time_s for t in trials),
        "wall_s_median": median(t.outcome.wall_time_s for t in trials),
        "real_time_factor_median": median(rtf) if rtf else None,
        "real_time_factor_min": min(rtf) if rtf else None,
        "failure_reasons": reasons,
    }


def fmt_fingers(xs) -> str:
    return "/".join("-" if x is None else f"{x:g}" for x in xs)


def fmt(x, spec) -> str:
    return "-" if x is None else format(x, spec)


def print_table(rows, with_servo: bool) -> None:
    if with_servo:
        hdr = (f"{'object':10s} {'picked':>7s} {'held':>7s}  {'servo med T/I/M/R':>17s} {'servo max':>15s} "
               f"{'err px med (max)':>16s} {'replan':>6s} {'sim s':>6s} {'wall s':>6s} {'RTF med':>7s} {'min':>5s}")
    else:
        hdr = (f"{'object':10s} {'picked':>7s} {'held':>7s}  {'sim s':>6s} {'wall s':>6s} {'RTF med':>7s} "
               f"{'min':>5s}")
    print(hdr)
    for r in rows:
        n = r["trials"]
        line = f"{r['object']:10s} {r['picked_up']:>3d}/{n:<3d} {r['held']:>3d}/{n:<3d}  "
        if with_servo:
            err = (f"{fmt(r['final_image_error_px_median'], '.2f')} "
                   f"({fmt(r['final_image_error_px_max'], '.2f')})")
            line += (f"{fmt_fingers(r['servo_iterations_median']):>17s} {fmt_fingers(r['servo_iterations_max']):>15s} "
                     f"{err:>16s} {r['replanned_trials']:>6d} ")
        line += (f"{r['sim_s_median']:6.1f} {r['wall_s_median']:6.2f} {fmt(r['real_time_factor_median'], '7.1f')} "
                 f"{fmt(r['real_time_factor_min'], '5.1f')}")
        print(line)


def print_reasons(rows) -> None:
    any_failure = False
    for r in rows:
        for why, cnt in sorted(r["failure_reasons"].items()):
            print(f"  {r['object']:10s} {r['strategy']:8s} x{cnt}  {why}")
            any_failure = True
    if not any_failure:
        print("  none")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--trials", type=int, default=10, help="randomised trials per object and strategy (default 10)")
    ap.add_argument("--objects", default=None, help="comma-separated subset of vgrasp.object_names() (default all)")
    ap.add_argument("--random-seed", type=int, default=1, help="seed of the placements, cameras and noise")
    ap.add_argument("--json", default=None, help="write the figures and every trial's report (without its plan) here")
    ap.add_argument("--profile", default="realistic", choices=["ideal", "realistic", "harsh"],
                    help="realism profile of the simulated world (default realistic)")
    args = ap.parse_args(argv)
    if args.trials < 1:
        ap.error(f"--trials: expected at least 1, got {args.trials}")
    if args.random_seed < 0:
        ap.error(f"--random-seed: expected a non-negative integer, got {args.random_seed}")

    vgrasp = import_vgrasp()
    names = list(vgrasp.object_names())
    if args.objects is not None:
        wanted = [s.strip() for s in args.objects.split(",") if s.strip()]
        unknown = [s for s in wanted if s not in names]
        if unknown or not wanted:
            ap.error(f"--objects: unknown object(s) {', '.join(unknown) or '(none given)'}; "
                     f"expected some of {', '.join(names)}")
        names = wanted
    if args.json:
        d = os.path.dirname(os.path.abspath(args.json))
        if not os.path.isdir(d):
            ap.error(f"--json: the folder '{d}' does not exist")
    print(f"vgrasp {vgrasp.__version__} | Python {platform.python_version()} | {cpu_name()} | "
          f"{os.cpu_count()} CPUs | load average {load_average()}")
    print(f"source: {build_info(vgrasp)}")
    print(f"{args.trials} randomised trials per object and strategy, random seed {args.random_seed}, "
          f"one trial at a time (jobs=1), realism profile {args.profile}")

    t0 = time.perf_counter()
    vision_rows, tactile_rows, per_trial = [], [], []

    def run(name, strategy):
        trials = vgrasp.simulate(name, strategy=strategy, trials=args.trials, random_seed=args.random_seed, jobs=1,
                                 profile=args.profile)
        for t in trials:
            per_trial.append(t.to_dict() | {"plan": None})
        return summarise(name, strategy, trials)

    print(f"\nVision strategy (calibrate, plan, visual servo, approach, force, lift, manipulate), "
          f"{args.trials} trials per object:")
    try:
        for name in names:
            vision_rows.append(run(name, "vision"))
    except vgrasp.InputError as e:  # e.g. a random seed out of range
        ap.error(str(e))
    print_table(vision_rows, with_servo=True)

    tactile_names = [n for n in TABLE1_OBJECTS if n in names]
    if tactile_names:
        for name in tactile_names:
            tactile_rows.append(run(name, "tactile"))
        print(f"\nTactile baseline (fixed preshape, close to contact, squeeze), Table 1 objects, "
              f"{args.trials} trials, the same placements:")
        print_table(tactile_rows, with_servo=False)

    rows = vision_rows + tactile_rows
    print("\nFailures (result: phase: reason):")
    print_reasons(rows)

    all_rtf = [d["timing"]["real_time_factor"] for d in per_trial if d["timing"]["real_time_factor"]]
    wall = time.perf_counter() - t0
    n_vision = sum(r["trials"] for r in vision_rows)
    print(f"\nVision overall: picked up {sum(r['picked_up'] for r in vision_rows)}/{n_vision}, "
          f"held {sum(r['held'] for r in vision_rows)}/{n_vision}")
    if tactile_rows:
        n_tactile = sum(r["trials"] for r in tactile_rows)
        print(f"Tactile overall: picked up {sum(r['picked_up'] for r in tactile_rows)}/{n_tactile}, "
              f"held {sum(r['held'] for r in tactile_rows)}/{n_tactile}")
    print(f"Real-time factor over all {len(per_trial)} trials: median {median(all_rtf):.1f}, "
          f"min {min(all_rtf, default=float('nan')):.1f}; {wall:.0f} s wall in all; "
          f"load average now {load_average()}")

    if args.json:
        data = {"version": vgrasp.__version__, "source": build_info(vgrasp), "trials": args.trials,
                "random_seed": args.random_seed, "wall_s": round(wall, 2), "vision": vision_rows,
                "tactile": tactile_rows, "per_trial": per_trial}
        tmp = args.json + ".part"
        with open(tmp, "w", encoding="utf-8") as f:
            json.dump(data, f, indent=1, allow_nan=False)
            f.write("\n")
        os.replace(tmp, args.json)
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
