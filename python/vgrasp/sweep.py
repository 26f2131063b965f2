"""Sweeps of independent simulated trials, on this machine or on a Ray cluster.

A trial is a pure function of its task -- (object, strategy, seed, profile, configuration)
-> one result record -- so trials can run anywhere, in any order, and a sweep is just a
list of tasks::

    from vgrasp import sweep
    tasks = [sweep.make_task("hexagon", "vision", seed=s, profile="realistic") for s in range(100)]
    res = sweep.run_sweep(tasks, out="trials.jsonl", engine=sweep.LocalEngine(jobs=2))
    print(res.counts())

Results stream to a JSON-lines file (one record per line) as they finish; a rerun with
``resume=True`` skips the tasks whose key (object, strategy, seed, profile, hash of the
effective configuration) is already in the file. Ctrl-C ends a sweep between two lines, so
the file always holds whole records.

Engines: :class:`LocalEngine` (a process pool; the default) and :class:`RayEngine` (Ray,
``pip install .[cluster]``; joins a cluster at ``address`` or starts a local one). The same
task gives the byte-identical record (less its ``wall`` part: wall time and worker) on
either engine and with any number of workers.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import multiprocessing
import os
import signal
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence

from . import _core
from .config import config_to_dict, load_config

#: Version of the record layout written to the JSON-lines file.
RECORD_VERSION = 1
PROFILES = ("ideal", "realistic", "harsh")


# ---- configuration and profiles


def profiles_supported() -> bool:
    """True when the core has realism profiles (a ``[realism]`` section)."""
    return "realism" in config_to_dict(_core.Config())


def default_profile() -> str:
    """``realistic`` (the documented default), or ``ideal`` on a core without profiles
    (whose simulated world is the ideal one)."""
    return "realistic" if profiles_supported() else "ideal"


def check_profile(profile: str) -> str:
    if profile not in PROFILES:
        raise _core.ConfigError(f"profile: expected one of {', '.join(PROFILES)}, got '{profile}'")
    if profile != "ideal" and not profiles_supported():
        raise _core.ConfigError(f"profile: this build of vgrasp has no realism profiles, only 'ideal' "
                                f"(got '{profile}')")
    return profile


def merge(base: Mapping, over: Mapping) -> dict:
    """``base`` with ``over``'s keys written over it (nested tables merged key by key)."""
    out = copy.deepcopy(dict(base))
    for k, v in over.items():
        if isinstance(v, Mapping) and isinstance(out.get(k), Mapping):
            out[k] = merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def read_config_file(path: str | None) -> dict:
    """The keys written in a TOML file, as a dict (validated by the core first, so errors name
    the key). Only the written keys: a profile's values are not overwritten by defaults."""
    if path is None:
        return {}
    _core.Config.load(os.fspath(path))  # raises ConfigError naming the file and key
    try:
        import tomllib  # Python >= 3.11
    except ModuleNotFoundError:  # pragma: no cover
        import tomli as tomllib  # type: ignore[no-redef]
    with open(path, "rb") as f:
        return tomllib.load(f)


def build_config(config: Mapping, profile: str):
    """The effective ``Config`` of a task: the profile first, then the written keys."""
    check_profile(profile)
    d = dict(config)
    if profiles_supported():
        d = merge(d, {"realism": {"profile": profile}})
    return load_config(d)


_HASHES: dict[str, str] = {}


def config_hash(config: Mapping, profile: str) -> str:
    """16 hex digits of SHA-256 over the effective configuration (TOML), so two ways of
    writing the same configuration share trials."""
    memo = json.dumps([config, profile], sort_keys=True)
    h = _HASHES.get(memo)
    if h is None:
        text = build_config(config, profile).to_toml()
        h = hashlib.sha256(text.encode()).hexdigest()[:16]
        _HASHES[memo] = h
    return h


# ---- tasks and the trial function


