"""The command line: outputs, exit codes, and every bad input of the issue."""

import json
import os
import shutil
import sys

import pytest
from conftest import assert_clean_error, circle_outline, run_cli


def test_plan_writes_json_and_figure(objects_dir, manifest, tmp_path):
    m = manifest["triangle"]
    out, fig = tmp_path / "t.json", tmp_path / "t.png"
    code, stdout, err = run_cli("plan", objects_dir / m["image"], "--seed", f"{m['seed'][0]},{m['seed'][1]}",
                                "--random-seed", 4, "--json", out, "--figure", fig, "--include-contour")
    assert code == 0, err
    d = json.loads(out.read_text())
    assert d["feasible"] and d["ga"]["random_seed"] == 4
    assert len(d["object"]["contour"]) == d["object"]["contour_points"]
    assert fig.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "Q=" in stdout


def test_plan_prints_json_without_json_option(objects_dir, manifest):
    m = manifest["circle"]
    code, stdout, err = run_cli("plan", objects_dir / m["image"], "--seed", f"{m['seed'][0]},{m['seed'][1]}")
    assert code == 0, err
    assert json.loads(stdout)["grasp"]["quality"] > 0


def test_plan_contour_json_and_csv(tmp_path):
    pts = circle_outline()
    j = tmp_path / "c.json"
    j.write_text(json.dumps(pts.tolist()))
    c = tmp_path / "c.csv"
    c.write_text("\n".join(f"{x},{y}" for x, y in pts))
    for f in (j, c):
        out = tmp_path / (f.name + ".plan.json")
        code, _, err = run_cli("plan", "--contour", f, "--json", out)
        assert code == 0, err
        assert json.loads(out.read_text())["input"] == {"contour": str(f)}


def test_objects_command(tmp_path):
    code, stdout, err = run_cli("objects", tmp_path / "objs")
    assert code == 0, err
    names = sorted(p.name for p in (tmp_path / "objs").iterdir())
    assert "objects.json" in names and len([n for n in names if n.endswith(".png")]) == 9


def test_installed_console_script():
    exe = shutil.which("vgrasp", path=os.path.dirname(sys.executable)) or shutil.which("vgrasp")
    assert exe, "the vgrasp command is not installed beside the interpreter"
    import subprocess

    p = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0 and p.stdout.startswith("vgrasp ")


@pytest.mark.slow
def test_demo_main_job(tmp_path):
    code, stdout, err = run_cli("demo", "--out", tmp_path / "demo")
    assert code == 0, err
    d = tmp_path / "demo"
    assert (d / "summary.md").exists() and (d / "all_objects.png").exists()
    table = (d / "summary.md").read_text()
    for name in ["cross", "circle", "hexagon", "pentagon", "pie_slice", "square", "star", "trapezoid", "triangle"]:
        assert f"| {name} |" in table
        assert json.loads((d / f"{name}.json").read_text())["feasible"]


# ---- bad input: exit code 2 (3 for an infeasible hand), one line on stderr, no traceback


@pytest.fixture
def square_image(objects_dir, manifest):
    m = manifest["square"]
    return objects_dir / m["image"], m["seed"]


def test_missing_empty_truncated_and_non_image_files(tmp_path, square_image):
    img, seed = square_image
    s = f"{seed[0]},{seed[1]}"
    empty = tmp_path / "empty.png"
    empty.write_bytes(b"")
    trunc = tmp_path / "trunc.png"
    trunc.write_bytes(img.read_bytes()[:2000])
    text = tmp_path / "notes.png"
    text.write_text("this is not an image\n")
    for path, frag in [(tmp_path / "nope.png", "cannot open"), (empty, "empty"), (trunc, "truncated"),
                       (text, "not an image")]:
        code, _, err = run_cli("plan", path, "--seed", s)
        assert_clean_error(code, err, 2, frag)


def test_truncated_jpeg(tmp_path, square_image):
    import vgrasp

    img, seed = square_image
    jpg = tmp_path / "sq.jpg"
    vgrasp.write_image(str(jpg), vgrasp.read_image(str(img)))
    cut = tmp_path / "cut.jpg"
    cut.write_bytes(jpg.read_bytes()[:-400])
    code, _, err = run_cli("plan", cut, "--seed", f"{seed[0]},{seed[1]}")
    assert_clean_error(code, err, 2, "truncated")
    code, _, err = run_cli("plan", jpg, "--seed", f"{seed[0]},{seed[1]}", "--json", tmp_path / "ok.json")
    assert code == 0, err


@pytest.mark.parametrize("seed, frag", [("5000,10", "outside"), ("-3,10", "outside"), ("abc", "--seed"),
                                        ("1,2,3", "--seed"), ("5,5", "background")])
def test_bad_seeds(square_image, seed, frag):
    img, _ = square_image
    code, _, err = run_cli("plan", img, f"--seed={seed}")
    assert_clean_error(code, err, 2, frag)


def test_region_too_small(square_image, tmp_path):
    img, seed = square_image
    cfg = tmp_path / "c.toml"
    cfg.write_text("[vision]\nmin_area_px = 10000000\n")
    code, _, err = run_cli("plan", img, "--seed", f"{seed[0]},{seed[1]}", "--config", cfg)
    assert_clean_error(code, err, 2, "too small")


