"""What the web server does, apart from HTTP: plans (with a bounded cache for the quality
endpoint), configuration overrides, and a bounded table of simulation jobs.

Everything here raises :class:`WebError` (with an HTTP status) or the core's
``InputError`` / ``ConfigError``, whose one-line messages are the command line's.
"""

from __future__ import annotations

import io
import math
import os
import re
import tempfile
import threading
import time
import uuid
from collections import OrderedDict
from collections.abc import Mapping
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import numpy as np

from .. import _core
from ..cli import UsageError, _parse_seed
from ..config import config_to_dict, load_config
from ..plan import Plan, grasp_dict
from ..plan import plan as plan_image

try:
    import tomllib
except ModuleNotFoundError:  # pragma: no cover  (Python < 3.11)
    import tomli as tomllib  # type: ignore[no-redef]

DEFAULT_MAX_UPLOAD_BYTES = 20 * 1024 * 1024
DEFAULT_MAX_PIXELS = 40_000_000  # the core's own limit (docs/web.md)

# Keys a request's configuration may not set: the web server reads and writes no file and
# drives no device on a client's behalf. The whole [driver] section (a hand's address, a
# log file, real-time settings) and any key, anywhere, whose name says it is a file, a
# folder, a device, an address or a key.
REFUSED_SECTIONS = ("driver",)
_REFUSED_KEY = re.compile(r"(^|_)(log|path|file|dir|folder|device|url|address|key)$")


class WebError(Exception):
    """A request the server refuses; ``status`` is the HTTP status (4xx)."""

    def __init__(self, message: str, status: int = 400):
        super().__init__(message)
        self.status = status


def _deep_merge(base: Mapping[str, Any], over: Mapping[str, Any]) -> dict:
    out = dict(base)
    for k, v in over.items():
        if isinstance(v, Mapping) and isinstance(out.get(k), Mapping):
            out[k] = _deep_merge(out[k], v)
        else:
            out[k] = v
    return out


def _refused_keys(d: Mapping[str, Any], where: str = ""):
    for k, v in d.items():
        name = f"{where}.{k}" if where else str(k)
        if not where and k in REFUSED_SECTIONS:
            if isinstance(v, Mapping) and v:
                yield from (f"{name}.{sub}" for sub in v)
            else:
                yield name
        elif _REFUSED_KEY.search(str(k)):
            yield name
        elif isinstance(v, Mapping):
            yield from _refused_keys(v, name)


def image_size_from_header(data: bytes) -> tuple[int, int] | None:
    """(width, height) read from an image's header without decoding it, or None."""
    try:
        from PIL import Image

        with Image.open(io.BytesIO(data)) as im:
            return int(im.size[0]), int(im.size[1])
    except Exception:  # noqa: BLE001  (not an image Pillow knows: the core decides)
        return None


def png_bytes(image: np.ndarray) -> bytes:
    """A uint8 grey or RGB array as PNG bytes (fast compression)."""
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(image)).save(buf, format="PNG", compress_level=1)
    return buf.getvalue()


def _safe_name(name: str) -> str:
    """An upload's file name as it may appear in a message (no folders, printable, short)."""
    base = os.path.basename((name or "").replace("\\", "/")) or "upload"
    base = "".join(c for c in base if c.isprintable() and c not in "'\"")[:80]
    return base or "upload"


class _CachedPlan:
    def __init__(self, plan: Plan, label: str):
        self.plan = plan
        self.label = label
        self.lock = threading.Lock()
        self._quality: _core.GraspQuality | None = None
        self.nbytes = int(plan.image.nbytes) if plan.image is not None else 0

    def quality(self) -> _core.GraspQuality:
        with self.lock:
            if self._quality is None:
                r = self.plan.result
                self._quality = _core.GraspQuality(r.contour, r.hand, self.plan.config.quality)
            return self._quality


