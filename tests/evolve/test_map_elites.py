"""MAP-Elites (pyribs) behind ask/tell: its config's checks, valid candidates, the archive keeps each cell's fittest,
its state resumes bit for bit (in this process, in another, and a killed training run), the body descriptors."""

import json
import math
import os
import pickle
import subprocess
import sys

import numpy as np
import pytest

from gaitforge.body.genome import Genome, is_valid
from gaitforge.body.plan import get_plan
from gaitforge.config import ConfigError
from gaitforge.evolve import map_elites, search
from gaitforge.evolve.base import ALGORITHMS, Descriptor, Problem
from gaitforge.evolve.map_elites import MapElites, MapElitesConfig
from gaitforge.evolve.search import SearchConfig
from gaitforge.run import body_search
from gaitforge.run.config import resolve
from gaitforge.run.body_search import genome_problem

QUAD = get_plan("quadruped")
GENOME_PROBLEM = genome_problem(QUAD)

# Plain arrays (no body): two descriptors, the log-means of the first and of the second row, in [-2.2, 1.1].
PLAIN = Problem(center=np.ones((2, 3)), low=1 / 9, high=3.0, repair=lambda x: np.array(x, dtype=np.float64),
                sample=lambda rng, rate, sigma: np.exp(sigma * rng.standard_normal((2, 3))),
                descriptors={"leg_torso_length": Descriptor(lambda x: float(np.log(x[0]).mean()), lambda: (-2.2, 1.1)),
                             "mass": Descriptor(lambda x: float(np.log(x[1]).mean()), lambda: (-2.2, 1.1))})


def plain_fitness(pop):
    return np.array([-float(np.sum(np.log(c.x) ** 2)) for c in pop])


# ------------------------------------------------------------------ config


@pytest.mark.parametrize("sets, message", [
    (["search.map_elites.descriptors=[leg_torso_length, wingspan]"],
     "search.map_elites.descriptors=['leg_torso_length', 'wingspan']: unknown descriptor 'wingspan' (known: "),
    (["search.map_elites.ranges=[[0, 1], [2, 2]]"], "search.map_elites.ranges[1]=[2, 2]: low must be < high"),
    (["search.map_elites.ranges=[[3, 1], [0, 2]]"], "search.map_elites.ranges[0]=[3, 1]: low must be < high"),
    (["search.map_elites.cells=[0, 10]"], "search.map_elites.cells=[0, 10]: a grid of 0 cells"),
    (["search.map_elites.descriptors=[mass]"], "search.map_elites.descriptors=['mass']: must name two descriptors"),
    (["search.map_elites.descriptors=[mass, mass]"], "must name two different descriptors"),
    (["search.map_elites.emitters=3"], "search.map_elites.emitters=3: must be >= 1 and divide the population (10)"),
    (["search.map_elites.emitter=cma"], "search.map_elites.emitter='cma': must be one of ['iso_line', 'gaussian']"),
    (["search.map_elites.objective=distance"], "search.map_elites.objective='distance': must be one of"),
])
def test_bad_settings_are_one_line_config_errors(sets, message):
    with pytest.raises(ConfigError) as e:
        resolve(None, None, ["search.algorithm=map_elites", *sets])
    assert message in str(e.value) and "\n" not in str(e.value)


def test_a_bad_setting_exits_2_in_one_line_and_writes_nothing(one_line_error, tmp_path):
    out = tmp_path / "run"
    line = one_line_error(["train", "--preset", "tiny", "--set", "search.algorithm=map_elites", "--set",
                           "search.map_elites.cells=[10, 0]", "--out", out])
    assert "search.map_elites.cells=[10, 0]: a grid of 0 cells" in line
    assert not out.exists()


def test_the_defaults_and_the_preset():
    c = resolve("map", None, None)
    assert c.search.algorithm == "map_elites" and c.total_steps == 3_000_000
    me = c.search.map_elites
    assert (me.descriptors, me.ranges, me.cells, me.emitter, me.objective) == (
        ["leg_torso_length", "mass"], [], [10, 10], "iso_line", "fitness")
    assert resolve(None, None, None).search.algorithm == "ga"  # the default run is untouched
    got = resolve(None, None, ["search.algorithm=map_elites", "search.map_elites.descriptors=[height_length, mass]",
                               "search.map_elites.ranges=[[-4, 1], [0.5, 3.5]]", "search.map_elites.cells=[5, 7]"])
    assert got.search.map_elites.cells == [5, 7] and got.search.map_elites.ranges == [[-4, 1], [0.5, 3.5]]


