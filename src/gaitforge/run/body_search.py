"""The body search as the trainer runs it: a body plan's genome functions composed with an ``evolve`` search.

evolve sees arrays of the plan's genome shape within its bounds ((8, 3) in [1/9, 3] for the quadruped);
this module tells it how to repair one (``body.genome.repair``), how to draw the first population
(``sample_mutated_default``) and, for MAP-Elites, what a body's descriptors are (``DESCRIPTORS``), and turns
its candidates back into genomes of the plan.

The descriptors (``search.map_elites.descriptors``, docs/MAP.md), each a function of a valid genome of any plan,
on its rest pose (``BodyPlan.placement``; parts a genome folds away do not count):

- ``leg_torso_length``: log2(mean leg length / torso length).  A leg is a foot and the parts above it up to the
  part it branches from (the quadruped: lower and upper leg); a part's length is tip to tip (its axis plus both end
  radii); the torso is the plan's root part.  Default quadruped: log2(1.02 / 1.2) = -0.23.
- ``mass``: log10(total mass in kg), the body_mass of the built MjModel's creature (at the plan's density, the
  default ``body.density``; another density moves every body by the same log10 ratio).  Default quadruped: 2.24
  (172 kg).
- ``front_back_cross_section``: log2(front legs' mean cross-section area / back legs'), the legs whose top is
  furthest forward and furthest back (area pi r r_far per part: its peak torque); 0 when those are the same legs.
- ``height_length``: log2(the root's height at rest / the body's length along x, nose to tail).
- ``com_height``: log2(the height in m of the creature's centre of mass at rest, standing on the floor), from the
  built MjModel.  Default quadruped: log2(0.774) = -0.37.  Of these five it predicts best which random bodies the
  generalist walks (tall ones roll over; docs/GENERALISATION.md).

A descriptor's default range (``Descriptor.span``) is its span over 256 genomes drawn log-uniformly within the
plan's scale bounds and repaired, and the default body, padded by 5 % of the span on each side (computed once
per plan and descriptor, ~0.1-0.5 s, only when a MAP-Elites search starts).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..body.genome import Genome, repair, sample_mutated_default
from ..body.plan import BodyPlan
from ..evolve import search
from ..evolve.base import Descriptor, Problem, Search
from ..evolve.search import SearchConfig


def genome_problem(plan: BodyPlan, center: Genome | None = None) -> Problem:
    """The search problem of a plan's genomes: its center (the default body, or ``center``), bounds, repair and
    initial sampler (mutations of the center)."""
    def repair_scales(x: np.ndarray) -> np.ndarray:
        return repair(Genome(x, plan)).scales

    def sample(rng: np.random.Generator, rate: float, sigma: float) -> np.ndarray:
        if center is None:
            return sample_mutated_default(rng, rate, sigma, plan).scales
        from ..body.genome import mutate
        return repair(Genome(mutate(center.scales, rng, rate, sigma, plan), plan)).scales

    low, high = plan.scale_bounds
    return Problem(center=(Genome.default(plan) if center is None else center).scales, low=low, high=high,
                   repair=repair_scales, sample=sample, descriptors=descriptors(plan))


def start_genome(d: dict[str, Any], plan: BodyPlan) -> Genome | None:
    """The ``start_body`` of a run config (a genome's JSON mapping; empty: none) as a valid genome of ``plan``;
    ConfigError naming the key if it is not one."""
    from ..body.genome import GenomeError, as_plan, violations
    from ..config import ConfigError

    if not d:
        return None
    try:
        g = as_plan(Genome.from_dict(d), plan)
    except GenomeError as e:
        raise ConfigError(f"start_body: {e}") from None
    if g.plan is not plan:
        raise ConfigError(f"start_body: a genome of body plan {g.plan.name!r}, the run's bodies are {plan.name!r}")
    bad = violations(g)
    if bad:
        raise ConfigError(f"start_body: invalid genome, violates: {', '.join(bad)}")
    return g


def _length(pl, part: str) -> float:
    """A part's length at rest, tip to tip: its axis plus both end radii (m)."""
    a, b = pl.fromto[part]
    return float(np.linalg.norm(np.asarray(b) - np.asarray(a))) + pl.radius[part] + pl.far_radius[part]


def _legs(plan: BodyPlan, pl) -> list[list[str]]:
    """Each unfolded foot's leg: the foot, then the parts above it while each has that one child."""
    children: dict[str, list[str]] = {}
    for part, parent in plan.parent.items():
        children.setdefault(parent, []).append(part)
    legs = []
    for foot in plan.feet:
        if foot in pl.folded:
            continue
        leg, p = [foot], plan.parent.get(foot)
        while p is not None and p != plan.root and len(children.get(p, ())) == 1:
            leg.append(p)
            p = plan.parent.get(p)
        legs.append(leg)
    return legs


def leg_torso_length(plan: BodyPlan, scales: np.ndarray) -> float:
    pl = plan.placement(scales)
    legs = _legs(plan, pl)
    return math.log2(float(np.mean([sum(_length(pl, q) for q in leg) for leg in legs])) / _length(pl, plan.root))


def _built(plan: BodyPlan, scales: np.ndarray):
    """(the MjModel of these scales at the plan's density, its root body's id)."""
    import mujoco

    from ..body.builder import BodyConfig
    from ..world.scene import build_model

    m = build_model(Genome(scales, plan), BodyConfig(density=plan.density, tapered=plan.tapered), textures=False)
    return m, mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, plan.root)


