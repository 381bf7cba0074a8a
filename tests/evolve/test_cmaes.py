"""CMA-ES behind ask/tell: valid candidates, it optimises, its state resumes bit for bit, the registry."""

import pickle

import numpy as np
import pytest

from gaitforge.body.genome import Genome, is_valid
from gaitforge.evolve import search
from gaitforge.evolve.base import ALGORITHMS, Problem
from gaitforge.evolve.cmaes import CMAES, CMAESConfig
from gaitforge.evolve.ga import GA
from gaitforge.evolve.search import SearchConfig
from gaitforge.body.plan import get_plan
from gaitforge.run.body_search import genome_problem

GENOME_PROBLEM = genome_problem(get_plan("quadruped"))

TARGET = np.array([[0.5, 2.0, 1.0], [1.5, 0.3, 2.5]])
# A problem of plain arrays (no body): maximise closeness to TARGET in log space; repair is the identity.
PLAIN = Problem(center=np.ones((2, 3)), low=1 / 9, high=3.0, repair=lambda x: np.array(x, dtype=np.float64),
                sample=lambda rng, rate, sigma: np.ones((2, 3)))


def plain_fitness(pop):
    return np.array([-float(np.sum((np.log(c.x) - np.log(TARGET)) ** 2)) for c in pop])


def test_candidates_are_valid_repaired_genomes_and_ask_repeats_until_tell():
    es = CMAES.start(CMAESConfig(), GENOME_PROBLEM, 10, seed=1)
    pop = es.ask()
    assert len(pop) == 10 and len({c.id for c in pop}) == 10
    assert all(is_valid(Genome(c.x)) for c in pop)
    assert all(c.parents == () and not c.elite for c in pop)
    assert [c.id for c in es.ask()] == [c.id for c in pop]
    nxt = es.tell(np.arange(10.0))
    assert es.generation == 1 and {c.id for c in nxt}.isdisjoint({c.id for c in pop})
    assert all(is_valid(Genome(c.x)) for c in nxt)


def test_it_optimises_within_the_bounds():
    es = CMAES.start(CMAESConfig(sigma0=0.5), PLAIN, 10, seed=0)
    first = plain_fitness(es.ask()).max()
    for _ in range(60):
        pop = es.ask()
        assert all(np.all((c.x >= 1 / 9) & (c.x <= 3.0)) for c in pop)
        es.tell(plain_fitness(pop))
    last = plain_fitness(es.ask()).max()
    assert last > -0.01 > first


def test_the_repair_penalty_pulls_samples_towards_designs_that_need_none():
    """With a repair that sets entry (0, 0) to 1, a flat fitness, and the penalty on, the mean of that
    entry's samples (log) goes to 0; told values are -fitness + penalty * squared log distance moved."""
    def repair(x):
        y = np.array(x, dtype=np.float64)
        y[0, 0] = 1.0
        return y

    pb = Problem(center=np.full((2, 3), 2.0), low=1 / 9, high=3.0, repair=repair, sample=PLAIN.sample)
    es = CMAES.start(CMAESConfig(sigma0=0.3, repair_penalty=10.0), pb, 10, seed=4)
    for _ in range(40):
        es.tell(np.zeros(10))
    assert abs(es.es.mean[0]) < 0.1 and abs(es.es.mean[1] - np.log(2.0)) < 0.5


def test_state_roundtrip_resumes_bit_for_bit():
    a = CMAES.start(CMAESConfig(), GENOME_PROBLEM, 10, seed=7)
    for _ in range(3):
        a.tell(np.array([float(c.x.sum()) for c in a.ask()]))
    saved = pickle.loads(pickle.dumps(search.save(a)))
    b = search.restore(SearchConfig(algorithm="cmaes"), GENOME_PROBLEM, 10, saved)
    for _ in range(4):
        pa, pb = a.ask(), b.ask()
        assert [c.id for c in pa] == [c.id for c in pb]
        assert all(np.array_equal(x.x, y.x) for x, y in zip(pa, pb))
        f = np.array([float(c.x[2, 1]) for c in pa])
        a.tell(f)
        b.tell(f)


