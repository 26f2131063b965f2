"""`vgrasp serve`: a local web page to click an object and see its grasp (docs/web.md).

    from vgrasp.web import create_app, serve
    serve(host="127.0.0.1", port=8000)          # blocks; Ctrl-C stops it

The page is plain HTML, CSS and JavaScript under ``static/`` (no build step, no CDN).
"""

from __future__ import annotations

import socket
import sys

from .app import STATIC_DIR, create_app  # noqa: F401

__all__ = ["create_app", "serve", "bind_socket", "make_server", "ServerThread", "STATIC_DIR"]


def bind_socket(host: str = "127.0.0.1", port: int = 8000) -> socket.socket:
    """A listening TCP socket (port 0: a free one); OSError when the address is taken."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host, port))
    except OSError:
        sock.close()
        raise
    sock.listen(128)
    return sock


def make_server(host: str = "127.0.0.1", port: int = 8000, config: str | None = None,
                max_upload_bytes: int = 20 * 1024 * 1024, max_pixels: int = 40_000_000, log_level: str = "warning"):
    """(uvicorn.Server, socket, url) ready to run: ``server.run(sockets=[sock])``."""
    import uvicorn

    sock = bind_socket(host, port)
    actual = sock.getsockname()[1]
    app = create_app(config, host=host, port=actual, max_upload_bytes=max_upload_bytes, max_pixels=max_pixels)
    cfg = uvicorn.Config(app, log_level=log_level, access_log=False, lifespan="off", timeout_graceful_shutdown=2)
    server = uvicorn.Server(cfg)
    shown = f"[{host}]" if ":" in host else host
    if host in ("0.0.0.0", "::"):
        shown = "127.0.0.1"
    return server, sock, f"http://{shown}:{actual}/"


def serve(host: str = "127.0.0.1", port: int = 8000, config: str | None = None, open_browser: bool = False,
          max_upload_bytes: int = 20 * 1024 * 1024, max_pixels: int = 40_000_000) -> None:
    """Serves the page until interrupted; prints the URL."""
    server, sock, url = make_server(host, port, config, max_upload_bytes, max_pixels)
    print(f"vgrasp serve: {url}  (Ctrl-C stops it)", flush=True)
    if open_browser:
        import webbrowser

        webbrowser.open(url)
    try:
        server.run(sockets=[sock])
    finally:
        sock.close()
        sys.stdout.flush()


class ServerThread:
    """The server in a background thread of this process, on a free loopback port (tests,
    benchmarks, notebooks). ``url`` is its address; ``stop()`` ends it."""

    def __init__(self, config: str | None = None, host: str = "127.0.0.1", port: int = 0, **limits):
        import threading

        self.server, self._sock, self.url = make_server(host, port, config, **limits)
        self._thread = threading.Thread(target=self.server.run, kwargs={"sockets": [self._sock]},
                                        name="vgrasp-web", daemon=True)
        self._thread.start()
        import time

        t0 = time.monotonic()
        while not self.server.started:
            if not self._thread.is_alive() or time.monotonic() - t0 > 30:
                raise RuntimeError("vgrasp web server did not start")
            time.sleep(0.01)

    @property
    def port(self) -> int:
        return int(self._sock.getsockname()[1])

    def stop(self) -> None:
        self.server.should_exit = True
        self._thread.join(timeout=10)
        self._sock.close()
        jobs = getattr(self.server.config.app.state, "jobs", None)
        if jobs is not None:
            jobs.shutdown()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()
