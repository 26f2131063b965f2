"""Simulated trials (vgrasp.simulate), the execution helpers the core exposes (hand
kinematics, LED detection, the automatic seed), and the `simulate` / `experiment` commands.

A trial takes about 0.5-1.5 s; the fast tests share trials through module fixtures and
run about twenty in all. The per-object pick-up rates are in the slow tests.
"""

import json
import subprocess
import sys

import numpy as np
import pytest
import vgrasp
from conftest import assert_clean_error, run_cli
from vgrasp.cli import main
from vgrasp.config import config_to_dict

VISION_PHASES = ["calibrate", "plan", "preshape", "approach", "force", "lift", "manipulate"]
TACTILE_PHASES = ["preshape", "approach", "force", "lift", "manipulate"]
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def square_mm(side=44.0):
    h = side / 2
    return np.array([[-h, -h], [h, -h], [h, h], [-h, h]], dtype=float)


def comparable(d: dict) -> dict:
    """A trial's JSON without what depends on the machine's speed (wall clock)."""
    d = json.loads(json.dumps(d, allow_nan=False))
    d.pop("timing")
    if d.get("plan"):
        d["plan"].pop("timing_ms", None)
    return d


def simulate_ideal(*args, **kwargs):
    """The exact world (realism profile "ideal"): these are regression tests of it; the
    realistic world is tested at the end of this file and in tests/cpp/sim/test_realism.cpp."""
    return vgrasp.simulate(*args, profile="ideal", **kwargs)


def faults(**kw) -> vgrasp.CameraFaults:
    f = vgrasp.CameraFaults()
    for k, v in kw.items():
        setattr(f, k, v)
    return f


@pytest.fixture(scope="module")
def vision_trial():
    (t,) = simulate_ideal("hexagon", strategy="vision", trials=1, random_seed=1)
    return t


def servo_start_frame(trial) -> int:
    """The first camera frame of the visual servo: its frames are the trial's last ones, one
    per iteration (how many the calibration takes before them depends on how soon the LEDs
    stand still after each of its moves)."""
    d = trial.to_dict()
    return d["frames"]["captured"] - max(f["servo_iterations"] for f in d["fingers"])


@pytest.fixture(scope="module")
def tactile_trial():
    (t,) = simulate_ideal("hexagon", strategy="tactile", trials=1, random_seed=1)
    return t


# ---- one trial and its report


def check_report(d: dict, strategy: str) -> None:
    text = json.dumps(d, allow_nan=False)  # strict JSON: no NaN or infinity anywhere
    assert json.loads(text) == d  # and only plain JSON types (no tuples, no numpy scalars)
    assert d["object"] == "hexagon" and d["strategy"] == strategy and d["trial"] == 0
    o = d["outcome"]
    assert o["result"] == "success"
    assert o["picked_up"] and o["held_through_manipulation"]
    assert o["controller_grasped"] and o["controller_manipulated"]
    assert o["failed_phase"] is None and o["failure"] is None
    assert o["lift_height_mm"] > 20 and o["final_height_mm"] > 20
    assert [p["name"] for p in d["phases"]] == (VISION_PHASES if strategy == "vision" else TACTILE_PHASES)
    assert all(p["ok"] for p in d["phases"])
    starts = [p["start_s"] for p in d["phases"]]
    assert starts == sorted(starts) and all(p["end_s"] >= p["start_s"] for p in d["phases"])
    assert [f["name"] for f in d["fingers"]] == ["thumb", "index", "middle", "ring"] == list(vgrasp.FINGER_NAMES)
    for f in d["fingers"]:
        assert f["contact"] and f["measured_force_n"] > 0 and f["true_force_n"] > 0
        assert f["out_of_range_cycles"] >= 0 and f["led_lost_frames"] == 0
    t = d["timing"]
    assert t["sim_s"] > 1 and t["wall_s"] > 0 and t["real_time_factor"] > 0
    assert t["real_time_factor"] == pytest.approx(t["sim_s"] / t["wall_s"], rel=0.02)
    assert d["phases"][-1]["end_s"] <= t["sim_s"] + 1e-3


