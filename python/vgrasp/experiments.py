"""The paper's experiments in simulation: Table 1 (§7.1) and the execution figures 13-21.

    vgrasp experiment table1 [--trials 10]   -> table1.md, table1.json
    vgrasp experiment figures OUTDIR         -> one figure per object
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Mapping

import numpy as np

from . import _core, sweep
from ._atomic import write_json_atomic, write_text_atomic
from .config import config_to_dict, load_config
from .simulate import Trial, check_random_seed, simulate, trial_seed

#: The paper's Table 1: failures in ten trials, (grasping, manipulation).
PAPER_TABLE1 = {
    "hexagon": {"tactile": (0, 4), "vision": (0, 0)},
    "triangle": {"tactile": (0, 10), "vision": (0, 2)},
}
TABLE1_OBJECTS = ("hexagon", "triangle")
TABLE1_STRATEGIES = ("tactile", "vision")


def table1_tasks(trials: int = 10, random_seed: int = 1, config: Mapping | None = None,
                 profile: str | None = None) -> list[dict]:
    """The sweep of Table 1: each object with each strategy, `trials` trials. Trial i of an
    object has the same seed for both strategies, so they meet the same poses and cameras."""
    random_seed = check_random_seed(random_seed, trials)
    return [sweep.make_task(obj, strategy, trial_seed(random_seed, i), profile=profile, config=config, index=i,
                            random_seed=random_seed)
            for obj in TABLE1_OBJECTS for strategy in TABLE1_STRATEGIES for i in range(trials)]


def run_table1(trials: int = 10, random_seed: int = 1, config=None, jobs: int = 2,
               progress=None, profile: str | None = None, engine=None, out_jsonl: str | None = None,
               resume: bool = False) -> dict:
    """Runs the comparison through the sweep engine (default: a local pool of `jobs`
    processes) and returns table1.json's content.

    config: a TOML path or a dict of the keys to set (written over the profile).
    progress: True for a progress bar, or a callable called with each finished record.
    out_jsonl: stream each trial's record here (resumable with `resume`).
    """
    if trials < 1:
        raise _core.InputError(f"trials: expected at least 1, got {trials}")
    t0 = time.perf_counter()
    cfg = _config_dict(config)
    profile = sweep.check_profile(profile or cfg.get("realism", {}).get("profile") or sweep.default_profile())
    tasks = table1_tasks(trials, random_seed, cfg, profile)
    engine = engine or sweep.LocalEngine(jobs)
    res = sweep.run_sweep(tasks, out=out_jsonl, engine=engine, resume=resume, progress=progress is True,
                          label="table 1", on_record=progress if callable(progress) else None)
    result = {"trials": trials, "random_seed": random_seed, "profile": profile, "engine": engine.name,
              "wall_s": 0.0, "cells": {}}
    for obj in TABLE1_OBJECTS:
        for strategy in TABLE1_STRATEGIES:
            ts = res.trials(t for t in tasks if t["object"] == obj and t["strategy"] == strategy)
            result["cells"][f"{obj}/{strategy}"] = _table1_cell(obj, strategy, ts)
    result["wall_s"] = round(time.perf_counter() - t0, 2)
    return result


def _config_dict(config) -> dict:
    """The keys a user wrote: a TOML path's, a dict's, or none."""
    if config is None:
        return {}
    if isinstance(config, Mapping):
        load_config(config)  # the same errors as a file's
        return dict(config)
    if isinstance(config, (str, os.PathLike)):
        return sweep.read_config_file(os.fspath(config))
    raise _core.ConfigError("config: expected None, a TOML path or a dict of keys")


def _disagrees(t: Mapping) -> bool:
    """The controller's own belief differs from the truth judge's verdict."""
    o = t["outcome"]
    if "controller_agrees" in o:
        return not o["controller_agrees"]
    return bool(o["controller_manipulated"]) != sweep.is_success(t)


def _table1_cell(obj: str, strategy: str, ts: list[dict]) -> dict:
    s = sweep.summarize(ts)
    reasons: dict[str, int] = {}
    for t in ts:
        if not sweep.is_success(t):
            o = t["outcome"]
            key = f"{o['failed_phase'] or 'judged'}: {o['failure'] or o.get('reason') or o['result']}"
            if o.get("reason") and o.get("failure"):
                key += f" (judge: {o['reason']})"
            reasons[key] = reasons.get(key, 0) + 1
    margins = [min(f["range_margin_min_mm"] for f in t["fingers"]) for t in ts if t["outcome"]["picked_up"]]
    pg, pm = PAPER_TABLE1[obj][strategy]
    disagree = sum(_disagrees(t) for t in ts)
    return {
        "object": obj, "strategy": strategy, "trials": len(ts),
        "grasping_failures": s["grasping_failures"], "manipulation_failures": s["manipulation_failures"],
        "successes": s["successes"],
        "paper_grasping_failures": pg, "paper_manipulation_failures": pm,
        "grasping_failure_interval_95": s["grasping_failure_interval_95"],
        "manipulation_failure_interval_95": s["manipulation_failure_interval_95"],
        "success_interval_95": s["success_interval_95"],
        "paper_grasping_failure_interval_95": sweep.interval(pg, 10),
        "paper_manipulation_failure_interval_95": sweep.interval(pm, 10),
        "controller_disagrees": disagree,
        "median_min_range_margin_mm": float(np.median(margins)) if margins else None,
        "failure_reasons": reasons,
        "per_trial": ts,
    }


def _pct(iv) -> str:
    return f"{100 * iv[0]:.0f}-{100 * iv[1]:.0f} %"


def table1_markdown(res: dict) -> str:
    """The table in the paper's layout, measured (with its 95 % Wilson interval) beside the
    paper's numbers."""
    n = res["trials"]
    c = res["cells"]
    lines = [
        f"Failures in {n} trials per cell, profile `{res.get('profile', 'ideal')}`, measured in simulation "
        f"[95 % Wilson interval of the rate]; the paper's, of 10 trials, in brackets",
        "",
        "| | Tactile: grasping | Tactile: manipulation | Vision: grasping | Vision: manipulation |",
        "|---|---|---|---|---|",
    ]
    for obj in TABLE1_OBJECTS:
        row = [obj.capitalize()]
        for strategy in TABLE1_STRATEGIES:
            cell = c[f"{obj}/{strategy}"]
            for kind in ("grasping", "manipulation"):
                iv = cell.get(f"{kind}_failure_interval_95")
                ivs = f" [{_pct(iv)}]" if iv else ""
                row.append(f"{cell[f'{kind}_failures']}{ivs} ({cell[f'paper_{kind}_failures']})")
        lines.append("| " + " | ".join(row) + " |")
    lines.append("")
    lines.append("The paper's 10 trials per cell give intervals as wide: 0 of 10 is 0-28 %, 2 of 10 6-51 %, "
                 "4 of 10 17-69 %, 10 of 10 72-100 %.")
    lines.append("")
    lines.append("Median of each trial's smallest fingertip range margin during manipulation (mm):")
    lines.append("")
    for obj in TABLE1_OBJECTS:
        parts = []
        for strategy in TABLE1_STRATEGIES:
            m = c[f"{obj}/{strategy}"]["median_min_range_margin_mm"]
            parts.append(f"{strategy} {'-' if m is None else f'{m:.1f}'}")
        lines.append(f"- {obj}: " + ", ".join(parts))
    dis = [(k, cell.get("controller_disagrees", 0)) for k, cell in c.items()]
    lines.append("")
    lines.append("Trials where the controller's belief (manipulation completed) differs from the truth judge's "
                 "verdict: " + ", ".join(f"{k} {d}" for k, d in dis))
    reasons = [(k, cell["failure_reasons"]) for k, cell in c.items() if cell["failure_reasons"]]
    if reasons:
        lines.append("")
        lines.append("Failures by reason:")
        lines.append("")
        for k, r in reasons:
            lines.append(f"- {k}: " + "; ".join(f"{why} x{cnt}" for why, cnt in sorted(r.items())))
    lines.append("")
    lines.append(f"({res['wall_s']:.0f} s wall time, random seed {res['random_seed']})")
    return "\n".join(lines) + "\n"


