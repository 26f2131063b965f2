"""The ``vgrasp`` command line.

    vgrasp plan IMAGE --seed X,Y [--config FILE] [--random-seed N] [--json OUT]
                [--figure OUT.png] [--include-contour]
    vgrasp plan --contour FILE [...]
    vgrasp objects OUTDIR
    vgrasp demo [--out DIR]
    vgrasp simulate OBJECT [--strategy vision|tactile] [--trials N] [--random-seed N]
                    [--json OUT] [--figures DIR] [--config FILE] [fault options]
    vgrasp experiment table1 [--trials 10] [--out DIR] [--profile P] [--engine local|ray] [--resume]
    vgrasp experiment robustness [--out DIR] [--trials N] [--axes a,b] [--engine local|ray] [--resume]
    vgrasp experiment figures OUTDIR [--profile P]
    vgrasp serve [--host 127.0.0.1] [--port 8000] [--config FILE] [--open]

Exit codes (README, "Exit codes"): 0 success, 1 internal error, 2 bad input or usage, 3 no feasible
grasp (the JSON is still written, with "feasible": false), 4 execution failed (the
report says which phase and why).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

from . import _atomic

EXIT_OK, EXIT_INTERNAL, EXIT_INPUT, EXIT_INFEASIBLE, EXIT_EXECUTION = 0, 1, 2, 3, 4
EXIT_SAFETY, EXIT_REFUSED_RT = 5, 6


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
    """Writes JSON whole or not at all (a missing folder or a failed write: UsageError)."""
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise UsageError(f"cannot write '{path}': the folder '{d}' does not exist")
    try:
        _atomic.write_json_atomic(path, data)
    except OSError as e:
        raise UsageError(str(e)) from None


def _summary_line(name: str, plan) -> str:
    r = plan.result
    g = " ".join(f"{x:.3f}" for x in r.grasp.g)
    t = r.timing
    return (f"{name:<10} Q={r.grasp.Q:.4f}  eps={r.grasp.epsilon:.4f}  g=[{g}]  vision {t.vision_ms:.2f} ms  "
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
    if plan.warning:
        print(f"vgrasp: warning: {name}: {plan.warning}", file=sys.stderr)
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
    if args.grasp_object not in vgrasp.object_names():
        raise UsageError(f"--grasp-object: unknown object '{args.grasp_object}' "
                         f"(known: {', '.join(vgrasp.object_names())})")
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
        rows.append((name, r.grasp.Q, r.grasp.epsilon, list(r.grasp.g), r.timing.vision_ms, r.timing.plan_ms,
                     r.timing.total_ms, r.feasible))
        print(_summary_line(name, plan))
    save_mosaic(plans, os.path.join(out, "all_objects.png"))
    lines = [
        "| object | Q | epsilon | g1 | g2 | g3 | g4 | g5 | vision ms | GA ms | total ms |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, q, eps, g, tv, tp, tt, _ in rows:
        gs = " | ".join(f"{x:.3f}" for x in g)
        lines.append(f"| {name} | {q:.4f} | {eps:.4f} | {gs} | {tv:.2f} | {tp:.2f} | {tt:.2f} |")
    table = "\n".join(lines) + "\n"
    _atomic.write_text_atomic(os.path.join(out, "summary.md"), "# vgrasp demo: the paper's nine objects\n\n" + table)
    print()
    print(table)
    print(f"wrote {out}/summary.md, {out}/all_objects.png and a figure and JSON per object "
          f"({time.perf_counter() - t0:.1f} s)")
    if not all(r[-1] for r in rows):
        return EXIT_INFEASIBLE
    # Then a whole simulated grasp: calibration, plan, visual servo, contact, force, lift, manipulation.
    from .experiments import execution_figure
    from .simulate import SUCCESS, simulate

    print()
    print(f"vgrasp demo: a simulated vision-based grasp of the {args.grasp_object} "
          "(random placement and camera, MuJoCo hand)")
    seed = 1 if args.random_seed is None else args.random_seed
    (trial,) = simulate(args.grasp_object, strategy="vision", trials=1, random_seed=seed, config=config,
                        keep_frames=True)
    print(_trial_line(trial))
    for p in trial.report.phases:
        print(f"  {p.name:<10} {'ok  ' if p.ok else 'FAIL'} {p.end_s - p.start_s:5.2f} s  {p.message}")
    write_json_atomic(os.path.join(out, "simulated_grasp.json"), trial.to_dict())
    execution_figure(trial, os.path.join(out, "simulated_grasp.png"), title=args.grasp_object)
    print(f"wrote {out}/simulated_grasp.json and {out}/simulated_grasp.png")
    return EXIT_OK if trial.result == SUCCESS else EXIT_EXECUTION


def _progress(total: int, label: str):
    """A progress bar on stderr (tqdm), or nothing when stderr is not a terminal."""
    from tqdm import tqdm

    bar = tqdm(total=total, desc=label, unit="trial", file=sys.stderr, disable=None, leave=False)
    return bar


def _faults_from_args(args):
    import vgrasp

    f = vgrasp.CameraFaults()
    used = False
    if args.hide_led:
        parts = args.hide_led.split(":")
        names = list(vgrasp.FINGER_NAMES)
        try:
            if len(parts) != 3 or parts[0] not in names:
                raise ValueError
            f.hide_led_finger = names.index(parts[0])
            f.hide_led_from, f.hide_led_frames = int(parts[1]), int(parts[2])
        except ValueError:
            raise UsageError(f"--hide-led: expected FINGER:FROM:FRAMES with FINGER one of {', '.join(names)}, "
                             f"got '{args.hide_led}'") from None
        if f.hide_led_from < 0 or f.hide_led_frames < 0:
            raise UsageError("--hide-led: FROM and FRAMES must not be negative")
        used = True
    if args.drop_frames:
        try:
            f.drop_frames = [int(x) for x in args.drop_frames.split(",") if x.strip()]
        except ValueError:
            raise UsageError(f"--drop-frames: expected frame numbers separated by commas, "
                             f"got '{args.drop_frames}'") from None
        if any(x < 0 for x in f.drop_frames):
            raise UsageError("--drop-frames: frame numbers must not be negative")
        used = True
    if args.extra_noise:
        parts = args.extra_noise.split(":")
        try:
            f.extra_noise_sigma = float(parts[0])
            f.extra_noise_from = int(parts[1]) if len(parts) > 1 else 0
            if len(parts) > 2 or not (0 <= f.extra_noise_sigma <= 100) or f.extra_noise_from < 0:
                raise ValueError
        except ValueError:
            raise UsageError(f"--extra-noise: expected SIGMA[:FROM] (grey levels 0..100, a frame number), "
                             f"got '{args.extra_noise}'") from None
        used = True
    return f if used else None


def _trial_line(t) -> str:
    r = t.report
    iters = "/".join(str(f.servo_iterations) for f in r.fingers)
    forces = " ".join(f"{f.measured_force_n:.2f}" + (f"/{f.target_force_n:.2f}" if f.target_force_n > 0 else "")
                      for f in r.fingers)
    margin = min(f.range_margin_min_mm for f in r.fingers)
    why = f"  [{r.failed_phase}: {r.failure}]" if r.failure else ""
    o = t.outcome
    if o.reason:
        why += f"  (truth: {o.reason})"
    return (f"trial {t.index:>2}  {t.result:<21} lift {o.lift_height_mm:5.1f} mm  forces N {forces}  "
            f"servo frames {iters}  min margin {margin:.1f} mm  "
            f"sim {o.sim_time_s:.1f} s / wall {o.wall_time_s:.2f} s{why}")


def cmd_run(args) -> int:
    import vgrasp

    if args.idle is not None and not (0 < args.idle <= 86400):
        raise UsageError(f"--idle: expected 0 < SECONDS <= 86400, got {args.idle}")
    r = vgrasp.run(driver=args.driver, config=args.config, log=args.log, idle_s=args.idle or 0.0)
    if args.json:
        _atomic.write_json_atomic(args.json, r)
    ex = r.get("execution") or {}
    for p in ex.get("phases", []):
        mark = "ok" if p["ok"] else "FAILED"
        print(f"  {p['name']:<11} {mark:<6} {p['end_s'] - p['start_s']:6.2f} s  {p['message']}")
    link = r["link"]
    t = r["timing"]
    print(f"link: {link['accepted']}/{link['received']} states accepted (corrupt {link['corrupt']}, "
          f"duplicate {link['duplicate']}, reordered {link['reordered']}, late {link['late']})")
    print(f"loop: {t['cycles']} cycles, {t['deadline_misses']} deadline misses, {t['stalls']} stalls, "
          f"wake-up p50 {t['late_p50_us']:.0f} us, p99 {t['late_p99_us']:.0f} us, worst {t['late_worst_us']:.0f} us")
    why = f": {r['reason']}" if r["reason"] else ""
    print(f"{r['outcome']}{why} (exit {r['exit_code']})")
    return int(r["exit_code"])


def cmd_simulate(args) -> int:
    import vgrasp

    from .experiments import execution_figure
    from .simulate import SUCCESS, simulate

    if args.trials < 1:
        raise UsageError(f"--trials: expected at least 1, got {args.trials}")
    if args.figures and not os.path.isdir(args.figures):
        try:
            os.makedirs(args.figures, exist_ok=True)
        except OSError as e:
            raise UsageError(f"--figures: cannot create '{args.figures}': {e.strerror or e}") from None
    if args.json:
        d = os.path.dirname(os.path.abspath(args.json))
        if not os.path.isdir(d):
            raise UsageError(f"cannot write '{args.json}': the folder '{d}' does not exist")
        if os.path.isdir(args.json):
            raise UsageError(f"cannot write '{args.json}': it is a folder")
    faults = _faults_from_args(args)
    config = vgrasp.load_config(args.config, profile=args.profile)
    bar = _progress(args.trials, f"{args.object} ({args.strategy})")
    trials = simulate(args.object, strategy=args.strategy, trials=args.trials, random_seed=args.random_seed,
                      config=config, faults=faults, keep_frames=bool(args.figures), jobs=args.jobs,
                      progress=lambda t: bar.update(1))
    bar.close()
    for t in trials:
        print(_trial_line(t))
    ok = sum(t.result == SUCCESS for t in trials)
    picked = sum(t.outcome.picked_up for t in trials)
    disagree = sum(t.controller_result != t.result for t in trials)
    print(f"{args.object} ({args.strategy}, {trials[0].profile}): picked up {picked}/{len(trials)}, held through "
          f"manipulation {ok}/{len(trials)}; the controller's belief disagreed with the truth in {disagree}")
    data = {"object": trials[0].object_name, "strategy": args.strategy, "profile": trials[0].profile,
            "trials": [t.to_dict() for t in trials]}
    if args.json:  # the report first: a figure that cannot be written must not lose it
        write_json_atomic(args.json, data)
    if args.figures:
        for t in trials:
            execution_figure(t, os.path.join(args.figures, f"{t.object_name}_{args.strategy}_{t.index}.png"))
    return EXIT_OK if ok == len(trials) else EXIT_EXECUTION


def _engine_from_args(args):
    from .sweep import make_engine

    if args.jobs < 1:
        raise UsageError(f"--jobs: expected at least 1, got {args.jobs}")
    if args.address and args.engine != "ray":
        raise UsageError("--address: goes with --engine ray")
    return make_engine(args.engine, jobs=args.jobs, address=args.address)


def _trials_file(out: str, name: str, resume: bool) -> str:
    """The sweep's JSON-lines file in OUT. Without --resume an earlier one is kept as .bak."""
    path = os.path.join(out, name)
    if not resume and os.path.exists(path) and os.path.getsize(path) > 0:
        os.replace(path, path + ".bak")
        print(f"(the trials of an earlier run are kept in {path}.bak; --resume would have continued them)",
              file=sys.stderr)
    return path