def make_task(obj, strategy: str, seed: int, profile: str | None = None, config: Mapping | None = None,
              index: int = 0, random_seed: int = 0, offset_mm: float = 8.0) -> dict:
    """One trial to run. ``obj``: a paper object's name, an outline file (mm) or N x 2 points
    (mm); ``seed``: the trial's own seed (placement, camera, noise, realism draws)."""
    from .outline import read_outline
    from .simulate import STRATEGIES

    if strategy not in STRATEGIES:
        raise _core.InputError(f"strategy: expected one of {', '.join(STRATEGIES)}, got '{strategy}'")
    profile = check_profile(profile or default_profile())
    config = dict(config or {})
    outline = None
    if isinstance(obj, str) and obj in _core.object_names():
        name = obj
    else:
        if isinstance(obj, (str, os.PathLike)):
            path = os.fspath(obj)
            if not os.path.exists(path):
                raise _core.InputError(f"object: '{path}' is neither a paper object "
                                       f"({', '.join(_core.object_names())}) nor an outline file")
            pts, base = read_outline(path), os.path.splitext(os.path.basename(path))[0]
        else:
            pts, base = obj, "outline"
        outline = [[float(x), float(y)] for x, y in pts]
        digest = hashlib.sha256(json.dumps(outline).encode()).hexdigest()[:8]
        name = f"{base}@{digest}"
    return {"object": name, "outline_mm": outline, "strategy": strategy, "seed": int(seed), "profile": profile,
            "config": config, "config_hash": config_hash(config, profile), "index": int(index),
            "random_seed": int(random_seed), "offset_mm": float(offset_mm)}


def task_key(task: Mapping) -> tuple:
    """What identifies a trial: (object, strategy, seed, profile, configuration hash)."""
    return (task["object"], task["strategy"], int(task["seed"]), task["profile"], task["config_hash"])


def record_key(rec: Mapping) -> tuple:
    k = rec["key"]
    return (k["object"], k["strategy"], int(k["seed"]), k["profile"], k["config_hash"])


def run_task(task: Mapping) -> dict:
    """Runs one trial. Pure: the record (less ``wall``) depends on the task alone.

    Returns {"version", "key", "trial": the trial's JSON (as `vgrasp simulate --json`, without
    the plan and the wall-clock timing), "wall": {"wall_s", "real_time_factor", "pid"}}, or
    {"error": {"type", "message"}, "key"} when the trial raised. ``wall`` holds what depends on
    the machine: the trial's wall and CPU time, its real-time factor, the worker's process id.
    """
    import time

    from .simulate import Trial, _spec_for

    key = dict(zip(("object", "strategy", "seed", "profile", "config_hash"), task_key(task)))
    c0 = time.process_time()
    try:
        cfg = build_config(task["config"], task["profile"])
        obj = task["object"] if task["outline_mm"] is None else task["outline_mm"]
        spec, _ = _spec_for(obj, task["strategy"], int(task["seed"]), float(task["offset_mm"]))
        outcome = _core.run_trial(spec, cfg)
        t = Trial(outcome, cfg, index=int(task["index"]), random_seed=int(task["random_seed"]),
                  object_name=task["object"])
        d = t.to_dict()
    except Exception as e:  # noqa: BLE001  (sent back whole: pybind's exceptions do not pickle)
        return {"version": RECORD_VERSION, "key": key,
                "error": {"type": type(e).__name__, "message": (str(e).strip().splitlines() or [""])[0]}}
    d["plan"] = None
    timing = d.pop("timing")
    d["timing"] = {"sim_s": timing["sim_s"]}
    d.setdefault("profile", task["profile"])
    return {"version": RECORD_VERSION, "key": key, "trial": d,
            "wall": {"wall_s": timing["wall_s"], "real_time_factor": timing["real_time_factor"],
                     "cpu_s": round(time.process_time() - c0, 3), "pid": os.getpid()}}