def table1_text(res: dict) -> str:
    """The table as the paper prints it, measured [95 % interval] and paper side by side."""
    c = res["cells"]
    w = 22
    head = f"{'':10}{'Tactile-based Grasp':^{2 * w}}{'Vision-based Grasp':^{2 * w}}"
    sub = f"{'':10}" + "".join(f"{h:^{w}}" for h in ("Grasping", "Manipulation") * 2)
    rows = [f"Failures in {res['trials']} trials, profile {res.get('profile', 'ideal')}: "
            f"measured [95 % interval] (paper, of 10)", head, sub]
    for obj in TABLE1_OBJECTS:
        r = f"{obj.capitalize():10}"
        for strategy in TABLE1_STRATEGIES:
            cell = c[f"{obj}/{strategy}"]
            for kind in ("grasping", "manipulation"):
                iv = cell.get(f"{kind}_failure_interval_95")
                txt = f"{cell[f'{kind}_failures']}" + (f" [{_pct(iv)}]" if iv else "")
                txt += f" ({cell[f'paper_{kind}_failures']})"
                r += f"{txt:^{w}}"
        rows.append(r)
    return "\n".join(rows) + "\n"


def write_table1(res: dict, outdir: str) -> list[str]:
    os.makedirs(outdir, exist_ok=True)
    md = os.path.join(outdir, "table1.md")
    js = os.path.join(outdir, "table1.json")
    write_text_atomic(md, "# Table 1 in simulation\n\n" + table1_markdown(res))
    write_json_atomic(js, res)
    return [md, js]