class PlanService:
    """Plans for the web server. Thread-safe: requests call it from worker threads."""

    def __init__(self, config_path: str | None = None, max_upload_bytes: int = DEFAULT_MAX_UPLOAD_BYTES,
                 max_pixels: int = DEFAULT_MAX_PIXELS, plan_cache: int = 64,
                 plan_cache_bytes: int = 256 * 1024 * 1024, max_parallel_plans: int = 4):
        self.config_path = config_path
        self.base_config = load_config(config_path)  # ConfigError at start-up for a bad file
        self.base_dict: dict = {}
        if config_path:
            with open(config_path, "rb") as f:
                self.base_dict = tomllib.load(f)
        self.max_upload_bytes = int(max_upload_bytes)
        self.max_pixels = int(max_pixels)
        self._cache: OrderedDict[str, _CachedPlan] = OrderedDict()
        self._cache_max = int(plan_cache)
        self._cache_bytes_max = int(plan_cache_bytes)
        self._cache_lock = threading.Lock()
        self._planning = threading.BoundedSemaphore(max_parallel_plans)
        self._objects: dict[str, tuple[np.ndarray, list]] = {}
        self._objects_lock = threading.Lock()

    # -- inputs --------------------------------------------------------------------------
    def object_image(self, name: str) -> tuple[np.ndarray, list]:
        """One of the nine objects as `vgrasp objects` writes it and `vgrasp plan` reads it
        back (the PNG decoded to grey), with its suggested click."""
        if name not in _core.object_names():
            raise WebError(f"object: unknown object '{name}' (known: {', '.join(_core.object_names())})")
        with self._objects_lock:
            if not self._objects:
                from ..objects import write_paper_objects

                with tempfile.TemporaryDirectory(prefix="vgrasp-web-") as d:
                    manifest = write_paper_objects(d)
                    for n, m in manifest.items():
                        self._objects[n] = (_core.read_image(os.path.join(d, m["image"])), list(m["seed"]))
            return self._objects[name]

    def camera_image(self, name: str, trial_seed: int) -> np.ndarray:
        """The simulated camera's first frame of a trial of a paper object (grey)."""
        if name not in _core.object_names():
            raise WebError(f"object: unknown object '{name}' (known: {', '.join(_core.object_names())})")
        from ..simulate import check_random_seed
        from ..simulate import trial_seed as seed_of

        seed = check_random_seed(trial_seed)
        spec = _core.random_trial(name, "vision", seed_of(seed, 0))
        return _core.first_camera_frame(spec, self.base_config)

    def config_for(self, toml_text: str | None) -> _core.Config:
        """The server's configuration with a request's TOML laid over it key by key."""
        if toml_text is None or not toml_text.strip():
            return self.base_config
        # The override alone first: its syntax and keys get the core's messages.
        _core.Config.from_toml(toml_text, "config")
        over = tomllib.loads(toml_text)
        refused = list(_refused_keys(over))
        if refused:
            raise WebError(f"config: {', '.join(refused)} names a file, a device or the hand's driver; the web "
                           "server does not take such keys from a request (set them in the server's --config)")
        return load_config(_deep_merge(self.base_dict, over))

    # -- planning ------------------------------------------------------------------------
    def plan(self, seed_text: str, *, object_name: str | None = None, upload: bytes | None = None,
             upload_name: str = "", camera_seed: int | None = None,
             config_text: str | None = None) -> dict:
        """The plan JSON of `vgrasp plan --include-contour` plus `plan_id`."""
        if (object_name is None) == (upload is None):
            raise WebError("plan: give either 'image' (a file) or 'object' (one of the nine objects), not both")
        if seed_text is None:
            raise WebError("plan: 'seed' (\"x,y\", image pixels) is required")
        try:
            seed = _parse_seed(seed_text)
        except UsageError as e:
            raise WebError(str(e).replace("--seed", "seed", 1)) from None
        if not all(math.isfinite(v) for v in seed):
            raise WebError(f"seed: expected two finite numbers X,Y, got '{seed_text}'")
        cfg = self.config_for(config_text)
        t0 = time.perf_counter()
        with self._planning:
            if upload is not None:
                plan, inp, label = self._plan_upload(upload, upload_name, seed, cfg)
            elif camera_seed is not None:
                img = self.camera_image(object_name, camera_seed)
                plan = plan_image(img, seed=seed, config=cfg)
                inp = {"image": None, "object": object_name, "camera": int(camera_seed), "seed": list(seed)}
                label = f"{object_name} (camera {camera_seed})"
            else:
                img, _ = self.object_image(object_name)
                plan = plan_image(img, seed=seed, config=cfg)
                inp = {"image": None, "object": object_name, "seed": list(seed)}
                label = object_name
            data = plan.to_dict(include_contour=True)
        data["input"] = inp
        data["timing_ms"]["server"] = (time.perf_counter() - t0) * 1e3
        data["plan_id"] = self._remember(plan, label)
        return data

    def _plan_upload(self, data: bytes, name: str, seed, cfg):
        shown = _safe_name(name)
        if len(data) > self.max_upload_bytes:
            raise WebError(f"image '{shown}': {len(data)} bytes is over this server's upload limit of "
                           f"{self.max_upload_bytes} bytes", status=413)
        size = image_size_from_header(data)
        if size is not None and size[0] * size[1] > self.max_pixels:
            raise WebError(f"image '{shown}': {size[0]}x{size[1]} is larger than this server's "
                           f"{self.max_pixels / 1e6:g}-megapixel limit; scale the image down", status=413)
        suffix = os.path.splitext(shown)[1][:8] if "." in shown else ""
        fd, tmp = tempfile.mkstemp(prefix="vgrasp-upload-", suffix=suffix)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
            try:
                plan = plan_image(tmp, seed=seed, config=cfg)  # what `vgrasp plan FILE` does
            except _core.InputError as e:
                raise _core.InputError(str(e).replace(tmp, shown)) from None
        finally:
            try:
                os.remove(tmp)
            except OSError:
                pass
        plan.image_path = shown
        return plan, {"image": shown, "seed": list(seed)}, shown

    def _remember(self, plan: Plan, label: str) -> str:
        pid = uuid.uuid4().hex[:16]
        entry = _CachedPlan(plan, label)
        with self._cache_lock:
            self._cache[pid] = entry
            total = sum(e.nbytes for e in self._cache.values())
            while len(self._cache) > self._cache_max or (total > self._cache_bytes_max and len(self._cache) > 1):
                _, old = self._cache.popitem(last=False)
                total -= old.nbytes
        return pid

    def cached(self, plan_id: Any) -> _CachedPlan:
        if not isinstance(plan_id, str):
            raise WebError("plan_id: expected the string a plan returned")
        with self._cache_lock:
            e = self._cache.get(plan_id)
            if e is not None:
                self._cache.move_to_end(plan_id)
        if e is None:
            raise WebError(f"plan_id: no plan '{plan_id[:40]}' (plans are kept for the last {self._cache_max} "
                           "requests; plan again)", status=404)
        return e

    def quality(self, body: Any) -> dict:
        """Q, g (and ε where the core computes it) of a cached plan's contour at four s values."""
        if not isinstance(body, dict):
            raise WebError("quality: expected a JSON object {\"plan_id\": ..., \"s\": [s0, s1, s2, s3]}")
        unknown = sorted(set(body) - {"plan_id", "s"})
        if unknown:
            raise WebError(f"quality: unknown field(s) {', '.join(unknown)} (expected plan_id and s)")
        entry = self.cached(body.get("plan_id"))
        s = body.get("s")
        if not isinstance(s, list) or len(s) != 4 or not all(
                isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in s):
            raise WebError(f"s: expected four finite numbers [s0, s1, s2, s3] (thumb first), got {str(s)[:80]}")
        s = [float(x) % 1.0 for x in s]
        e = entry.quality().evaluate(s)
        return {"plan_id": body["plan_id"], "feasible": bool(e.Q > 0), **grasp_dict(e)}

    def figure_png(self, plan_id: str) -> bytes:
        entry = self.cached(plan_id)
        from ..figures import save_plan_figure

        fd, tmp = tempfile.mkstemp(prefix="vgrasp-figure-", suffix=".png")
        os.close(fd)
        try:
            with _FIGURE_LOCK:  # pyplot is not thread-safe
                save_plan_figure(entry.plan, tmp, title=entry.label)
            with open(tmp, "rb") as f:
                return f.read()
        finally:
            try:
                os.remove(tmp)
            except OSError:
                pass

    def plan_image_png(self, plan_id: str) -> bytes:
        entry = self.cached(plan_id)
        if entry.plan.image is None:
            raise WebError("this plan has no image", status=404)
        return png_bytes(entry.plan.image)