_CONTINUE = """
import pickle, sys
import numpy as np
from gaitforge.evolve import search
from gaitforge.evolve.search import SearchConfig
from test_cmaes import PLAIN, towards_the_upper_bound
s = search.restore(SearchConfig(algorithm="cmaes"), PLAIN, 6, pickle.load(open(sys.argv[1], "rb")))
np.save(sys.argv[2], towards_the_upper_bound(s, 3))
"""


def towards_the_upper_bound(s, n):
    """n generations of a fitness that pushes every entry to the bound (samples in cma's bound transform)."""
    out = []
    for _ in range(n):
        s.tell(np.array([float(np.log(c.x).sum()) for c in s.ask()]))
        out.append(np.stack([c.x for c in s.ask()]))
    return np.stack(out)


def test_a_state_resumed_in_another_process_goes_on_bit_for_bit(tmp_path):
    """cma keys the solutions it handed out by Python's hash, salted per process: a resume is another
    process (another PYTHONHASHSEED), where the state must still find them."""
    import os
    import subprocess
    import sys

    a = CMAES.start(CMAESConfig(), PLAIN, 6, seed=0)
    towards_the_upper_bound(a, 2)
    (tmp_path / "state.pkl").write_bytes(pickle.dumps(search.save(a)))
    ref = towards_the_upper_bound(a, 3)
    env = {**os.environ, "PYTHONHASHSEED": "2" if os.environ.get("PYTHONHASHSEED") == "1" else "1",
           "PYTHONPATH": os.pathsep.join(filter(None, [os.path.dirname(__file__), os.environ.get("PYTHONPATH")]))}
    subprocess.run([sys.executable, "-c", _CONTINUE, str(tmp_path / "state.pkl"), str(tmp_path / "got.npy")],
                   env=env, check=True, timeout=120)
    assert np.array_equal(np.load(tmp_path / "got.npy"), ref)


def test_same_seed_same_samples_and_no_global_numpy_draws():
    before = np.random.get_state()[1].copy()
    a, b = CMAES.start(CMAESConfig(), GENOME_PROBLEM, 6, 3), CMAES.start(CMAESConfig(), GENOME_PROBLEM, 6, 3)
    c = CMAES.start(CMAESConfig(), GENOME_PROBLEM, 6, 4)
    a.tell(np.arange(6.0))
    b.tell(np.arange(6.0))
    assert all(np.array_equal(x.x, y.x) for x, y in zip(a.ask(), b.ask()))
    assert not all(np.array_equal(x.x, y.x) for x, y in zip(a.ask(), c.ask()))
    assert np.array_equal(np.random.get_state()[1], before)


def test_registry_config_and_a_mismatched_state():
    assert set(ALGORITHMS) == {"ga", "cmaes", "map_elites"} and (ALGORITHMS["ga"], ALGORITHMS["cmaes"]) == (GA, CMAES)
    assert isinstance(search.start(SearchConfig(algorithm="cmaes"), GENOME_PROBLEM, 4, 0), CMAES)
    ga = search.start(SearchConfig(), GENOME_PROBLEM, 4, 0)
    assert isinstance(ga, GA)
    with pytest.raises(ValueError, match="saved search is 'ga'"):
        search.restore(SearchConfig(algorithm="cmaes"), GENOME_PROBLEM, 4, search.save(ga))
    with pytest.raises(ValueError, match="search.algorithm='nes'"):
        SearchConfig(algorithm="nes").validate("search", 4)
    with pytest.raises(ValueError, match="search.cmaes.sigma0=0.0"):
        SearchConfig(algorithm="cmaes", cmaes=CMAESConfig(sigma0=0.0)).validate("search", 4)


def test_tell_rejects_bad_fitness():
    es = CMAES.start(CMAESConfig(), GENOME_PROBLEM, 4, 0)
    with pytest.raises(ValueError):
        es.tell(np.array([1.0, np.inf, 0.0, 0.0]))
    with pytest.raises(ValueError):
        es.tell(np.zeros(5))


@pytest.mark.slow
def test_a_cmaes_run_killed_and_resumed_writes_what_an_uninterrupted_one_does(tmp_path):
    from kill_resume import killed_and_resumed  # here: the bit-for-bit test's subprocess imports this module

    killed_and_resumed(tmp_path, "cmaes")
