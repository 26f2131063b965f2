"""The HTTP API of `vgrasp serve` (docs/web.md), against a real server on a free loopback port."""

from __future__ import annotations

import http.client
import io
import json
import os
import time
import uuid
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
import vgrasp
from vgrasp.cli import main as cli_main
from vgrasp.web import ServerThread

MAX_PIXELS = 1_000_000  # this module's server: 1 megapixel, so that a small file can be over it


@pytest.fixture(scope="module")
def server():
    with ServerThread(max_pixels=MAX_PIXELS) as s:
        yield s


@pytest.fixture(scope="module")
def objects_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("objects")
    assert cli_main(["objects", str(d)]) == 0
    return d


@pytest.fixture(scope="module")
def manifest(objects_dir):
    return json.loads((objects_dir / "objects.json").read_text())


def request(server, method, path, body=None, headers=None):
    c = http.client.HTTPConnection("127.0.0.1", server.port, timeout=60)
    h = {"Host": f"127.0.0.1:{server.port}"}
    h.update(headers or {})
    c.request(method, path, body=body, headers=h)
    r = c.getresponse()
    data = r.read()
    c.close()
    ctype = r.getheader("Content-Type", "")
    return r.status, (json.loads(data) if ctype.startswith("application/json") else data)


def multipart(fields=None, files=None):
    """(body, content type) of a multipart/form-data request."""
    b = uuid.uuid4().hex
    out = io.BytesIO()
    for k, v in (fields or {}).items():
        out.write(f'--{b}\r\nContent-Disposition: form-data; name="{k}"\r\n\r\n{v}\r\n'.encode())
    for k, (name, data) in (files or {}).items():
        out.write(f'--{b}\r\nContent-Disposition: form-data; name="{k}"; filename="{name}"\r\n'
                  f'Content-Type: application/octet-stream\r\n\r\n'.encode())
        out.write(data + b"\r\n")
    out.write(f"--{b}--\r\n".encode())
    return out.getvalue(), f"multipart/form-data; boundary={b}"


def post_plan(server, fields=None, files=None, headers=None):
    body, ctype = multipart(fields, files)
    return request(server, "POST", "/api/plan", body, {"Content-Type": ctype, **(headers or {})})


def post_json(server, path, obj):
    return request(server, "POST", path, json.dumps(obj).encode(), {"Content-Type": "application/json"})


def cli_json(image, seed, tmp_path, *extra):
    out = tmp_path / f"cli_{uuid.uuid4().hex}.json"
    rc = cli_main(["plan", str(image), "--seed", seed, "--json", str(out), "--include-contour", *extra])
    assert rc in (0, 3)
    return json.loads(out.read_text())


def cli_error(args, capsys, cwd):
    """The one-line message `vgrasp ARGS` prints (without the 'vgrasp: ' prefix)."""
    old = os.getcwd()
    os.chdir(cwd)
    try:
        capsys.readouterr()
        assert cli_main(args) == 2
        err = capsys.readouterr().err.strip()
    finally:
        os.chdir(old)
    assert err.startswith("vgrasp: ") and "\n" not in err
    return err[len("vgrasp: "):]


def strip(d):
    return {k: v for k, v in d.items() if k not in ("timing_ms", "input", "plan_id")}


def test_plan_of_an_object_equals_the_cli_json(server, objects_dir, manifest, tmp_path):
    seed = manifest["hexagon"]["seed"]
    seed_text = f"{seed[0]},{seed[1]}"
    st, web = post_plan(server, {"object": "hexagon", "seed": seed_text})
    assert st == 200, web
    cli = cli_json(objects_dir / "hexagon.png", seed_text, tmp_path)
    assert strip(web) == strip(cli)
    assert web["feasible"] is True and web["grasp"]["quality"] > 0.5
    assert web["input"] == {"image": None, "object": "hexagon", "seed": [float(seed[0]), float(seed[1])]}
    assert set(cli["timing_ms"]) <= set(web["timing_ms"]) and "server" in web["timing_ms"]
    # The same file uploaded plans the same, and a config override equals --config.
    cfg = tmp_path / "c.toml"
    cfg.write_text("[ga]\nrandom_seed = 7\npopulation = 60\n[vision]\nflood_tolerance = 30\n")
    png = (objects_dir / "triangle.png").read_bytes()
    s2 = manifest["triangle"]["seed"]
    st, web2 = post_plan(server, {"seed": f"{s2[0]},{s2[1]}", "config": cfg.read_text()},
                         {"image": ("triangle.png", png)})
    assert st == 200, web2
    cli2 = cli_json(objects_dir / "triangle.png", f"{s2[0]},{s2[1]}", tmp_path, "--config", str(cfg))
    assert strip(web2) == strip(cli2)
    assert web2["ga"]["population"] == 60 and web2["input"]["image"] == "triangle.png"


