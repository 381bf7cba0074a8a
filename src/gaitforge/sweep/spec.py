"""The sweep file: a base (preset, config file, overrides), settings (a grid or a list) and seeds.

``load_spec(path)`` reads and checks a sweep file into a ``SweepSpec``; ``SweepSpec.runs()`` expands
it into one ``RunSpec`` per (seed, setting), each with a stable name (``<setting>-s<seed>``), and
``check_runs`` resolves every run's config (``gaitforge.run.config.resolve``, as ``gaitforge train``
does) so that a bad key or value is refused, in one line naming it, before anything starts.

Example (``sweeps/tiny.yaml``)::

    preset: tiny
    seeds: [0, 1]
    settings:
      - name: epochs3
      - name: epochs1
        set: {ppo.n_epochs: 1}
"""

from __future__ import annotations

import dataclasses
import itertools
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import SEED_MAX, UserError

#: A setting's or run's name: a directory name that needs no quoting.
NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._+=-]*$")
_FIELD_RE = re.compile(r"\{([A-Za-z_][\w.]*)\}")


@dataclass
class Setting:
    """One point of the sweep: overrides on top of the base."""

    name: str
    """the setting's name; its runs are ``<name>-s<seed>``"""
    set: list[str] = field(default_factory=list)
    """``KEY=VALUE`` overrides, exactly as ``gaitforge train --set`` takes them (values are YAML)"""
    preset: str | None = None
    """a preset for this setting instead of the sweep's ``preset``"""


@dataclass
class SweepSpec:
    """A sweep file (YAML). Every field but ``seeds`` is optional; unknown fields are refused."""

    seeds: list[int]
    """the seeds; every setting runs once per seed (seeds are the outer loop of the run order)"""
    preset: str = "default"
    """the base preset of every run (``gaitforge train --preset``)"""
    config: str | None = None
    """a base YAML config file (``gaitforge train --config``), relative to the sweep file"""
    set: list[str] = field(default_factory=list)
    """base ``KEY=VALUE`` overrides of every run (a mapping ``{key: value}`` is accepted too)"""
    steps: int | None = None
    """total env steps of every run (``gaitforge train --steps``); default: the preset's"""
    grid: dict[str, list[Any]] | None = None
    """``{config key: [values]}``: one setting per combination (first key slowest); the key ``preset``
    varies the preset. Exclusive with ``settings``"""
    name: str | None = None
    """a grid setting's name as a template of its keys, e.g. ``"{preset}-{body.actuation}"``;
    default: the values joined by ``-`` (numbers after their key's last part: ``n_epochs3``)"""
    settings: list[Setting] | None = None
    """named settings, each ``{name, set, preset}``; without ``grid`` and ``settings``: one setting, the base"""

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    # ------------------------------------------------------------------ expansion
    def expanded_settings(self) -> list[Setting]:
        """The settings in run order: the ``settings`` list, the ``grid``'s combinations, or the base."""
        if self.settings is not None:
            return self.settings
        if self.grid is None:
            return [Setting(self.preset)]
        keys = list(self.grid)
        out = []
        for combo in itertools.product(*(self.grid[k] for k in keys)):
            values = dict(zip(keys, combo))
            if self.name:
                name = _FIELD_RE.sub(lambda m: _name_part(values[m.group(1)]), self.name)
            else:
                name = "-".join(_name_part(v) if k == "preset" or isinstance(v, str)
                                else k.rsplit(".", 1)[-1] + _name_part(v) for k, v in values.items())
            out.append(Setting(name, [f"{k}={set_value(v)}" for k, v in values.items() if k != "preset"],
                               values.get("preset")))
        return out

    def runs(self) -> list["RunSpec"]:
        """Every run, seeds outermost, settings in order."""
        return [RunSpec(f"{s.name}-s{seed}", s.name, seed, s.preset or self.preset, self.config,
                        list(self.set) + list(s.set), self.steps)
                for seed in self.seeds for s in self.expanded_settings()]


