"""A body plan as a value: a creature's parts, its genome and the rules on it, and the registry of plans.

A plan is everything that differs between a quadruped, a biped or a hexapod; the builder, the genome,
the tasks (observation and action sizes), the batched simulation and the search read it from the plan
a run names (``body.plan``), never from module constants.  Every part is a capsule hanging from its
parent by three hinges (about x, y, z); the root part (``parts[0]``) carries the free joint.

Adding a plan is one module: ``body/plans/<name>.py`` that builds a ``BodyPlan`` and calls ``register``
(found by name, ``body.plan: <name>``), or any importable module named as ``module:attribute``
(``body.plan: mypkg.bodies:BIPED``), which is how a plan from outside the package is given.
"""

from __future__ import annotations

import functools
import importlib
import inspect
import math
from dataclasses import dataclass, replace
from typing import Callable, Mapping

import numpy as np

from ..config import load_plugin
from .geometry import Capsule, Placement

JOINT_AXES = ("x", "y", "z")
#: A hinge's sign in the body's left-right mirror image (world y -> -y): a roll (x) or a yaw (z) turns the other
#: way, a pitch (y) the same way.
MIRROR_SIGN = (-1.0, 1.0, -1.0)


@dataclass(frozen=True, eq=False)
class BodyPlan:
    """One body plan; compared and hashed by identity (a plan is made once, at import).

    A genome of the plan is a (len(sections), 3) array of (x, y, z) scales within ``scale_bounds``
    (y: the capsule's long axis); ``capsules`` and ``placement`` turn one into metres.

    Tapered limbs (``body.tapered``): ``plan.variant(tapered=True)`` is the same plan whose capsules have
    near-end radius r0 sx and far-end radius r0 sz (``capsules_from``); its four callables are the plan's
    own, called with ``tapered=True`` (a plan supports tapering when they take that keyword; the package's
    plans do).  The genome's shape and bounds are the plan's; a genome of the tapered variant is another
    plan's genome (``genome.plan is plan.variant(True)``), and says so in its file (``"tapered": true``).
    """

    name: str  #: the key it is registered under (``body.plan``)
    parts: tuple[str, ...]  #: every part, the root first, each after its parent
    parent: Mapping[str, str]  #: part -> its parent, for every part but the root
    part_section: Mapping[str, str]  #: part -> the genome section (row) that sizes it
    sections: tuple[str, ...]  #: genome rows, in order
    scale_bounds: tuple[float, float]  #: (low, high) of every scale
    feet: tuple[str, ...]  #: parts whose floor contact is observed (in this order)
    fall_parts: tuple[str, ...]  #: parts whose floor contact is a fall
    joint_range_deg: Mapping[str, tuple[tuple[float, float], ...]]  #: actuated part -> 3 (lo, hi) limits, deg
    capsules: Callable[[np.ndarray], dict[str, Capsule]]  #: scales -> capsule per section (m)
    placement: Callable[[np.ndarray], Placement]  #: scales -> rest pose of every part (world frame)
    constraints: tuple[str, ...]  #: names of the rules a valid genome keeps (besides 'bounds')
    violations: Callable[[np.ndarray], list[str]]  #: scales within bounds -> names of broken constraints
    repair: Callable[[np.ndarray], np.ndarray]  #: any scales -> valid ones, deterministically
    colors: Mapping[str, list[float]]  #: part -> RGBA
    density: float = 1000.0  #: kg/m^3, the default of ``body.density``
    tapered: bool = False  #: the tapered variant (``variant``): capsules are two-radius hulls, built as meshes
    untapered: "BodyPlan | None" = None  #: the tapered variant's plain plan (None on a plain plan)
    #: parts some genome folds away (its ``placement(...).folded``): every genome's model keeps them, so all of a
    #: plan's models share one layout, and the builder rewrites their folding for each genome (``plans/segmented.py``)
    foldable: tuple[str, ...] = ()

    def __reduce__(self):  # pickles as its name: unpickling finds the one registered plan
        if self.tapered:
            return (_tapered_plan, (self.untapered.name,))
        return (get_plan, (self.name,))

    def variant(self, tapered: bool) -> "BodyPlan":
        """This plan with (``tapered=True``) or without tapered capsules; made once, then the same object.

        Raises ValueError if the plan's callables take no ``tapered`` keyword.
        """
        base = self.untapered if self.tapered else self
        if not tapered:
            return base
        if base in _TAPERED:
            return _TAPERED[base]
        fns = {k: getattr(base, k) for k in ("capsules", "placement", "violations", "repair")}
        for k, fn in fns.items():
            params = inspect.signature(fn).parameters
            if "tapered" not in params and not any(p.kind is p.VAR_KEYWORD for p in params.values()):
                raise ValueError(f"body plan '{base.name}' has no tapered variant (its {k} takes no 'tapered' keyword)")
        plan = replace(base, tapered=True, untapered=base,
                       **{k: functools.partial(fn, tapered=True) for k, fn in fns.items()})
        return _TAPERED.setdefault(base, plan)

    @property
    def root(self) -> str:
        return self.parts[0]

    @property
    def actuated_parts(self) -> tuple[str, ...]:
        """Every part but the root, in action order (3 actions each: x, y, z)."""
        return self.parts[1:]

    @property
    def action_size(self) -> int:
        return 3 * len(self.actuated_parts)

    @property
    def n_joints(self) -> int:
        """Hinges (3 per actuated part): the length of the joint angle and velocity observations."""
        return 3 * len(self.actuated_parts)

    @property
    def genome_shape(self) -> tuple[int, int]:
        return (len(self.sections), 3)

    @property
    def genome_size(self) -> int:
        return 3 * len(self.sections)

    @property
    def section_index(self) -> dict[str, int]:
        return {name: i for i, name in enumerate(self.sections)}

    def joint_names(self, part: str) -> tuple[str, str, str]:
        """The three hinge names of a part, about its x, y and z axes."""
        return tuple(f"{part}_j{a}" for a in JOINT_AXES)  # type: ignore[return-value]

    def mirror_part(self, part: str) -> str:
        """The part's image in the left-right mirror: 'left' and 'right' swapped in its name (a part on the
        midline is its own).  ValueError if the plan has no such part or a genome section names a side (then the
        genome is not its own mirror image)."""
        swap = {"left": "right", "right": "left"}
        other = "_".join(swap.get(w, w) for w in part.split("_"))
        if other not in self.parts or any(w in swap for s in self.sections for w in s.split("_")):
            raise ValueError(f"body plan '{self.name}' has no left-right mirror of part '{part}'")
        return other

    def joint_mirror(self) -> tuple[np.ndarray, np.ndarray]:
        """(perm, sign), each (n_joints,): the hinge values (angles, velocities or targets, in action order) of a
        body's mirror image are ``sign * values[perm]``."""
        index = {p: i for i, p in enumerate(self.actuated_parts)}
        perm = np.array([3 * index[self.mirror_part(p)] + k for p in self.actuated_parts for k in range(3)])
        return perm, np.tile(MIRROR_SIGN, len(self.actuated_parts))

    def feet_mirror(self) -> np.ndarray:
        """perm (len(feet),): the mirror image's foot contacts are ``contacts[perm]``."""
        return np.array([self.feet.index(self.mirror_part(f)) for f in self.feet])