def execution_figure(trial: Trial, path: str, title: str = "") -> None:
    """Three panels from the simulated camera: the initial scene with the segmented
    contour and planned trajectories, the final fingertip positions, the object picked up."""
    from .figures import _pyplot, _save

    plt = _pyplot()
    r = trial.report
    fig, axes = plt.subplots(1, 3, figsize=(12.0, 3.4), layout="constrained")
    panels = [(r.frame_initial, "initial position, contour, trajectories"),
              (r.frame_grasped, "final fingertip positions"),
              (r.frame_lifted, "object picked up")]
    colours = ["tab:red", "tab:blue", "tab:green", "tab:orange"]
    for k, (ax, (img, sub)) in enumerate(zip(axes, panels)):
        ax.set_axis_off()
        ax.set_title(sub, fontsize=9)
        if img is None:
            ax.text(0.5, 0.5, "(not reached)", ha="center", va="center", transform=ax.transAxes)
            continue
        ax.imshow(img, cmap="gray", vmin=0, vmax=255)
        if k == 0 and r.plan is not None:
            pr = r.plan
            pts = np.asarray(pr.contour.points)
            ax.plot(np.r_[pts[:, 0], pts[:1, 0]], np.r_[pts[:, 1], pts[:1, 1]], "-", color="yellow", lw=1.0)
            for i, tr in enumerate(pr.trajectories):
                tp = np.asarray(tr.points)
                if len(tp):
                    ax.plot(tp[:, 0], tp[:, 1], "-", color=colours[i], lw=1.2)
            c = np.asarray(pr.grasp.contacts)
            ax.plot(c[:, 0], c[:, 1], "o", ms=4, mfc="white", mec="black")
        ax.set_xlim(0, img.shape[1])
        ax.set_ylim(img.shape[0], 0)
    fig.suptitle(f"{title or trial.object_name}: {trial.result}", fontsize=11)
    _save(fig, path, 100)


def run_figures(outdir: str, objects: list[str] | None = None, random_seed: int = 1, config=None,
                progress: Callable[[Trial], None] | None = None, profile: str | None = None) -> list[dict]:
    os.makedirs(outdir, exist_ok=True)
    cfg = _config_dict(config)
    profile = sweep.check_profile(profile or cfg.get("realism", {}).get("profile") or sweep.default_profile())
    effective = sweep.build_config(cfg, profile)
    rows = []
    for name in objects or list(_core.object_names()):
        (t,) = simulate(name, strategy="vision", trials=1, random_seed=random_seed, config=effective,
                        keep_frames=True, progress=progress)
        path = os.path.join(outdir, f"{name}_execution.png")
        execution_figure(t, path, title=name)
        rows.append({"object": name, "result": t.result, "figure": path,
                     "failure": t.report.failure or None})
    return rows