def test_quality_endpoint_matches_the_core(server, manifest, objects_dir):
    seed = manifest["star"]["seed"]
    st, web = post_plan(server, {"object": "star", "seed": f"{seed[0]},{seed[1]}"})
    assert st == 200
    st, q = post_json(server, "/api/quality", {"plan_id": web["plan_id"], "s": web["grasp"]["s"]})
    assert st == 200, q
    assert q["quality"] == web["grasp"]["quality"] and q["g"] == web["grasp"]["g"]
    assert q["contacts"] == web["grasp"]["contacts"]
    # Elsewhere on the contour: what the core's quality function says for that contour and hand.
    p = vgrasp.plan(str(objects_dir / "star.png"), seed=seed)
    gq = vgrasp.GraspQuality(p.result.contour, p.result.hand, p.config.quality)
    s = [(x + 0.03 * (i + 1)) % 1.0 for i, x in enumerate(web["grasp"]["s"])]
    st, q2 = post_json(server, "/api/quality", {"plan_id": web["plan_id"], "s": s})
    e = gq.evaluate(s)
    assert st == 200 and q2["quality"] == pytest.approx(e.Q, abs=1e-12) and q2["quality"] != q["quality"]
    assert q2["g"] == pytest.approx(list(e.g), abs=1e-12)


def _png(w, h, fill=200):
    from PIL import Image

    buf = io.BytesIO()
    Image.new("L", (w, h), fill).save(buf, format="PNG")
    return buf.getvalue()