def full_trial(rec: Mapping) -> dict:
    """A record's trial dict with its wall-clock timing back in ``timing``. A trial that could
    not run (an error record, kept by ``run_sweep(keep_errors=True)``) reads as a grasping
    failure whose reason is the error."""
    if "trial" not in rec:
        err = rec["error"]
        why = f"{err['type']}: {err['message']}"
        return {"object": rec["key"]["object"], "strategy": rec["key"]["strategy"], "profile": rec["key"]["profile"],
                "error": dict(err), "fingers": [],
                "outcome": {"result": "grasping failure", "picked_up": False, "held_through_manipulation": False,
                            "reason": f"could not run: {why}", "controller_agrees": True,
                            "controller_grasped": False, "controller_manipulated": False,
                            "failed_phase": "setup", "failure": why}}
    d = dict(rec["trial"])
    w = rec.get("wall") or {}
    d["timing"] = dict(d.get("timing") or {}) | {k: w[k] for k in ("wall_s", "real_time_factor") if k in w}
    return d


def canonical(rec: Mapping) -> str:
    """The deterministic part of a record as canonical JSON (what must not depend on where
    or with how many workers the trial ran)."""
    return json.dumps({"key": rec["key"], "trial": rec.get("trial"), "error": rec.get("error")},
                      sort_keys=True, allow_nan=False)


def _raise_error(rec: Mapping) -> None:
    err = rec["error"]
    kind = {"InputError": _core.InputError, "ConfigError": _core.ConfigError}.get(err["type"], _core.Error)
    k = rec["key"]
    raise kind(f"trial {k['object']}/{k['strategy']}/seed {k['seed']}: {err['type']}: {err['message']}")


# ---- engines


def _worker_init() -> None:
    # Ctrl-C is the parent's to handle: it stops the pool; a worker must not die half-way on its own.
    signal.signal(signal.SIGINT, signal.SIG_IGN)


class LocalEngine:
    """A pool of ``jobs`` worker processes on this machine (``jobs=1``: in this process)."""

    name = "local"

    def __init__(self, jobs: int = 2):
        if int(jobs) < 1:
            raise _core.InputError(f"jobs: expected at least 1, got {jobs}")
        self.jobs = int(jobs)

    @property
    def workers(self) -> int:
        return self.jobs

    def run(self, tasks: Sequence[Mapping]) -> Iterator[dict]:
        if self.jobs == 1 or len(tasks) <= 1:
            for t in tasks:
                yield run_task(t)
            return
        ctx = multiprocessing.get_context("forkserver")
        pool = ctx.Pool(min(self.jobs, len(tasks)), initializer=_worker_init)
        ok = False
        try:
            yield from pool.imap_unordered(run_task, tasks, chunksize=1)
            ok = True
        finally:
            if ok:
                pool.close()
            else:  # interrupted, or the consumer stopped early: running trials are abandoned
                pool.terminate()
            pool.join()


class RayEngine:
    """Ray tasks, at most ``workers`` in flight (default: the cluster's CPUs).

    address: join this running cluster ("auto", "ray://host:10001", "host:6379"); without it a
    local instance is started with ``workers`` CPUs (or this machine's) and shut down after
    the sweep. When Ray is already initialised in this process (tests), it is used as is.
    """

    name = "ray"

    def __init__(self, address: str | None = None, workers: int | None = None):
        try:
            import ray  # noqa: F401
        except ImportError:
            raise _core.InputError("engine ray: Ray is not installed (pip install 'vgrasp[cluster]')") from None
        if workers is not None and int(workers) < 1:
            raise _core.InputError(f"workers: expected at least 1, got {workers}")
        self.address = address
        self._workers = None if workers is None else int(workers)

    @property
    def workers(self) -> int:
        import ray

        if self._workers is not None:
            return self._workers
        return int(ray.cluster_resources().get("CPU", 1)) if ray.is_initialized() else (os.cpu_count() or 1)

    def run(self, tasks: Sequence[Mapping]) -> Iterator[dict]:
        import ray

        started = False
        if not ray.is_initialized():
            if self.address:
                ray.init(address=self.address, log_to_driver=False)
            else:
                ray.init(num_cpus=self._workers or os.cpu_count() or 1, include_dashboard=False,
                         log_to_driver=False)
            started = True
        remote = ray.remote(num_cpus=1, max_retries=0)(run_task)
        window = max(1, self.workers)
        todo = list(tasks)
        pending: list = []
        try:
            while todo or pending:
                while todo and len(pending) < window:
                    pending.append(remote.remote(todo.pop(0)))
                done, pending = ray.wait(pending, num_returns=1)
                yield ray.get(done[0])
        finally:
            for ref in pending:
                ray.cancel(ref, force=True)
            if started:
                ray.shutdown()


