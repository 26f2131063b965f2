"""Configuration: one TOML file (docs/configuration.md), parsed and validated by the core.

``load_config`` accepts what users have at hand: ``None`` (defaults), a path to a TOML
file, a ``dict`` shaped like the file ({"ga": {"population": 100}, ...}) or a
``vgrasp.Config``. A dict goes through the same parser as a file, so its errors name the
same keys.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping
from typing import Any, Union

from ._core import Config, ConfigError

ConfigLike = Union[None, str, "os.PathLike[str]", Mapping[str, Any], Config]


PROFILES = ("ideal", "realistic", "harsh")


def load_config(config: ConfigLike = None, profile: None | str = None) -> Config:
    """Returns a validated ``Config`` from None, a TOML path, a dict or a Config.

    profile: a realism profile ("ideal", "realistic", "harsh") that replaces the one the
    configuration names (default "realistic"); it is applied first, so every key the file
    or dict writes still overrides it. A ``Config`` given with a profile gets all of the
    profile's values (a Config does not remember which keys were written).
    """
    if profile is not None:
        return _with_profile(config, profile)
    if config is None:
        return Config()
    if isinstance(config, Config):
        config.validate()
        return config
    if isinstance(config, (str, os.PathLike)):
        return Config.load(os.fspath(config))
    if isinstance(config, Mapping):
        return Config.from_toml(dict_to_toml(config), "<dict>")
    raise ConfigError(
        f"config: expected None, a TOML path, a dict or a vgrasp.Config, got {type(config).__name__}"
    )


def _with_profile(config: ConfigLike, profile: str) -> Config:
    if not isinstance(profile, str) or profile not in PROFILES:
        raise ConfigError(f"realism.profile: expected \"ideal\", \"realistic\" or \"harsh\", got {profile!r}")
    if isinstance(config, Config):
        c = config.copy()
        c.apply_profile(profile)
        return c
    source = "<dict>"
    if config is None:
        d: dict = {}
    elif isinstance(config, (str, os.PathLike)):
        try:
            import tomllib  # Python >= 3.11
        except ModuleNotFoundError:  # pragma: no cover
            import tomli as tomllib  # type: ignore[no-redef]
        source = os.fspath(config)
        try:
            with open(source, "rb") as f:
                d = tomllib.load(f)
        except OSError as e:
            raise ConfigError(f"{source}: cannot open configuration file ({e.strerror or e})") from None
        except tomllib.TOMLDecodeError as e:
            raise ConfigError(f"{source}: {e}") from None
    elif isinstance(config, Mapping):
        d = dict(config)
    else:
        raise ConfigError(
            f"config: expected None, a TOML path, a dict or a vgrasp.Config, got {type(config).__name__}")
    realism = d.get("realism", {})
    if not isinstance(realism, Mapping):
        return Config.from_toml(dict_to_toml(d), source)  # the core names the bad section
    d["realism"] = {**realism, "profile": profile}
    return Config.from_toml(dict_to_toml(d), source)


def _key(k: Any, where: str) -> str:
    if not isinstance(k, str):
        raise ConfigError(f"{where or 'config'}: keys must be strings, got {k!r}")
    return '"' + k.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _value(v: Any, where: str) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ConfigError(f"{where}: expected a finite number, got {v}")
        return repr(v)
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if hasattr(v, "tolist"):  # numpy scalars and arrays
        return _value(v.tolist(), where)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x, f"{where}[{i}]") for i, x in enumerate(v)) + "]"
    raise ConfigError(f"{where}: unsupported value of type {type(v).__name__}")


def dict_to_toml(d: Mapping[str, Any]) -> str:
    """Serialises a nested dict as TOML (tables as inline tables, so nesting is exact)."""

    def table(m: Mapping[str, Any], where: str) -> str:
        items = []
        for k, v in m.items():
            sub = f"{where}.{k}" if where else str(k)
            if isinstance(v, Mapping):
                items.append(f"{_key(k, where)} = {table(v, sub)}")
            else:
                items.append(f"{_key(k, where)} = {_value(v, sub)}")
        return "{" + ", ".join(items) + "}"

    lines = []
    for k, v in d.items():
        if isinstance(v, Mapping):
            lines.append(f"{_key(k, '')} = {table(v, str(k))}")
        else:
            lines.append(f"{_key(k, '')} = {_value(v, str(k))}")
    return "\n".join(lines) + "\n"


def config_to_dict(config: Config) -> dict:
    """The effective configuration as a plain dict (the TOML file's shape)."""
    return config.to_dict()