def _make_out(out: str) -> None:
    try:
        os.makedirs(out, exist_ok=True)
    except OSError as e:
        raise UsageError(f"cannot create '{out}': {e.strerror or e}") from None


def _interrupted(path: str) -> int:
    from .sweep import read_results

    n = len(read_results(path))
    print(f"vgrasp: interrupted; {n} trials are in {path} (rerun with --resume to complete the sweep)",
          file=sys.stderr)
    return 130


def cmd_serve(args) -> int:
    if not 0 <= args.port <= 65535:
        raise UsageError(f"--port: expected 0..65535, got {args.port}")
    if args.max_upload_mb <= 0 or args.max_megapixels <= 0:
        raise UsageError("--max-upload-mb and --max-megapixels must be positive")
    try:
        from .web import serve
    except ImportError as e:
        raise UsageError(f"serve: the web server's packages are missing ({e}); pip install 'vgrasp'") from None
    try:
        serve(host=args.host, port=args.port, config=args.config, open_browser=args.open,
              max_upload_bytes=int(args.max_upload_mb * 1024 * 1024), max_pixels=int(args.max_megapixels * 1e6))
    except OSError as e:
        raise UsageError(f"serve: cannot listen on {args.host}:{args.port}: {e.strerror or e}") from None
    return EXIT_OK