def make_engine(name: str = "local", jobs: int = 2, address: str | None = None):
    if name == "local":
        if address:
            raise _core.InputError("address: goes with the ray engine (--engine ray)")
        return LocalEngine(jobs)
    if name == "ray":
        return RayEngine(address=address, workers=None if address else jobs)
    raise _core.InputError(f"engine: expected local or ray, got '{name}'")


# ---- the results file


def read_results(path: str, repair: bool = False) -> list[dict]:
    """The records of a JSON-lines results file. A last line cut short (the process was
    killed while writing it) is dropped -- and cut off the file with ``repair`` -- any other
    bad line is an InputError naming it."""
    if not os.path.exists(path):
        return []
    with open(path, "rb") as f:
        data = f.read()
    recs: list[dict] = []
    good_end = 0
    pos = 0
    lineno = 0
    while pos < len(data):
        nl = data.find(b"\n", pos)
        end = len(data) if nl < 0 else nl
        lineno += 1
        line = data[pos:end]
        try:
            rec = json.loads(line) if line.strip() else None
            if rec is not None and not (isinstance(rec, dict) and "key" in rec):
                raise ValueError("not a trial record")
            if rec is not None:
                record_key(rec)
        except (ValueError, KeyError, TypeError):
            if nl < 0:  # the last line, unfinished
                break
            raise _core.InputError(f"{path}: line {lineno} is not a trial record") from None
        if nl < 0:  # a complete record without its newline: keep it, finish the line
            if rec is not None:
                recs.append(rec)
            good_end = -1
            break
        if rec is not None:
            recs.append(rec)
        good_end = nl + 1
        pos = nl + 1
    if repair:
        if good_end == -1:
            with open(path, "ab") as f:
                f.write(b"\n")
        elif good_end < len(data):
            with open(path, "r+b") as f:
                f.truncate(good_end)
    return recs


def is_success(trial: Mapping) -> bool:
    o = trial["outcome"]
    return bool(o["picked_up"]) and bool(o["held_through_manipulation"])


class SweepResult:
    """What a sweep produced: every record by key (resumed ones included)."""

    def __init__(self, records: dict[tuple, dict], ran: int, resumed: int, wall_s: float):
        self.records = records
        self.ran = ran
        self.resumed = resumed
        self.wall_s = wall_s

    def trials(self, tasks: Iterable[Mapping]) -> list[dict]:
        """The trial dicts of these tasks, in the tasks' order, with their wall-clock timing
        put back (the JSON of `vgrasp simulate --json`, less the plan)."""
        return [full_trial(self.records[task_key(t)]) for t in tasks]

    def counts(self) -> dict[str, dict[str, int]]:
        out: dict[str, dict[str, int]] = {}
        for rec in self.records.values():
            c = out.setdefault(rec["key"]["strategy"], {"trials": 0, "successes": 0})
            c["trials"] += 1
            c["successes"] += is_success(full_trial(rec))
        return out


def _rates(counts: Mapping[str, Mapping[str, int]]) -> str:
    return "  ".join(f"{s} {c['successes']}/{c['trials']} ok" for s, c in sorted(counts.items()))