def test_vision_trial_succeeds_and_reports(vision_trial):
    t = vision_trial
    assert t.result == "success"
    d = t.to_dict()
    check_report(d, "vision")
    assert d["plan"]["feasible"] and len(d["plan"]["grasp"]["g"]) == 5
    assert d["seed"]["source"] and len(d["seed"]["point_px"]) == 2
    assert d["frames"]["captured"] > 0 and d["frames"]["dropped"] == 0
    assert d["grip_n"] > 0 and d["estimated_mass_g"] > 0
    for f in d["fingers"]:
        assert f["servo_iterations"] > 0 and f["final_image_error_px"] >= 0
        assert f["planned_force_n"] > 0
        assert np.asarray(f["jacobian_px_per_mm"]).shape == (2, 2)
    assert t.plan is not None and t.plan.feasible


def test_tactile_trial_succeeds_and_reports(tactile_trial):
    t = tactile_trial
    assert t.result == "success"
    d = t.to_dict()
    check_report(d, "tactile")
    # the baseline uses no camera and plans nothing
    assert d["plan"] is None and t.plan is None
    assert d["frames"] == {"captured": 0, "dropped": 0}
    assert all(f["servo_iterations"] == 0 for f in d["fingers"])


def test_same_random_seed_same_trial(vision_trial):
    (again,) = simulate_ideal("hexagon", strategy="vision", trials=1, random_seed=1)
    assert comparable(again.to_dict()) == comparable(vision_trial.to_dict())


def test_trials_of_a_run_differ():
    a, b = simulate_ideal("triangle", trials=2, random_seed=5, jobs=2)
    da, db = a.to_dict(), b.to_dict()
    assert (da["trial"], db["trial"]) == (0, 1)
    assert da["placement"] != db["placement"] and da["camera_truth"] != db["camera_truth"]


def test_jobs_do_not_change_results():
    serial = simulate_ideal("square", trials=2, random_seed=3, jobs=1)
    threaded = simulate_ideal("square", trials=2, random_seed=3, jobs=2)
    assert [t.index for t in threaded] == [0, 1]
    assert [comparable(t.to_dict()) for t in threaded] == [comparable(t.to_dict()) for t in serial]


def test_outline_array_and_file(tmp_path):
    pts = square_mm(44.0)
    f = tmp_path / "block.json"
    f.write_text(json.dumps(pts.tolist()))
    (from_array,) = simulate_ideal(pts, trials=1, random_seed=2)
    (from_file,) = simulate_ideal(str(f), trials=1, random_seed=2)
    assert from_array.object_name == "outline" and from_file.object_name == "block"
    assert from_array.result == "success", from_array.report.failure
    # An outline has no documented mass: the paper objects' density, 1.15 g/cm^3, 25 mm tall.
    assert from_array.to_dict()["placement"]["mass_g"] == pytest.approx(44.0 * 44.0 * 25.0 * 1.15e-3, abs=0.01)
    a, b = comparable(from_array.to_dict()), comparable(from_file.to_dict())
    assert a.pop("object") == "outline" and b.pop("object") == "block"
    assert a == b  # the same points give the same trial, from an array or a file


@pytest.mark.parametrize(
    "obj, kwargs, fragment",
    [
        ("blob", {}, "neither a paper object"),
        ("hexagon", {"strategy": "foo"}, "strategy"),
        ("hexagon", {"trials": 0}, "trials"),
        ("hexagon", {"jobs": 0}, "jobs"),
        ("hexagon", {"random_seed": -1}, "random_seed"),
        ("hexagon", {"random_seed": 2**64}, "random_seed"),
        ("hexagon", {"random_seed": 1.5}, "random_seed"),
        (np.array([[0.0, 0.0], [40.0, 20.0], [40.0, 0.0], [0.0, 30.0]]), {}, "crosses itself"),
        (np.array([[0.0, 0.0], [10.0, 0.0]]), {}, "at least 3"),
        ([[0.0, 0.0], [10.0, 0.0], [np.nan, 4.0], [0.0, 10.0]], {}, "finite"),
    ],
    ids=["unknown-object", "strategy", "trials", "jobs", "negative-seed", "huge-seed", "float-seed",
         "self-intersecting", "two-points", "nan"],
)
def test_bad_inputs_raise_input_error(obj, kwargs, fragment):
    with pytest.raises(vgrasp.InputError, match=fragment):
        simulate_ideal(obj, **kwargs)


