"""Trial throughput of the sweep engines, measured in one run.

    .venv/bin/python bench/bench_sweep.py [--trials 12] [--rounds 2] [--profile realistic]

Runs the same batch of trials (Table 1's objects, both strategies) on the Ray engine with 1
and with 2 workers (one local Ray instance of 2 CPUs, started once; the worker count is the
number of trials in flight) and on the local process pool with 1 and 2 workers, rounds
interleaved so that the machine's load falls on all of them alike. Prints trials per second
(median over rounds), the ratio 2 workers / 1 (goal for Ray: >= 1.6), the per-trial
real-time factor, and beside it what the machine gave: the load average and the speed-up
of two processes over one on a pure CPU loop measured in the same run (on a machine shared
with other work, the engines cannot beat that).
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import statistics
import sys
import time

from vgrasp import sweep


def _spin(n: int) -> int:
    s = 0
    for i in range(n):
        s += i * i % 7
    return s


def cpu_speedup(n: int = 4_000_000) -> float:
    """Two processes spinning at once vs one alone: what two workers can gain right now."""
    ctx = multiprocessing.get_context("forkserver")
    with ctx.Pool(2) as pool:
        pool.map(_spin, [1000, 1000])  # started
        t0 = time.perf_counter()
        pool.map(_spin, [n])
        one = time.perf_counter() - t0
        t0 = time.perf_counter()
        pool.map(_spin, [n, n], chunksize=1)
        two = time.perf_counter() - t0
    return 2 * one / two


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=12, help="trials per batch (default 12)")
    ap.add_argument("--rounds", type=int, default=2, help="rounds of every engine (default 2)")
    ap.add_argument("--profile", default=None, help="realism profile (default: the default profile)")
    args = ap.parse_args()

    import ray

    objs = [(o, s) for o in ("hexagon", "triangle") for s in ("vision", "tactile")]
    tasks = [sweep.make_task(objs[i % 4][0], objs[i % 4][1], seed=5000 + i, profile=args.profile, index=i)
             for i in range(args.trials)]
    print(f"bench_sweep: {len(tasks)} trials per batch, profile {tasks[0]['profile']}, {args.rounds} rounds, "
          f"{os.cpu_count()} CPUs")
    load0 = os.getloadavg()
    t0 = time.perf_counter()
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    print(f"ray.init: {time.perf_counter() - t0:.1f} s (Ray {ray.__version__})")
    engines = {"ray, 1 worker": sweep.RayEngine(workers=1), "ray, 2 workers": sweep.RayEngine(workers=2),
               "local, 1 worker": sweep.LocalEngine(jobs=1), "local, 2 workers": sweep.LocalEngine(jobs=2)}
    # warm-up: Ray's workers import vgrasp once
    sweep.run_sweep(tasks[:2], engine=engines["ray, 2 workers"])
    rates = {k: [] for k in engines}
    overlap = {k: [] for k in engines}
    rtf = []
    ref = None
    same = True
    cpu = []
    speedups = []
    for r in range(args.rounds):
        speedups.append(cpu_speedup())
        for name, eng in engines.items():
            t0 = time.perf_counter()
            res = sweep.run_sweep(tasks, engine=eng)
            dt = time.perf_counter() - t0
            rates[name].append(len(tasks) / dt)
            # trials in flight on average: how parallel the engine really ran
            overlap[name].append(sum(v["wall"]["wall_s"] for v in res.records.values()) / dt)
            canon = {k: sweep.canonical(v) for k, v in res.records.items()}
            if ref is None:
                ref = canon
            elif canon != ref:
                same = False
                print(f"  MISMATCH: {name} gave other records than the first engine")
            rtf += [v["wall"]["real_time_factor"] for v in res.records.values()]
            cpu += [v["wall"]["cpu_s"] for v in res.records.values()]
            print(f"  round {r + 1}: {name:<17} {dt:6.1f} s  {len(tasks) / dt:5.2f} trials/s")
    ray.shutdown()
    load1 = os.getloadavg()
    med = {k: statistics.median(v) for k, v in rates.items()}
    print()
    print("| engine | trials/s (median) | vs 1 worker | trials in flight (mean) |")
    print("|---|---|---|---|")
    for name in engines:
        one = med[name.split(",")[0] + ", 1 worker"]
        print(f"| {name} | {med[name]:.2f} | {med[name] / one:.2f}x | {statistics.median(overlap[name]):.2f} |")
    ratio = med["ray, 2 workers"] / med["ray, 1 worker"]
    print(f"\nRay 2 workers / 1 worker: {ratio:.2f}x (goal >= 1.6: {'holds' if ratio >= 1.6 else 'does not hold'})")
    print(f"records identical across all engines and worker counts: {'yes' if same else 'NO'}")
    print(f"CPU time per trial: median {statistics.median(cpu):.2f} s (a load-independent cost: two free cores "
          f"run 2 / that trials per second)")
    print(f"real-time factor per trial: median {statistics.median(rtf):.1f}x, slowest {min(rtf):.1f}x "
          f"({len(rtf)} trials; with 2 workers the two share the machine)")
    print(f"machine: load average {load0[0]:.1f} before, {load1[0]:.1f} after; two processes on a CPU loop ran "
          f"{statistics.median(speedups):.2f}x one ({', '.join(f'{s:.2f}' for s in speedups)}), the most two "
          f"workers could gain then")
    return 0


if __name__ == "__main__":
    sys.exit(main())