def _sweep(args, name: str, run, text, write) -> int:
    """Runs one sweep of trials (table1, robustness) into --out: the trials stream to
    NAME_trials.jsonl (resumable), the summary is printed and written beside it."""
    engine = _engine_from_args(args)
    out = args.out or f"{name}_out"
    _make_out(out)
    path = _trials_file(out, f"{name}_trials.jsonl", args.resume)
    try:
        res = run(random_seed=args.random_seed, config=args.config, profile=args.profile, engine=engine,
                  out_jsonl=path, resume=args.resume, progress=True)
    except KeyboardInterrupt:
        return _interrupted(path)
    print(text(res))
    paths = write(res, out)
    print(f"wrote {', '.join(paths)} and {path} ({res['wall_s']:.0f} s)")
    return EXIT_OK


def cmd_experiment(args) -> int:
    from .experiments import run_figures, run_table1, table1_text, write_table1

    if args.trials is not None and args.trials < 1:
        raise UsageError(f"--trials: expected at least 1, got {args.trials}")
    if args.which != "robustness" and args.axes:
        raise UsageError("--axes goes with 'experiment robustness'")
    if args.which == "table1":
        if args.outdir:
            raise UsageError(f"experiment table1: the output folder goes with --out, e.g. "
                             f"'vgrasp experiment table1 --out {args.outdir}'")
        if args.objects:
            raise UsageError("experiment table1: --objects goes with 'experiment figures' "
                             "(table 1 is the hexagon and the triangle)")
        return _sweep(args, "table1", lambda **kw: run_table1(trials=args.trials or 10, **kw), table1_text,
                      write_table1)
    if args.which == "robustness":
        from .experiments import (
            ROBUSTNESS_OBJECTS,
            ROBUSTNESS_TRIALS,
            robustness_text,
            run_robustness,
            write_robustness,
        )

        if args.outdir:
            raise UsageError(f"experiment robustness: the output folder goes with --out, e.g. "
                             f"'vgrasp experiment robustness --out {args.outdir}'")
        axes = _names(args.axes, "--axes") if args.axes is not None else None
        objects = _objects(args.objects) if args.objects is not None else list(ROBUSTNESS_OBJECTS)
        return _sweep(args, "robustness",
                      lambda **kw: run_robustness(axes=axes, trials=args.trials or ROBUSTNESS_TRIALS, objects=objects,
                                                  **kw),
                      robustness_text, write_robustness)
    if not args.outdir:
        raise UsageError("experiment figures: give the output folder, e.g. 'vgrasp experiment figures figs'")
    objects = _objects(args.objects) if args.objects is not None else None
    try:
        os.makedirs(args.outdir, exist_ok=True)
    except OSError as e:
        raise UsageError(f"cannot create '{args.outdir}': {e.strerror or e}") from None
    bar = _progress(len(objects) if objects else 9, "figures")
    rows = run_figures(args.outdir, objects=objects, random_seed=args.random_seed, config=args.config,
                       progress=lambda t: bar.update(1), profile=args.profile)
    bar.close()
    for r in rows:
        print(f"{r['object']:<10} {r['result']:<21} {r['figure']}" + (f"  [{r['failure']}]" if r["failure"] else ""))
    return EXIT_OK


