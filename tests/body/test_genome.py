"""The genome: bounds, the four named constraints, repair, sampling and the JSON format."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from gaitforge.body.plans import quadruped
from gaitforge.body.genome import (
    Genome,
    GenomeError,
    is_valid,
    mutate,
    repair,
    sample_mutated_default,
    validate,
    violations,
)

S = quadruped.SECTION_INDEX
LO, HI = quadruped.SCALE_MIN, quadruped.SCALE_MAX

# Scales from everywhere: inside the bounds, on them, just past them, and any finite float
# (negative, zero, subnormal, 1e308).
_scale = st.one_of(
    st.floats(LO, HI),
    st.sampled_from([LO, HI, LO * (1 - 1e-9), HI * (1 + 1e-9), 1.0]),
    st.floats(-10.0, 20.0),
    st.floats(allow_nan=False, allow_infinity=False),
)
genome_arrays = hnp.arrays(np.float64, (8, 3), elements=_scale)
_settings = settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _with(changes: dict[str, tuple[float, float, float]], base: np.ndarray | None = None) -> Genome:
    s = np.ones((8, 3)) if base is None else np.array(base, dtype=float)
    for sec, v in changes.items():
        s[S[sec]] = v
    return Genome(s)


# --------------------------------------------------------------------------- repair, property-based

@_settings
@given(genome_arrays)
def test_repair_gives_a_valid_genome_in_bounds(a):
    r = repair(Genome(a))
    assert violations(r) == []
    assert is_valid(r)
    assert validate(r) is r
    assert np.all(r.scales >= LO) and np.all(r.scales <= HI)
    assert np.all(np.isfinite(r.scales))
    # the quantities the constraints are about, checked directly in metres
    caps = quadruped.capsules(r.scales)
    assert abs(quadruped.leg_height(caps, "front") - quadruped.leg_height(caps, "back")) <= 1e-6
    for pair in ("front", "back"):
        np.testing.assert_allclose(r.section(f"{pair}_upper_leg")[[0, 2]], r.section(f"{pair}_lower_leg")[[0, 2]],
                                   rtol=0, atol=1e-9)
    for p in ("head", "neck", "tail"):
        assert caps[p].r <= caps["torso"].r + 1e-9


@_settings
@given(genome_arrays)
def test_repair_is_deterministic_and_idempotent(a):
    g = Genome(a)
    r1 = repair(g)
    r2 = repair(Genome(a.copy()))
    assert np.array_equal(r1.scales, r2.scales)  # bitwise
    assert r1 == r2 and hash(r1) == hash(r2)
    rr = repair(r1)  # repairing a valid genome barely moves it, and keeps it valid
    assert np.max(np.abs(rr.scales - r1.scales)) < 1e-6
    assert violations(rr) == []


@_settings
@given(hnp.arrays(np.float64, (8, 3), elements=st.floats(LO, HI)))
def test_repair_leaves_narrow_head_neck_tail_alone(a):
    """Repair changes as little as it can: head/neck/tail already narrower than the torso keep their scales."""
    g = Genome(a)
    r = repair(g)
    rt = quadruped.capsules(r.scales)["torso"].r
    for p in ("head", "neck", "tail"):
        if quadruped.DEFAULT_RADIUS[p] * np.sqrt(a[S[p], 0] * a[S[p], 2]) <= rt:
            assert np.array_equal(r.section(p), a[S[p]]), p


def test_repair_of_a_valid_genome_is_the_identity_on_hand_built_bodies():
    tall = _with({"front_upper_leg": (1, 2, 1), "front_lower_leg": (1, 2, 1),
                  "back_upper_leg": (1, 2, 1), "back_lower_leg": (1, 2, 1)})
    # thick front legs (r 0.12) on a wider torso (r 0.18), back legs lengthened to match the height
    s = _with({"torso": (1.2, 1, 1.2), "front_upper_leg": (1.5, 1, 1.5), "front_lower_leg": (1.5, 1, 1.5)}).scales.copy()
    caps = quadruped.capsules(s)
    need = quadruped.leg_height(caps, "front") - quadruped.leg_height(caps, "back")  # m of cylinder the back legs lack
    k = 1 + need / (2 * (quadruped.DEFAULT_HALF_LENGTH["back_upper_leg"] + quadruped.DEFAULT_HALF_LENGTH["back_lower_leg"]))
    s[S["back_upper_leg"], 1] = s[S["back_lower_leg"], 1] = k
    uneven = Genome(s)
    assert k > 1.05
    for g in (Genome.default(), tall, uneven):
        assert violations(g) == []
        assert np.max(np.abs(repair(g).scales - g.scales)) < 1e-6


@_settings
@given(genome_arrays, st.integers(0, 2**32 - 1))
def test_valid_genomes_stay_valid_through_mutation_plus_repair_and_validate(a, seed):
    valid = repair(Genome(a))
    assert validate(valid) is valid
    child = repair(Genome(mutate(valid.scales, np.random.default_rng(seed), rate=0.1, sigma=0.3)))
    assert violations(child) == []


def test_repair_extremes_are_valid():
    cases = {
        "all_min": np.full((8, 3), LO), "all_max": np.full((8, 3), HI),
        "zeros": np.zeros((8, 3)), "negative": np.full((8, 3), -1e300), "huge": np.full((8, 3), 1e300),
        "checker": np.fromfunction(lambda i, j: np.where((i + j) % 2 == 0, LO, HI), (8, 3)),
    }
    for name, a in cases.items():
        r = repair(Genome(a))
        assert violations(r) == [], name
        assert np.all(r.scales >= LO) and np.all(r.scales <= HI), name
    # in-bounds all-max is already valid: repair moves it by rounding error at most
    assert np.max(np.abs(repair(Genome(np.full((8, 3), HI))).scales - HI)) < 1e-12


# --------------------------------------------------------------------------- validate names constraints

#: one genome per constraint that breaks that constraint (and nothing else)
SINGLE_BREAKERS = {
    "equal_leg_length": _with({"front_upper_leg": (1, 1.5, 1)}),
    # same radius (sqrt(2 * 0.5) = 1), so only the cross-section shape differs
    "matching_leg_cross_section": _with({"front_upper_leg": (2, 1, 0.5)}),
    "head_neck_tail_within_torso_width:head": _with({"head": (2, 1, 2)}),
    "head_neck_tail_within_torso_width:neck": _with({"neck": (2.5, 1, 2.5)}),
    "head_neck_tail_within_torso_width:tail": _with({"tail": (3, 1, 3), "torso": (0.9, 1, 0.9)}),
    # torso r = 0.085 < leg r 0.08 + CLEARANCE/2; head shrunk so it stays narrower than the torso
    "torso_holds_legs:narrow": _with({"torso": (0.5667, 1, 0.5667), "head": (0.8, 1, 0.8)}),
    # torso half-length 0.0675 < (0.08 + 0.08 + CLEARANCE) / 2
    "torso_holds_legs:short": _with({"torso": (1, 0.15, 1)}),
    # r = 0.45 torso on the shortest legs: its belly is under CLEARANCE off the floor
    "torso_holds_legs:low": _with({"torso": (3, 1, 3), "front_upper_leg": (1, LO, 1), "front_lower_leg": (1, LO, 1),
                                   "back_upper_leg": (1, LO, 1), "back_lower_leg": (1, LO, 1)}),
}


@pytest.mark.parametrize("case", sorted(SINGLE_BREAKERS))
def test_each_constraint_is_named_when_broken_alone(case):
    name = case.split(":")[0]
    g = SINGLE_BREAKERS[case]
    assert violations(g) == [name]
    with pytest.raises(GenomeError) as e:
        validate(g)
    assert name in str(e.value)
    for other in set(quadruped.CONSTRAINTS) - {name}:
        assert other not in str(e.value)
    assert violations(repair(g)) == []


def test_every_broken_constraint_is_named_at_once():
    g = _with({"front_upper_leg": (2, 1.5, 0.5), "head": (2, 1, 2), "torso": (1, 0.15, 1), "neck": (1, 4.0, 1)})
    bad = violations(g)
    assert bad[0] == "bounds"
    assert set(bad) == {"bounds", *quadruped.CONSTRAINTS}
    with pytest.raises(GenomeError) as e:
        validate(g)
    for name in bad:
        assert name in str(e.value)


@pytest.mark.parametrize("axis", [0, 1, 2])
@pytest.mark.parametrize("value", [LO * 0.999, HI * 1.001, 0.0, -1.0])
def test_out_of_bounds_scale_is_named_bounds(value, axis):
    """On any axis, zero and negative included (no capsule radius to take a square root of)."""
    xyz = [1.0, 1.0, 1.0]
    xyz[axis] = value
    g = _with({"tail": tuple(xyz)})
    assert violations(g) == ["bounds"]
    assert is_valid(repair(g))


def test_genome_rejects_bad_shape_and_non_finite():
    with pytest.raises(GenomeError):
        Genome(np.ones((7, 3)))
    with pytest.raises(GenomeError):
        Genome(np.ones(24))
    for bad in (np.nan, np.inf, -np.inf):
        a = np.ones((8, 3))
        a[3, 1] = bad
        with pytest.raises(GenomeError):
            Genome(a)


def test_genome_is_immutable_and_copies_its_input():
    a = np.ones((8, 3))
    g = Genome(a)
    a[0, 0] = 2.0
    assert g.scales[0, 0] == 1.0
    with pytest.raises(ValueError):
        g.scales[0, 0] = 2.0


# --------------------------------------------------------------------------- sampling

def test_sample_mutated_default_is_valid_varied_and_seeded():
    gs = [sample_mutated_default(np.random.default_rng(seed)) for seed in range(200)]
    for g in gs:
        assert violations(g) == []
        assert np.all(g.scales >= LO) and np.all(g.scales <= HI)
    assert len({g for g in gs}) == 200  # all different
    assert sample_mutated_default(np.random.default_rng(7)) == sample_mutated_default(np.random.default_rng(7))
    assert sample_mutated_default(np.random.default_rng(0), rate=0.0) == Genome.default()
    spread = np.std(np.log(np.stack([g.scales for g in gs])), axis=0)
    assert np.all(spread > 0.05)  # every scale actually varies across the population


def test_mutate_rate_and_bounds():
    rng = np.random.default_rng(0)
    base = np.ones((8, 3))
    assert np.array_equal(mutate(base, rng, rate=0.0, sigma=1.0), base)
    many = np.stack([mutate(base, rng, rate=0.1, sigma=0.3) for _ in range(2000)])
    frac = np.mean(many != 1.0)
    assert 0.085 < frac < 0.115  # each attribute mutated with p = 0.1
    wild = np.stack([mutate(base, rng, rate=1.0, sigma=5.0) for _ in range(200)])
    assert wild.min() >= LO and wild.max() <= HI
    assert np.any(wild == LO) and np.any(wild == HI)
    # log-normal: shrinking and growing equally likely
    logs = np.log(np.stack([mutate(base, rng, 1.0, 0.3) for _ in range(2000)]))
    assert abs(np.mean(logs > 0) - 0.5) < 0.02
    assert np.array_equal(base, np.ones((8, 3)))  # input untouched


# --------------------------------------------------------------------------- JSON

def test_json_round_trip_is_exact(tmp_path):
    g = sample_mutated_default(np.random.default_rng(3))
    assert Genome.from_json(g.to_json()) == g
    p = tmp_path / "g.json"
    g.save(p)
    assert Genome.load(p) == g
    d = json.loads(p.read_text())
    assert d["format"] == "gaitforge.genome" and d["version"] == 1
    assert list(d["sections"]) == list(quadruped.SECTIONS)


@pytest.mark.parametrize("text, words", [
    ("{not json", "not valid JSON"),
    ("[1, 2, 3]", "not a genome file"),
    ('{"format": "other"}', "not a genome file"),
    ('{"format": "gaitforge.genome", "version": 99, "sections": {}}', "version"),
    ('{"format": "gaitforge.genome", "version": 1}', "sections"),
    ('{"format": "gaitforge.genome", "version": 1, "sections": {"head": [1, 1, 1]}}', "missing"),
])
def test_bad_json_raises_genome_error(text, words):
    with pytest.raises(GenomeError) as e:
        Genome.from_json(text)
    assert words in str(e.value)


@pytest.mark.parametrize("bad", [[1, 1], [1, 1, "x"], [1, True, 1], "111", [1, 1, None]])
def test_bad_section_values_are_rejected(bad):
    d = Genome.default().to_dict()
    d["sections"]["neck"] = bad
    with pytest.raises(GenomeError) as e:
        Genome.from_dict(d)
    assert "neck" in str(e.value)


def test_non_finite_json_and_missing_file_raise_genome_error(tmp_path):
    text = Genome.default().to_json().replace("1.0", "NaN", 1)
    with pytest.raises(GenomeError):
        Genome.from_json(text)
    with pytest.raises(GenomeError):
        Genome.load(tmp_path / "nope.json")
    d = Genome.default().to_dict()
    d["sections"]["wings"] = [1, 1, 1]
    with pytest.raises(GenomeError) as e:
        Genome.from_dict(d)
    assert "wings" in str(e.value)


def test_unreadable_or_overflowing_files_raise_genome_error(tmp_path):
    p = tmp_path / "binary.json"
    p.write_bytes(b"\xff\xfe\x00\x80 not text")
    with pytest.raises(GenomeError):
        Genome.load(p)
    with pytest.raises(GenomeError):
        Genome.load(tmp_path)  # a directory
    # an integer too large for a float: a GenomeError, not an OverflowError
    text = Genome.default().to_json().replace("1.0", "1" + "0" * 400, 1)
    with pytest.raises(GenomeError):
        Genome.from_json(text)
    with pytest.raises(GenomeError):  # 1e400 parses to inf: non-finite
        Genome.from_json(Genome.default().to_json().replace("1.0", "1e400", 1))
