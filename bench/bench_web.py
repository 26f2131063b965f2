"""Benchmark of `vgrasp serve`: the server-side latency of POST /api/plan, and the page's
time from a click to the finished drawing, measured in the browser (headless Chromium).

    .venv/bin/python bench/bench_web.py [--requests 100] [--clicks 30] [--screenshot docs/images/web.png]

Goals: /api/plan median <= 20 ms (server side: from the request's arrival to the start of
the answer, its JSON encoded, read from the Server-Timing header),
click-to-drawing median <= 100 ms. The client-side round trip of /api/plan is printed
beside the server's figure, and the plan's own time (vision + GA + trajectories) beside
both, so that the server's overhead can be read as a difference within one run.
"""

from __future__ import annotations

import argparse
import http.client
import json
import os
import statistics
import sys
import time
import uuid


def pct(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(p / 100 * (len(xs) - 1))))]


def post_plan(port, fields):
    b = uuid.uuid4().hex
    body = "".join(f'--{b}\r\nContent-Disposition: form-data; name="{k}"\r\n\r\n{v}\r\n' for k, v in fields.items())
    body = (body + f"--{b}--\r\n").encode()
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
    t0 = time.perf_counter()
    c.request("POST", "/api/plan", body, {"Host": f"127.0.0.1:{port}",
                                           "Content-Type": f"multipart/form-data; boundary={b}"})
    r = c.getresponse()
    data = r.read()
    rtt = (time.perf_counter() - t0) * 1e3
    c.close()
    if r.status != 200:
        raise SystemExit(f"bench_web: /api/plan answered {r.status}: {data[:200]!r}")
    server = float(r.getheader("Server-Timing").split("dur=")[1])
    return json.loads(data), rtt, server


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--requests", type=int, default=100)
    ap.add_argument("--clicks", type=int, default=30)
    ap.add_argument("--screenshot", help="write a screenshot of the page with a plan drawn here (PNG)")
    ap.add_argument("--chromium", default="/usr/bin/chromium")
    args = ap.parse_args(argv)

    with ServeProcess() as srv:
        info = json.loads(_get(srv.port, "/api/info"))
        names = list(info["objects"])
        # Warm-up: the nine images are rendered on first use.
        for n in names:
            s = info["objects"][n]
            post_plan(srv.port, {"object": n, "seed": f"{s[0]},{s[1]}"})
        server_ms, rtt_ms, core_ms = [], [], []
        for i in range(args.requests):
            n = names[i % len(names)]
            s = info["objects"][n]
            d, rtt, server = post_plan(srv.port, {"object": n, "seed": f"{s[0]},{s[1]}"})
            server_ms.append(server)
            core_ms.append(d["timing_ms"]["total"])
            rtt_ms.append(rtt)
        print(f"POST /api/plan, {args.requests} requests over the nine objects (GA 200 x 100):")
        over = [a - b for a, b in zip(server_ms, core_ms)]
        for label, xs in (("server side", server_ms), ("client round trip", rtt_ms), ("plan itself (core)", core_ms),
                          ("server minus plan", over)):
            print(f"  {label:<20} median {statistics.median(xs):6.2f} ms   p95 {pct(xs, 95):6.2f} ms")
        print(f"  goal: server-side median <= 20 ms -> {'holds' if statistics.median(server_ms) <= 20 else 'MISSED'}")

        if not os.path.exists(args.chromium):
            print(f"no browser at {args.chromium}: the click-to-drawing figure is not measured")
            return 0
        from playwright.sync_api import sync_playwright

        with sync_playwright() as p:
            b = p.chromium.launch(executable_path=args.chromium, args=["--no-sandbox"])
            pg = b.new_page(viewport={"width": 1280, "height": 860})
            pg.goto(srv.url)
            pg.wait_for_selector("body[data-state=ready]", timeout=30000)
            clicks = []
            for i in range(args.clicks + 1):
                n = names[i % len(names)]
                pg.select_option("#object-select", n)
                pg.wait_for_selector("body[data-state=ready]")
                sx, sy = info["objects"][n]
                box = pg.locator("#stage").bounding_box()
                vb = [float(v) for v in pg.get_attribute("#stage", "viewBox").split()]
                prev = pg.evaluate("window.vgraspState.timings.length")
                pg.mouse.click(box["x"] + (sx - vb[0]) * box["width"] / vb[2],
                               box["y"] + (sy - vb[1]) * box["height"] / vb[3])
                pg.wait_for_function("(k) => window.vgraspState.timings.length > k", arg=prev, timeout=30000)
                if i > 0:  # the first click warms the page up
                    clicks.append(pg.evaluate("window.vgraspState.timings[window.vgraspState.timings.length - 1]"))
            print(f"click to drawing in the browser, {len(clicks)} clicks: median {statistics.median(clicks):.1f} ms, "
                  f"p95 {pct(clicks, 95):.1f} ms")
            print(f"  goal: median <= 100 ms -> {'holds' if statistics.median(clicks) <= 100 else 'MISSED'}")
            if args.screenshot:
                pg.select_option("#object-select", "hexagon")
                pg.wait_for_selector("body[data-state=ready]")
                sx, sy = info["objects"]["hexagon"]
                box = pg.locator("#stage").bounding_box()
                vb = [float(v) for v in pg.get_attribute("#stage", "viewBox").split()]
                pg.mouse.click(box["x"] + (sx - vb[0]) * box["width"] / vb[2],
                               box["y"] + (sy - vb[1]) * box["height"] / vb[3])
                pg.wait_for_selector("body[data-state=drawn]")
                pg.wait_for_timeout(200)
                pg.screenshot(path=args.screenshot)
                print(f"wrote {args.screenshot}")
            b.close()
    return 0


class ServeProcess:
    """`vgrasp serve --port 0` in a process of its own (so that the client here does not
    share its interpreter lock), stopped with SIGTERM at the end."""

    def __enter__(self):
        import subprocess

        self.proc = subprocess.Popen([sys.executable, "-m", "vgrasp.cli", "serve", "--port", "0"],
                                     stdout=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        if not line.startswith("vgrasp serve: http://"):
            self.proc.kill()
            raise SystemExit(f"bench_web: the server did not start: {line!r}")
        self.url = line.split()[2]
        self.port = int(self.url.rstrip("/").rsplit(":", 1)[1])
        return self

    def __exit__(self, *exc):
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except Exception:  # noqa: BLE001
            self.proc.kill()
        self.proc.stdout.close()


def _get(port, path):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
    c.request("GET", path, headers={"Host": f"127.0.0.1:{port}"})
    r = c.getresponse()
    data = r.read()
    c.close()
    return data


if __name__ == "__main__":
    sys.exit(main())
