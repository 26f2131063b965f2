"""The page of `vgrasp serve` in a real headless Chromium (Debian's `chromium`, driven by
Playwright from PyPI; nothing downloads a browser). Screenshots go to the test's
artifacts folder (printed; `pytest -s` shows where)."""

from __future__ import annotations

import io
import json
import shutil

import numpy as np
import pytest
import vgrasp
from vgrasp.web import ServerThread

CHROMIUM = "/usr/bin/chromium"
pytestmark = pytest.mark.skipif(shutil.which(CHROMIUM) is None,
                                reason="Debian's chromium is not installed (scripts/setup.sh installs it)")


@pytest.fixture(scope="module")
def server():
    with ServerThread() as s:
        yield s


@pytest.fixture(scope="module")
def artifacts(tmp_path_factory):
    d = tmp_path_factory.mktemp("web_screenshots")
    print(f"\nscreenshots: {d}")
    return d


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        yield b
        b.close()


@pytest.fixture()
def page(browser, server):
    ctx = browser.new_context(viewport={"width": 1280, "height": 900})
    pg = ctx.new_page()
    errors = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.goto(server.url)
    pg.wait_for_selector("body[data-state=ready]", timeout=30000)
    yield pg
    ctx.close()
    assert not errors, errors


@pytest.fixture(scope="module")
def objects_dir(tmp_path_factory):
    from vgrasp.cli import main

    d = tmp_path_factory.mktemp("objects_b")
    assert main(["objects", str(d)]) == 0
    return d


def click_image(page, x, y):
    """Clicks the picture at image pixel (x, y) (pixel centres at integers)."""
    box = page.locator("#stage").bounding_box()
    vb = [float(v) for v in page.get_attribute("#stage", "viewBox").split()]
    page.mouse.click(box["x"] + (x - vb[0]) * box["width"] / vb[2], box["y"] + (y - vb[1]) * box["height"] / vb[3])


def to_page(page, x, y):
    box = page.locator("#stage").bounding_box()
    vb = [float(v) for v in page.get_attribute("#stage", "viewBox").split()]
    return box["x"] + (x - vb[0]) * box["width"] / vb[2], box["y"] + (y - vb[1]) * box["height"] / vb[3]


def wait_drawn(page, previous=None):
    page.wait_for_function("(p) => document.body.dataset.state === 'drawn' && "
                           "document.getElementById('stage').dataset.planId !== p", arg=previous, timeout=30000)


def contacts_shown(page):
    return [[float(c.get_attribute("cx")), float(c.get_attribute("cy"))]
            for c in page.locator("circle.contact").all()]


def test_pick_hexagon_click_and_see_the_plan(page, objects_dir, artifacts):
    page.select_option("#object-select", "hexagon")
    page.wait_for_selector("body[data-state=ready]")
    manifest = json.loads((objects_dir / "objects.json").read_text())
    sx, sy = manifest["hexagon"]["seed"]
    click_image(page, sx + 3, sy - 2)
    wait_drawn(page)
    seed = page.evaluate("window.vgraspState.seed")
    assert abs(seed[0] - (sx + 3)) < 1.5 and abs(seed[1] - (sy - 2)) < 1.5  # a screen pixel or so
    ref = vgrasp.plan(str(objects_dir / "hexagon.png"), seed=seed)
    assert page.inner_text("#q-value") == f"{ref.Q:.4f}"
    for i in range(5):
        assert page.inner_text(f"#g{i + 1}") == f"{ref.g[i]:.4f}"
    assert page.inner_text("#feasible") == "yes"
    np.testing.assert_allclose(contacts_shown(page), ref.contacts, atol=1e-9)
    # The rest of the drawing is there: contour, centroid, ranges, starts, trajectories, forces.
    assert page.locator("polygon.contour").count() == 1
    c = page.locator("#centroid")
    assert [float(c.get_attribute("data-x")), float(c.get_attribute("data-y"))] == pytest.approx(
        list(ref.result.contour.centroid), abs=1e-9)
    assert page.locator("polygon.range").count() == 4 and page.locator("circle.start").count() == 4
    assert page.locator("polyline.approach").count() == 4 and page.locator("line.force").count() == 4
    assert page.locator("line.normal").count() == 4
    assert page.get_attribute("#download-png", "href").endswith("/figure.png")
    page.screenshot(path=str(artifacts / "hexagon.png"))


