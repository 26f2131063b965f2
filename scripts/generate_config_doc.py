"""Writes docs/configuration.md from the configuration's field tables.

Every key's name, type, unit, bounds, default and one-line doc come from the one
description in cpp/core/config_fields.cpp (through ``vgrasp.config_fields``); the values
the realism profiles give come from applying each profile; the prose around the tables is
scripts/configuration.template.md, whose ``{{keys SECTION}}`` lines become the tables.
tests/python/test_config_doc.py fails when the committed doc differs from what this writes.

    python scripts/generate_config_doc.py          # rewrite docs/configuration.md
    python scripts/generate_config_doc.py --check  # exit 1 if it is out of date
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
TEMPLATE = ROOT / "scripts" / "configuration.template.md"
DOC = ROOT / "docs" / "configuration.md"
PROFILES = ("ideal", "realistic", "harsh")


def _num(x: float) -> str:
    """A bound or default as the docs write it: 40, 0.5, 1e-09, and 1e6 for a round million."""
    x = float(x)
    if x.is_integer() and abs(x) >= 1e6:
        mantissa, exponent = f"{x:e}".split("e")
        mantissa = mantissa.rstrip("0").rstrip(".")
        if abs(float(mantissa) * 10 ** int(exponent) - x) < 0.5:
            return f"{mantissa}e{int(exponent)}"
    if x.is_integer() and abs(x) < 1e15:
        return str(int(x))
    return repr(x)


def _value(v: Any) -> str:
    """A value as the TOML file writes it."""
    if v is None:
        return "unset"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return f'`"{v}"`'
    if isinstance(v, float):
        return _num(v)
    if isinstance(v, (list, tuple)):
        return "`" + str(v) + "`"
    return str(v)


def _type(f: dict) -> str:
    kind = f["kind"]
    if f["preset"]:
        return "preset name"
    if kind == "integer" and f["odd"]:
        return "odd integer"
    if kind == "optional point":
        return "`[x, y]`, optional"
    if kind == "optional polygon":
        return "`[[x, y], …]`, optional"
    if kind == "unsigned integer":
        return "integer"
    return kind.replace("optional number", "number, optional")


def _bounds(f: dict) -> str:
    unit = f" {f['unit']}" if f["unit"] else ""
    kind = f["kind"]
    if kind in ("boolean",):
        return ""
    if kind == "text":
        choices = f["choices"]
        if not choices or choices == ["**"]:
            return "any"
        if choices == ["*"]:
            return "non-empty"
        return " / ".join(f'`"{c}"`' for c in choices)
    if kind == "integer" and f["choices"]:
        return " or ".join(f["choices"])
    if kind in ("optional point", "optional polygon"):
        return f"±{_num(f['hi'])}{unit}"
    if kind == "unsigned integer":  # the 64-bit seed: 0 .. 2^63 - 1, a TOML integer
        return "0 – 2⁶³ − 1"
    lo, hi = _num(f["lo"]), f["hi"]
    if math.isinf(hi) or hi >= 2147483647:
        text = f"> {lo}" if f["lo_open"] else f"≥ {lo}"
    elif f["lo_open"]:
        text = f"> {lo}, ≤ {_num(hi)}"
    else:
        text = f"{lo} – {_num(hi)}"
    if f["zero_off"]:
        text = f"0 (off) or {text}"
    return text + unit


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


def _profile_values(vgrasp: Any) -> dict[str, dict]:
    return {p: vgrasp.load_config({}, profile=p).to_dict() for p in PROFILES}


def _section_values(values: dict, section: str) -> dict:
    if section == "hand.finger":
        return {}
    top, _, sub = section.partition(".")
    d = values.get(top, {})
    return d.get(sub, {}) if sub else d


def keys_table(vgrasp: Any, section: str, profiles: dict[str, dict], default: dict) -> str:
    fields = vgrasp.config_fields(section)
    per_profile = {p: _section_values(profiles[p], section) for p in PROFILES}
    varies = any(
        len({repr(per_profile[p].get(f["name"])) for p in PROFILES}) > 1 for f in fields
    )
    values = _section_values(default, section)
    if varies:
        head = ("| key | type | ideal | realistic | harsh | bounds | meaning | source |\n"
                "|---|---|---|---|---|---|---|---|")
    else:
        head = "| key | type | default | bounds | meaning |\n|---|---|---|---|---|"
    rows = [head]
    for f in fields:
        key = f"`{f['name']}`"
        if varies:
            cols = [_value(per_profile[p].get(f["name"])) for p in PROFILES]
            rows.append(
                f"| {key} | {_type(f)} | {' | '.join(cols)} | {_cell(_bounds(f))} | {_cell(f['doc'])} "
                f"| {_cell(f['source'])} |"
            )
        else:
            rows.append(
                f"| {key} | {_type(f)} | {_value(values.get(f['name']))} | {_cell(_bounds(f))} | {_cell(f['doc'])} |"
            )
    return "\n".join(rows)


def render(vgrasp: Any | None = None) -> str:
    """The doc as it should be, from the installed module's field tables."""
    if vgrasp is None:
        import vgrasp  # noqa: PLC0415
    template = TEMPLATE.read_text(encoding="utf-8")
    profiles = _profile_values(vgrasp)
    default = vgrasp.load_config({}).to_dict()
    known = set(vgrasp.config_sections())
    seen: set[str] = set()

    def table(m: re.Match) -> str:
        section = m.group(1)
        if section not in known:
            raise SystemExit(f"{TEMPLATE.name}: unknown section {section!r} in {m.group(0)}")
        seen.add(section)
        return keys_table(vgrasp, section, profiles, default)

    text = re.sub(r"^\{\{keys ([a-z_.]+)\}\}$", table, template, flags=re.M)
    missing = known - seen
    if missing:
        raise SystemExit(f"{TEMPLATE.name}: no table for the sections {sorted(missing)}")
    return text


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="exit 1 if docs/configuration.md is out of date")
    args = ap.parse_args(argv)
    text = render()
    if args.check:
        if DOC.read_text(encoding="utf-8") != text:
            print(f"{DOC.relative_to(ROOT)} is out of date: run python scripts/generate_config_doc.py", file=sys.stderr)
            return 1
        return 0
    DOC.write_text(text, encoding="utf-8")
    print(f"wrote {DOC.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