# ---- robustness: success against one source of uncertainty at a time

#: The model-error keys of [realism] scaled together by the model_error axis.
MODEL_KEYS = ("model_link_error", "model_base_error_mm", "model_zero_error_deg", "model_tip_radius_error_mm")
#: The hand-compliance keys scaled together by the compliance axis.
COMPLIANCE_KEYS = ("tip_compliance_mm_per_n", "servo_lag_s", "backlash_deg")


def _scaled(keys):
    def over(v: float, realistic: Mapping) -> dict:
        return {"realism": {k: float(v) * float(realistic["realism"][k]) for k in keys}}

    def at(profile: Mapping, realistic: Mapping) -> float:
        r = float(realistic["realism"][keys[0]])
        return float(profile["realism"][keys[0]]) / r if r else 0.0

    return over, at


def _key(section: str, key: str, also=None):
    def over(v: float, realistic: Mapping) -> dict:
        d = {key: float(v)}
        if also:
            d.update({k: f(float(v)) for k, f in also.items()})
        return {section: d}

    def at(profile: Mapping, realistic: Mapping) -> float:
        return float(profile[section][key])

    return over, at


def _friction():
    def over(v: float, realistic: Mapping) -> dict:
        return {"realism": {"fingertip_friction_min": float(v), "fingertip_friction_max": float(v)}}

    def at(profile: Mapping, realistic: Mapping) -> float:  # the middle of the profile's range
        r = profile["realism"]
        lo, hi = float(r["fingertip_friction_min"]), float(r["fingertip_friction_max"])
        if lo == hi == 0:  # the object's own friction (docs/objects.md)
            own = profile.get("simulation", {}).get("object_friction")
            return float(own) if own is not None else PAPER_OBJECT_FRICTION
        return 0.5 * (lo + hi)

    return over, at


#: The paper objects' fingertip friction (docs/objects.md), the ideal world's.
PAPER_OBJECT_FRICTION = 0.8

#: The robustness axes, in ONE table: name -> (values swept, unit, what a value sets, (overrides, value of a profile)).
#: Every axis starts at the ideal world's value and goes beyond `harsh`'s; all other values
#: stay at the base profile's (realistic by default).
ROBUSTNESS_AXES: dict[str, tuple] = {
    "camera_tilt": ((0.0, 5.0, 10.0, 20.0, 30.0), "deg",
                    "camera.tilt_max_deg = v (optical axis drawn up to v off vertical)",
                    _key("camera", "tilt_max_deg")),
    "model_error": ((0.0, 0.5, 1.0, 2.0, 3.0), "x realistic",
                    "model_link_error, model_base_error_mm, model_zero_error_deg, model_tip_radius_error_mm "
                    "= v x realistic's", _scaled(MODEL_KEYS)),
    "compliance": ((0.0, 0.5, 1.0, 2.0, 4.0), "x realistic",
                   "tip_compliance_mm_per_n, servo_lag_s, backlash_deg = v x realistic's", _scaled(COMPLIANCE_KEYS)),
    "tactile_noise": ((0.0, 0.01, 0.02, 0.05, 0.1), "N",
                      "realism.tactile_noise_n = v, realism.tactile_dead_zone_n = 2 v",
                      _key("realism", "tactile_noise_n", {"tactile_dead_zone_n": lambda v: 2.0 * v})),
    "friction": ((1.0, 0.8, 0.6, 0.4, 0.25), "mu",
                 "realism.fingertip_friction_min = fingertip_friction_max = v", _friction()),
    "com_offset": ((0.0, 0.05, 0.1, 0.2, 0.3), "of the object's size", "realism.com_offset = v",
                   _key("realism", "com_offset")),
}
#: The objects of the robustness sweep: Table 1's two, the circle (no corner to lock a
#: fingertip against: the grasp holds by friction alone) and the cross (the lowest planned Q
#: of the nine, concave, its fingertips close to re-entrant corners).
ROBUSTNESS_OBJECTS = ("hexagon", "triangle", "circle", "cross")
#: Trials per (axis value, object, strategy) by default: about 30 minutes here (README).
ROBUSTNESS_TRIALS = 10