def test_bad_inputs_get_the_cli_message(server, objects_dir, manifest, tmp_path, capsys):
    # A non-image and a truncated image: the message the CLI gives for the same file name.
    (tmp_path / "notes.png").write_bytes(b"this is not an image\n" * 20)
    good = (objects_dir / "hexagon.png").read_bytes()
    (tmp_path / "cut.png").write_bytes(good[: len(good) // 2])
    for name in ("notes.png", "cut.png"):
        st, r = post_plan(server, {"seed": "320,240"}, {"image": (name, (tmp_path / name).read_bytes())})
        assert st == 400
        assert r == {"error": cli_error(["plan", name, "--seed", "320,240"], capsys, tmp_path)}
    # A click on the background, outside the image, a malformed seed.
    (tmp_path / "hexagon.png").write_bytes(good)
    for seed in ("8,8", "-10,3", "700,20", "12;3"):
        st, r = post_plan(server, {"object": "hexagon", "seed": seed})
        assert st == 400, (seed, r)
        msg = cli_error(["plan", "hexagon.png", f"--seed={seed}"], capsys, tmp_path)
        assert r["error"] == msg.replace("--seed", "seed", 1), seed
    # Unknown object.
    st, r = post_plan(server, {"object": "spoon", "seed": "1,1"})
    assert st == 400 and "unknown object 'spoon'" in r["error"] and "hexagon" in r["error"]
    # Malformed configuration (syntax, unknown key, impossible value), as the CLI words them.
    (tmp_path / "config").write_text("[ga\npopulation = 3\n")
    for text in ("[ga\npopulation = 3\n", "[ga]\npopulaton = 3\n", "[ga]\npopulation = -3\n"):
        st, r = post_plan(server, {"object": "hexagon", "seed": "320,240", "config": text})
        assert st == 400, text
        (tmp_path / "config").write_text(text)
        assert r["error"] == cli_error(["plan", "hexagon.png", "--seed", "320,240", "--config", "config"], capsys,
                                       tmp_path)
    # Keys that name files or devices are refused.
    for text in ('[driver]\nlog = "/tmp/x.jsonl"\n', '[driver]\ndriver = "udp://10.0.0.1:5600"\n'):
        st, r = post_plan(server, {"object": "hexagon", "seed": "320,240", "config": text})
        assert st == 400 and "driver." in r["error"] and "does not take" in r["error"]


def test_limits_and_wrong_bodies(server, manifest):
    # Over the size limit (20 MB by default): refused from Content-Length, before reading it.
    big = b"\0" * (21 * 1024 * 1024)
    st, r = post_plan(server, {"seed": "1,1"}, {"image": ("big.png", big)})
    assert st == 413 and "limit" in r["error"]
    # Over the pixel limit (this server's: 1 megapixel), judged from the header.
    st, r = post_plan(server, {"seed": "1,1"}, {"image": ("wide.png", _png(1200, 900))})
    assert st == 413 and "1200x900" in r["error"] and "megapixel" in r["error"]
    # Wrong bodies.
    cases = [
        request(server, "POST", "/api/plan", b'{"object": "hexagon"}', {"Content-Type": "application/json"}),
        post_plan(server, {"object": "hexagon"}),                                      # no seed
        post_plan(server, {"seed": "1,1"}),                                            # neither image nor object
        post_plan(server, {"object": "hexagon", "seed": "1,1"}, {"image": ("a.png", b"x")}),  # both
        post_plan(server, {"object": "hexagon", "seed": "1,1", "colour": "red"}),      # unknown field
        post_plan(server, {"seed": "1,1", "image": "not a file"}),
        request(server, "POST", "/api/plan", b"--x\r\ngarbage", {"Content-Type": "multipart/form-data; boundary=x"}),
        request(server, "POST", "/api/quality", b"{not json", {"Content-Type": "application/json"}),
        request(server, "POST", "/api/quality", b"plan_id=1", {"Content-Type": "text/plain"}),
        post_json(server, "/api/quality", ["a", "b"]),
        post_json(server, "/api/quality", {"plan_id": "nope", "s": [0, 0.25, 0.5, 0.75]}),
        post_json(server, "/api/simulate", {"object": "spoon"}),
        post_json(server, "/api/simulate", {"object": "hexagon", "random_seed": "one"}),
        post_json(server, "/api/simulate", {"object": "hexagon", "trials": 100}),
        request(server, "GET", "/api/plan"),
        request(server, "GET", "/api/jobs/nope"),
        request(server, "GET", "/api/nothing"),
    ]
    for st, r in cases:
        assert 400 <= st < 500, (st, r)
        assert isinstance(r, dict) and set(r) == {"error"} and r["error"] and "\n" not in r["error"]
        assert "Traceback" not in r["error"]
    seed = manifest["square"]["seed"]
    st, p = post_plan(server, {"object": "square", "seed": f"{seed[0]},{seed[1]}"})
    assert st == 200
    for s in ([0, 0.1, 0.2], [0, 0.1, 0.2, "x"], [0, 0.1, 0.2, float("nan")], None):
        body = json.dumps({"plan_id": p["plan_id"], "s": s}).encode()
        st, r = request(server, "POST", "/api/quality", body, {"Content-Type": "application/json"})
        assert st == 400 and r["error"].startswith("s: expected four finite numbers"), (s, r)
    st, info = request(server, "GET", "/api/info")
    assert st == 200 and len(info["objects"]) == 9  # still serving


def test_host_origin_and_files_outside_static(server):
    ok = {"Content-Type": "application/json"}
    body = json.dumps({"plan_id": "x", "s": [0, 0, 0, 0]}).encode()
    # DNS rebinding: a foreign Host name.
    st, r = request(server, "GET", "/api/info", headers={"Host": f"evil.example:{server.port}"})
    assert st == 403 and "not this server" in r["error"]
    # A cross-site POST from another page in the browser.
    st, r = request(server, "POST", "/api/quality", body, {**ok, "Origin": "http://evil.example"})
    assert st == 403
    st, r = request(server, "POST", "/api/quality", body, {**ok, "Sec-Fetch-Site": "cross-site"})
    assert st == 403
    st, r = request(server, "POST", "/api/quality", body, {**ok, "Origin": f"http://localhost:{server.port}"})
    assert st == 404  # allowed through: the plan is unknown
    # Nothing outside the static folder.
    for path in ("/static/../app.py", "/static/%2e%2e/app.py", "/static/..%2fservice.py", "/static/../../cli.py",
                 "/static//etc/passwd", "/api/objects/..%2f..%2fcli.py.png"):
        st, r = request(server, "GET", path)
        assert st in (400, 404), path
        assert b"import" not in (r if isinstance(r, bytes) else json.dumps(r).encode()), path
    st, page = request(server, "GET", "/")
    assert st == 200 and b"<script src=\"/static/app.js\">" in page
    st, js = request(server, "GET", "/static/app.js")
    assert st == 200 and b"api/plan" in js


def test_twenty_concurrent_plans(server, manifest):
    names = vgrasp.object_names()

    def one(i):
        name = names[i % len(names)]
        s = manifest[name]["seed"]
        return name, post_plan(server, {"object": name, "seed": f"{s[0]},{s[1]}"})

    with ThreadPoolExecutor(20) as pool:
        results = list(pool.map(one, range(20)))
    by_name = {}
    for name, (st, r) in results:
        assert st == 200, r
        assert r["feasible"]
        by_name.setdefault(name, set()).add(r["grasp"]["quality"])
    assert all(len(q) == 1 for q in by_name.values())  # the same input plans the same under load
    assert len({r["plan_id"] for _, (_, r) in results}) == 20


def test_simulation_job_with_playback(server):
    st, job = post_json(server, "/api/simulate", {"object": "hexagon", "random_seed": 3})
    assert st == 202 and job["state"] in ("queued", "running")
    t0 = time.monotonic()
    while True:
        st, j = request(server, "GET", f"/api/jobs/{job['id']}")
        assert st == 200
        if j["state"] in ("done", "failed"):
            break
        assert time.monotonic() - t0 < 120
        time.sleep(0.1)
    assert j["state"] == "done", j.get("error")
    trial, pb = j["trial"], j["playback"]
    # The same trial as vgrasp.simulate: recording the playback changes nothing.
    (ref,) = vgrasp.simulate("hexagon", trials=1, random_seed=3)
    ref = ref.to_dict()
    assert trial["outcome"] == ref["outcome"] and trial["phases"] == ref["phases"]
    assert trial["plan"]["grasp"] == ref["plan"]["grasp"]
    n = len(pb["frame_t_s"])
    assert 50 <= n <= 200 and pb["frame_t_s"] == sorted(pb["frame_t_s"])
    assert len(pb["touch_n"]) == len(pb["force_t_s"]) > 100 and len(pb["touch_n"][0]) == 4
    if trial["outcome"]["picked_up"]:
        assert max(max(r) for r in pb["touch_n"]) > 0.1
    st, png = request(server, "GET", f"/api/jobs/{job['id']}/frames/{n - 1}.png")
    from PIL import Image

    im = np.asarray(Image.open(io.BytesIO(png)))
    assert st == 200 and im.shape[0] > 100 and im.dtype == np.uint8
    st, r = request(server, "GET", f"/api/jobs/{job['id']}/frames/{n}.png")
    assert st == 404 and "frames 0.." in r["error"]


def test_vgrasp_serve_command(tmp_path):
    import subprocess
    import sys

    bad = tmp_path / "bad.toml"
    bad.write_text("[ga]\npopulaton = 3\n")
    r = subprocess.run([sys.executable, "-m", "vgrasp.cli", "serve", "--port", "0", "--config", str(bad)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "populaton" in r.stderr and "Traceback" not in r.stderr
    with subprocess.Popen([sys.executable, "-m", "vgrasp.cli", "serve", "--port", "0"], stdout=subprocess.PIPE,
                          stderr=subprocess.DEVNULL, text=True) as p:
        _serve_and_fetch(p)


def _serve_and_fetch(p):
    try:
        line = p.stdout.readline()
        assert line.startswith("vgrasp serve: http://127.0.0.1:"), line
        port = int(line.split()[2].rstrip("/").rsplit(":", 1)[1])
        c = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
        c.request("GET", "/")
        resp = c.getresponse()
        assert resp.status == 200 and b"vgrasp" in resp.read()
        c.close()
    finally:
        p.terminate()
        p.wait(timeout=20)


def test_plan_on_a_simulated_camera_frame(server):
    from PIL import Image

    st, png = request(server, "GET", "/api/objects/triangle.png?camera=2")
    assert st == 200
    frame = np.asarray(Image.open(io.BytesIO(png)))
    spec = vgrasp.random_trial("triangle", "vision", 2 * 1000003)  # trial 0 of random seed 2
    assert np.array_equal(frame, vgrasp.first_camera_frame(spec))
    seed = vgrasp.find_object_seed(frame)
    assert seed is not None
    st, web = post_plan(server, {"object": "triangle", "camera": "2", "seed": f"{seed[0]},{seed[1]}"})
    assert st == 200, web
    ref = vgrasp.plan(frame, seed=tuple(seed)).to_dict(include_contour=True)
    assert strip(web) == strip(ref) and web["input"]["camera"] == 2
    st, r = post_plan(server, {"object": "triangle", "camera": "x", "seed": "1,1"})
    assert st == 400 and r["error"].startswith("camera: expected an integer")