def test_the_map_preset_starts_with_less_action_noise_and_map_v1_keeps_the_first_version():
    """map-v1 is the map preset as first released (results/map/map-v1-s*); map changes its initial action noise
    only, from std 0.37 to 0.2, as the generalist does."""
    new, old = resolve("map").to_dict(), resolve("map-v1").to_dict()
    assert old == resolve("walk-v2", sets=["total_steps=3000000", "search.algorithm=map_elites",
                                           "curriculum.judged_share=0.3"]).to_dict()
    assert {k for k in new if new[k] != old[k]} == {"ppo"}
    assert {k for k in new["ppo"] if new["ppo"][k] != old["ppo"][k]} == {"log_std_init"}
    assert (old["ppo"]["log_std_init"], new["ppo"]["log_std_init"]) == (-1.0, -1.6)


# ------------------------------------------------------------------ the search


def test_registry_and_a_mismatched_state():
    assert ALGORITHMS["map_elites"] is MapElites
    s = search.start(SearchConfig(algorithm="map_elites"), PLAIN, 4, 0)
    assert isinstance(s, MapElites)
    with pytest.raises(ValueError, match="saved search is 'map_elites'"):
        search.restore(SearchConfig(), PLAIN, 4, search.save(s))
    other = SearchConfig(algorithm="map_elites", map_elites=MapElitesConfig(cells=[5, 5]))
    with pytest.raises(ValueError, match="the saved map is"):
        search.restore(other, PLAIN, 4, search.save(s))


def test_candidates_are_valid_repaired_genomes_with_their_descriptors():
    s = MapElites.start(MapElitesConfig(), GENOME_PROBLEM, 10, seed=1)
    pop = s.ask()
    assert len(pop) == 10 and len({c.id for c in pop}) == 10
    assert all(is_valid(Genome(c.x)) for c in pop) and [c.id for c in s.ask()] == [c.id for c in pop]
    for c, m in zip(pop, s.measures):
        assert m == [body_search.leg_torso_length(QUAD, c.x), body_search.mass(QUAD, c.x)]
    s.tell(np.arange(10.0))
    nxt = s.ask()
    assert s.generation == 1 and {c.id for c in nxt}.isdisjoint({c.id for c in pop})
    assert all(is_valid(Genome(c.x)) for c in nxt)
    cells = s.cells()
    assert 1 <= len(cells) <= 10 and sum(1 for _ in cells) == len(s.archive)
    ranges = s.ranges
    for cell in cells:  # each elite is a body told, in the cell its descriptors name
        k = [c.id for c in pop].index(cell["id"])
        assert np.array_equal(np.array(cell["design"]), pop[k].x) and cell["objective"] == float(k)
        for d, (lo, hi), i, n in zip(cell["descriptors"], ranges, cell["index"], (10, 10)):
            assert i == min(n - 1, max(0, int((d - lo) / (hi - lo) * n)))


def test_each_cell_keeps_its_fittest_and_the_map_spreads():
    s = MapElites.start(MapElitesConfig(), PLAIN, 10, seed=0)
    best: dict[tuple, float] = {}
    first = None
    for g in range(40):
        pop = s.ask()
        f = plain_fitness(pop)
        for c, m, fi in zip(pop, s.measures, f):
            key = tuple(s.archive.int_to_grid_index(s.archive.index_of(np.array([m])))[0])
            best[key] = max(best.get(key, -np.inf), fi)
        s.tell(f)
        first = len(s.cells()) if first is None else first
    cells = {tuple(c["index"]): c["objective"] for c in s.cells()}
    assert cells == best and len(cells) >= 2 * first  # bred from elites all over the grid, the map spreads


def test_the_gaussian_emitter_and_several_emitters():
    s = MapElites.start(MapElitesConfig(emitter="gaussian", emitters=2, sigma=0.2), PLAIN, 10, seed=3)
    assert len(s.scheduler.emitters) == 2
    for _ in range(5):
        pop = s.ask()
        assert len(pop) == 10 and all(np.all((c.x >= 1 / 9) & (c.x <= 3.0)) for c in pop)
        s.tell(plain_fitness(pop))
    assert len(s.cells()) > 5