@pytest.mark.parametrize(
    "content, frag",
    [
        ("[[0, 0], [1, 1]]", "at least 3"),
        ("[[0, 0], [10, 0], [NaN, 4], [0, 10]]", "not finite"),
        ("[[0, 0], [10, 0], [0, 1e999]]", "not finite"),
        ("[[0, 0], [10, 0", "malformed JSON"),
        ("[[0, 0], [10, 0], [\"a\", 3]]", "non-numeric"),
        ("", "empty"),
    ],
)
def test_bad_contours(tmp_path, content, frag):
    f = tmp_path / "c.json"
    f.write_text(content)
    code, _, err = run_cli("plan", "--contour", f)
    assert_clean_error(code, err, 2, frag)


@pytest.mark.parametrize(
    "toml, frag",
    [
        ("[ga]\npopulaton = 10\n", "ga.populaton"),
        ("[ga]\npopulation = \"x\"\n", "ga.population"),
        ("[ga]\npopulation = -4\n", "ga.population"),
        ("[hand]\ntip_radius_px = 0\n", "hand.tip_radius_px"),
        ("[hand.thumb]\ntip_radius_px = -2.0\n", "hand.thumb.tip_radius_px"),
        ("[ga\n", "c.toml:1"),
        # absurd values are refused, not run
        ("[hand.thumb]\nstart_px = [1e300, 1e300]\n", "hand.thumb.start_px"),
        ("[ga]\npopulation = 1000000\ngenerations = 1000000\n", "ga.population"),
        ("[hand]\nrange_scale = 1e300\n", "hand.range_scale"),
        ("[trajectory]\napproach_distance_px = 1e12\n", "trajectory.approach_distance_px"),
        ("[exhaustive]\nsamples = 2048\n", "exhaustive.samples"),
    ],
)
def test_bad_configs(square_image, tmp_path, toml, frag):
    img, seed = square_image
    cfg = tmp_path / "c.toml"
    cfg.write_text(toml)
    code, _, err = run_cli("plan", img, "--seed", f"{seed[0]},{seed[1]}", "--config", cfg)
    assert_clean_error(code, err, 2, frag)


def test_usage_errors(square_image):
    img, seed = square_image
    assert_clean_error(*run_cli("plan", img)[::2], 2, "--seed")
    code, _, err = run_cli("plan")
    assert_clean_error(code, err, 2, "either IMAGE")
    code, _, err = run_cli("plan", img, "--seed", "1,1", "--random-seed", "-1")
    assert_clean_error(code, err, 2, "random_seed")


def test_infeasible_hand_exit_3_with_json(square_image, tmp_path):
    img, seed = square_image
    cfg = tmp_path / "c.toml"
    cfg.write_text("[hand.thumb]\nrange_centre_px = [20, 20]\n"
                   "range_polygon_px = [[10, 10], [30, 10], [30, 30], [10, 30]]\n")
    out = tmp_path / "p.json"
    code, _, err = run_cli("plan", img, "--seed", f"{seed[0]},{seed[1]}", "--config", cfg, "--json", out)
    assert_clean_error(code, err, 3, "no feasible grasp")
    assert json.loads(out.read_text())["feasible"] is False


def test_failure_leaves_existing_output_untouched(square_image, tmp_path):
    img, _ = square_image
    out = tmp_path / "p.json"
    out.write_text('{"keep": true}')
    code, _, err = run_cli("plan", img, "--seed", "5,5", "--json", out)
    assert code == 2
    assert json.loads(out.read_text()) == {"keep": True}
    code, _, err = run_cli("plan", img, "--seed", "320,240", "--json", tmp_path / "no" / "dir" / "p.json")
    assert_clean_error(code, err, 2, "does not exist")


def test_random_seed_out_of_range(square_image):
    img, seed = square_image
    code, _, err = run_cli("plan", img, "--seed", f"{seed[0]},{seed[1]}", "--random-seed", "99999999999999999999")
    assert_clean_error(code, err, 2, "random_seed")


def test_self_intersecting_contour(tmp_path):
    f = tmp_path / "bowtie.json"
    f.write_text("[[0, 0], [200, 100], [200, 0], [0, 150]]")
    code, _, err = run_cli("plan", "--contour", f)
    assert_clean_error(code, err, 2, "crosses itself")


def test_png_with_trailing_bytes_and_truncated_bmp(square_image, tmp_path):
    import vgrasp

    img, seed = square_image
    s = f"{seed[0]},{seed[1]}"
    padded = tmp_path / "padded.png"
    padded.write_bytes(img.read_bytes() + b"\0" * 64)
    code, _, err = run_cli("plan", padded, "--seed", s, "--json", tmp_path / "p.json")
    assert code == 0, err
    bmp = tmp_path / "sq.bmp"
    vgrasp.write_image(str(bmp), vgrasp.read_image(str(img)))
    cut = tmp_path / "cut.bmp"
    cut.write_bytes(bmp.read_bytes()[: len(bmp.read_bytes()) // 2])
    code, _, err = run_cli("plan", cut, "--seed", s)
    assert_clean_error(code, err, 2, "truncated")


def test_image_over_the_size_limit(tmp_path):
    import numpy as np
    import vgrasp

    big = tmp_path / "big.png"
    vgrasp.write_image(str(big), np.full((6400, 6400), 200, np.uint8))  # 41 megapixels
    code, _, err = run_cli("plan", big, "--seed", "10,10")
    assert_clean_error(code, err, 2, "megapixel")