def test_drag_a_contact_and_see_q_change(page, server, objects_dir, artifacts):
    page.select_option("#object-select", "pentagon")
    page.wait_for_selector("body[data-state=ready]")
    manifest = json.loads((objects_dir / "objects.json").read_text())
    sx, sy = manifest["pentagon"]["seed"]
    click_image(page, sx, sy)
    wait_drawn(page)
    q0 = page.inner_text("#q-value")
    ref = vgrasp.plan(str(objects_dir / "pentagon.png"), seed=page.evaluate("window.vgraspState.seed"))
    contour = ref.result.contour
    # Drag the index finger's contact a stretch along the contour.
    s_from = ref.result.grasp.s[1]
    start = to_page(page, *ref.contacts[1])
    page.mouse.move(*start)
    page.mouse.down()
    for k in range(1, 9):
        p = contour.point_at((s_from + 0.01 * k) % 1.0)
        page.mouse.move(*to_page(page, *p))
    page.mouse.up()
    page.wait_for_function("() => (+document.getElementById('stage').dataset.qualitySeq || 0) >= 1")
    page.wait_for_function("() => !window.vgraspState.quality.busy && !window.vgraspState.quality.pending")
    s = page.evaluate("window.vgraspState.s")
    assert abs(((s[1] - s_from + 0.5) % 1.0) - 0.5) > 0.05  # it moved along the contour
    assert s[0] == ref.result.grasp.s[0] and s[2:] == list(ref.result.grasp.s[2:])
    e = vgrasp.GraspQuality(contour, ref.result.hand, ref.config.quality).evaluate(s)
    assert page.inner_text("#q-value") == f"{e.Q:.4f}" != q0
    assert contacts_shown(page)[1] == pytest.approx(list(e.contacts[1]), abs=1e-9)
    page.screenshot(path=str(artifacts / "dragged.png"))


def photo_like_jpeg() -> bytes:
    """A grey-green object on a textured, unevenly lit table, blurred, noisy, JPEG-compressed."""
    from PIL import Image, ImageFilter

    rng = np.random.default_rng(5)
    h, w = 600, 800
    yy, xx = np.mgrid[0:h, 0:w]
    table = 205 - 40 * ((xx - 300) ** 2 + (yy - 200) ** 2) / (w**2 + h**2)   # light fall-off
    table += 6 * np.sin(xx / 7.0) * np.sin(yy / 11.0)                        # woven texture
    img = np.stack([table * 0.98, table, table * 0.93], axis=-1)
    # A rounded rectangle with a bite out of it, darker, with a soft shading across it.
    inside = (np.abs(xx - 420) < 150) & (np.abs(yy - 310) < 95)
    inside &= ~(((xx - 570) ** 2 + (yy - 215) ** 2) < 60**2)
    shade = 70 + 25 * (xx - 270) / 300.0
    img[inside] = np.stack([shade * 0.8, shade, shade * 0.85], axis=-1)[inside]
    img += rng.normal(0, 4, img.shape)
    pil = Image.fromarray(np.clip(img, 0, 255).astype(np.uint8)).filter(ImageFilter.GaussianBlur(1.2))
    buf = io.BytesIO()
    pil.save(buf, format="JPEG", quality=82)
    return buf.getvalue()


def test_upload_a_photo_like_image_and_plan(page, tmp_path, artifacts):
    path = tmp_path / "desk_photo.jpg"
    path.write_bytes(photo_like_jpeg())
    page.set_input_files("#file-input", str(path))
    page.wait_for_function("() => document.getElementById('source-label').textContent.includes('desk_photo.jpg')")
    click_image(page, 400, 320)
    wait_drawn(page)
    seed = page.evaluate("window.vgraspState.seed")
    ref = vgrasp.plan(str(path), seed=seed)
    assert ref.feasible
    assert page.inner_text("#q-value") == f"{ref.Q:.4f}"
    np.testing.assert_allclose(contacts_shown(page), ref.contacts, atol=1e-9)
    assert page.is_hidden("#error")
    page.screenshot(path=str(artifacts / "upload.png"))


def test_click_on_the_background_shows_the_error(page, objects_dir, artifacts):
    page.select_option("#object-select", "circle")
    page.wait_for_selector("body[data-state=ready]")
    click_image(page, 12, 15)
    page.wait_for_selector("body[data-state=error]", timeout=30000)
    with pytest.raises(vgrasp.InputError) as e:
        vgrasp.plan(str(objects_dir / "circle.png"), seed=(12, 15))
    assert page.inner_text("#error") == str(e.value)
    assert "background" in page.inner_text("#error")
    assert page.locator("circle.contact").count() == 0
    page.screenshot(path=str(artifacts / "background_error.png"))


def test_short_simulation_to_its_playback(page, artifacts):
    page.select_option("#object-select", "square")
    page.wait_for_selector("body[data-state=ready]")
    page.click("#simulate")
    page.wait_for_selector("#sim-progress:not([hidden])", timeout=5000)
    page.wait_for_selector("#playback[data-ready='1']", timeout=120000)
    n = int(page.get_attribute("#playback", "data-frames"))
    assert n > 20
    phases = page.locator("#pb-phases li").all_inner_texts()
    assert len(phases) >= 5 and phases[0].startswith("calibrate ok")
    assert page.locator("#pb-timeline div").count() == len(phases)
    assert page.locator("#pb-forces polyline.force-line").count() == 4
    page.wait_for_function("() => document.getElementById('pb-frame').naturalWidth > 0")
    # Scrub to the middle: another frame, a time, a current phase.
    page.fill("#pb-slider", str(n // 2))
    page.dispatch_event("#pb-slider", "input")
    page.wait_for_function(f"() => document.getElementById('pb-frame').src.endsWith('/frames/{n // 2}.png')")
    assert page.inner_text("#pb-time").startswith("t = ")
    assert page.locator("#pb-phases li.current").count() == 1
    assert page.inner_text("#sim-result").split(":")[0] in ("success", "grasping failure", "manipulation failure")
    page.screenshot(path=str(artifacts / "playback.png"), full_page=True)
