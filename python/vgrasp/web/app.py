"""The ASGI application of `vgrasp serve` (Starlette): the page's static files and the
HTTP API of docs/web.md. Every error is JSON ``{"error": "<one line>"}`` with a 4xx
status (a 500 for a bug, without a traceback); the server keeps serving."""

from __future__ import annotations

import json
import logging
import os
import time
from collections.abc import Iterable

from starlette.applications import Starlette
from starlette.concurrency import run_in_threadpool
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, Response
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from .. import _core
from ..cli import UsageError
from .service import JobService, PlanService, WebError, config_summary, png_bytes

STATIC_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "static")
log = logging.getLogger("vgrasp.web")


class BodyTooLarge(Exception):
    pass


def _error(message: str, status: int = 400) -> JSONResponse:
    first = (str(message).strip().splitlines() or ["error"])[0]
    return JSONResponse({"error": first}, status_code=status)


class GuardMiddleware:
    """Refuses requests whose Host is not this server's (DNS rebinding), cross-site
    requests that change state (an Origin that is not this server's, or Sec-Fetch-Site
    cross-site), and bodies over the size limit (Content-Length, or counted as they come)."""

    def __init__(self, app, allowed_hosts: Iterable[str], max_body: int):
        self.app = app
        self.allowed_hosts = {h.lower() for h in allowed_hosts}
        self.max_body = max_body

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope.get("headers", [])}
        host = headers.get("host", "").lower()
        if host not in self.allowed_hosts:
            return await _error(f"host '{host[:60]}' is not this server's (allowed: "
                                f"{', '.join(sorted(self.allowed_hosts))})", 403)(scope, receive, send)
        origin = headers.get("origin")
        if origin is not None and origin.lower() not in {f"http://{h}" for h in self.allowed_hosts}:
            return await _error(f"origin '{origin[:60]}' may not use this server", 403)(scope, receive, send)
        if scope["method"] not in ("GET", "HEAD") and headers.get("sec-fetch-site") == "cross-site":
            return await _error("cross-site requests may not use this server", 403)(scope, receive, send)
        length = headers.get("content-length")
        if length is not None:
            try:
                too_big = int(length) > self.max_body
            except ValueError:
                return await _error("Content-Length: expected a number")(scope, receive, send)
            if too_big:
                return await _error(f"request body of {length} bytes is over this server's limit of "
                                    f"{self.max_body} bytes", 413)(scope, receive, send)
        seen = 0

        async def counted():
            nonlocal seen
            msg = await receive()
            if msg["type"] == "http.request":
                seen += len(msg.get("body", b""))
                if seen > self.max_body:
                    raise BodyTooLarge()
            return msg

        t0 = time.perf_counter()

        async def timed_send(msg):
            # Server-Timing: from the request's arrival to the answer's start (the body encoded).
            if msg["type"] == "http.response.start":
                dur = (time.perf_counter() - t0) * 1e3
                msg = dict(msg)
                msg["headers"] = list(msg.get("headers", [])) + [(b"server-timing", f"app;dur={dur:.3f}".encode())]
            await send(msg)

        return await self.app(scope, counted, timed_send)