def _profile_dict(profile: str) -> dict:
    return config_to_dict(sweep.build_config({}, profile))


def robustness_tasks(axes=None, trials: int = ROBUSTNESS_TRIALS, random_seed: int = 1, config=None,
                     profile: str | None = None, objects=ROBUSTNESS_OBJECTS, values=None):
    """The sweep: [(axis, value, [tasks])]. values: {axis: [values]} to replace an axis's."""
    cfg = _config_dict(config)
    profile = sweep.check_profile(profile or cfg.get("realism", {}).get("profile") or sweep.default_profile())
    axes = list(axes or ROBUSTNESS_AXES)
    unknown = [a for a in axes if a not in ROBUSTNESS_AXES]
    if unknown:
        raise _core.InputError(f"axes: unknown axis {', '.join(unknown)} (known: {', '.join(ROBUSTNESS_AXES)})")
    if trials < 1:
        raise _core.InputError(f"trials: expected at least 1, got {trials}")
    random_seed = check_random_seed(random_seed, trials)
    base = _profile_dict(profile)
    out = []
    for axis in axes:
        vals, _, _, (over, _) = ROBUSTNESS_AXES[axis]
        vals = list((values or {}).get(axis, vals))
        for v in vals:
            try:
                ov = over(v, base)
            except KeyError as e:
                raise _core.ConfigError(f"axes: {axis} needs the key {e} that this build's configuration "
                                        f"does not have") from None
            c = sweep.merge(cfg, ov)
            tasks = [sweep.make_task(obj, strategy, trial_seed(random_seed, i), profile=profile, config=c,
                                     index=i, random_seed=random_seed)
                     for obj in objects for strategy in TABLE1_STRATEGIES for i in range(trials)]
            out.append((axis, float(v), tasks))
    return profile, out


def run_robustness(axes=None, trials: int = ROBUSTNESS_TRIALS, random_seed: int = 1, config=None,
                   profile: str | None = None, engine=None, out_jsonl: str | None = None,
                   resume: bool = False, progress=None, objects=ROBUSTNESS_OBJECTS, values=None) -> dict:
    """Runs the robustness sweep; returns robustness.json's content."""
    t0 = time.perf_counter()
    profile, plan = robustness_tasks(axes, trials, random_seed, config, profile, objects, values)
    engine = engine or sweep.LocalEngine(2)
    every = [t for _, _, ts in plan for t in ts]
    res = sweep.run_sweep(every, out=out_jsonl, engine=engine, resume=resume, progress=progress is True,
                          label="robustness", on_record=progress if callable(progress) else None, keep_errors=True)
    profiles = {p: _profile_dict(p) for p in sweep.PROFILES} if sweep.profiles_supported() else {}
    base = profiles.get(profile) or _profile_dict(profile)
    result = {"profile": profile, "trials_per_point": trials, "objects": list(objects),
              "strategies": list(TABLE1_STRATEGIES), "random_seed": random_seed, "engine": engine.name,
              "trials_run": res.ran, "trials_resumed": res.resumed, "wall_s": 0.0, "axes": {}}
    for axis in dict.fromkeys(a for a, _, _ in plan):
        _, unit, doc, (_, at) = ROBUSTNESS_AXES[axis]
        points = [(v, ts) for a, v, ts in plan if a == axis]
        pv = {}
        for p, d in profiles.items():
            try:
                pv[p] = round(at(d, base), 6)
            except KeyError:
                pass
        entry = {"values": [v for v, _ in points], "unit": unit, "sets": doc, "profile_values": pv,
                 "strategies": {}}
        for strategy in TABLE1_STRATEGIES:
            cols: dict[str, list] = {k: [] for k in ("trials", "successes", "grasping_failures",
                                                     "manipulation_failures", "success_rate",
                                                     "success_interval_95", "grasping_failure_interval_95",
                                                     "manipulation_failure_interval_95")}
            per_object: dict[str, list] = {o: [] for o in objects}
            disagree: list[int] = []
            for _, ts in points:
                mine = [t for t in ts if t["strategy"] == strategy]
                got = res.trials(mine)
                s = sweep.summarize(got)
                for k in cols:
                    cols[k].append(s[k])
                disagree.append(sum(_disagrees(t) for t in got))
                for o in objects:
                    so = sweep.summarize(res.trials(t for t in mine if t["object"] == o))
                    per_object[o].append(so["successes"])
            entry["strategies"][strategy] = cols | {"successes_per_object": per_object,
                                                    "controller_disagrees": disagree}
        result["axes"][axis] = entry
    result["wall_s"] = round(time.perf_counter() - t0, 2)
    return result