def mass(plan: BodyPlan, scales: np.ndarray) -> float:
    m, root = _built(plan, scales)
    return math.log10(float(m.body_mass[m.body_rootid == m.body_rootid[root]].sum()))


def com_height(plan: BodyPlan, scales: np.ndarray) -> float:
    import mujoco

    m, root = _built(plan, scales)
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    return math.log2(float(d.subtree_com[root][2]))


def front_back_cross_section(plan: BodyPlan, scales: np.ndarray) -> float:
    pl = plan.placement(scales)
    legs = _legs(plan, pl)
    top_x = [float(pl.origin[leg[-1]][0]) for leg in legs]
    area = [float(np.mean([math.pi * pl.radius[q] * pl.far_radius[q] for q in leg])) for leg in legs]
    front = [a for a, x in zip(area, top_x) if x >= max(top_x) - 1e-3]
    back = [a for a, x in zip(area, top_x) if x <= min(top_x) + 1e-3]
    return 0.0 if max(top_x) - min(top_x) < 1e-3 else math.log2(float(np.mean(front)) / float(np.mean(back)))


def height_length(plan: BodyPlan, scales: np.ndarray) -> float:
    pl = plan.placement(scales)
    lo, hi = math.inf, -math.inf
    for part, (a, b) in pl.fromto.items():
        if part in pl.folded:
            continue
        for end, r in ((a, pl.radius[part]), (b, pl.far_radius[part])):
            lo, hi = min(lo, float(end[0]) - r), max(hi, float(end[0]) + r)
    return math.log2(pl.torso_height / (hi - lo))


#: name -> (value of a plan's valid genome scales, axis label); the names are evolve.map_elites.DESCRIPTORS
DESCRIPTORS = {
    "leg_torso_length": (leg_torso_length, "log2 leg length / torso length"),
    "mass": (mass, "log10 mass (kg)"),
    "front_back_cross_section": (front_back_cross_section, "log2 front / back leg cross-section"),
    "height_length": (height_length, "log2 standing height / body length"),
    "com_height": (com_height, "log2 centre of mass height (m)"),
}
_SPANS: dict[tuple[str, bool, str], tuple[float, float]] = {}
SPAN_SAMPLES = 256


