"""The GA's operators and its ask/tell loop (fitness is maximised), on the trainer's genome problem."""

import json
from pathlib import Path

import numpy as np
import pytest

from gaitforge.body.genome import Genome, is_valid, sample_mutated_default
from gaitforge.evolve.ga import GA, GAConfig, mutate, tournament, uniform_crossover
from gaitforge.body.plan import get_plan
from gaitforge.run.body_search import genome_problem

GENOME_PROBLEM = genome_problem(get_plan("quadruped"))


def start(population=10, seed=0, **kw) -> GA:
    return GA.start(GAConfig(**kw), GENOME_PROBLEM, population, seed)


def genomes(pop):
    return [Genome(c.x) for c in pop]


def test_tournament_prefers_the_fitter():
    rng = np.random.default_rng(0)
    fitness = np.arange(10.0)  # individual i has fitness i
    wins = np.bincount([tournament(fitness, 3, rng) for _ in range(20000)], minlength=10)
    # P(i wins) = C(i, 2) / C(10, 3): zero for the two least fit, rising with fitness.
    assert wins[0] == 0 and wins[1] == 0
    assert np.all(np.diff(wins[2:]) > 0)
    assert abs(wins[9] / 20000 - 36 / 120) < 0.02


def test_tournament_of_one_is_uniform_and_of_all_is_the_best():
    rng = np.random.default_rng(1)
    f = np.array([3.0, -1.0, 7.0, 2.0])
    assert all(tournament(f, 4, rng) == 2 for _ in range(50))
    counts = np.bincount([tournament(f, 1, rng) for _ in range(8000)], minlength=4)
    assert np.all(np.abs(counts / 8000 - 0.25) < 0.03)


def test_crossover_takes_every_attribute_from_one_parent_at_rate_p():
    rng = np.random.default_rng(2)
    a, b = np.full((8, 3), 1.0), np.full((8, 3), 2.0)
    share = []
    for _ in range(400):
        c = uniform_crossover(a, b, 0.5, rng)
        assert np.all((c == a) | (c == b))
        share.append(np.mean(c == b))
    assert abs(np.mean(share) - 0.5) < 0.02
    assert np.all(uniform_crossover(a, b, 0.0, rng) == a)
    assert np.all(uniform_crossover(a, b, 1.0, rng) == b)


def _run(ga: GA, gens: int, score):
    history = []
    for _ in range(gens):
        pop = ga.ask()
        f = np.array([score(Genome(i.x)) for i in pop])
        history.append((pop, f))
        ga.tell(f)
    return history


def test_elite_is_never_lost_and_children_are_valid():
    ga = start(10, seed=3)
    score = lambda g: float(g.scales[2, 1])  # noqa: E731  favour long torsos
    hist = _run(ga, 15, score)
    for (pop, f), (nxt, _) in zip(hist, hist[1:]):
        best = pop[int(np.argmax(f))]
        elites = [i for i in nxt if i.elite]
        assert len(elites) == 1 and elites[0].id == best.id and np.array_equal(elites[0].x, best.x)
        assert all(is_valid(g) for g in genomes(nxt))
        children = [i for i in nxt if not i.elite]
        ids = {i.id for i in pop}
        assert all(len(c.parents) == 2 and set(c.parents) <= ids for c in children)
    # Selection works: the favoured trait rose.
    first = np.mean([i.x[2, 1] for i in hist[0][0]])
    last = np.mean([i.x[2, 1] for i in hist[-1][0]])
    assert last > first


def test_mutation_operator_rate_and_bounds():
    rng = np.random.default_rng(5)
    draws = [mutate(np.ones((8, 3)), rng, 0.1, 0.3, 1 / 9, 3.0) for _ in range(3000)]
    frac = np.mean([np.mean(d != 1.0) for d in draws])
    assert abs(frac - 0.1) < 0.005
    big = mutate(np.ones((8, 3)), rng, 1.0, 50.0, 1 / 9, 3.0)
    assert big.min() >= 1 / 9 and big.max() <= 3.0


def test_mutation_draws_what_the_body_mutation_draws():
    """body.genome.mutate is the GA's operator (gaitforge.mutation) within the plan's bounds: the same draws, the
    same numbers."""
    from gaitforge.body.genome import mutate as body_mutate

    a, b = np.random.default_rng(9), np.random.default_rng(9)
    for rate in (0.0, 0.1, 1.0):
        assert np.array_equal(mutate(np.ones((8, 3)), a, rate, 0.35, 1 / 9, 3.0),
                              body_mutate(np.ones((8, 3)), b, rate, 0.35))


def test_children_mutate_at_about_rate_with_identical_parents():
    ga = start(10, 6, mutation_rate=0.1, mutation_sigma=0.3, init_mutation_rate=0.0)
    free, overall = [], []
    lengths = [(0, 1), (1, 1), (3, 1)]  # head, neck, tail length: attributes repair never moves
    for _ in range(150):
        for ind in ga.population:
            ind.x = Genome.default().scales
        for c in ga.tell(np.arange(10.0)):
            if not c.elite:
                d = np.abs(c.x - 1.0) > 1e-12
                free.extend(d[i, j] for i, j in lengths)
                overall.append(d.mean())
    assert abs(np.mean(free) - 0.1) < 0.02, np.mean(free)
    # Repair can only add changes (e.g. re-levelling both leg pairs after one is mutated).
    assert np.mean(overall) >= 0.09


