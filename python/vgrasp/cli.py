"""The ``vgrasp`` command line.

    vgrasp plan IMAGE --seed X,Y [--config FILE] [--random-seed N] [--json OUT]
                [--figure OUT.png] [--include-contour]
    vgrasp plan --contour FILE [...]
    vgrasp objects OUTDIR
    vgrasp demo [--out DIR]

Exit codes (DESIGN.md): 0 success, 1 internal error, 2 bad input or usage, 3 no feasible
grasp (the JSON is still written, with "feasible": false).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from typing import List, Optional

EXIT_OK, EXIT_INTERNAL, EXIT_INPUT, EXIT_INFEASIBLE = 0, 1, 2, 3


class UsageError(Exception):
    """Bad command-line usage (exit code 2)."""


def _parse_seed(text: str):
    parts = text.replace(" ", "").split(",")
    if len(parts) != 2:
        raise UsageError(f"--seed: expected X,Y (two numbers separated by a comma), got '{text}'")
    try:
        return float(parts[0]), float(parts[1])
    except ValueError:
        raise UsageError(f"--seed: expected two numbers X,Y, got '{text}'") from None


def write_json_atomic(path: str, data) -> None:
    """Writes JSON beside the target and moves it into place: no half-written file."""
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise UsageError(f"cannot write '{path}': the folder '{d}' does not exist")
    tmp = path + ".part"
    try:
        with open(tmp, "w", encoding="utf-8") as f:
            json.dump(data, f, indent=1, allow_nan=False)
            f.write("\n")
        os.replace(tmp, path)
    except OSError as e:
        try:
            os.remove(tmp)
        except OSError:
            pass
        raise UsageError(f"cannot write '{path}': {e.strerror or e}") from None


def _summary_line(name: str, plan) -> str:
    r = plan.result
    g = " ".join(f"{x:.3f}" for x in r.grasp.g)
    t = r.timing
    return (f"{name:<10} Q={r.grasp.Q:.4f}  g=[{g}]  vision {t.vision_ms:.2f} ms  "
            f"GA {t.plan_ms:.2f} ms  total {t.total_ms:.2f} ms")


def cmd_plan(args) -> int:
    import vgrasp

    if (args.image is None) == (args.contour is None):
        raise UsageError("plan: give either IMAGE with --seed X,Y, or --contour FILE")
    if args.image is not None:
        if args.seed is None:
            raise UsageError("plan: --seed X,Y is required with an image (a point inside the object)")
        plan = vgrasp.plan(args.image, seed=_parse_seed(args.seed), config=args.config, random_seed=args.random_seed)
        name = os.path.basename(args.image)
    else:
        if args.seed is not None:
            raise UsageError("plan: --seed goes with an image, not with --contour")
        plan = vgrasp.plan_contour(args.contour, config=args.config, random_seed=args.random_seed)
        name = os.path.basename(args.contour)
    data = plan.to_dict(include_contour=args.include_contour)
    if args.json:
        write_json_atomic(args.json, data)
    if args.figure:
        from .figures import save_plan_figure

        try:
            save_plan_figure(plan, args.figure, title=name)
        except OSError as e:
            raise UsageError(f"cannot write '{args.figure}': {e.strerror or e}") from None
    if args.json or args.figure:
        print(_summary_line(name, plan))
    else:
        json.dump(data, sys.stdout, indent=1, allow_nan=False)
        sys.stdout.write("\n")
    if not plan.feasible:
        print(f"vgrasp: no feasible grasp for {name}: Q = 0 everywhere the GA searched", file=sys.stderr)
        return EXIT_INFEASIBLE
    return EXIT_OK


def cmd_objects(args) -> int:
    from .objects import write_paper_objects

    try:
        manifest = write_paper_objects(args.outdir, seed=args.noise_seed)
    except OSError as e:
        raise UsageError(f"cannot write into '{args.outdir}': {e.strerror or e}") from None
    for m in manifest.values():
        print(f"{os.path.join(args.outdir, m['image'])}  seed {m['seed'][0]},{m['seed'][1]}")
    return EXIT_OK


def cmd_demo(args) -> int:
    import vgrasp

    from .figures import save_mosaic, save_plan_figure
    from .objects import write_paper_objects

    out = args.out
    try:
        manifest = write_paper_objects(os.path.join(out, "images"))
    except OSError as e:
        raise UsageError(f"cannot write into '{out}': {e.strerror or e}") from None
    plans = {}
    rows = []
    t0 = time.perf_counter()
    config = vgrasp.load_config(args.config)
    print(f"vgrasp demo: planning the paper's nine objects (GA: population {config.ga.population}, "
          f"generations {config.ga.generations})")
    for name, m in manifest.items():
        image_path = os.path.join(out, "images", m["image"])
        plan = vgrasp.plan(image_path, seed=m["seed"], config=config, random_seed=args.random_seed)
        plans[name] = plan
        write_json_atomic(os.path.join(out, f"{name}.json"), plan.to_dict())
        save_plan_figure(plan, os.path.join(out, f"{name}.png"), title=name)
        r = plan.result
        rows.append((name, r.grasp.Q, list(r.grasp.g), r.timing.vision_ms, r.timing.plan_ms, r.timing.total_ms,
                     r.feasible))
        print(_summary_line(name, plan))
    save_mosaic(plans, os.path.join(out, "all_objects.png"))
    lines = [
        "| object | Q | g1 | g2 | g3 | g4 | g5 | vision ms | GA ms | total ms |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, q, g, tv, tp, tt, _ in rows:
        gs = " | ".join(f"{x:.3f}" for x in g)
        lines.append(f"| {name} | {q:.4f} | {gs} | {tv:.2f} | {tp:.2f} | {tt:.2f} |")
    table = "\n".join(lines) + "\n"
    tmp = os.path.join(out, "summary.md.part")
    with open(tmp, "w", encoding="utf-8") as f:
        f.write("# vgrasp demo: the paper's nine objects\n\n" + table)
    os.replace(tmp, os.path.join(out, "summary.md"))
    print()
    print(table)
    print(f"wrote {out}/summary.md, {out}/all_objects.png and a figure and JSON per object "
          f"({time.perf_counter() - t0:.1f} s)")
    return EXIT_OK if all(r[-1] for r in rows) else EXIT_INFEASIBLE


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors on stderr (exit code 2), like every other error."""

    def error(self, message):  # noqa: D401
        sys.stderr.write(f"vgrasp: {self.prog.split(' ', 1)[-1] if ' ' in self.prog else 'usage'}: {message}"
                         f" (see '{self.prog} --help')\n")
        sys.exit(EXIT_INPUT)


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="vgrasp", description="Vision-based grasp planning for a four-fingered hand.")
    p.add_argument("--version", action="version", version=f"vgrasp {_version()}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    pp = sub.add_parser("plan", help="plan one grasp on an image or an outline")
    pp.add_argument("image", nargs="?", help="camera image of the object (PNG, JPEG, ...)")
    pp.add_argument("--seed", help="X,Y: a point inside the object (image pixels), as a user would click")
    pp.add_argument("--contour", help="plan on an outline instead: JSON array of [x, y] or CSV of x,y rows")
    pp.add_argument("--config", help="TOML configuration file (docs/configuration.md)")
    pp.add_argument("--random-seed", type=int, help="the GA's random seed (overrides [ga] random_seed)")
    pp.add_argument("--json", help="write the plan as JSON here (default: print it)")
    pp.add_argument("--figure", help="write a figure of the plan here (PNG)")
    pp.add_argument("--include-contour", action="store_true", help="add the contour points and normals to the JSON")
    pp.set_defaults(func=cmd_plan)

    po = sub.add_parser("objects", help="render camera-like images of the paper's nine objects")
    po.add_argument("outdir")
    po.add_argument("--noise-seed", type=int, default=1, help="seed of the sensor noise")
    po.set_defaults(func=cmd_objects)

    pd = sub.add_parser("demo", help="the main job: plan, draw and tabulate the paper's nine objects")
    pd.add_argument("--out", default="demo_out", help="output folder (default: demo_out)")
    pd.add_argument("--config", help="TOML configuration file")
    pd.add_argument("--random-seed", type=int, help="the GA's random seed")
    pd.set_defaults(func=cmd_demo)
    return p


def _version() -> str:
    try:
        from ._core import __version__

        return __version__
    except ImportError:  # pragma: no cover
        return "unknown"


def main(argv: Optional[List[str]] = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "command", None):
        parser.print_help(sys.stderr)
        return EXIT_INPUT
    try:
        import vgrasp
    except ImportError as e:  # pragma: no cover
        print(f"vgrasp: cannot load the compiled core: {e}", file=sys.stderr)
        return EXIT_INTERNAL
    try:
        return args.func(args)
    except UsageError as e:
        print(f"vgrasp: {e}", file=sys.stderr)
        return EXIT_INPUT
    except (vgrasp.InputError, vgrasp.ConfigError) as e:
        print(f"vgrasp: {e}", file=sys.stderr)
        return EXIT_INPUT
    except vgrasp.Error as e:
        print(f"vgrasp: {e}", file=sys.stderr)
        return EXIT_INTERNAL
    except KeyboardInterrupt:
        print("vgrasp: interrupted", file=sys.stderr)
        return 130
    except Exception as e:  # noqa: BLE001  (no traceback for users; VGRASP_DEBUG=1 shows it)
        if os.environ.get("VGRASP_DEBUG"):
            raise
        first = (str(e).strip().splitlines() or [""])[0]
        print(f"vgrasp: internal error: {type(e).__name__}: {first}", file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