def descriptor_span(plan: BodyPlan, name: str) -> tuple[float, float]:
    """A descriptor's default range over the plan's genomes (module docstring); cached per plan."""
    key = (plan.name, plan.tapered, name)
    if key not in _SPANS:
        fn = DESCRIPTORS[name][0]
        low, high = plan.scale_bounds
        rng = np.random.default_rng(np.random.SeedSequence(0x6D6170))  # 'map': the same draws for every run
        shape = plan.genome_shape
        designs = [Genome.default(plan).scales] + [
            repair(Genome(np.exp(rng.uniform(math.log(low), math.log(high), shape)), plan)).scales
            for _ in range(SPAN_SAMPLES)]
        v = np.array([fn(plan, x) for x in designs])
        lo, hi = float(v.min()), float(v.max())
        pad = 0.05 * (hi - lo) if hi - lo > 1e-9 else 0.5
        _SPANS[key] = (lo - pad, hi + pad)
    return _SPANS[key]


def descriptors(plan: BodyPlan) -> dict[str, Descriptor]:
    """The plan's descriptors as the search sees them: functions of its arrays, with their default ranges."""
    def one(name: str) -> Descriptor:
        fn, label = DESCRIPTORS[name]
        return Descriptor(value=lambda x: fn(plan, x), span=lambda: descriptor_span(plan, name), label=label)

    return {name: one(name) for name in DESCRIPTORS}


def bin_into_map(cfg, plan: BodyPlan, genomes: list[Genome], fitness: list[float],
                 ids: list[int]) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """(grid, cells) of a MAP-Elites archive (``cfg``: a ``search.map_elites`` section) filled with the given
    bodies, the fittest of each cell kept: how a GA's or CMA-ES's bred bodies would sit on the map."""
    from ..evolve.map_elites import archive_cells, grid_doc, grid_ranges, new_archive

    problem = genome_problem(plan)
    ranges = grid_ranges(cfg, problem)
    archive = new_archive(cfg, ranges, int(np.prod(plan.genome_shape)), seed=0)
    if genomes:
        designs = np.stack([g.scales.ravel() for g in genomes])
        measures = np.array([[problem.descriptors[d].value(g.scales) for d in cfg.descriptors] for g in genomes])
        archive.add(np.log(designs), np.asarray(fitness, dtype=np.float64), measures, design=designs,
                    id=np.asarray(ids, dtype=np.int64))
    return grid_doc(cfg, ranges, problem, "fitness"), archive_cells(archive, tuple(plan.genome_shape))


def start_search(cfg: SearchConfig, population: int, seed: int, plan: BodyPlan, center: Genome | None = None) -> Search:
    return search.start(cfg, genome_problem(plan, center), population, seed)


def restore_search(cfg: SearchConfig, population: int, state: dict[str, Any], plan: BodyPlan,
                   center: Genome | None = None) -> Search:
    return search.restore(cfg, genome_problem(plan, center), population, state)


@dataclass(frozen=True)
class Individual:
    """A candidate as the trainer records it: id, parents' ids, elite flag, and its genome."""

    id: int
    genome: Genome
    parents: tuple[int, ...] = ()
    elite: bool = False


def individuals(s: Search, plan: BodyPlan) -> list[Individual]:
    """The search's current population (``ask``) as genomes of ``plan``."""
    return [Individual(c.id, Genome(c.x, plan), c.parents, c.elite) for c in s.ask()]


#: How the drawn bodies are drawn (``DrawnBodiesConfig.distribution``).
DISTRIBUTIONS = ("random", "around")


