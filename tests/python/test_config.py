"""Configuration: file, dict and object; errors that name the key."""

import numpy as np
import pytest
import vgrasp
from vgrasp.config import config_to_dict


def test_defaults_and_round_trip(tmp_path):
    cfg = vgrasp.load_config(None)
    assert cfg.ga.population == 200 and cfg.ga.generations == 100
    path = tmp_path / "c.toml"
    path.write_text(cfg.to_toml())
    again = vgrasp.load_config(path)
    assert config_to_dict(again) == config_to_dict(cfg)


def test_dict_and_file_agree(tmp_path):
    d = {"ga": {"population": 50, "mutation_sigma": 0.05}, "hand": {"index": {"tip_radius_px": 9.5}}}
    a = vgrasp.load_config(d)
    path = tmp_path / "c.toml"
    path.write_text("[ga]\npopulation = 50\nmutation_sigma = 0.05\n[hand.index]\ntip_radius_px = 9.5\n")
    b = vgrasp.load_config(str(path))
    assert config_to_dict(a) == config_to_dict(b)
    assert a.ga.population == 50


@pytest.mark.parametrize(
    "d, key",
    [
        ({"ga": {"populaton": 10}}, "ga.populaton"),
        ({"ga": {"population": "many"}}, "ga.population"),
        ({"ga": {"population": -5}}, "ga.population"),
        ({"hand": {"tip_radius_px": 0}}, "hand.tip_radius_px"),
        ({"hand": {"ring": {"tip_radius_px": -1.0}}}, "hand.ring.tip_radius_px"),
        ({"vision": {"median_size": 4}}, "vision.median_size"),
        ({"vision": {"working_size_px": 100}}, "vision.working_size_px"),
        ({"quality": {"force_model": "magic"}}, "quality.force_model"),
        ({"hand": {"thumb": {"range_polygon_px": [[0, 0], [1, 1]]}}}, "hand.thumb.range_polygon_px"),
        ({"colour": 1}, "colour"),
    ],
)
def test_bad_values_name_the_key(d, key):
    with pytest.raises(vgrasp.ConfigError) as e:
        vgrasp.load_config(d)
    assert str(e.value).startswith(key), str(e.value)


def test_working_size_attribute():
    cfg = vgrasp.Config()
    assert cfg.vision.working_size_px == 640
    cfg.vision.working_size_px = 0
    assert vgrasp.load_config({"vision": {"working_size_px": 1280}}).vision.working_size_px == 1280
    assert "working_size_px = 0" in cfg.to_toml()


def test_file_errors(tmp_path):
    with pytest.raises(vgrasp.ConfigError, match="cannot open"):
        vgrasp.load_config(tmp_path / "missing.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[ga]\npopulation = = 3\n")
    with pytest.raises(vgrasp.ConfigError, match="bad.toml:2"):
        vgrasp.load_config(bad)
    with pytest.raises(vgrasp.ConfigError):
        vgrasp.load_config(42)


def test_config_object_passes_through():
    cfg = vgrasp.Config()
    cfg.ga.population = 30
    assert vgrasp.load_config(cfg).ga.population == 30
    cfg.ga.population = 1
    with pytest.raises(vgrasp.ConfigError, match="ga.population"):
        vgrasp.load_config(cfg)


@pytest.mark.parametrize(
    "d",
    [
        {},
        {"hand": {"thumb": {"start_px": [100.5, 200.25], "tip_radius_px": 3.3}, "tip_radius_px": 4.0}},
        {"quality": {"preset": "paper"}, "ga": {"preset": "paper", "population": 50}, "realism": {"profile": "harsh"}},
        {"quality": {"friction": 0.1 + 0.2}, "simulation": {"timestep_s": 1.0 / 3000.0}},
    ],
)
def test_to_dict_is_what_the_toml_text_parses_to(d):
    import tomllib

    cfg = vgrasp.load_config(d)
    direct = cfg.to_dict()
    parsed = tomllib.loads(cfg.to_toml())
    assert direct == parsed
    # The same order of sections and keys, so the JSON files that carry it keep their shape.
    def keys(x):
        return [(k, keys(v)) if isinstance(v, dict) else k for k, v in x.items()]

    assert keys(direct) == keys(parsed)
    assert config_to_dict(cfg) == direct


def test_every_section_is_an_attribute_with_the_files_keys():
    cfg = vgrasp.load_config({"execution": {"range_inset_mm": 2.5}, "realism": {"profile": "harsh"}})
    d = cfg.to_dict()
    for section, keys in d.items():
        obj = getattr(cfg, section)  # every section of the file is reachable
        if section in ("simulation", "camera", "execution", "scene", "driver", "realism"):
            attrs = obj.to_dict()
            assert set(keys) <= set(attrs), section
            for k, v in attrs.items():  # an unset optional is None, and absent from the file
                assert keys.get(k) == v == getattr(obj, k), f"{section}.{k}"
    assert cfg.execution.range_inset_mm == 2.5
    assert cfg.realism.link_collisions is True  # the harsh profile's value