def _names(text: str, flag: str) -> list[str]:
    names = [o.strip() for o in text.split(",") if o.strip()]
    if not names:
        raise UsageError(f"{flag}: expected comma-separated names, got '{text}'")
    return names


def _objects(text: str) -> list[str]:
    import vgrasp

    objects = _names(text, "--objects")
    unknown = [o for o in objects if o not in vgrasp.object_names()]
    if unknown:
        raise UsageError(f"--objects: unknown object(s) {', '.join(unknown)} "
                         f"(known: {', '.join(vgrasp.object_names())})")
    return objects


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

    pd = sub.add_parser("demo", help="the main job: plan, draw and tabulate the paper's nine objects, "
                                     "then a simulated grasp")
    pd.add_argument("--out", default="demo_out", help="output folder (default: demo_out)")
    pd.add_argument("--config", help="TOML configuration file")
    pd.add_argument("--random-seed", type=int, help="the GA's random seed (and the simulated trial's)")
    pd.add_argument("--grasp-object", default="hexagon", help="the object of the simulated grasp (default hexagon)")
    pd.set_defaults(func=cmd_demo)

    ps = sub.add_parser("simulate", help="grasp, lift and manipulate an object with the simulated hand")
    ps.add_argument("object", help="a paper object (cross, circle, hexagon, ...) or an outline file in millimetres")
    ps.add_argument("--strategy", choices=["vision", "tactile"], default="vision")
    ps.add_argument("--trials", type=int, default=1, help="randomised trials (default 1)")
    ps.add_argument("--random-seed", type=int, default=1, help="seed of the placements, cameras and noise")
    ps.add_argument("--json", help="write every trial's report here")
    ps.add_argument("--figures", help="draw each trial's camera views into this folder")
    ps.add_argument("--config", help="TOML configuration file")
    ps.add_argument("--jobs", type=int, default=1, help="trials run in parallel (threads)")
    ps.add_argument("--profile", choices=["ideal", "realistic", "harsh"],
                    help="realism profile of the simulated world (default: the configuration's, realistic)")
    ps.add_argument("--hide-led", metavar="FINGER:FROM:FRAMES", help="fault: hide a fingertip LED for some frames")
    ps.add_argument("--drop-frames", metavar="N,N,...", help="fault: the camera delivers no image at these frames")
    ps.add_argument("--extra-noise", metavar="SIGMA[:FROM]", help="fault: extra image noise from a frame on")
    ps.set_defaults(func=cmd_simulate)

    pr = sub.add_parser("run", help="the embedded controller: a whole grasp through the real-time driver "
                                    "(sim, or a hand controller over UDP)")
    pr.add_argument("--driver", help="sim or udp://HOST:PORT (overrides [driver] driver)")
    pr.add_argument("--config", help="TOML configuration file")
    pr.add_argument("--log", help="JSON-lines event log (overrides [driver] log; - for stderr)")
    pr.add_argument("--json", help="write the result here")
    pr.add_argument("--idle", type=float, help="hold the hand for SECONDS instead of grasping (loop benchmark)")
    pr.set_defaults(func=cmd_run)

    pw = sub.add_parser("serve", help="a local web page: click the object, see the grasp (docs/web.md)")
    pw.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1, loopback only)")
    pw.add_argument("--port", type=int, default=8000, help="port (default 8000; 0 picks a free one)")
    pw.add_argument("--config", help="TOML configuration file (a request's config overrides it key by key)")
    pw.add_argument("--open", action="store_true", help="open the page in the default browser")
    pw.add_argument("--max-upload-mb", type=float, default=20.0, help="largest image upload (default 20 MB)")
    pw.add_argument("--max-megapixels", type=float, default=40.0, help="largest image (default 40 megapixels)")
    pw.set_defaults(func=cmd_serve)

    pe = sub.add_parser("experiment", help="the paper's experiments in simulation (table1, figures) and the "
                                           "robustness sweep")
    pe.add_argument("which", choices=["table1", "figures", "robustness"])
    pe.add_argument("outdir", nargs="?", help="figures: output folder")
    pe.add_argument("--trials", type=int, help="table1: trials per object and strategy (default 10); robustness: "
                                               "per axis value, object and strategy (default 10)")
    pe.add_argument("--out", help="table1, robustness: output folder (default table1_out, robustness_out)")
    pe.add_argument("--objects", help="figures, robustness: comma-separated subset of the nine objects")
    pe.add_argument("--axes", help="robustness: comma-separated axes (default all: camera_tilt, model_error, "
                                   "compliance, tactile_noise, friction, com_offset)")
    pe.add_argument("--profile", choices=["ideal", "realistic", "harsh"],
                    help="realism profile of the simulated world (default realistic, or the config file's)")
    pe.add_argument("--random-seed", type=int, default=1)
    pe.add_argument("--config", help="TOML configuration file")
    pe.add_argument("--engine", choices=["local", "ray"], default="local",
                    help="table1, robustness: where trials run (local process pool, or Ray)")
    pe.add_argument("--address", help="--engine ray: join this running Ray cluster (else a local one is started)")
    pe.add_argument("--jobs", type=int, default=2, help="worker processes (local engine; a local Ray's CPUs), "
                                                        "default 2")
    pe.add_argument("--resume", action="store_true",
                    help="table1, robustness: skip the trials already in OUT's *_trials.jsonl")
    pe.set_defaults(func=cmd_experiment)
    return p


def _version() -> str:
    try:
        from ._core import __version__

        return __version__
    except ImportError:  # pragma: no cover
        return "unknown"


def main(argv: list[str] | None = None) -> int:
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
    except OSError as e:  # an output that cannot be written (the message names it)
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
