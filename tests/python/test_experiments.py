"""The experiments on the sweep engine at a tiny size: Table 1 with its profile and Wilson
intervals, the robustness sweep's JSON and plots (one axis, two values, one object)."""

import json
import pathlib

import pytest
import vgrasp
from vgrasp import experiments, sweep

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def test_table1_has_the_profile_and_intervals(tmp_path):
    res = experiments.run_table1(trials=1, profile="ideal", jobs=2, out_jsonl=str(tmp_path / "t.jsonl"))
    assert res["profile"] == "ideal" and res["trials"] == 1
    assert sorted(res["cells"]) == ["hexagon/tactile", "hexagon/vision", "triangle/tactile", "triangle/vision"]
    for key, c in res["cells"].items():
        assert c["grasping_failures"] + c["manipulation_failures"] + c["successes"] == 1
        assert c["grasping_failure_interval_95"] == sweep.interval(c["grasping_failures"], 1)
        assert c["success_interval_95"] == sweep.interval(c["successes"], 1)
        assert c["paper_manipulation_failure_interval_95"] == sweep.interval(c["paper_manipulation_failures"], 10)
        (t,) = c["per_trial"]
        assert t["timing"]["wall_s"] > 0 and t["plan"] is None and t["object"] == key.split("/")[0]
    # the same seeds for both strategies: they meet the same placement and camera
    h = res["cells"]
    assert h["hexagon/vision"]["per_trial"][0]["placement"] == h["hexagon/tactile"]["per_trial"][0]["placement"]
    md = experiments.table1_markdown(res)
    assert "profile `ideal`" in md and ("[0-79 %]" in md or "[21-100 %]" in md)
    assert len((tmp_path / "t.jsonl").read_text().splitlines()) == 4


def test_robustness_tiny(tmp_path):
    res = experiments.run_robustness(axes=["camera_tilt"], trials=1, profile="ideal", objects=["hexagon"],
                                     values={"camera_tilt": [0.0, 25.0]}, engine=sweep.LocalEngine(jobs=2),
                                     out_jsonl=str(tmp_path / "r.jsonl"))
    assert res["profile"] == "ideal" and res["trials_run"] == 4
    e = res["axes"]["camera_tilt"]
    assert e["values"] == [0.0, 25.0] and e["unit"] == "deg"
    for strategy in ("vision", "tactile"):
        col = e["strategies"][strategy]
        assert col["trials"] == [1, 1]
        for i in range(2):
            assert col["successes"][i] + col["grasping_failures"][i] + col["manipulation_failures"][i] == 1
            assert col["success_interval_95"][i] == sweep.interval(col["successes"][i], 1)
        assert col["successes_per_object"]["hexagon"] == col["successes"]
    # the axis really reached the trial: the same seed meets another camera at 25 deg
    recs = [json.loads(x) for x in (tmp_path / "r.jsonl").read_text().splitlines()]
    cams = {}
    for r in recs:
        cams.setdefault(r["key"]["strategy"], {})[r["key"]["config_hash"]] = r["trial"]["camera_truth"]["R"]
    for by_config in cams.values():
        assert len(by_config) == 2
        a, b = by_config.values()
        assert a != b
    paths = experiments.write_robustness(res, str(tmp_path / "out"))
    assert [p.rsplit("/", 1)[1] for p in paths] == ["robustness.json", "robustness_camera_tilt.png"]
    assert pathlib.Path(paths[1]).read_bytes()[:8] == PNG_MAGIC
    assert json.loads(pathlib.Path(paths[0]).read_text())["axes"]["camera_tilt"]["values"] == [0.0, 25.0]
    assert "camera_tilt" in experiments.robustness_text(res)


def test_every_axis_maps_to_known_configuration_keys():
    if not sweep.profiles_supported():
        pytest.skip("this core has no [realism] section yet")  # pragma: no cover
    _, plan = experiments.robustness_tasks(trials=1, profile="realistic", objects=["hexagon"])
    assert {a for a, _, _ in plan} == set(experiments.ROBUSTNESS_AXES)
    for _axis, _v, ts in plan:
        vgrasp.load_config(sweep.merge(ts[0]["config"], {"realism": {"profile": "realistic"}}))


def test_robustness_refuses_unknown_axes():
    with pytest.raises(vgrasp.InputError, match="gravity"):
        experiments.robustness_tasks(axes=["gravity"], profile="ideal")