def test_unknown_object_names_the_paper_objects():
    with pytest.raises(vgrasp.InputError) as e:
        simulate_ideal("blob")
    assert all(name in str(e.value) for name in vgrasp.object_names())


def test_bad_outline_file(tmp_path):
    f = tmp_path / "bowtie.json"
    f.write_text("[[0, 0], [40, 20], [40, 0], [0, 30]]")
    with pytest.raises(vgrasp.InputError, match="crosses itself"):
        simulate_ideal(str(f))
    g = tmp_path / "broken.json"
    g.write_text("[[0, 0], [10, 0")
    with pytest.raises(vgrasp.InputError, match="malformed JSON"):
        simulate_ideal(str(g))


# ---- faults of the simulated camera


def test_long_hidden_led_is_a_reported_failure(vision_trial):
    start = servo_start_frame(vision_trial) + 4  # during the visual servo
    (t,) = simulate_ideal("hexagon", trials=1, random_seed=1,
                           faults=faults(hide_led_finger=0, hide_led_from=start, hide_led_frames=100))
    d = t.to_dict()
    json.dumps(d, allow_nan=False)
    assert t.result == "grasping failure"
    assert d["outcome"]["failed_phase"] == "preshape"
    assert "LED lost" in d["outcome"]["failure"] and "thumb" in d["outcome"]["failure"]
    assert d["phases"][-1]["name"] == "preshape" and not d["phases"][-1]["ok"]
    assert d["fingers"][0]["led_lost_frames"] >= 25
    assert [f["led_lost_frames"] for f in d["fingers"][1:]] == [0, 0, 0]


def test_led_hidden_from_the_start_fails_calibration():
    (t,) = simulate_ideal("hexagon", trials=1, random_seed=1,
                           faults=faults(hide_led_finger=2, hide_led_from=0, hide_led_frames=1000))
    assert t.result == "grasping failure"
    assert t.report.failed_phase == "calibrate" and "LED lost" in t.report.failure
    assert t.to_dict()["plan"] is None


def test_dropped_frames_and_a_short_hidden_led_are_waited_out(vision_trial):
    # The drops during the calibration delay the servo by a frame each; the hide falls in it.
    start = servo_start_frame(vision_trial) + 8
    f = faults(drop_frames=[3, 4, 20], hide_led_finger=1, hide_led_from=start, hide_led_frames=10)
    (t,) = simulate_ideal("hexagon", trials=1, random_seed=1, faults=f)
    d = t.to_dict()
    assert t.result == "success", t.report.failure
    assert d["frames"]["dropped"] == 3
    assert d["frames"]["captured"] > vision_trial.to_dict()["frames"]["captured"]
    assert d["fingers"][1]["led_lost_frames"] == 10


def test_bad_fault_is_an_input_error():
    with pytest.raises(vgrasp.InputError, match="hide_led_finger"):
        simulate_ideal("hexagon", faults=faults(hide_led_finger=7, hide_led_frames=5))


# ---- the hand's kinematics


@pytest.fixture(scope="module")
def hand():
    return vgrasp.HandKinematics()


@pytest.mark.parametrize("i", range(4))
def test_forward_of_inverse_is_the_point(hand, i):
    k = hand.finger(i)
    g = k.geometry
    assert g.name == vgrasp.FINGER_NAMES[i]
    centre = np.asarray(k.range_centre)
    poly = np.asarray(k.range_polygon)
    # the range centre, the start position and points between the centre and the boundary
    points = [centre, np.asarray(g.start_mm)] + [centre + s * (v - centre) for v in poly[::9] for s in (0.3, 0.9)]
    for p in points:
        assert k.range_margin(p) > 0
        q = k.inverse(p)
        assert q is not None, p
        assert len(q) == 4
        assert all(lo - 1e-9 <= x <= hi + 1e-9 for x, lo, hi in zip(q, g.q_min, g.q_max))
        tip = np.asarray(k.forward(q))
        assert tip[:2] == pytest.approx(p, abs=1e-6)
        assert abs(tip[2]) < 1e-6  # in the tip plane


