"""Config dataclasses from plain dicts, in one place: keys and types checked per field, errors by dotted key.

Every package owns its config dataclass (``body.builder.BodyConfig``, ``evolve.search.SearchConfig``,
``learn.config.PPOConfig``, ...) and its ``validate(key)`` beside it; ``run.config`` only composes them.
A field's type is its default's: bool, int (a float that is a whole number is taken), float (finite),
str, list, or a nested config dataclass (a section).  Every error is a ``ConfigError`` whose message
starts with the dotted key and the value (``ppo.n_epochs=0: must be >= 1``).
"""

from __future__ import annotations

import copy
import dataclasses
import importlib
import math
from typing import Any, Iterable, TypeVar

T = TypeVar("T")


class ConfigError(ValueError):
    """A bad config: the message names the key and the value."""


def need(ok: bool, key: str, value: Any, why: str) -> None:
    """Raise ConfigError('key=value: why') unless ok."""
    if not ok:
        raise ConfigError(f"{key}={value!r}: {why}")


def load_plugin(spec: str, kind: type[T]) -> T:
    """The ``kind`` named by ``module:attribute`` (a plug-in from outside the package: a task, a body plan).

    Raises LookupError, one line: the module does not import, has no such attribute, or it is not a ``kind``."""
    module, _, attr = spec.partition(":")
    try:
        obj = getattr(importlib.import_module(module), attr)
    except Exception as e:  # a module that fails to import raises anything: one line naming it
        raise LookupError(f"cannot load it: {type(e).__name__}: {e}") from None
    if not isinstance(obj, kind):
        raise LookupError(f"a {type(obj).__name__}, not a {kind.__name__}")
    return obj


def need_positive(obj: Any, key: str, names: Iterable[str], strict: bool = True) -> None:
    """Every named field of obj > 0 (strict) or >= 0, else ConfigError naming ``key.name``."""
    for name in names:
        v = getattr(obj, name)
        need(v > 0 if strict else v >= 0, f"{key}.{name}", v, "must be > 0" if strict else "must be >= 0")


def build(cls: type[T], d: Any, prefix: str = "") -> T:
    """Make config dataclass ``cls`` from dict ``d``: unknown keys and wrong types raise ConfigError.

    Missing keys keep their defaults; ``prefix`` is the dotted path of ``d`` (for messages).
    """
    if not isinstance(d, dict):
        raise ConfigError(f"{prefix.rstrip('.') or 'config'}={d!r}: must be a mapping")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = [k for k in d if k not in fields]
    if unknown:
        raise ConfigError(f"unknown config key '{prefix}{unknown[0]}' (known: {', '.join(fields)})")
    kwargs = {}
    defaults = cls()
    for name in fields:
        if name not in d:
            continue
        v, key = d[name], f"{prefix}{name}"
        default = getattr(defaults, name)
        if dataclasses.is_dataclass(default):
            kwargs[name] = build(type(default), v, key + ".")
        else:
            kwargs[name] = coerce(v, default, key)
    return cls(**kwargs)


def coerce(v: Any, default: Any, key: str) -> Any:
    """v as the type of ``default``, or ConfigError naming ``key``."""
    if isinstance(default, bool):
        if not isinstance(v, bool):
            raise ConfigError(f"{key}={v!r}: must be true or false")
        return v
    if isinstance(default, int):
        if isinstance(v, bool) or not (isinstance(v, int) or (isinstance(v, float) and math.isfinite(v)
                                                               and v == int(v))):
            raise ConfigError(f"{key}={v!r}: must be a whole number")
        return int(v)
    if isinstance(default, float):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ConfigError(f"{key}={v!r}: must be a finite number")
        return float(v)
    if isinstance(default, str):
        if not isinstance(v, str):
            raise ConfigError(f"{key}={v!r}: must be a string")
        return v
    if isinstance(default, list):
        if not isinstance(v, list):
            raise ConfigError(f"{key}={v!r}: must be a list")
        return copy.deepcopy(v)
    return v
