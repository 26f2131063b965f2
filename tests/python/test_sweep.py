"""The sweep engine (vgrasp.sweep): tasks and keys, the local process pool, the JSON-lines
results file, resume, Ctrl-C, the Wilson interval. Ray is tested in test_sweep_ray.py (one
Ray instance for the whole session, only there).

The trials run under the default profile (``realistic`` once the core has profiles); each
takes about 1 s, and the module runs about twenty."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest
import vgrasp
from conftest import assert_clean_error, run_cli
from vgrasp import sweep
from vgrasp.simulate import _spec_for


def tasks(n=3, obj="hexagon", config=None, first=0):
    """Trial 0 with the vision strategy, the others with the (shorter) tactile one."""
    return [sweep.make_task(obj, "vision" if i == 0 else "tactile", seed=1000 + i, config=config, index=i,
                            random_seed=1)
            for i in range(first, first + n)]


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    """Three trials run one after the other in this process, streamed to a file."""
    out = tmp_path_factory.mktemp("serial") / "trials.jsonl"
    ts = tasks(3)
    res = sweep.run_sweep(ts, out=str(out), engine=sweep.LocalEngine(jobs=1))
    return ts, res, out


# ---- statistics


def test_wilson_interval_against_hand_computed_values():
    # 8 of 10, z = 1.96: p = 0.8, z^2/n = 0.38415, centre = (0.8 + 0.19207) / 1.38415 = 0.71676,
    # half-width = 1.96 / 1.38415 * sqrt(0.8 * 0.2 / 10 + 3.8415 / 400) = 0.22660 -> [0.4902, 0.9433]
    lo, hi = sweep.wilson(8, 10)
    assert lo == pytest.approx(0.4902, abs=1e-4) and hi == pytest.approx(0.9433, abs=1e-4)
    assert sweep.wilson(0, 10) == pytest.approx((0.0, 0.2775), abs=1e-4)  # z^2 / (n + z^2)
    assert sweep.wilson(10, 10) == pytest.approx((0.7225, 1.0), abs=1e-4)
    assert sweep.wilson(38, 40) == pytest.approx((0.8350, 0.9862), abs=1e-4)
    assert sweep.wilson(0, 0) == (0.0, 1.0)
    lo, hi = sweep.wilson(5, 10)
    assert lo + hi == pytest.approx(1.0) and lo < 0.5 < hi  # symmetric at one half
    with pytest.raises(ValueError):
        sweep.wilson(11, 10)


def test_summarize_splits_grasping_and_manipulation_failures():
    def t(picked, held):
        return {"outcome": {"picked_up": picked, "held_through_manipulation": held}}

    s = sweep.summarize([t(True, True)] * 7 + [t(False, False)] * 2 + [t(True, False)])
    assert (s["trials"], s["successes"], s["grasping_failures"], s["manipulation_failures"]) == (10, 7, 2, 1)
    assert s["success_interval_95"] == sweep.interval(7, 10)
    assert s["grasping_failure_interval_95"] == sweep.interval(2, 10)


# ---- tasks and keys


def test_config_hash_follows_the_effective_configuration():
    a = sweep.config_hash({"execution": {"servo_gain": 0.6, "servo_tolerance_px": 1.5}}, "ideal")
    b = sweep.config_hash({"execution": {"servo_tolerance_px": 1.5, "servo_gain": 0.6}}, "ideal")
    default = sweep.config_hash({}, "ideal")
    assert a == b == default  # the values written are the defaults: the same configuration
    assert sweep.config_hash({"execution": {"servo_gain": 0.5}}, "ideal") != default
    if sweep.profiles_supported():
        assert sweep.config_hash({}, "harsh") != default


def test_task_key_and_bad_tasks():
    t = tasks(1)[0]
    assert sweep.task_key(t) == ("hexagon", "vision", 1000, t["profile"], t["config_hash"])
    assert sweep.task_key(tasks(2)[1])[1:3] == ("tactile", 1001)
    assert t["profile"] == sweep.default_profile()
    with pytest.raises(vgrasp.InputError, match="strategy"):
        sweep.make_task("hexagon", "telepathy", seed=1)
    with pytest.raises(vgrasp.InputError, match="neither a paper object"):
        sweep.make_task("blob", "vision", seed=1)
    with pytest.raises(vgrasp.ConfigError, match="profile"):
        sweep.make_task("hexagon", "vision", seed=1, profile="gentle")
    with pytest.raises(vgrasp.ConfigError, match="servo_gain"):
        sweep.make_task("hexagon", "vision", seed=1, config={"execution": {"servo_gain": "fast"}})
    with pytest.raises(vgrasp.InputError, match="jobs"):
        sweep.LocalEngine(jobs=0)
    with pytest.raises(vgrasp.InputError, match="engine"):
        sweep.make_engine("dask")


def test_an_outline_task_keys_on_its_points(tmp_path):
    pts = [[-20.0, -15.0], [20.0, -15.0], [20.0, 15.0], [-20.0, 15.0]]
    a = sweep.make_task(pts, "vision", seed=1)
    b = sweep.make_task([[-20.0, -15.0], [20.0, -15.0], [20.0, 16.0], [-20.0, 15.0]], "vision", seed=1)
    f = tmp_path / "box.json"
    f.write_text(json.dumps(pts))
    c = sweep.make_task(str(f), "vision", seed=1)
    assert a["object"] != b["object"] and a["object"].startswith("outline@")
    assert c["object"].startswith("box@") and c["object"].split("@")[1] == a["object"].split("@")[1]
    assert c["outline_mm"] == pts


# ---- the engine and the file


def test_sweep_streams_every_record_and_matches_simulate(serial):
    ts, res, out = serial
    lines = out.read_text().splitlines()
    assert len(lines) == 3 and res.ran == 3 and res.resumed == 0
    recs = [json.loads(x) for x in lines]
    assert {sweep.record_key(r) for r in recs} == {sweep.task_key(t) for t in ts}
    for r in recs:
        assert r["trial"]["profile"] == ts[0]["profile"]
        assert r["trial"]["outcome"]["result"] in ("success", "grasping failure", "manipulation failure")
        assert r["wall"]["wall_s"] > 0 and "wall_s" not in r["trial"]["timing"]
    # the same trial as `vgrasp.simulate` runs it (same object, seed, configuration)
    cfg = sweep.build_config({}, ts[0]["profile"])
    first = ts[0]
    spec, _ = _spec_for("hexagon", "vision", first["seed"], 8.0)
    direct = vgrasp.Trial(vgrasp.run_trial(spec, cfg), cfg, index=0, random_seed=1).to_dict()
    got = sweep.full_trial(res.records[sweep.task_key(first)])
    assert got["outcome"] == direct["outcome"] and got["fingers"] == direct["fingers"]
    assert got["placement"] == direct["placement"] and got["camera_truth"] == direct["camera_truth"]


def test_pool_of_two_gives_byte_identical_records(serial):
    ts, res, _ = serial
    pooled = sweep.run_sweep(ts, engine=sweep.LocalEngine(jobs=2))
    for t in ts:
        k = sweep.task_key(t)
        assert sweep.canonical(pooled.records[k]) == sweep.canonical(res.records[k])
    assert len({r["wall"]["pid"] for r in pooled.records.values()} - {os.getpid()}) >= 1  # really elsewhere


def test_resume_skips_what_is_done_and_refuses_to_overwrite(serial, tmp_path):
    ts, res, out = serial
    f = tmp_path / "t.jsonl"
    f.write_text(out.read_text())
    with pytest.raises(vgrasp.InputError, match="already holds results"):
        sweep.run_sweep(ts, out=str(f))
    more = ts + tasks(1, first=3)
    again = sweep.run_sweep(more + ts[:1], out=str(f), resume=True, engine=sweep.LocalEngine(jobs=1))
    assert again.resumed == 3 and again.ran == 1
    keys = [sweep.record_key(json.loads(x)) for x in f.read_text().splitlines()]
    assert len(keys) == 4 and len(set(keys)) == 4
    done = sweep.run_sweep(more, out=str(f), resume=True)
    assert done.ran == 0 and done.resumed == 4 and len(f.read_text().splitlines()) == 4


def test_a_record_cut_short_is_dropped_and_rerun(serial, tmp_path):
    ts, res, out = serial
    lines = out.read_text().splitlines()
    f = tmp_path / "t.jsonl"
    f.write_text(lines[0] + "\n" + lines[1] + "\n" + lines[2][: len(lines[2]) // 2])  # killed mid-write
    recs = sweep.read_results(str(f))
    assert [sweep.record_key(r) for r in recs] == [sweep.record_key(json.loads(x)) for x in lines[:2]]
    again = sweep.run_sweep(ts, out=str(f), resume=True, engine=sweep.LocalEngine(jobs=1))
    assert again.ran == 1
    assert [json.loads(x)["key"] for x in f.read_text().splitlines()] == [json.loads(x)["key"] for x in
                                                                       lines[:2]] + [json.loads(lines[2])["key"]]
    bad = tmp_path / "bad.jsonl"
    bad.write_text(lines[0] + "\nnot json\n" + lines[1] + "\n")
    with pytest.raises(vgrasp.InputError, match="line 2"):
        sweep.read_results(str(bad))


def test_ctrl_c_ends_the_sweep_cleanly_and_resume_completes_it(tmp_path):
    out = tmp_path / "t1"
    cmd = [sys.executable, "-m", "vgrasp.cli", "experiment", "table1", "--trials", "1", "--profile", "ideal",
           "--jobs", "2", "--out", str(out)]
    # Ctrl-C's default action restored in the child: a test run started in the background
    # (`cmd &` in a script) inherits SIGINT ignored, and Python then installs no handler.
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env={**os.environ, "MPLBACKEND": "Agg"},
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    path = out / "table1_trials.jsonl"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and p.poll() is None:
        if path.exists() and len(path.read_text().splitlines()) >= 1:
            break
        time.sleep(0.05)
    assert p.poll() is None, p.communicate()
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert "interrupted" in err and "--resume" in err and "Traceback" not in err
    first = [json.loads(x) for x in path.read_text().splitlines()]  # every line whole
    assert 1 <= len(first) < 4
    assert not (out / "table1.json").exists()
    code, stdout, err = run_cli("experiment", "table1", "--trials", "1", "--profile", "ideal", "--jobs", "2",
                                "--out", out, "--resume")
    assert code == 0, err
    keys = [sweep.record_key(json.loads(x)) for x in path.read_text().splitlines()]
    assert len(keys) == 4 and len(set(keys)) == 4
    assert [sweep.record_key(r) for r in first] == keys[: len(first)]  # nothing rewritten
    res = json.loads((out / "table1.json").read_text())
    assert res["profile"] == "ideal" and all(c["trials"] == 1 for c in res["cells"].values())


def test_cli_experiment_usage_errors(tmp_path, capsys):
    from vgrasp.cli import main

    for args, frag in [(["experiment", "table1", "--engine", "local", "--address", "auto"], "--address"),
                       (["experiment", "table1", "--jobs", "0"], "--jobs"),
                       (["experiment", "table1", "--profile", "gentle"], "--profile"),
                       (["experiment", "table1", "--axes", "friction"], "--axes"),
                       (["experiment", "robustness", "--axes", "gravity"], "gravity"),
                       (["experiment", "robustness", "--axes", ","], "--axes"),
                       (["experiment", "robustness", "--objects", "blob"], "blob"),
                       (["experiment", "robustness", "--trials", "0"], "--trials"),
                       (["experiment", "robustness", str(tmp_path / "r")], "--out")]:
        try:
            code = main([*args, "--out", str(tmp_path / "o")] if args[-1] != str(tmp_path / "r") else args)
        except SystemExit as e:  # argparse's own errors
            code = e.code
        err = capsys.readouterr().err
        assert_clean_error(code, err, 2, frag)
    assert not (tmp_path / "r").exists()


def test_a_trial_that_cannot_run_stops_the_sweep_or_counts_as_a_failure(tmp_path):
    bad = dict(tasks(1)[0], object="nosuch")  # as a task from elsewhere might arrive: no such object
    rec = sweep.run_task(bad)
    assert rec["error"]["type"] == "InputError" and "nosuch" in rec["error"]["message"]
    with pytest.raises(vgrasp.InputError, match="nosuch"):
        sweep.run_sweep([bad], out=str(tmp_path / "a.jsonl"))
    assert (tmp_path / "a.jsonl").read_text() == ""
    res = sweep.run_sweep([bad], out=str(tmp_path / "b.jsonl"), keep_errors=True)
    (t,) = res.trials([bad])
    assert t["outcome"]["picked_up"] is False and t["outcome"]["reason"].startswith("could not run: InputError")
    assert sweep.summarize([t])["grasping_failures"] == 1
    again = sweep.run_sweep([bad], out=str(tmp_path / "b.jsonl"), keep_errors=True, resume=True)
    assert (again.ran, again.resumed) == (0, 1)