def test_field_sections_are_settable_and_checked():
    cfg = vgrasp.Config()
    cfg.execution.range_inset_mm = 3  # an int is a number; the section is the config's own
    cfg.simulation.object_mass_g = 25.0
    cfg.realism.link_collisions = True
    text = cfg.to_toml()
    again = vgrasp.Config.from_toml(text)
    assert again.execution.range_inset_mm == 3.0
    assert again.simulation.object_mass_g == 25.0 and again.realism.link_collisions is True
    cfg.simulation.object_mass_g = None
    assert cfg.simulation.object_mass_g is None
    with pytest.raises(vgrasp.ConfigError, match=r"^execution\.range_inset_mm: expected a number from 0 to 20, got -1"):
        cfg.execution.range_inset_mm = -1
    assert cfg.execution.range_inset_mm == 3.0  # unchanged by the refused value
    with pytest.raises(vgrasp.ConfigError, match=r"^execution\.plan_attempts: expected an integer"):
        cfg.execution.plan_attempts = 2.5
    with pytest.raises(vgrasp.ConfigError, match=r"^execution\.seed: expected one of auto/given"):
        cfg.execution.seed = "clicked"
    with pytest.raises(vgrasp.ConfigError, match=r"^camera\.mirror: expected a number, true/false or a string"):
        cfg.camera.mirror = [1]
    with pytest.raises(AttributeError):
        cfg.execution.no_such_key = 1
    assert "range_inset_mm=3.0" in repr(cfg.execution)


def test_every_section_is_settable_and_checked_from_python():
    # The older sections and [hand]'s fingers come from the same field tables as the rest:
    # each assignment is checked as the file's value, and the section stays as it was.
    cfg = vgrasp.Config()
    cfg.hand.thumb.start_px = (320, 400.5)
    cfg.hand.index.range_polygon_px = np.array([[0, 0], [10, 0], [0, 10.0]])
    cfg.ga.random_seed = 2**40
    assert cfg.hand.thumb.start_px == (320.0, 400.5)
    assert cfg.to_dict()["hand"]["index"]["range_polygon_px"] == [[0.0, 0.0], [10.0, 0.0], [0.0, 10.0]]
    again = vgrasp.load_config(cfg.to_dict())
    assert again.hand.thumb.start_px == (320.0, 400.5) and again.ga.random_seed == 2**40
    for section, key, value, message in [
        ("vision", "median_size", 4, "vision.median_size: expected an odd integer from 1 to 31, got 4"),
        ("vision", "connectivity", 6, "vision.connectivity: expected one of 4/8, got 6"),
        ("ga", "random_seed", -3, "ga.random_seed: expected a non-negative integer, got -3"),
        ("ga", "random_seed", 2**70, "ga.random_seed: value out of range"),
        ("quality", "eps", 0.0, "quality.eps: expected a number more than 0, got 0"),
        ("trajectory", "points", 3, "trajectory.points: expected an integer from 8 to 100000, got 3"),
    ]:
        before = getattr(cfg, section).to_dict()
        with pytest.raises(vgrasp.ConfigError) as e:
            setattr(getattr(cfg, section), key, value)
        assert str(e.value) == message
        assert getattr(cfg, section).to_dict() == before
    with pytest.raises(vgrasp.ConfigError, match=r"^hand\.middle\.range_polygon_px: expected at least 3 points"):
        cfg.hand.middle.range_polygon_px = [(0, 0), (1, 1)]
    with pytest.raises(vgrasp.ConfigError, match=r"^hand\.ring\.start_px: expected finite coordinates"):
        cfg.hand.ring.start_px = (float("nan"), 1)
    assert cfg.hand.middle.range_polygon_px is None and cfg.hand.ring.start_px is None
    with pytest.raises(AttributeError):
        cfg.ga.preset = "paper"  # a preset is applied, not assigned
    cfg.ga.apply_preset("paper")
    assert cfg.ga.preset == "paper" and cfg.ga.islands == 1


def test_field_descriptions_are_public():
    fields = {f["name"]: f for f in vgrasp.config_fields("ga")}
    assert fields["population"]["kind"] == "integer" and fields["population"]["doc"]
    assert fields["mutation_sigma"]["lo_open"] and fields["mutation_sigma"]["unit"] == "× perimeter"
    assert [f["name"] for f in vgrasp.config_fields("hand.finger")] == [
        "start_px", "range_centre_px", "range_polygon_px", "tip_radius_px"]
    assert vgrasp.config_sections()[:3] == ["vision", "hand", "hand.finger"]
    with pytest.raises(vgrasp.ConfigError, match="nosuch: unknown section"):
        vgrasp.config_fields("nosuch")


def test_an_object_whose_index_raises_is_refused_with_the_key():
    class Bad:
        def __index__(self):
            raise RuntimeError("no")

    cfg = vgrasp.Config()
    with pytest.raises(vgrasp.ConfigError, match=r"^ga\.population: expected an integer"):
        cfg.ga.population = Bad()
    assert cfg.ga.population == 200