def create_app(config: str | None = None, host: str = "127.0.0.1", port: int = 8000,
               max_upload_bytes: int = 20 * 1024 * 1024, max_pixels: int = 40_000_000,
               extra_hosts: Iterable[str] = ()):
    """The application. `host`/`port` are where it is served (for the Host check)."""
    plans = PlanService(config, max_upload_bytes=max_upload_bytes, max_pixels=max_pixels)
    jobs = JobService(plans)
    # Room for the multipart framing and the other fields beside the image.
    max_body = max_upload_bytes + 256 * 1024

    async def guarded(fn, *args):
        try:
            return await fn(*args)
        except WebError as e:
            return _error(str(e), e.status)
        except BodyTooLarge:
            return _error(f"request body is over this server's limit of {max_body} bytes", 413)
        except (_core.InputError, _core.ConfigError, UsageError) as e:
            return _error(str(e), 400)
        except Exception as e:  # noqa: BLE001  (a bug: logged here, one line to the client)
            log.exception("internal error")
            return _error(f"internal error: {type(e).__name__}", 500)

    async def index(request: Request):
        return FileResponse(os.path.join(STATIC_DIR, "index.html"), headers={"Cache-Control": "no-cache"})

    async def info(request: Request):
        async def go():
            return JSONResponse({
                "version": _core.__version__,
                "objects": {n: plans.object_image(n)[1] for n in _core.object_names()},
                "settings": config_summary(plans.base_config),
                "limits": {"upload_bytes": plans.max_upload_bytes, "pixels": plans.max_pixels,
                           "jobs": jobs.max_jobs, "frames_per_job": jobs.max_frames,
                           "frame_memory_bytes": jobs.memory_bound_bytes()},
            })
        return await guarded(go)

    async def object_png(request: Request):
        async def go():
            name = request.path_params["name"]
            cam = request.query_params.get("camera")
            if cam is not None:
                seed = _int_field(cam, "camera")
                img = await run_in_threadpool(plans.camera_image, name, seed)
            else:
                img = (await run_in_threadpool(plans.object_image, name))[0]
            return Response(await run_in_threadpool(png_bytes, img), media_type="image/png")
        return await guarded(go)

    async def api_plan(request: Request):
        async def go():
            ctype = request.headers.get("content-type", "")
            if not ctype.startswith("multipart/form-data"):
                raise WebError("plan: expected multipart/form-data with 'image' or 'object', 'seed' and "
                               f"optionally 'config', got '{ctype[:60] or 'no content type'}'", 415)
            try:
                form = await request.form(max_files=1, max_fields=8, max_part_size=1024 * 1024)
            except BodyTooLarge:
                raise
            except Exception as e:  # noqa: BLE001  (the multipart parser's own errors)
                raise WebError(f"plan: the multipart body cannot be read: {getattr(e, 'detail', e)}") from None
            try:
                unknown = sorted(set(form.keys()) - {"image", "object", "seed", "config", "camera"})
                if unknown:
                    raise WebError(f"plan: unknown field(s) {', '.join(unknown)} "
                                   "(expected image or object, seed, config, camera)")
                image = form.get("image")
                upload = name = None
                if image is not None:
                    if isinstance(image, str):
                        raise WebError("image: expected a file upload, got a text field")
                    upload = await image.read()
                    name = image.filename or "upload"
                obj = _text(form.get("object"), "object")
                cam = _text(form.get("camera"), "camera")
                if cam is not None and obj is None:
                    raise WebError("camera: goes with 'object' (a frame of the simulated camera of that object)")
                data = await run_in_threadpool(
                    lambda: plans.plan(_text(form.get("seed"), "seed"), object_name=obj, upload=upload,
                                       upload_name=name or "", camera_seed=None if cam is None else
                                       _int_field(cam, "camera"), config_text=_text(form.get("config"), "config")))
            finally:
                await form.close()
            return JSONResponse(data)
        return await guarded(go)

    async def api_quality(request: Request):
        async def go():
            body = await _json_body(request, "quality")
            return JSONResponse(await run_in_threadpool(plans.quality, body))
        return await guarded(go)

    async def plan_figure(request: Request):
        async def go():
            png = await run_in_threadpool(plans.figure_png, request.path_params["plan_id"])
            return Response(png, media_type="image/png",
                            headers={"Content-Disposition": 'attachment; filename="vgrasp_plan.png"'})
        return await guarded(go)

    async def plan_image(request: Request):
        async def go():
            png = await run_in_threadpool(plans.plan_image_png, request.path_params["plan_id"])
            return Response(png, media_type="image/png")
        return await guarded(go)

    async def api_simulate(request: Request):
        async def go():
            body = await _json_body(request, "simulate")
            return JSONResponse(await run_in_threadpool(jobs.submit, body), status_code=202)
        return await guarded(go)

    async def api_job(request: Request):
        async def go():
            return JSONResponse(jobs.get(request.path_params["job_id"]).to_dict())
        return await guarded(go)

    async def api_frame(request: Request):
        async def go():
            png = jobs.frame_png(request.path_params["job_id"], request.path_params["k"])
            return Response(png, media_type="image/png")
        return await guarded(go)

    async def not_found(request: Request, exc):
        return _error(f"no such page or endpoint: {request.method} {request.url.path[:80]}",
                      getattr(exc, "status_code", 404))

    async def server_error(request: Request, exc):
        return _error(f"internal error: {type(exc).__name__}", 500)

    routes = [
        Route("/", index),
        Route("/api/info", info),
        Route("/api/objects/{name}.png", object_png),
        Route("/api/plan", api_plan, methods=["POST"]),
        Route("/api/quality", api_quality, methods=["POST"]),
        Route("/api/plans/{plan_id}/figure.png", plan_figure),
        Route("/api/plans/{plan_id}/image.png", plan_image),
        Route("/api/simulate", api_simulate, methods=["POST"]),
        Route("/api/jobs/{job_id}", api_job),
        Route("/api/jobs/{job_id}/frames/{k}.png", api_frame),
        Mount("/static", app=StaticFiles(directory=STATIC_DIR), name="static"),
    ]
    app = Starlette(routes=routes, exception_handlers={404: not_found, 405: not_found, Exception: server_error})
    app.state.plans, app.state.jobs = plans, jobs
    hosts = _allowed_hosts(host, port, extra_hosts)
    guarded_app = GuardMiddleware(app, hosts, max_body)
    guarded_app.state = app.state  # type: ignore[attr-defined]
    return guarded_app


def _allowed_hosts(host: str, port: int, extra: Iterable[str]) -> set:
    names = {"127.0.0.1", "localhost", "[::1]"} | set(extra)
    if host not in ("0.0.0.0", "::", ""):
        names.add(f"[{host}]" if ":" in host else host)
    out = set()
    for n in names:
        out.add(f"{n}:{port}")
        if port == 80:
            out.add(n)
    return out


def _text(v, what: str) -> str | None:
    if v is None:
        return None
    if not isinstance(v, str):
        raise WebError(f"{what}: expected a text field, got a file")
    return v


def _int_field(v: str, what: str) -> int:
    try:
        return int(v)
    except (TypeError, ValueError):
        raise WebError(f"{what}: expected an integer, got '{str(v)[:40]}'") from None


async def _json_body(request: Request, what: str):
    ctype = request.headers.get("content-type", "")
    if not ctype.startswith("application/json"):
        raise WebError(f"{what}: expected a JSON body (Content-Type application/json), "
                       f"got '{ctype[:60] or 'no content type'}'", 415)
    raw = await request.body()
    try:
        return json.loads(raw)
    except (ValueError, UnicodeDecodeError) as e:
        raise WebError(f"{what}: the body is not valid JSON ({str(e)[:80]})") from None
