#!/usr/bin/env python3
"""Planner benchmark on the paper's nine objects: vision, GA, whole plan, GA quality
against the exhaustive reference, and the C++ GA against a vectorised NumPy GA (and,
on one object, a per-individual pure-Python GA).

    python3 bench/bench_plan.py [--quick] [--objects cross,star] [--no-python-ga]

Per object (rendered by vgrasp.render_paper_object, 640 x 480, seed = true centroid):
  vision ms   median of planner.analyse(image, seed)           (segmentation + contour)
  Qset ms     median of building q = GraspQuality(contour, Hand.for_image(640, 480))
              (rho and fingertip-fit tables); not part of "GA ms", part of "plan ms"
  GA ms       median of GeneticAlgorithm().run(q, seed=k), k = 1..runs (default settings,
              with the final polish); GA-only: the algorithm the NumPy GA runs (the paper
              preset: one population, Q alone without the force-closure test, no polish),
              the like-for-like time of the NumPy/C++ ratio
  evals/s     GA evaluations of Q / GA time (medians)
  plan ms     median of plan_image(image, seed).timing: vision_ms + plan_ms, the
              "image to grasp" figure; total ms adds the trajectories; wall ms is
              the whole plan_image call timed from Python (colour to grey, binding)
  Q/Qex       GA best Q / exhaustive_search(q, N=128).best_q, median over the GA seeds
              (worst seed in brackets); > 1 is possible: the reference is a grid
  NumPy ms    median of the NumPy GA (bench/numpy_ga.py) on the same contour and hand,
              seeds 1..runs; NumPy/C++ the ratio of the two medians, same process, the
              GA-only runs and the NumPy runs interleaved (a few C++ runs before each
              NumPy one) so that the host's changes of speed hit both alike
Runs: 51 per C++ figure, 11 per NumPy GA (--quick: 7 and 3). Times: time.perf_counter,
garbage collector off while timing, one core when the OS lets us pin the process,
BLAS/OpenMP threads 1. The header names the source commit and the compiled module's
time, as the tree may hold uncommitted C++ changes.
"""

from __future__ import annotations

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ[_var] = "1"

import argparse  # noqa: E402
import gc  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy_ga  # noqa: E402
import python_ga  # noqa: E402
from machine import cpu_name  # noqa: E402

EXHAUSTIVE_N = 128
TARGET_PLAN_MS = 5.0
TARGET_SPEEDUP = 20.0
TARGET_Q_RATIO = 0.98


def timed(fn, runs):
    """Median and all times (ms) of fn(i) for i in range(runs); returns (median, times, last result)."""
    times, out = [], None
    gc_was = gc.isenabled()
    gc.disable()
    try:
        for i in range(runs):
            t = time.perf_counter()
            out = fn(i)
            times.append((time.perf_counter() - t) * 1e3)
    finally:
        if gc_was:
            gc.enable()
    return statistics.median(times), times, out


def timed_interleaved(fa, runs_a, fb, runs_b):
    """fa(i), i < runs_a, and fb(j), j < runs_b, in turn (runs_a // runs_b calls of fa before
    each call of fb, the rest after), so that a shared host's changes of speed hit both
    alike; returns timed()'s (median, times, last result) for each."""
    per = max(1, runs_a // max(1, runs_b))
    order = []  # (which, argument) in the order of the calls
    for j in range(runs_b):
        order += [("a", i) for i in range(j * per, min(runs_a, (j + 1) * per))] + [("b", j)]
    order += [("a", i) for i in range(min(runs_a, runs_b * per), runs_a)]
    times = {"a": [], "b": []}
    last = {"a": None, "b": None}

    def call(k):
        which, arg = order[k]
        t = time.perf_counter()
        last[which] = (fa if which == "a" else fb)(arg)
        times[which].append((time.perf_counter() - t) * 1e3)

    timed(call, len(order))
    return tuple((statistics.median(times[w]), times[w], last[w]) for w in ("a", "b"))



def build_info(vgrasp):
    import subprocess
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    try:
        head = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", root, "status", "--porcelain", "--", "cpp"], capture_output=True,
                               text=True, timeout=10).stdout.strip()
        src = f"commit {head}" + (" + uncommitted cpp/ changes" if dirty else "")
    except (OSError, subprocess.SubprocessError):
        src = "commit unknown"
    so = getattr(vgrasp._core, "__file__", None)
    built = time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(os.path.getmtime(so))) if so else "?"
    return f"{src}; module {os.path.realpath(so) if so else '?'} built {built}"


