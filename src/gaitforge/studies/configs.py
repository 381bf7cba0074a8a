"""What an arm of runs changes from another, read from their saved configs (the worlds and map pages' column).

A config is read as today's code reads it (``RunConfig.from_dict``: older keys migrated, left-out keys at their
defaults) and flattened to one key per setting (``task.rewards.retreat``; each lesson field one key,
``curriculum.lessons[].relief``, a tuple over the lessons).
"""

from __future__ import annotations

import dataclasses
from typing import Any

from ..run.config import RunConfig

#: Settings an arm's changes never name: the seed differs between runs by design.
IGNORED = {"seed"}


def config_settings(cfg: dict[str, Any]) -> dict[str, Any]:
    """A saved config's settings, flat (module docstring)."""
    rc = RunConfig.from_dict(cfg)
    d = rc.to_dict()
    lessons = [dataclasses.asdict(les) for les in rc.lesson_list()]
    d["curriculum"] = {k: v for k, v in d["curriculum"].items() if k != "lessons"}
    flat = _flatten(d)
    for key in lessons[0]:
        flat[f"curriculum.lessons[].{key}"] = tuple(les[key] for les in lessons)
    return flat


def bodies_of(cfg: dict[str, Any]) -> str:
    """The bodies a saved config trains on each generation: '10 bred', '10 bred + 2 drawn (random, σ 0.2)', or with
    replays '10 bred + 10 drawn (random, σ 0.35; the 3 worst drawn again)'."""
    d = cfg.get("drawn_bodies") or {}
    if not d.get("count"):
        return f"{cfg['population']} bred"
    sigma = (f"σ {d['sigma_start']:g} → {d['sigma']:g} over the first {100 * d['widen_share']:g} % of the run"
             if d.get("sigma_start") else f"σ {d.get('sigma'):g}")
    replay = f"; the {d['replay']} worst drawn again" if d.get("replay") else ""
    return f"{cfg['population']} bred + {d['count']} drawn ({d.get('distribution')}, {sigma}{replay})"


def _flatten(d: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(_flatten(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = tuple(v) if isinstance(v, list) else v
    return out


def _shared(cfgs: list[dict[str, Any]]) -> dict[str, Any]:
    """The settings every config of `cfgs` has alike (the seed and whatever else differs between them left out)."""
    settings = [{k: v for k, v in config_settings(c).items() if k not in IGNORED} for c in cfgs]
    return {k: v for k, v in settings[0].items() if all(s.get(k, v) == v and k in s for s in settings)}


def _value(v: Any) -> str:
    if isinstance(v, tuple):
        return "-".join(_value(x) for x in v) or "[]"
    if isinstance(v, bool):
        return str(v).lower()
    return f"{v:g}" if isinstance(v, float) else f"{v:,}" if isinstance(v, int) else str(v)


def config_changes(arm: list[dict[str, Any]], default: list[dict[str, Any]]) -> str:
    """What an arm's configs change from the default's: the settings the arm's share and set otherwise than the
    default's all do (``task.target_speed`` 1 → 0.6); '–' for none, or where either side has no config."""
    if not arm or not default:
        return "–"
    ours, theirs = _shared(arm), _shared(default)
    diff = [f"`{k}` {_value(theirs[k])} → {_value(v)}" for k, v in ours.items() if k in theirs and theirs[k] != v]
    return "; ".join(diff) or "–"