def run_sweep(tasks: Sequence[Mapping], out: str | None = None, engine=None, resume: bool = False,
              progress: bool = False, label: str = "sweep",
              on_record: Callable[[dict], None] | None = None, keep_errors: bool = False) -> SweepResult:
    """Runs every task not already done; streams each record to ``out`` (JSON lines) as it
    finishes. Without ``resume`` an existing non-empty ``out`` is refused (nothing already
    written is overwritten). A trial that raised stops the sweep with its error (the records
    before it stay in the file) -- or, with ``keep_errors``, is written and counted as a
    grasping failure (a world drawn so far off that the controller cannot even start).
    KeyboardInterrupt stops it between two records and is
    re-raised; the file is complete up to there."""
    import time

    engine = engine or LocalEngine()
    t0 = time.perf_counter()
    unique: dict[tuple, Mapping] = {}
    for t in tasks:
        unique.setdefault(task_key(t), t)
    records: dict[tuple, dict] = {}
    if out is not None:
        d = os.path.dirname(os.path.abspath(out))
        if not os.path.isdir(d):
            raise _core.InputError(f"cannot write '{out}': the folder '{d}' does not exist")
        if os.path.isdir(out):
            raise _core.InputError(f"cannot write '{out}': it is a folder")
        if os.path.exists(out) and os.path.getsize(out) > 0:
            if not resume:
                raise _core.InputError(f"'{out}' already holds results: resume it (--resume) or remove it")
            for rec in read_results(out, repair=True):
                if "trial" in rec or keep_errors:  # errors are retried unless kept
                    records[record_key(rec)] = rec
    resumed = sum(k in records for k in unique)
    todo = [t for k, t in unique.items() if k not in records]
    bar = None
    if progress:
        import sys

        from tqdm import tqdm

        bar = tqdm(total=len(unique), initial=resumed, desc=label, unit="trial", file=sys.stderr, disable=None,
                   leave=False, dynamic_ncols=True)
        mine = {k: records[k] for k in unique if k in records}
        if mine:
            bar.set_postfix_str(_rates(SweepResult(mine, 0, 0, 0).counts()))
    f = open(out, "a", encoding="utf-8") if out is not None else None
    ran = 0
    counts = SweepResult({k: records[k] for k in unique if k in records}, 0, 0, 0).counts()
    gen = engine.run(todo) if todo else iter(())
    try:
        for rec in gen:
            if "error" in rec and not keep_errors:
                _raise_error(rec)
            line = json.dumps(rec, sort_keys=True, allow_nan=False)
            if f is not None:
                f.write(line + "\n")
                f.flush()
            records[record_key(rec)] = rec
            ran += 1
            c = counts.setdefault(rec["key"]["strategy"], {"trials": 0, "successes": 0})
            c["trials"] += 1
            c["successes"] += is_success(full_trial(rec))
            if bar is not None:
                bar.update(1)
                bar.set_postfix_str(_rates(counts), refresh=False)
            if on_record is not None:
                on_record(rec)
    finally:
        close = getattr(gen, "close", None)
        if close is not None:
            close()
        if f is not None:
            f.close()
        if bar is not None:
            bar.close()
    mine = {k: records[k] for k in unique}
    return SweepResult(mine, ran, resumed, time.perf_counter() - t0)


# ---- statistics


def wilson(successes: int, trials: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion (95 % for the default z).
    (0, 1) for no trials."""
    n = int(trials)
    k = int(successes)
    if n <= 0:
        return (0.0, 1.0)
    if not 0 <= k <= n:
        raise ValueError(f"wilson: successes {k} outside 0..{n}")
    p = k / n
    z2 = z * z
    denom = 1.0 + z2 / n
    centre = (p + z2 / (2 * n)) / denom
    half = z / denom * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n))
    return (max(0.0, centre - half), min(1.0, centre + half))


def interval(successes: int, trials: int, ndigits: int = 4) -> list[float]:
    lo, hi = wilson(successes, trials)
    return [round(lo, ndigits), round(hi, ndigits)]


def summarize(trials: Iterable[Mapping]) -> dict:
    """Counts of a set of trial dicts: successes, grasping and manipulation failures, with
    95 % Wilson intervals of each rate."""
    ts = list(trials)
    n = len(ts)
    ok = sum(is_success(t) for t in ts)
    grasp = sum(not t["outcome"]["picked_up"] for t in ts)
    manip = n - ok - grasp
    return {"trials": n, "successes": ok, "grasping_failures": grasp, "manipulation_failures": manip,
            "success_rate": round(ok / n, 4) if n else None,
            "success_interval_95": interval(ok, n), "grasping_failure_interval_95": interval(grasp, n),
            "manipulation_failure_interval_95": interval(manip, n)}