def load_average():
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "n/a"


def bench_object(vgrasp, name, args):
    image, _outline, centroid = vgrasp.render_paper_object(name)
    seed = (float(centroid[0]), float(centroid[1]))
    planner = vgrasp.Planner()
    row = {"name": name}

    # vision
    planner.analyse(image, seed)  # warm-up: working memory
    row["vision_ms"], _, contour = timed(lambda i: planner.analyse(image, seed), args.runs)
    row["N"] = len(contour)

    # GA (C++), quality set up once outside the timing
    hand = vgrasp.Hand.for_image(640, 480)
    row["qset_ms"], _, q = timed(lambda i: vgrasp.GraspQuality(contour, hand), args.runs)
    ga = vgrasp.GeneticAlgorithm()
    ga.run(q, seed=1000)  # warm-up
    results = []
    row["ga_ms"], _, _ = timed(lambda i: results.append(ga.run(q, seed=i + 1)), args.runs)
    row["evals"] = statistics.median(r.evaluations for r in results)
    row["evals_per_s"] = row["evals"] / (row["ga_ms"] * 1e-3)
    # the algorithm the NumPy GA runs, in C++: the paper preset (one population, Q alone, no
    # force-closure test) without the final polish; the like-for-like time of the ratio
    paper = vgrasp.load_config({"quality": {"preset": "paper"}, "ga": {"preset": "paper", "polish": False}})
    q_paper = vgrasp.GraspQuality(contour, hand, paper.quality)
    ga_np = vgrasp.GeneticAlgorithm(paper.ga)
    ga_np.run(q_paper, seed=1000)

    # whole plan, image to grasp
    planner.plan_image(image, seed)  # warm-up
    timings = []
    row["wall_ms"], _, _ = timed(lambda i: timings.append(planner.plan_image(image, seed).timing), args.runs)
    row["plan_ms"] = statistics.median(t.vision_ms + t.plan_ms for t in timings)
    row["total_ms"] = statistics.median(t.total_ms for t in timings)

    # exhaustive reference
    t = time.perf_counter()
    ex = vgrasp.exhaustive_search(q, EXHAUSTIVE_N)
    row["exhaustive_ms"] = (time.perf_counter() - t) * 1e3
    row["q_ex"] = ex.best_q
    ratios = [r.best_q / ex.best_q if ex.best_q > 0 else float("nan") for r in results]
    row["q_ratio"] = statistics.median(ratios)
    row["q_ratio_min"] = min(ratios)

    # NumPy GA on the same contour and hand (its set-up, rho at the samples from the
    # C++, is outside the timing as GraspQuality's construction is for the C++ GA)
    nq = numpy_ga.NumpyQuality.from_vgrasp(contour, hand, q)
    nga = numpy_ga.NumpyGA.from_config(vgrasp.GAConfig())
    nga.run(nq, seed=1000)  # warm-up
    np_results, ga_only = [], []
    # the two sides of the ratio interleaved
    (row["ga_only_ms"], _, _), (row["np_ms"], _, _) = timed_interleaved(
        lambda i: ga_only.append(ga_np.run(q_paper, seed=i + 1)), args.runs,
        lambda j: np_results.append(nga.run(nq, seed=j + 1)), args.np_runs)
    row["np_q_ratio"] = statistics.median(r["best_q"] / ex.best_q if ex.best_q > 0 else float("nan")
                                          for r in np_results)
    row["np_evals"] = statistics.median(r["evaluations"] for r in np_results)
    row["np_over_cpp"] = row["np_ms"] / row["ga_only_ms"]
    row["ga_only_q_ratio"] = statistics.median(r.best_q / ex.best_q if ex.best_q > 0 else float("nan") for r in ga_only)
    return row, (contour, hand, nq)