def test_the_speed_objective_is_told_beside_the_fitness():
    s = MapElites.start(MapElitesConfig(objective="speed"), PLAIN, 4, seed=0)
    with pytest.raises(ValueError, match="needs each body's speed"):
        s.tell(np.zeros(4))
    s.tell(np.zeros(4), speed=np.array([0.5, 1.0, 1.5, 2.0]))
    assert sorted({c["objective"] for c in s.cells()}) <= [0.5, 1.0, 1.5, 2.0]


def test_tell_rejects_bad_fitness():
    s = MapElites.start(MapElitesConfig(), PLAIN, 4, 0)
    with pytest.raises(ValueError):
        s.tell(np.array([1.0, np.inf, 0.0, 0.0]))
    with pytest.raises(ValueError):
        s.tell(np.zeros(5))


def test_same_seed_same_samples_and_no_global_numpy_draws():
    before = np.random.get_state()[1].copy()
    a, b, c = (MapElites.start(MapElitesConfig(), PLAIN, 6, k) for k in (3, 3, 4))
    for s in (a, b, c):
        s.tell(plain_fitness(s.ask()))
    assert all(np.array_equal(x.x, y.x) for x, y in zip(a.ask(), b.ask()))
    assert not all(np.array_equal(x.x, y.x) for x, y in zip(a.ask(), c.ask()))
    assert np.array_equal(np.random.get_state()[1], before)


def test_state_roundtrip_resumes_bit_for_bit():
    a = MapElites.start(MapElitesConfig(), GENOME_PROBLEM, 10, seed=7)
    for _ in range(3):
        a.tell(np.array([float(c.x.sum()) for c in a.ask()]))
    saved = pickle.loads(pickle.dumps(search.save(a)))
    b = search.restore(SearchConfig(algorithm="map_elites"), GENOME_PROBLEM, 10, saved)
    for _ in range(4):
        pa, pb = a.ask(), b.ask()
        assert [c.id for c in pa] == [c.id for c in pb] and a.measures == b.measures
        assert all(np.array_equal(x.x, y.x) for x, y in zip(pa, pb))
        f = np.array([float(c.x[2, 1]) for c in pa])
        a.tell(f)
        b.tell(f)
    assert a.cells() == b.cells()


_CONTINUE = """
import pickle, sys
import numpy as np
from gaitforge.evolve import search
from gaitforge.evolve.search import SearchConfig
from test_map_elites import PLAIN, go_on
s = search.restore(SearchConfig(algorithm="map_elites"), PLAIN, 6, pickle.load(open(sys.argv[1], "rb")))
np.save(sys.argv[2], go_on(s, 3))
"""


def go_on(s, n):
    out = []
    for _ in range(n):
        s.tell(plain_fitness(s.ask()))
        out.append(np.stack([c.x for c in s.ask()]))
    return np.stack(out)


def test_a_state_resumed_in_another_process_goes_on_bit_for_bit(tmp_path):
    a = MapElites.start(MapElitesConfig(), PLAIN, 6, seed=0)
    go_on(a, 2)
    (tmp_path / "state.pkl").write_bytes(pickle.dumps(search.save(a)))
    ref = go_on(a, 3)
    env = {**os.environ, "PYTHONHASHSEED": "2" if os.environ.get("PYTHONHASHSEED") == "1" else "1",
           "PYTHONPATH": os.pathsep.join(filter(None, [os.path.dirname(__file__), os.environ.get("PYTHONPATH")]))}
    subprocess.run([sys.executable, "-c", _CONTINUE, str(tmp_path / "state.pkl"), str(tmp_path / "got.npy")],
                   env=env, check=True, timeout=300)
    assert np.array_equal(np.load(tmp_path / "got.npy"), ref)


# ------------------------------------------------------------------ the body descriptors


def test_the_adapter_offers_exactly_the_named_descriptors():
    assert set(body_search.DESCRIPTORS) == set(map_elites.DESCRIPTORS) == set(GENOME_PROBLEM.descriptors)