@dataclass
class RunSpec:
    """One run of a sweep: what ``gaitforge train`` is given to create it."""

    name: str
    setting: str
    seed: int
    preset: str
    config: str | None
    sets: list[str]
    steps: int | None

    def resolve(self):
        """The run's config (``RunConfig``), as ``gaitforge train`` resolves it; ConfigError if bad."""
        from ..run.config import resolve

        over: dict[str, Any] = {"seed": self.seed}
        if self.steps is not None:
            over["total_steps"] = self.steps
        return resolve(self.preset, self.config, self.sets, over)

    def train_args(self, out: str | Path) -> list[str]:
        """``gaitforge train`` arguments that create this run in `out` (after ``train``)."""
        args = ["--preset", self.preset]
        if self.config:
            args += ["--config", self.config]
        for s in self.sets:
            args += ["--set", s]
        args += ["--seed", str(self.seed)]
        if self.steps is not None:
            args += ["--steps", str(self.steps)]
        return args + ["--out", str(out)]


def set_value(v: Any) -> str:
    """A value as the VALUE of ``--set KEY=VALUE`` (read back as YAML): a plain string as itself when it
    reads back as itself (``joint_motor``), anything else as JSON (``3``, ``0.0003``, ``[128, 128]``, ``"1"``)."""
    from ..run.config import yaml_load

    if isinstance(v, str):
        try:
            if yaml_load(v) == v:
                return v
        except Exception:  # not YAML on its own: quote it
            pass
    return json.dumps(v)


def _name_part(v: Any) -> str:
    """A value as part of a name: ``[128, 128]`` -> ``128x128``, other characters than NAME_RE's -> ``_``."""
    if isinstance(v, list):
        return "x".join(_name_part(x) for x in v)
    text = json.dumps(v) if not isinstance(v, str) else v
    return re.sub(r"[^A-Za-z0-9._+=-]", "_", text)


# --------------------------------------------------------------------------- parsing

_FIELDS = {f.name for f in dataclasses.fields(SweepSpec)}
_SETTING_FIELDS = {f.name for f in dataclasses.fields(Setting)}


def _sets(value: Any, where: str) -> list[str]:
    """``set:`` as a list of ``KEY=VALUE`` strings or a mapping -> ``KEY=VALUE`` strings."""
    if value is None:
        return []
    if isinstance(value, dict):
        return [f"{k}={set_value(v)}" for k, v in value.items()]
    if isinstance(value, list) and all(isinstance(s, str) and "=" in s for s in value):
        return list(value)
    raise UserError(f"{where}: must be a list of KEY=VALUE strings or a mapping of keys to values, got {value!r}")


def _int(value: Any, where: str, lo: int, hi: int | None = None) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < lo or (hi is not None and value > hi):
        raise UserError(f"{where}={value!r}: must be a whole number in [{lo}, {hi if hi is not None else '...'}]")
    return value


def _name(value: Any, where: str) -> str:
    if not isinstance(value, str) or not NAME_RE.match(value):
        raise UserError(f"{where}={value!r}: must be a name of letters, digits and . _ + = - (a directory name)")
    return value