def test_no_mutation_keeps_every_body_the_default():
    ga = start(6, 7, mutate=False)
    for _ in range(5):
        assert all(g == Genome.default() for g in genomes(ga.ask()))
        ga.tell(np.random.default_rng(0).normal(size=6))


def test_same_seed_same_populations_and_state_roundtrip():
    a, b = start(10, 11), start(10, 11)
    score = lambda g: float(g.scales.sum())  # noqa: E731
    ha, hb = _run(a, 5, score), _run(b, 5, score)
    for (pa, _), (pb, _) in zip(ha, hb):
        assert genomes(pa) == genomes(pb)
    c = GA.from_state(GAConfig(), GENOME_PROBLEM, 10, a.state())
    f = np.arange(10.0)
    assert genomes(a.tell(f)) == genomes(c.tell(f))


def test_tell_rejects_bad_fitness():
    ga = start(4, 0)
    with pytest.raises(ValueError):
        ga.tell(np.array([1.0, np.nan, 0.0, 0.0]))
    with pytest.raises(ValueError):
        ga.tell(np.zeros(3))


def test_initial_population_is_mutated_defaults():
    ga = start(10, 8)
    gs = genomes(ga.ask())
    assert len({g for g in gs}) == 10
    assert all(is_valid(g) and g != Genome.default() for g in gs)
    assert sample_mutated_default(np.random.default_rng(0)) == sample_mutated_default(np.random.default_rng(0))


#: The seed's GA's draws: 6 generations of ``start(10, 3)``, scored by ``_seed_score``, as commit 6c770de's GA
#: gave them (the file says where and how they were taken).
SEED_GA_DRAWS = Path(__file__).parents[1] / "data" / "ga_seed3_6_generations.json"
#: Relative tolerance on the genomes.  Another CPU's float64 exp (numpy picks its kernel by CPU: its AVX-512 one, or
#: the C library's) may differ by a few ulps, which 6 generations of products, clips and repair carry to a few 1e-15
#: relative (measured: exp's results moved at random by up to 4 ulps, 20 runs, at most 2.4e-15; by up to 16 ulps,
#: 6.7e-15).  A GA that draws other numbers misses by far more: mutation_sigma 0.36 by 3.6e-2, mutation_rate 0.11
#: by 0.56 (relative, at worst).
GENOME_RTOL = 1e-9


def _seed_score(x: np.ndarray) -> float:
    return float(x[2, 1] - x[0, 0])


def _draws(ga: GA, gens: int = 6) -> list[list[tuple[int, tuple[int, ...], bool, np.ndarray]]]:
    """(id, parents, elite, genome) of each candidate of ``gens`` generations, each scored by ``_seed_score``."""
    out = []
    for _ in range(gens):
        pop = ga.ask()
        out.append([(c.id, tuple(c.parents), c.elite, np.array(c.x, dtype=np.float64)) for c in pop])
        ga.tell(np.array([_seed_score(c.x) for c in pop]))
    return out


def _md5(draws) -> str:
    import hashlib

    h = hashlib.md5()
    for gen in draws:
        for cid, parents, elite, x in gen:
            h.update(x.tobytes())
            h.update(str((cid, parents, elite)).encode())
    return h.hexdigest()


def assert_seed_ga_draws(draws) -> None:
    """``draws`` are SEED_GA_DRAWS: ids, parents and elite flags equal, genomes within GENOME_RTOL."""
    ref = json.loads(SEED_GA_DRAWS.read_text())["generations"]
    assert len(draws) == len(ref)
    for g, (got, want) in enumerate(zip(draws, ref)):
        assert [(i, p, e) for i, p, e, _ in got] == [(w["id"], tuple(w["parents"]), w["elite"]) for w in want], g
        np.testing.assert_allclose(np.stack([x for *_, x in got]), np.array([w["x"] for w in want]),
                                   rtol=GENOME_RTOL, atol=0.0, err_msg=f"generation {g}")


def test_the_ga_draws_the_numbers_of_the_seeds_ga():
    """Ids, parents, elite flags and genomes of 6 generations are those of the GA before ask/tell on arrays
    (commit 6c770de's ``GA.start(GAParams(population=10), 3)``): same draws, same order.  Compared as values, not
    as one CPU's bits: the genomes within GENOME_RTOL, the rest exactly (docs/DECISIONS.md, "Same seed, other
    machine").  A GA with mutation_rate 0.11 instead of 0.1, or mutation_sigma 0.36, fails it."""
    assert_seed_ga_draws(_draws(start(10, 3)))


@pytest.mark.parametrize("change", [{"mutation_rate": 0.11}, {"mutation_sigma": 0.36}, {"crossover_p": 0.45}])
def test_a_ga_that_draws_other_numbers_is_not_the_seeds(change):
    """The comparison above is not loose enough to pass another GA."""
    with pytest.raises(AssertionError):
        assert_seed_ga_draws(_draws(start(10, 3, **change)))


def test_the_ga_repeats_bit_for_bit_in_another_process():
    """On one machine, in native numerics or portable, the draws repeat to the last bit: this process's MD5 of
    them equals a fresh interpreter's."""
    import subprocess
    import sys

    code = ("import gaitforge, sys; sys.path.insert(0, sys.argv[1]); import test_ga as t; "
            "print(t._md5(t._draws(t.start(10, 3))))")
    p = subprocess.run([sys.executable, "-c", code, str(Path(__file__).parent)], capture_output=True, text=True,
                       timeout=120, check=True)
    assert p.stdout.strip() == _md5(_draws(start(10, 3)))
