"""The task kinds: every module of this package with a ``TASK``, any registered since, and the run config's
``task`` section.

Adding a task is adding its module (or, from outside the package, a module that calls ``register``, or
``task.kind: module:ATTRIBUTE``).  The section is flat, as runs have always saved it: ``kind`` and every
task's settings (``TaskConfig.settings``), each at the default run's value; ``task_config`` picks the kind's
settings out of it and adds a lesson.
"""

from __future__ import annotations

import dataclasses
import importlib
import pkgutil
from pathlib import Path
from typing import Any

from ..config import ConfigError, load_plugin, need
from .base import Task, TaskConfig

DEFAULT = "walk"  #: the default run's task
_NOT_TASKS = {"base", "common", "curriculum", "kinds"}  # this package's own machinery

TASKS: dict[str, Task] = {}


def register(task: Task) -> Task:
    """Make a task known by its name (``task.kind``); a task module from outside the package calls this."""
    if not task.name or task.Config.kind != task.name:
        raise ValueError(f"task {task!r}: its name and its Config's kind must be one non-empty name")
    TASKS[task.name] = task
    _SECTIONS.clear()
    return task


def remove(name: str) -> None:
    """Forget a registered task and its ``module:attribute`` aliases (the package's own are found again only by a
    new process)."""
    task = TASKS.get(name)
    for k in [k for k, t in TASKS.items() if t is task]:
        del TASKS[k]
    _SECTIONS.clear()


def _discover() -> None:
    for info in sorted(pkgutil.iter_modules([str(Path(__file__).parent)]), key=lambda i: i.name):
        if info.name not in _NOT_TASKS:
            task = getattr(importlib.import_module(f"{__package__}.{info.name}"), "TASK", None)
            if isinstance(task, Task):
                register(task)


def get_task(name: str) -> Task:
    """The task called ``name``: a registered one, or ``module:attribute`` (imported, then registered).

    Raises ConfigError (one line naming the known tasks) if none is found.
    """
    if name in TASKS:
        return TASKS[name]
    if isinstance(name, str) and ":" in name:
        try:
            task = load_plugin(name, Task)
        except LookupError as e:
            raise ConfigError(f"task.kind={name!r}: {e}") from None
        register(task)
        TASKS[name] = task
        return task
    raise ConfigError(f"task.kind={name!r}: must be one of {known_tasks()} (or module:attribute for a task "
                      f"outside the package)")


def known_tasks() -> list[str]:
    return [k for k in TASKS if ":" not in k]


def task_of(cfg: TaskConfig) -> Task:
    """The task whose config ``cfg`` is."""
    return get_task(cfg.kind)


# --------------------------------------------------------------------------- the run config's section

_SECTIONS: dict[tuple[str, ...], type] = {}


def section_class() -> type:
    """The run config's ``task`` section as a dataclass of today's registered tasks: ``kind`` and each setting
    of each task, the default task's first (a setting two tasks share takes the default task's default)."""
    names = tuple(known_tasks())
    if names not in _SECTIONS:
        order = [DEFAULT] + [k for k in names if k != DEFAULT]
        specs: dict[str, tuple] = {}
        for kind in order:
            cls = TASKS[kind].Config
            for name in cls.settings():
                if name not in specs:
                    specs[name] = (name, *cls.section_field(name))
        section = dataclasses.make_dataclass("TaskSection", [("kind", str, dataclasses.field(default=DEFAULT))]
                                             + list(specs.values()))
        section.__doc__ = ("Run config section ``task``: the kind (task/<kind>.py) and every task's settings; "
                           "each setting is documented on its task's config class.")
        _SECTIONS[names] = section
    return _SECTIONS[names]


def section_kind(d: Any) -> None:
    """Load the task a section dict names (``module:attribute``), so that its settings are known before it is read."""
    if isinstance(d, dict) and isinstance(d.get("kind"), str):
        get_task(d["kind"])


def task_config(section: Any, over: dict[str, Any] | None = None, **lesson: Any) -> TaskConfig:
    """The config of the section's kind: its settings from the section (those in ``over`` from there), the
    lesson's from ``lesson``."""
    cls = get_task(section.kind).Config
    return cls.from_section({**{k: getattr(section, k) for k in cls.settings()}, **(over or {})}, **lesson)


def validate_section(section: Any, key: str = "task") -> None:
    """ConfigError for an unknown kind, a bad setting of it, or a setting its task does not have turned on."""
    task = get_task(section.kind)
    need(not section.height_scan or "height_scan" in task.Config.settings(), f"{key}.height_scan",
         section.height_scan, f"needs a task that observes the terrain (task.kind {section.kind!r} has no scan)")
    need(not section.history or "history" in task.Config.settings(), f"{key}.history", section.history,
         f"needs a task that observes its body's past steps (task.kind {section.kind!r} has no history)")
    task_config(section)  # its checks, on a lesson's defaults


_discover()