def bench_python_ga(vgrasp, name, nq, cpp_ga_ms, np_ms, args):
    pq = python_ga.PythonQuality.from_numpy_quality(nq)
    # Same Q as the C++ (spot check, 500 in-range individuals).
    image, _o, centroid = vgrasp.render_paper_object(name)
    cq = vgrasp.GraspQuality(vgrasp.Planner().analyse(image, centroid), vgrasp.Hand.for_image(640, 480))
    rng = np.random.default_rng(7)
    s = numpy_ga.random_in_range(nq, 500, rng).tolist()
    err = max(abs(pq(x) - cq(tuple(x))) for x in s)
    assert err < 1e-9, f"pure-Python Q differs from the C++ by {err}"
    gens = args.py_generations
    pga = python_ga.PythonGA.from_config(vgrasp.GAConfig(), generations=gens)
    init_ga = python_ga.PythonGA.from_config(vgrasp.GAConfig(), generations=0)
    t_init, _, _ = timed(lambda i: init_ga.run(pq, seed=i + 1), args.py_runs)
    t_run, _, res = timed(lambda i: pga.run(pq, seed=i + 1), args.py_runs)
    per_gen = (t_run - t_init) / gens if gens else 0.0
    full = t_init + 100 * per_gen
    print()
    print(f"Per-individual pure-Python GA (bench/python_ga.py; same operators, Python loop per individual,"
          f" Q in pure Python, |Q_py - Q_cpp| <= {err:.1e} on 500 in-range s), object {name}:")
    if gens == 100:
        print(f"  measured, population 200, 100 generations: {t_run:.0f} ms (median of {args.py_runs}), "
              f"{res['evaluations']} evaluations, best Q {res['best_q']:.4f}")
    else:
        print(f"  measured: initial population {t_init:.1f} ms, {gens} generations {t_run:.1f} ms "
              f"(medians of {args.py_runs})")
        print(f"  EXTRAPOLATED to 100 generations: {t_init:.1f} + 100 x {per_gen:.2f} = {full:.0f} ms "
              "(linear in the generations; not measured)")
    print(f"  pure Python / C++ GA = {full / cpp_ga_ms:.0f}x   pure Python / NumPy GA = {full / np_ms:.1f}x"
          + ("" if gens == 100 else "   (extrapolated)"))


def bench_corpus(vgrasp, seeds=10):
    """The GA against the exhaustive reference on the shape corpus, both presets (bench/corpus_eval.py)."""
    import corpus_eval

    shapes = corpus_eval.shape_corpus.corpus(0)
    print(f"\nCorpus: {len(shapes)} shapes (tests/shape_corpus.py, seed 0), GA seeds 1..{seeds}, exhaustive "
          f"N = {EXHAUSTIVE_N} under the same constraints; ratio = Q_GA / Q_exhaustive")
    summaries = {}
    for preset in ("default", "paper"):
        cfg = vgrasp.load_config({"quality": {"preset": preset}, "ga": {"preset": preset}})
        need = "required" if cfg.quality.require_force_closure else "not required"
        print(f"\npreset {preset} (force closure {need})")
        print(f"{'shape':20s} {'kind':10s} {'Qex':>7s} {'fc?':>4s} {'median':>7s} {'worst':>7s} {'>=0.98':>7s} "
              f"{'fc runs':>7s}")
        rows = []
        for shape in shapes:
            row = corpus_eval.evaluate_shape(vgrasp, shape, cfg, seeds=range(1, seeds + 1), samples=EXHAUSTIVE_N)
            rows.append(row)
            ratios = [r["ratio"] for r in row["runs"]]
            fc = sum(r["epsilon"] > 0 for r in row["runs"])
            fc_exists = "yes" if row["fc_exists"] else "no"
            at = sum(x >= TARGET_Q_RATIO for x in ratios)
            print(f"{row['name']:20s} {row['kind']:10s} {row['exhaustive_q']:7.4f} {fc_exists:>4s} "
                  f"{statistics.median(ratios):7.4f} {min(ratios):7.4f} {at:4d}/{len(ratios):<2d} "
                  f"{fc:4d}/{len(ratios):<2d}", flush=True)
        sm = corpus_eval.summarise(rows, TARGET_Q_RATIO)
        summaries[preset] = sm
        print(f"summary {preset}: {sm['runs']} runs, {100 * sm['share_at_threshold']:.1f} % >= {TARGET_Q_RATIO}, "
              f"median ratio {sm['median_ratio']:.4f}, worst {sm['worst_ratio']:.4f}; force closure in "
              f"{100 * sm['fc_share']:.1f} % of the runs on the {sm['fc_shapes']} shapes where the exhaustive search "
              f"finds a force-closure grasp")
    return summaries