PLANS: dict[str, BodyPlan] = {}
_TAPERED: dict[BodyPlan, BodyPlan] = {}  # plan -> its tapered variant


def _tapered_plan(name: str) -> BodyPlan:
    """The tapered variant of plan ``name`` (how a tapered plan unpickles)."""
    return get_plan(name).variant(True)


def register(plan: BodyPlan) -> BodyPlan:
    """Make a plan known by its name (a plan module calls this when imported)."""
    PLANS[plan.name] = plan
    return plan


def get_plan(name: str) -> BodyPlan:
    """The plan called ``name``: a registered one, ``gaitforge.body.plans.<name>``, or ``module:attribute``.

    Raises KeyError (one line naming the known plans) if none is found.
    """
    if name in PLANS:
        return PLANS[name]
    if ":" in name:
        try:
            plan = load_plugin(name, BodyPlan)
        except LookupError as e:
            raise KeyError(f"body plan '{name}': {e}") from None
        PLANS.setdefault(plan.name, plan)
        PLANS[name] = plan
        return plan
    if name.isidentifier():
        try:
            importlib.import_module(f"{__package__}.plans.{name}")
        except ModuleNotFoundError:
            pass
    if name in PLANS:
        return PLANS[name]
    raise KeyError(f"unknown body plan '{name}' (known: {', '.join(known_plans())}; "
                   f"or module:attribute for a plan outside the package)")


def known_plans() -> list[str]:
    """The plans in ``body/plans/`` and any registered since."""
    from importlib.resources import files

    here = {p.name[:-3] for p in files(f"{__package__}.plans").iterdir()
            if p.name.endswith(".py") and not p.name.startswith("_")}
    return sorted(here | {k for k in PLANS if ":" not in k})


def capsules_from(scales: np.ndarray, sections: tuple[str, ...], radius: Mapping[str, float],
                  half_length: Mapping[str, float], tapered: bool = False) -> dict[str, Capsule]:
    """Capsule per section from scales (rows in ``sections`` order): r = r0 sqrt(sx sz), h = h0 sy.

    ``tapered``: the near end's radius r0 sx, the far end's r0 sz (the same cross-section area,
    pi r0^2 sx sz; sx == sz is the plain capsule).
    """
    out = {}
    for i, sec in enumerate(sections):
        sx, sy, sz = (float(v) for v in scales[i])
        if tapered:
            out[sec] = Capsule(radius[sec] * sx, half_length[sec] * sy, radius[sec] * sz)
        else:
            out[sec] = Capsule(radius[sec] * math.sqrt(sx * sz), half_length[sec] * sy)
    return out