_FIGURE_LOCK = threading.Lock()


class Job:
    def __init__(self, job_id: str, object_name: str, random_seed: int):
        self.id = job_id
        self.object_name = object_name
        self.random_seed = random_seed
        self.state = "queued"  # queued, running, done, failed
        self.error: str | None = None
        self.recording: _core.TrialRecording | None = _core.TrialRecording()  # dropped once encoded
        self.sim_time_s = 0.0
        self.trial: dict | None = None
        self.playback: dict | None = None
        self.frames_png: list = []
        self.created = time.time()

    def progress_s(self) -> float:
        rec = self.recording
        return float(rec.sim_time_s) if rec is not None else self.sim_time_s

    def to_dict(self) -> dict:
        d: dict[str, Any] = {"id": self.id, "object": self.object_name, "random_seed": self.random_seed,
                             "state": self.state,
                             "progress": {"sim_time_s": round(self.progress_s(), 3)}}
        if self.error:
            d["error"] = self.error
        if self.state == "done":
            d["trial"] = self.trial
            d["playback"] = self.playback
        return d


class JobService:
    """Simulated trials for the page, one at a time (a trial keeps a core busy for about a
    second), at most `max_jobs` kept (finished ones are forgotten oldest first) and at most
    `max_pending` waiting or running. Frames: every `frame_period_s` of simulated time at
    half size, at most `max_frames` per job, kept as PNG."""

    def __init__(self, plans: PlanService, max_jobs: int = 4, max_pending: int = 2, frame_period_s: float = 0.1,
                 frame_scale: float = 0.5, max_frames: int = 200, force_period_s: float = 0.02):
        self.plans = plans
        self.max_jobs, self.max_pending = int(max_jobs), int(max_pending)
        self.frame_period_s, self.frame_scale = float(frame_period_s), float(frame_scale)
        self.max_frames, self.force_period_s = int(max_frames), float(force_period_s)
        self._jobs: OrderedDict[str, Job] = OrderedDict()
        self._lock = threading.Lock()
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="vgrasp-sim")

    def memory_bound_bytes(self, width: int = 640, height: int = 480) -> int:
        """Frames kept in all jobs at most, raw (the PNGs are smaller)."""
        w, h = int(width * self.frame_scale + 0.5), int(height * self.frame_scale + 0.5)
        return self.max_jobs * self.max_frames * w * h

    def submit(self, body: Any) -> dict:
        from ..simulate import check_random_seed

        if not isinstance(body, dict):
            raise WebError("simulate: expected a JSON object {\"object\": NAME, \"random_seed\": N, \"config\": TOML}")
        unknown = sorted(set(body) - {"object", "random_seed", "config"})
        if unknown:
            raise WebError(f"simulate: unknown field(s) {', '.join(unknown)} (expected object, random_seed, config)")
        name = body.get("object")
        if not isinstance(name, str) or name not in _core.object_names():
            raise WebError(f"object: unknown object '{str(name)[:40]}' (known: {', '.join(_core.object_names())})")
        seed = body.get("random_seed", 1)
        if isinstance(seed, bool) or not isinstance(seed, int):
            raise WebError(f"random_seed: expected an integer, got {str(seed)[:40]}")
        seed = check_random_seed(seed)
        cfg_text = body.get("config")
        if cfg_text is not None and not isinstance(cfg_text, str):
            raise WebError("config: expected TOML text")
        cfg = self.plans.config_for(cfg_text)
        with self._lock:
            pending = sum(j.state in ("queued", "running") for j in self._jobs.values())
            if pending >= self.max_pending:
                raise WebError(f"simulate: {pending} simulations are already waiting or running; "
                               "try again when one has finished", status=429)
            job = Job(uuid.uuid4().hex[:16], name, seed)
            r = job.recording
            r.frame_period_s, r.frame_scale = self.frame_period_s, self.frame_scale
            r.max_frames, r.force_period_s = self.max_frames, self.force_period_s
            self._jobs[job.id] = job
            while len(self._jobs) > self.max_jobs:
                old = next((k for k, j in self._jobs.items() if j.state in ("done", "failed")), None)
                if old is None:
                    break
                del self._jobs[old]
        self._pool.submit(self._run, job, cfg)
        return job.to_dict()

    def _run(self, job: Job, cfg) -> None:
        from ..simulate import Trial, trial_seed

        job.state = "running"
        try:
            spec = _core.random_trial(job.object_name, "vision", trial_seed(job.random_seed, 0))
            outcome = _core.run_trial(spec, cfg, job.recording)
            trial = Trial(outcome, cfg, index=0, random_seed=job.random_seed, object_name=job.object_name)
            rec = job.recording
            job.frames_png = [png_bytes(f) for f in rec.frames]
            job.playback = {
                "frame_scale": rec.frame_scale,
                "frame_period_s": rec.frame_period_s,
                "frame_t_s": [round(t, 4) for t in rec.frame_t_s],
                "force_t_s": [round(t, 4) for t in rec.force_t_s],
                "touch_n": np.round(rec.touch_n, 4).tolist(),
                "true_force_n": np.round(rec.true_force_n, 4).tolist(),
            }
            job.trial = trial.to_dict()
            job.sim_time_s = float(rec.sim_time_s)
            job.recording = None  # the raw frames: only the PNGs are kept
            job.state = "done"
        except (_core.InputError, _core.ConfigError) as e:
            job.error, job.state, job.recording = str(e), "failed", None
        except Exception as e:  # noqa: BLE001  (reported to the page, never raised into the pool)
            job.error, job.state, job.recording = f"internal error: {type(e).__name__}", "failed", None

    def get(self, job_id: str) -> Job:
        with self._lock:
            job = self._jobs.get(job_id)
        if job is None:
            raise WebError(f"job: no job '{job_id[:40]}' (at most {self.max_jobs} are kept)", status=404)
        return job

    def frame_png(self, job_id: str, index: str) -> bytes:
        job = self.get(job_id)
        if job.state != "done":
            raise WebError(f"job {job_id}: frames come when the simulation is done (it is {job.state})", status=409)
        try:
            k = int(index)
        except ValueError:
            raise WebError(f"frame: expected a frame number, got '{index[:20]}'", status=404) from None
        if not 0 <= k < len(job.frames_png):
            raise WebError(f"frame: job {job_id} has frames 0..{len(job.frames_png) - 1}, not {k}", status=404)
        return job.frames_png[k]

    def shutdown(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)


def config_summary(cfg) -> dict:
    """The settings the page shows and changes."""
    d = config_to_dict(cfg)
    return {
        "ga": {k: d["ga"][k] for k in ("random_seed", "population", "generations")},
        "quality": {"fingertip_fit": d["quality"]["fingertip_fit"]},
        "vision": {"flood_tolerance": d["vision"]["flood_tolerance"]},
        "hand": {"force_limit": d["hand"]["force_limit"]},
    }