def bench_user_calls(vgrasp, runs, tmpdir):
    """vgrasp.plan(array, seed) and vgrasp.plan(path, seed) as a user calls them, with timing_ms's parts."""
    image, _, centroid = vgrasp.render_paper_object("hexagon")
    grey = vgrasp.to_grey(image)
    path = os.path.join(tmpdir, "hexagon.png")
    vgrasp.write_image(path, image)
    print(f"\nUser calls on the hexagon (640 x 480), medians of {runs} runs, one process:")
    parts = ("decode", "vision", "setup", "ga", "polish", "epsilon", "trajectories", "total")
    print(f"{'call':28s} {'wall':>7s} " + " ".join(f"{k:>8s}" for k in parts))
    out = {}
    calls = (("plan(decoded grey array)", grey), ("plan(decoded RGB array)", image), ("plan(PNG path)", path))
    for label, arg in calls:
        plans = []

        def call(i, arg=arg, plans=plans):
            p = vgrasp.plan(arg, seed=centroid, random_seed=i + 1)
            plans.append(p)
            return p

        # the call alone is timed; its JSON (to_dict, which also serialises the configuration) is not part of it
        wall, _, _ = timed(call, runs)
        dicts = [p.to_dict()["timing_ms"] for p in plans]
        med = {k: statistics.median(d[k] for d in dicts) for k in parts}
        out[label] = (wall, med)
        print(f"{label:28s} {wall:7.2f} " + " ".join(f"{med[k]:8.2f}" for k in parts))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer runs (7 C++, 3 NumPy, 200 self-check samples)")
    ap.add_argument("--objects", default=None, help="comma-separated subset of vgrasp.object_names()")
    ap.add_argument("--no-python-ga", action="store_true", help="skip the pure-Python GA")
    ap.add_argument("--python-ga-object", default="cross")
    ap.add_argument("--corpus", action="store_true",
                    help="only the shape corpus table (both presets) and the user calls")
    ap.add_argument("--user-calls", action="store_true",
                    help="only the user calls (plan(array) and plan(path) with timing_ms's parts)")
    args = ap.parse_args(argv)
    args.runs = 7 if args.quick else 51
    args.np_runs = 3 if args.quick else 11
    args.check_samples = 200 if args.quick else 2000
    args.py_runs = 1 if args.quick else 3
    args.py_generations = 10 if args.quick else 100

    pinned = "no"
    if hasattr(os, "sched_setaffinity"):
        try:
            os.sched_setaffinity(0, {0})
            pinned = "core 0"
        except OSError as e:
            pinned = f"no ({e})"

    vgrasp = numpy_ga.import_vgrasp()
    names = vgrasp.object_names()
    if args.objects:
        wanted = [s.strip() for s in args.objects.split(",") if s.strip()]
        unknown = [s for s in wanted if s not in names]
        if unknown:
            ap.error(f"unknown object(s) {', '.join(unknown)}; expected some of {', '.join(names)}")
        names = wanted

    print(f"vgrasp {vgrasp.__version__} | Python {platform.python_version()} | NumPy {np.__version__} | "
          f"{cpu_name()} | {os.cpu_count()} CPUs, pinned: {pinned} | load average {load_average()}")
    print(f"source: {build_info(vgrasp)}")
    print(f"batched Q: {getattr(vgrasp, 'simd_path', lambda: '?')()} lanes (VGRASP_SIMD=avx2 or scalar caps it; "
          "every path gives the same values)")
    print(f"runs: {args.runs} per C++ timing, {args.np_runs} per NumPy GA; GA population 200, 100 generations; "
          f"exhaustive reference N = {EXHAUSTIVE_N} samples per finger (in-range only)")

    t0 = time.perf_counter()
    if args.corpus or args.user_calls:
        import tempfile

        with tempfile.TemporaryDirectory() as d:
            bench_user_calls(vgrasp, max(21, args.runs // 2), d)
        if args.corpus:
            bench_corpus(vgrasp)
        print(f"\nwall time {time.perf_counter() - t0:.1f} s, load average at the end {load_average()}")
        return 0
    print(f"\nSelf-check: NumPy Q == C++ GraspQuality(contour, hand)(s), {args.check_samples} random in-range s "
          f"(+ {args.check_samples} uniform s) per object, tolerance 1e-9")
    worst = numpy_ga.self_check(vgrasp, names, samples=args.check_samples, verbose=False)
    print(f"  passed on {len(names)} object(s): worst |Q_np - Q_cpp| = {worst:.1e}")

    hdr = (f"{'object':10s} {'N':>4s} {'vision':>7s} {'Qset':>5s} {'GA':>6s} {'evals/s':>8s} {'plan':>6s} "
           f"{'total':>7s} "
           f"{'wall':>6s} {'Q/Qex':>15s} {'GA-only':>7s} {'Qex':>6s} {'exh':>6s} {'GA-only':>7s} {'NumPy':>7s} "
           f"{'NumPy/C++':>9s} {'npQ/Qex':>7s}")
    units = (f"{'':10s} {'':>4s} {'ms':>7s} {'ms':>5s} {'ms':>6s} {'M/s':>8s} {'ms':>6s} {'ms':>7s} "
             f"{'ms':>6s} {'med (worst)':>15s} {'Q/Qex':>7s} {'N=128':>6s} {'ms':>6s} {'ms':>7s} {'ms':>7s} "
             f"{'x':>9s} {'median':>7s}")
    print()
    print(hdr)
    print(units)
    rows, keep = [], {}
    for name in names:
        row, keep[name] = bench_object(vgrasp, name, args)
        rows.append(row)
        print(f"{name:10s} {row['N']:4d} {row['vision_ms']:7.2f} {row['qset_ms']:5.2f} {row['ga_ms']:6.2f} "
              f"{row['evals_per_s'] / 1e6:8.2f} {row['plan_ms']:6.2f} {row['total_ms']:7.2f} {row['wall_ms']:6.2f} "
              f"{row['q_ratio']:7.4f} ({row['q_ratio_min']:.3f}) {row['ga_only_q_ratio']:7.4f} {row['q_ex']:6.4f} "
              f"{row['exhaustive_ms']:6.1f} {row['ga_only_ms']:7.2f} "
              f"{row['np_ms']:7.1f} {row['np_over_cpp']:9.1f} {row['np_q_ratio']:7.4f}", flush=True)

    med = {k: statistics.median(r[k] for r in rows) for k in
           ("vision_ms", "qset_ms", "ga_ms", "evals_per_s", "plan_ms", "total_ms", "wall_ms", "q_ratio", "np_ms",
            "np_over_cpp", "np_q_ratio", "ga_only_ms", "ga_only_q_ratio")}
    print(f"{'median':10s} {'':4s} {med['vision_ms']:7.2f} {med['qset_ms']:5.2f} {med['ga_ms']:6.2f} "
          f"{med['evals_per_s'] / 1e6:8.2f} {med['plan_ms']:6.2f} {med['total_ms']:7.2f} {med['wall_ms']:6.2f} "
          f"{med['q_ratio']:7.4f} {'':7s} {med['ga_only_q_ratio']:7.4f} {'':6s} {'':6s} {med['ga_only_ms']:7.2f} "
          f"{med['np_ms']:7.1f} {med['np_over_cpp']:9.1f} {med['np_q_ratio']:7.4f}")

    if not args.no_python_ga:
        pname = args.python_ga_object if args.python_ga_object in keep else names[0]
        prow = next(r for r in rows if r["name"] == pname)
        bench_python_ga(vgrasp, pname, keep[pname][2], prow["ga_ms"], prow["np_ms"], args)

    print("\nTargets (medians across the objects above):")
    checks = [
        (f"image to grasp (vision + plan) <= {TARGET_PLAN_MS:g} ms", med["plan_ms"] <= TARGET_PLAN_MS,
         f"{med['plan_ms']:.2f} ms (with trajectories: {med['total_ms']:.2f} ms)"),
        (f"C++ GA >= {TARGET_SPEEDUP:g}x faster than the NumPy GA", med["np_over_cpp"] >= TARGET_SPEEDUP,
         f"{med['np_over_cpp']:.1f}x (the same algorithm in C++, paper preset without the polish, "
         f"{med['ga_only_ms']:.2f} ms; NumPy {med['np_ms']:.1f} ms; the default GA with force closure "
         f"and its polish {med['ga_ms']:.2f} ms, {med['np_ms'] / med['ga_ms']:.1f}x)"),
        (f"Q_GA / Q_exhaustive(N={EXHAUSTIVE_N}) >= {TARGET_Q_RATIO:g}", med["q_ratio"] >= TARGET_Q_RATIO,
         f"{med['q_ratio']:.4f} (worst object {min(r['q_ratio'] for r in rows):.4f}, "
         f"worst single run {min(r['q_ratio_min'] for r in rows):.4f})"),
    ]
    for label, ok, detail in checks:
        print(f"  [{'HOLDS' if ok else 'FAILS'}] {label}: {detail}")
    print(f"\nwall time {time.perf_counter() - t0:.1f} s, load average at the end {load_average()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