def test_descriptors_of_the_default_quadruped():
    x = Genome.default(QUAD).scales
    # legs: two capsules r 0.08, 0.35 m axis each, tip to tip 0.51 m; torso r 0.15, 0.9 m axis: 1.2 m
    assert body_search.leg_torso_length(QUAD, x) == pytest.approx(math.log2(1.02 / 1.2))
    assert body_search.mass(QUAD, x) == pytest.approx(math.log10(172.1865), abs=1e-5)  # docs/SYSTEM.md: 172 kg
    assert body_search.front_back_cross_section(QUAD, x) == 0.0
    # the torso axis 0.95 m up; nose to tail 2.4 m (docs/SYSTEM.md)
    assert body_search.height_length(QUAD, x) == pytest.approx(math.log2(0.95 / 2.4), abs=0.02)
    # the centre of mass below the torso's axis: the legs hang under it
    assert body_search.com_height(QUAD, x) == pytest.approx(math.log2(0.774), abs=0.01)


def test_descriptors_follow_the_genes():
    x = Genome.default(QUAD).scales
    s = QUAD.section_index
    longer = x.copy()
    longer[s["front_upper_leg"], 1] = longer[s["back_upper_leg"], 1] = 1.5
    assert body_search.leg_torso_length(QUAD, longer) > body_search.leg_torso_length(QUAD, x)
    assert body_search.mass(QUAD, longer) > body_search.mass(QUAD, x)
    assert body_search.com_height(QUAD, longer) > body_search.com_height(QUAD, x)  # longer legs stand taller
    heavy_head = x.copy()
    heavy_head[s["head"], 0] = 2.0  # a longer head, ahead of and above the torso
    assert body_search.com_height(QUAD, heavy_head) > body_search.com_height(QUAD, x)
    thick = x.copy()
    thick[s["front_upper_leg"], [0, 2]] = thick[s["front_lower_leg"], [0, 2]] = 1.4
    assert body_search.front_back_cross_section(QUAD, thick) == pytest.approx(math.log2(1.4 ** 2), abs=1e-9)


@pytest.mark.parametrize("plan", ["quadruped", "hexapod", "biped", "segmented"])
def test_every_plan_has_finite_descriptors_within_their_default_spans(plan):
    p = get_plan(plan)
    pb = genome_problem(p)
    rng = np.random.default_rng(0)
    xs = [Genome.default(p).scales] + [pb.sample(rng, 1.0, 0.35) for _ in range(3)]
    for name, d in pb.descriptors.items():
        lo, hi = d.span()
        assert lo < hi and d.label
        for x in xs:
            v = d.value(x)
            assert math.isfinite(v) and lo <= v <= hi, (plan, name, v, lo, hi)


# ------------------------------------------------------------------ a training run killed and resumed


@pytest.mark.slow
def test_a_map_elites_run_killed_and_resumed_writes_what_an_uninterrupted_one_does(tmp_path):
    from gaitforge.run.store import RunDir
    from kill_resume import killed_and_resumed  # here: the bit-for-bit test's subprocess imports this module

    ref, run = killed_and_resumed(tmp_path, "map_elites")

    def archive(d):
        gen, path = RunDir.open(d).latest_checkpoint()
        return gen, pickle.loads((path / "state.pkl").read_bytes())["search"]["cells"]

    assert archive(run) == archive(ref) and len(archive(ref)[1]) >= 5


@pytest.mark.slow
def test_a_run_with_the_speed_objective_keeps_speeds_not_returns(tmp_path):
    from gaitforge.run.store import RunDir

    from kill_resume import train

    run = tmp_path / "speed"
    train("--preset", "tiny", "--set", "search.algorithm=map_elites", "--set", "search.map_elites.objective=speed",
           "--out", str(run))
    assert not (run / "map").exists()  # train --no-map (kill_resume.train): the map is left for gaitforge map
    _, path = RunDir.open(run).latest_checkpoint()
    cells = pickle.loads((path / "state.pkl").read_bytes())["search"]["cells"]
    fitness = {json.loads(line)["id"]: json.loads(line)["fitness"] for line in (run / "population.jsonl").open()}
    assert len(cells) >= 3
    assert all(-3.0 < c["objective"] < 3.0 for c in cells)  # m/s towards the goal, not a return
    assert any(abs(c["objective"] - fitness[c["id"]]) > 0.5 for c in cells)