def robustness_figure(axis: str, entry: Mapping, path: str) -> None:
    """Success rate against the axis value, both strategies, 95 % Wilson intervals drawn;
    dotted lines mark the profiles' values."""
    from .figures import _pyplot, _save

    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(5.6, 3.8), layout="constrained")
    x = np.asarray(entry["values"], dtype=float)
    span = (x.max() - x.min()) or 1.0
    style = {"vision": ("tab:blue", "o", -0.006), "tactile": ("tab:red", "s", 0.006)}
    for strategy, col in entry["strategies"].items():
        colour, marker, dx = style.get(strategy, ("black", "^", 0.0))
        rate = np.asarray([np.nan if r is None else r for r in col["success_rate"]], dtype=float)
        iv = np.asarray(col["success_interval_95"], dtype=float)
        xs = x + dx * span
        ax.errorbar(xs, rate, yerr=[rate - iv[:, 0], iv[:, 1] - rate], color=colour, marker=marker, capsize=3,
                    lw=1.4, label=f"{strategy} (held)")
        g = np.asarray(col["grasping_failures"], dtype=float) / np.maximum(1, np.asarray(col["trials"]))
        ax.plot(xs, 1.0 - g, ls=":", color=colour, lw=1.0, alpha=0.8, label=f"{strategy} (picked up)")
    for p, v in entry.get("profile_values", {}).items():
        ax.axvline(v, color="grey", ls="--", lw=0.8)
        ax.text(v, 1.04, p, rotation=0, ha="center", va="bottom", fontsize=7, color="dimgrey")
    ax.set_ylim(-0.03, 1.1)
    ax.set_xlabel(f"{axis} ({entry['unit']})")
    ax.set_ylabel("success rate (95 % Wilson interval)")
    n = entry["strategies"][next(iter(entry["strategies"]))]["trials"]
    count = f"{min(n)}" if min(n) == max(n) else f"{min(n)}-{max(n)}"
    ax.set_title(f"{axis}: {count} trials per point and strategy", fontsize=10)
    ax.legend(fontsize=7, loc="lower left")
    ax.grid(alpha=0.3)
    _save(fig, path, 110)


def write_robustness(res: dict, outdir: str) -> list[str]:
    os.makedirs(outdir, exist_ok=True)
    js = os.path.join(outdir, "robustness.json")
    write_json_atomic(js, res)
    paths = [js]
    for axis, entry in res["axes"].items():
        p = os.path.join(outdir, f"robustness_{axis}.png")
        robustness_figure(axis, entry, p)
        paths.append(p)
    return paths


def robustness_text(res: dict) -> str:
    rows = [f"Robustness, profile {res['profile']}: held through manipulation / trials "
            f"({res['trials_per_point']} per object and point on {', '.join(res['objects'])})"]
    for axis, e in res["axes"].items():
        rows.append(f"{axis} ({e['unit']}):")
        for i, v in enumerate(e["values"]):
            parts = []
            for strategy, col in e["strategies"].items():
                iv = col["success_interval_95"][i]
                parts.append(f"{strategy} {col['successes'][i]}/{col['trials'][i]} [{_pct(iv)}] "
                             f"(grasp fail {col['grasping_failures'][i]}, "
                             f"manip fail {col['manipulation_failures'][i]})")
            rows.append(f"  {v:g}: " + "   ".join(parts))
    return "\n".join(rows) + "\n"