@pytest.mark.parametrize("i", range(4))
def test_inverse_is_none_outside_the_range(hand, i):
    k = hand.finger(i)
    centre = np.asarray(k.range_centre)
    poly = np.asarray(k.range_polygon)
    for v in poly[::12]:
        outside = centre + 1.3 * (v - centre)
        assert k.range_margin(outside) < 0
        assert k.inverse(outside) is None
        clamped = np.asarray(k.clamp_to_range(outside))
        assert abs(k.range_margin(clamped)) < 1e-6
        assert k.inverse(clamped + 0.02 * (centre - clamped) / np.linalg.norm(centre - clamped)) is not None
    assert k.inverse(centre + np.array([500.0, 500.0])) is None


def test_finger_index_out_of_range_is_an_error():
    # in a child process, so that a crash (reading past the array) would fail the test, not the run
    code = ("import vgrasp\n"
            "k = vgrasp.HandKinematics()\n"
            "for i in (4, -1):\n"
            "    try:\n"
            "        k.finger(i).geometry.name\n"
            "    except (vgrasp.Error, IndexError, ValueError):\n"
            "        pass\n"
            "    else:\n"
            "        raise SystemExit(f'finger({i}) gave no error')\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr or f"exit code {p.returncode}"


# ---- LED detection and the automatic seed on synthetic images


def synthetic_frame(leds=((40.0, 30.0), (280.0, 40.0), (60.0, 200.0), (250.0, 210.0)), noise=0.0):
    """A grey 320 x 240 frame: light background, a dark disc (the object), four bright LEDs."""
    yy, xx = np.mgrid[:240, :320]
    img = np.full((240, 320), 200.0)
    img[(xx - 160) ** 2 + (yy - 120) ** 2 < 50**2] = 55
    for cx, cy in leds:
        img[(xx - cx) ** 2 + (yy - cy) ** 2 < 4**2] = 255
    if noise:
        img += np.random.default_rng(3).normal(0, noise, img.shape)
        for cx, cy in leds:  # the LEDs saturate
            img[(xx - cx) ** 2 + (yy - cy) ** 2 < 4**2] = 255
    return np.clip(img, 0, 255).astype(np.uint8)


def test_detect_leds_on_a_synthetic_frame():
    leds = np.array([[40.0, 30.0], [280.0, 40.0], [60.0, 200.0], [250.0, 210.0]])
    for img in (synthetic_frame(), synthetic_frame(noise=3.0)):
        found = vgrasp.detect_leds(img)
        assert found.shape == (4, 2)
        assert found == pytest.approx(leds, abs=0.3)  # sorted by y, then x
    assert vgrasp.detect_leds(np.full((240, 320), 200, np.uint8)).shape[0] == 0
    # a view of the array (mirrored: non-contiguous) is read correctly
    mirrored = vgrasp.detect_leds(synthetic_frame()[:, ::-1])
    assert sorted(map(tuple, np.round(mirrored, 3))) == sorted((319 - x, y) for x, y in leds)


def test_find_object_seed_on_a_synthetic_frame():
    seed = vgrasp.find_object_seed(synthetic_frame(noise=3.0))
    assert seed is not None
    assert np.hypot(seed[0] - 160, seed[1] - 120) < 3
    assert vgrasp.find_object_seed(np.full((240, 320), 200, np.uint8)) is None
    blank = np.clip(200 + np.random.default_rng(1).normal(0, 3, (240, 320)), 0, 255).astype(np.uint8)
    assert vgrasp.find_object_seed(blank) is None
    cut = np.full((240, 320), 200, np.uint8)
    cut[:, :100] = 55  # only an object cut by the border
    assert vgrasp.find_object_seed(cut) is None


@pytest.mark.parametrize("fn", [vgrasp.detect_leds, vgrasp.find_object_seed], ids=["detect_leds", "find_object_seed"])
@pytest.mark.parametrize(
    "bad, fragment",
    [
        (np.zeros((240, 320, 3), np.uint8), "grey"),
        (np.zeros((240, 320), np.float64), "uint8"),
        (np.zeros((0, 0), np.uint8), "empty"),
    ],
    ids=["colour", "float", "empty"],
)
def test_leds_and_seed_refuse_bad_images(fn, bad, fragment):
    with pytest.raises(vgrasp.InputError, match=fragment):
        fn(bad)


def test_leds_and_seed_on_a_simulated_frame(vision_trial):
    (t,) = simulate_ideal("hexagon", trials=1, random_seed=1, keep_frames=True)
    # keeping the frames changes nothing else
    assert comparable(t.to_dict()) == comparable(vision_trial.to_dict())
    frame = t.report.frame_initial
    assert frame.ndim == 2 and frame.dtype == np.uint8
    assert vgrasp.detect_leds(frame).shape == (4, 2)
    seed = vgrasp.find_object_seed(frame)
    assert seed is not None and t.report.seed_source == "auto"
    assert seed == pytest.approx(t.report.seed_px, abs=1e-9)
    assert t.report.frame_grasped is not None and t.report.frame_lifted is not None


# ---- the command line


def run_main(capsys, *args):
    """vgrasp.cli.main in this process; returns (code, stdout, stderr)."""
    try:
        code = main([str(a) for a in args])
    except SystemExit as e:  # argparse's own errors
        code = e.code
    out, err = capsys.readouterr()
    return code, out, err


def test_cli_simulate_json_and_figures(tmp_path):
    out, figs = tmp_path / "run.json", tmp_path / "figs"
    code, stdout, err = run_cli("simulate", "--profile", "ideal", "hexagon", "--json", out, "--figures", figs)
    assert code == 0, err
    d = json.loads(out.read_text())
    assert d["object"] == "hexagon" and d["strategy"] == "vision"
    assert len(d["trials"]) == 1 and d["trials"][0]["outcome"]["result"] == "success"
    pngs = list(figs.glob("*.png"))
    assert [p.name for p in pngs] == ["hexagon_vision_0.png"]
    assert pngs[0].read_bytes()[:8] == PNG_MAGIC
    assert "picked up 1/1" in stdout


def test_cli_simulate_failure_exit_4_with_report(tmp_path, vision_trial):
    out = tmp_path / "run.json"
    start = servo_start_frame(vision_trial) + 4  # the CLI's trial is the fixture's (random seed 1)
    code, stdout, err = run_cli("simulate", "--profile", "ideal", "hexagon", "--hide-led", f"thumb:{start}:100",
                                "--json", out)
    assert code == 4, err
    assert "Traceback" not in err
    assert "LED lost" in stdout
    assert json.loads(out.read_text())["trials"][0]["outcome"]["failed_phase"] == "preshape"


def test_cli_bad_object_subprocess():
    code, _, err = run_cli("simulate", "--profile", "ideal", "blob")
    assert_clean_error(code, err, 2, "blob", "neither a paper object")


@pytest.mark.parametrize(
    "args, fragments",
    [
        (["simulate", "blob"], ["neither a paper object"]),
        (["simulate", "hexagon", "--hide-led", "pinky:1:2"], ["--hide-led", "FINGER:FROM:FRAMES"]),
        (["simulate", "hexagon", "--hide-led", "thumb:1"], ["--hide-led"]),
        (["simulate", "hexagon", "--hide-led", "thumb:x:3"], ["--hide-led"]),
        (["simulate", "hexagon", "--hide-led", "thumb:-1:3"], ["--hide-led", "negative"]),
        (["simulate", "hexagon", "--drop-frames", "3,a"], ["--drop-frames"]),
        (["simulate", "hexagon", "--extra-noise", "500"], ["--extra-noise"]),
        (["simulate", "hexagon", "--trials", "0"], ["--trials"]),
        (["simulate", "hexagon", "--jobs", "0"], ["jobs"]),
        (["simulate", "hexagon", "--random-seed", "-1"], ["random_seed"]),
        (["simulate", "hexagon", "--strategy", "foo"], ["--strategy"]),
        (["experiment", "figures", "{tmp}/f", "--objects", "triangle,blob"], ["--objects", "blob"]),
        (["experiment", "figures", "{tmp}/f", "--objects", ","], ["--objects"]),
        (["experiment", "figures"], ["output folder"]),
        (["experiment", "table1", "{tmp}/t"], ["--out"]),
        (["experiment", "table1", "--objects", "triangle"], ["--objects"]),
        (["experiment", "table1", "--trials", "0"], ["--trials"]),
    ],
)
def test_cli_usage_errors(capsys, tmp_path, args, fragments):
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    code, _, err = run_main(capsys, *args)
    assert_clean_error(code, err, 2, *fragments)
    assert not (tmp_path / "f").exists()  # nothing created on a usage error


def test_cli_unwritable_json_folder(capsys, tmp_path):
    a_file = tmp_path / "file.txt"
    a_file.write_text("x")
    for target in (tmp_path / "no" / "such" / "run.json", a_file / "run.json"):
        code, _, err = run_main(capsys, "simulate", "hexagon", "--json", target)
        assert_clean_error(code, err, 2, "cannot write")
    code, _, err = run_main(capsys, "simulate", "hexagon", "--figures", a_file / "figs")
    assert_clean_error(code, err, 2, "--figures")


def test_cli_experiment_figures(tmp_path):
    out = tmp_path / "figs"
    code, stdout, err = run_cli("experiment", "figures", out, "--objects", "triangle")
    assert code == 0, err
    assert sorted(p.name for p in out.iterdir()) == ["triangle_execution.png"]
    assert (out / "triangle_execution.png").read_bytes()[:8] == PNG_MAGIC
    assert "triangle" in stdout


def test_cli_experiment_table1(tmp_path):
    out = tmp_path / "t1"
    code, stdout, err = run_cli("experiment", "table1", "--trials", 1, "--out", out)
    assert code == 0, err
    assert sorted(p.name for p in out.iterdir()) == ["table1.json", "table1.md", "table1_trials.jsonl"]
    res = json.loads((out / "table1.json").read_text())
    assert res["trials"] == 1
    assert sorted(res["cells"]) == ["hexagon/tactile", "hexagon/vision", "triangle/tactile", "triangle/vision"]
    for key, cell in res["cells"].items():
        assert cell["trials"] == 1 and len(cell["per_trial"]) == 1
        assert cell["grasping_failures"] + cell["manipulation_failures"] + cell["successes"] == 1
        obj, strategy = key.split("/")
        assert (cell["object"], cell["strategy"]) == (obj, strategy)
    md = (out / "table1.md").read_text()
    assert "| Hexagon |" in md and "| Triangle |" in md
    assert "Tactile: grasping" in md and "Vision: manipulation" in md


# ---- slow: every paper object, randomised


# Measured with bench/bench_execution.py (commit 804cdb9): 10 randomised vision trials per
# object with random seed 1 and 10 with seed 11, 180 in all, every one picked up and held
# through the manipulation. A pick-up rate that high leaves no reason to accept a miss, so
# all three trials per object must be picked up; the hold is asserted for at least two of
# three (also 180/180 measured), the manipulation's margins being smaller than the grasp's.
# The trials are seeded (these are the first three of the seed-11 run): the outcome does
# not vary between runs of one build.
@pytest.mark.slow
@pytest.mark.parametrize("name", ["cross", "circle", "hexagon", "pentagon", "pie_slice", "square", "star",
                                  "trapezoid", "triangle"])
def test_every_paper_object_is_picked_up(name):
    assert name in vgrasp.object_names()
    trials = simulate_ideal(name, strategy="vision", trials=3, random_seed=11, jobs=2)
    reasons = [f"trial {t.index}: {t.result}: {t.report.failed_phase}: {t.report.failure}"
               for t in trials if t.result != "success"]
    assert sum(t.outcome.picked_up for t in trials) == 3, reasons
    assert sum(t.result == "success" for t in trials) >= 2, reasons


def test_cli_json_is_written_even_when_a_figure_cannot_be(tmp_path, capsys):
    figs = tmp_path / "figs"
    (figs / "hexagon_vision_0.png").mkdir(parents=True)  # a folder where the figure should go
    out = tmp_path / "out.json"
    rc = main(["simulate", "hexagon", "--json", str(out), "--figures", str(figs)])
    err = capsys.readouterr().err
    assert rc == 2
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1 and "hexagon_vision_0.png" in err
    assert json.loads(out.read_text())["trials"][0]["outcome"]["result"] == "success"
    assert not list(figs.glob("*.part*"))


def test_cli_json_into_a_folder_is_refused_before_running(tmp_path, capsys):
    rc = main(["simulate", "hexagon", "--json", str(tmp_path)])
    assert rc == 2
    assert "is a folder" in capsys.readouterr().err


def test_demo_refuses_an_unknown_grasp_object_before_writing(tmp_path, capsys):
    out = tmp_path / "demo"
    assert main(["demo", "--out", str(out), "--grasp-object", "nosuch"]) == 2
    assert "unknown object" in capsys.readouterr().err
    assert not out.exists()


# ---- realism profiles: the default world is "realistic"; every trial records its truth


@pytest.fixture(scope="module")
def realistic_trial():
    (t,) = vgrasp.simulate("hexagon", trials=1, random_seed=4)
    return t


def test_default_profile_is_realistic_and_the_trial_records_its_truth(realistic_trial):
    d = json.loads(json.dumps(realistic_trial.to_dict(), allow_nan=False))
    assert d["profile"] == "realistic"
    truth = d["truth"]
    # The drawn values lie within the realistic bounds (docs/configuration.md).
    assert 15 <= truth["object_height_mm"] <= 40
    assert 0.4 <= truth["fingertip_friction"] <= 1.0
    assert 0.3 <= truth["table_friction"] <= 0.6
    assert all(abs(s - 1) <= 0.03 + 1e-9 for f in truth["link_scale"] for s in f)
    assert any(abs(z) > 0 for f in truth["joint_zero_offset_deg"] for z in f)
    assert truth["tip_compliance_mm_per_n"] == 1.5
    o = d["outcome"]
    assert o["result"] in ("success", "grasping failure", "manipulation failure")
    assert o["controller_result"] in ("success", "grasping failure", "manipulation failure")
    assert o["controller_agrees"] == (o["controller_result"] == o["result"])
    assert (o["reason"] is None) == (o["result"] == "success")
    assert set(o["judge"]) >= {"lift_lowest_mm", "lift_tilt_deg", "lift_tips"}


def test_profile_argument_config_keys_and_dicts():
    (ideal,) = vgrasp.simulate("square", trials=1, random_seed=2, profile="ideal")
    truth = ideal.to_dict()["truth"]
    assert ideal.profile == "ideal"
    assert truth["object_height_mm"] == vgrasp.object_spec("square").height_mm
    assert truth["link_scale"] == [[1.0, 1.0, 1.0]] * 4
    # A profile given as an argument replaces the configuration's; the file's keys override it.
    cfg = vgrasp.load_config({"realism": {"profile": "ideal", "servo_lag_s": 0.05}}, profile="harsh")
    d = config_to_dict(cfg)["realism"]
    assert d["profile"] == "harsh" and d["servo_lag_s"] == 0.05 and d["backlash_deg"] == 1.0
    back = vgrasp.load_config(config_to_dict(cfg))
    assert back.to_toml() == cfg.to_toml()
    with pytest.raises(vgrasp.ConfigError, match="realism.profile"):
        vgrasp.load_config(None, profile="heroic")
    with pytest.raises(vgrasp.ConfigError, match="realism.profile"):
        vgrasp.load_config({"realism": {"profile": "heroic"}})


def test_cli_simulate_profile_flag(tmp_path):
    out = tmp_path / "run.json"
    code, stdout, err = run_cli("simulate", "square", "--profile", "ideal", "--json", out)
    assert code == 0, err
    d = json.loads(out.read_text())
    assert d["profile"] == "ideal" and d["trials"][0]["profile"] == "ideal"
    assert "ideal" in stdout and "disagreed with the truth in 0" in stdout
    code, _, err = run_cli("simulate", "square", "--profile", "heroic")
    assert code == 2 and "Traceback" not in err