@dataclass
class DrawnBodiesConfig:
    """Bodies drawn afresh every generation and trained beside the search's population (run config section
    ``drawn_bodies``): the shared policy then meets bodies the search did not breed.  They play in the same round
    and PPO update; the search never sees their fitness; the lessons' pass mark counts their episodes only with
    ``curriculum`` (exams are the population's either way)."""

    count: int = 0  #: bodies drawn per generation (0: off, every body is the search's)
    #: 'random': what ``gaitforge body --random`` draws (every scale of the plan's default body times
    #: exp(sigma N(0, 1)), repaired); 'around': each a mutation (every scale, sigma) of a population member, in turn
    distribution: str = "random"
    sigma: float = 0.35  #: the log-normal step of every scale
    #: > 0: sigma widens linearly from this value to ``sigma`` over the first ``widen_share`` of the run's
    #: generations (of ``total_steps``), so the first lessons meet bodies near the default; 0: always ``sigma``
    sigma_start: float = 0.0
    widen_share: float = 0.5  #: the share of the run's generations over which sigma widens
    #: the lessons' pass mark counts the drawn bodies' episodes too; off: the population's alone (drawn bodies
    #: learn under exploration noise that topples them long after the policy walks them deterministically)
    curriculum: bool = False
    #: the round's fresh drawn bodies that walked worst (fewest arrivals, then the lowest mean return) drawn again in
    #: the next generation, in place of as many fresh draws, once each (PLR's replay of hard levels); 0: all fresh
    replay: int = 0

    def validate(self, key: str) -> None:
        from ..config import need

        need(isinstance(self.count, int) and not isinstance(self.count, bool) and self.count >= 0, f"{key}.count",
             self.count, "must be a whole number >= 0 (0: off)")
        need(self.distribution in DISTRIBUTIONS, f"{key}.distribution", self.distribution,
             f"must be one of {list(DISTRIBUTIONS)}")
        need(isinstance(self.sigma, (int, float)) and 0 < self.sigma <= 2, f"{key}.sigma", self.sigma,
             "must be in (0, 2]")
        need(isinstance(self.sigma_start, (int, float)) and 0 <= self.sigma_start <= 2, f"{key}.sigma_start",
             self.sigma_start, "must be in [0, 2] (0: no widening)")
        need(isinstance(self.widen_share, (int, float)) and 0 < self.widen_share <= 1, f"{key}.widen_share",
             self.widen_share, "must be in (0, 1]")
        need(isinstance(self.curriculum, bool), f"{key}.curriculum", self.curriculum, "must be true or false")
        need(isinstance(self.replay, int) and not isinstance(self.replay, bool)
             and 0 <= self.replay <= self.count // 2, f"{key}.replay", self.replay,
             f"must be a whole number in [0, count / 2] ({self.count // 2}: as many fresh bodies as replayed)")

    def sigma_at(self, generation: int, generations: int) -> float:
        """The log-normal step of generation ``generation`` of a run of ``generations``."""
        if self.sigma_start <= 0:
            return float(self.sigma)
        t = min(1.0, generation / max(1.0, self.widen_share * generations))
        return float(self.sigma_start + t * (self.sigma - self.sigma_start))


def replayed(cfg: DrawnBodiesConfig, fresh: list[Genome], episodes: list[list]) -> list[Genome]:
    """The ``cfg.replay`` bodies of ``fresh`` (a round's freshly drawn bodies, with each one's completed episodes:
    objects with ``reached`` and ``ret``) that walked worst: the fewest arrivals per episode (none completed counts
    as none arrived), then the lowest mean return, then the first drawn."""
    def key(k: int) -> tuple[float, float, int]:
        eps = episodes[k]
        if not eps:
            return 0.0, -math.inf, k
        return sum(e.reached for e in eps) / len(eps), float(np.mean([e.ret for e in eps])), k

    return [fresh[k] for k in sorted(range(len(fresh)), key=key)[:cfg.replay]]


def draw_bodies(cfg: DrawnBodiesConfig, plan: BodyPlan, population: list[Genome], seed: int,
                generation: int, generations: int = 1) -> list[Genome]:
    """Generation ``generation``'s drawn bodies (of a run of ``generations``): ``cfg.count`` valid genomes of
    ``plan``, from a generator of (seed, generation) alone, so a resumed run draws the same ones."""
    from ..body.genome import mutate

    if cfg.count == 0:
        return []
    rng = np.random.default_rng(np.random.SeedSequence([seed, generation, 0x64726177]))  # 'draw'
    sigma = cfg.sigma_at(generation, generations)
    if cfg.distribution == "random":
        return [sample_mutated_default(rng, 1.0, sigma, plan) for _ in range(cfg.count)]
    return [repair(Genome(mutate(population[k % len(population)].scales, rng, 1.0, sigma, plan), plan))
            for k in range(cfg.count)]
