#!/usr/bin/env python3
"""The user calls of two vgrasp builds side by side, call by call in turn.

    python3 bench/compare_builds.py --other /path/to/other/site [--calls 60] [--kinds grey,rgb,path]

`--other` is a directory holding another build's `vgrasp` package (for example
`pip install --no-deps --target /tmp/old_vg .` run in a checkout of another commit); the
build under test is the one this interpreter imports. Two worker processes, pinned to the
same core, are asked in turn for one call each (`vgrasp.plan` on the hexagon as a grey
array, an RGB array or a PNG path, each worker's plans kept as a user would keep them), so
a shared host's changes of speed, which come seconds apart, hit both builds alike. Prints
each build's median wall time and timing_ms parts, the ratio of the medians and the median
of the paired ratios (this build / the other).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

PARTS = ("decode", "vision", "setup", "ga", "polish", "trajectories")


def worker() -> None:
    import vgrasp

    image, _, seed = vgrasp.render_paper_object("hexagon")
    path = os.path.join(tempfile.mkdtemp(prefix="vgrasp_compare_"), "hexagon.png")
    vgrasp.write_image(path, image)
    args = {"grey": vgrasp.to_grey(image), "rgb": image, "path": path}
    kept = []
    for arg in args.values():  # warm-up
        vgrasp.plan(arg, seed=seed, random_seed=1000)
    print(json.dumps({"version": vgrasp.__version__, "module": vgrasp.__file__}), flush=True)
    for line in sys.stdin:
        kind, i = line.split()
        t0 = time.perf_counter()
        p = vgrasp.plan(args[kind], seed=seed, random_seed=int(i) + 1)
        wall = (time.perf_counter() - t0) * 1e3
        kept.append(p)
        t = p.to_dict()["timing_ms"]
        print(json.dumps({"wall": wall, **{k: t[k] for k in PARTS}}), flush=True)


def spawn(pythonpath: str | None, core: str) -> tuple[subprocess.Popen, dict]:
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    if pythonpath:
        env["PYTHONPATH"] = pythonpath
    cmd = [sys.executable, os.path.abspath(__file__), "--worker"]
    if core and sys.platform.startswith("linux"):
        cmd = ["taskset", "-c", core, *cmd]
    p = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env,
                         cwd=tempfile.gettempdir())
    line = p.stdout.readline()
    if not line:
        raise SystemExit(f"compare_builds: the worker ({pythonpath or 'this build'}) did not start")
    return p, json.loads(line)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--other", required=True, help="directory holding the other build's vgrasp package")
    ap.add_argument("--calls", type=int, default=60, help="calls of each kind per build")
    ap.add_argument("--kinds", default="grey,rgb,path", help="comma-separated: grey, rgb, path")
    ap.add_argument("--core", default="1", help="the core both workers are pinned to ('' for none)")
    args = ap.parse_args(argv)
    kinds = [k for k in args.kinds.split(",") if k]
    if not kinds or any(k not in ("grey", "rgb", "path") for k in kinds):
        print(f"compare_builds: --kinds: expected grey, rgb or path, got {args.kinds!r}", file=sys.stderr)
        return 2
    if not os.path.isdir(os.path.join(args.other, "vgrasp")):
        print(f"compare_builds: --other: no vgrasp package in {args.other!r}", file=sys.stderr)
        return 2
    this, this_info = spawn(None, args.core)
    other, other_info = spawn(args.other, args.core)
    print(f"this build: {this_info['module']}\nother build: {other_info['module']}")
    res = {w: {k: [] for k in kinds} for w in ("this", "other")}
    for i in range(args.calls):
        for kind in kinds:
            order = (("this", this), ("other", other)) if i % 2 == 0 else (("other", other), ("this", this))
            for name, w in order:
                w.stdin.write(f"{kind} {i}\n")
                w.stdin.flush()
                res[name][kind].append(json.loads(w.stdout.readline()))
    for w in (this, other):
        w.stdin.close()
        w.wait()
    med = statistics.median
    print(f"hexagon 640 x 480, {args.calls} calls of each kind per build, in turn; ms")
    for kind in kinds:
        a, b = res["this"][kind], res["other"][kind]
        for name, r in (("this", a), ("other", b)):
            parts = " ".join(f"{k} {med(x[k] for x in r):.2f}" for k in PARTS)
            print(f"  {kind:5s} {name:5s} wall {med(x['wall'] for x in r):6.2f}  ({parts})")
        ratios = [x["wall"] / y["wall"] for x, y in zip(a, b)]
        print(f"  {kind:5s} this/other: ratio of medians {med(x['wall'] for x in a) / med(x['wall'] for x in b):.3f}, "
              f"median of paired ratios {med(ratios):.3f}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        worker()
        sys.exit(0)
    sys.exit(main())
