"""docs/configuration.md is made from the field tables: the committed doc must be what the
generator writes now, and every key the module knows must be in it."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import pytest
import vgrasp

ROOT = Path(__file__).resolve().parents[2]


def _generator():
    spec = importlib.util.spec_from_file_location("generate_config_doc", ROOT / "scripts" / "generate_config_doc.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_committed_doc_is_the_generated_one():
    committed = (ROOT / "docs" / "configuration.md").read_text(encoding="utf-8")
    generated = _generator().render(vgrasp)
    assert committed == generated, (
        "docs/configuration.md differs from the field tables: run python scripts/generate_config_doc.py"
    )


def test_every_key_has_a_row_a_doc_and_an_attribute():
    doc = (ROOT / "docs" / "configuration.md").read_text(encoding="utf-8")
    cfg = vgrasp.Config()
    for section in vgrasp.config_sections():
        obj = cfg.hand.thumb if section == "hand.finger" else getattr(cfg, section)
        for f in vgrasp.config_fields(section):
            assert f["doc"], f"{section}.{f['name']} has no doc"
            assert re.search(rf"^\| `{f['name']}` \|", doc, re.M), f"{section}.{f['name']} is not in the doc"
            assert hasattr(obj, f["name"]), f"{section}.{f['name']} is not an attribute"
        assert set(obj.to_dict()) == {f["name"] for f in vgrasp.config_fields(section)}


def test_a_template_naming_an_unknown_section_is_refused(tmp_path, monkeypatch):
    gen = _generator()
    bad = tmp_path / "t.md"
    bad.write_text("{{keys nosuch}}\n", encoding="utf-8")
    monkeypatch.setattr(gen, "TEMPLATE", bad)
    with pytest.raises(SystemExit, match="unknown section 'nosuch'"):
        gen.render(vgrasp)