def spec_from_dict(d: Any, where: str, base_dir: Path | None = None) -> SweepSpec:
    """A checked SweepSpec from a sweep file's mapping; UserError (one line, prefixed `where`) if bad."""
    if not isinstance(d, dict):
        raise UserError(f"{where}: must hold a mapping of sweep fields, not {type(d).__name__}")
    unknown = [k for k in d if k not in _FIELDS]
    if unknown:
        raise UserError(f"{where}: unknown key '{unknown[0]}' (known: {', '.join(sorted(_FIELDS))})")
    if "seeds" not in d:
        raise UserError(f"{where}: needs 'seeds', a list of seeds")
    seeds = d["seeds"]
    if not isinstance(seeds, list) or not seeds:
        raise UserError(f"{where}: seeds={seeds!r}: must be a non-empty list of seeds")
    seeds = [_int(s, f"{where}: seeds", 0, SEED_MAX) for s in seeds]
    if len(set(seeds)) != len(seeds):
        raise UserError(f"{where}: seeds={seeds}: must be distinct")
    preset = d.get("preset", "default")
    if not isinstance(preset, str):
        raise UserError(f"{where}: preset={preset!r}: must be a preset's name")
    config = d.get("config")
    if config is not None:
        if not isinstance(config, str):
            raise UserError(f"{where}: config={config!r}: must be a path")
        p = Path(config)
        config = str((base_dir / p).resolve() if base_dir is not None and not p.is_absolute() else p)
    steps = d.get("steps")
    if steps is not None:
        steps = _int(steps, f"{where}: steps", 1)
    grid, settings, name = d.get("grid"), d.get("settings"), d.get("name")
    if grid is not None and settings is not None:
        raise UserError(f"{where}: give either 'grid' or 'settings', not both")
    if "grid" in d:
        if not isinstance(grid, dict) or not grid:
            raise UserError(f"{where}: the grid is empty (give 'grid: {{KEY: [VALUE, ...]}}')")
        for k, vs in grid.items():
            if not isinstance(k, str) or k in ("seed", "seeds"):
                raise UserError(f"{where}: grid key {k!r}: must be a config key (seeds go in 'seeds')")
            if not isinstance(vs, list) or not vs:
                raise UserError(f"{where}: the grid is empty: grid key '{k}' has no values (give a list)")
            if k == "preset" and not all(isinstance(v, str) for v in vs):
                raise UserError(f"{where}: grid key 'preset': values must be preset names, got {vs!r}")
    if name is not None:
        if grid is None:
            raise UserError(f"{where}: 'name' is a template for grid settings; give a grid")
        fields = _FIELD_RE.findall(name) if isinstance(name, str) else None
        if not fields or any(f not in grid for f in fields):
            raise UserError(f"{where}: name={name!r}: must be a template of grid keys, e.g. "
                            f"'{{{next(iter(grid))}}}' (known: {', '.join(grid)})")
    if "settings" in d:
        if not isinstance(settings, list) or not settings:
            raise UserError(f"{where}: settings={settings!r}: must be a non-empty list of {{name, set, preset}}")
        parsed = []
        for i, s in enumerate(settings):
            w = f"{where}: settings[{i}]"
            if not isinstance(s, dict) or "name" not in s:
                raise UserError(f"{w}: must be a mapping with a 'name' (and 'set', 'preset')")
            bad = [k for k in s if k not in _SETTING_FIELDS]
            if bad:
                raise UserError(f"{w}: unknown key '{bad[0]}' (known: {', '.join(sorted(_SETTING_FIELDS))})")
            if s.get("preset") is not None and not isinstance(s["preset"], str):
                raise UserError(f"{w}: preset={s['preset']!r}: must be a preset's name")
            parsed.append(Setting(_name(s["name"], f"{w}.name"), _sets(s.get("set"), f"{w}.set"), s.get("preset")))
        settings = parsed
    spec = SweepSpec(seeds=seeds, preset=preset, config=config, set=_sets(d.get("set"), f"{where}: set"),
                     steps=steps, grid=grid, name=name, settings=settings)
    names = [s.name for s in spec.expanded_settings()]
    for n in names:
        _name(n, f"{where}: setting name")
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise UserError(f"{where}: two settings are named '{dup[0]}' (name them: 'name' template or 'settings')")
    return spec


def load_spec(path: str | Path, steps: int | None = None, seeds: list[int] | None = None) -> SweepSpec:
    """Read and check a sweep file; `steps` and `seeds` (``--steps``, ``--seeds``) replace its own."""
    from ..run.config import ConfigError, load_yaml

    p = Path(path)
    if p.is_dir():
        raise UserError(f"{p} is a directory, not a sweep file (to resume a sweep: gaitforge sweep --resume {p})")
    try:
        d = load_yaml(p)
    except ConfigError as e:
        raise UserError(str(e).replace("config file", "sweep file")) from None
    return spec_from_dict(with_overrides(d, steps, seeds), str(p), p.parent)


def with_overrides(d: dict[str, Any], steps: int | None, seeds: list[int] | None) -> dict[str, Any]:
    """A sweep file's mapping with ``--steps`` / ``--seeds`` in place of its own."""
    if steps is not None:
        d = {**d, "steps": steps}
    if seeds is not None:
        d = {**d, "seeds": seeds}
    return d


def check_runs(spec: SweepSpec, where: str) -> list[tuple[RunSpec, dict[str, Any]]]:
    """Every run with its resolved config (a dict, as its config.yaml will hold it); the first bad one
    is a one-line UserError naming the run and the key."""
    from ..run.config import ConfigError

    out = []
    for r in spec.runs():
        try:
            out.append((r, r.resolve().to_dict()))
        except ConfigError as e:
            raise UserError(f"{where}: run {r.name}: {e}") from None
    return out
