"""start_body: the search starts around a given genome; with mutation off every body is it (one body's own policy)."""

import json

import numpy as np
import pytest

from gaitforge.body.genome import Genome, sample_mutated_default
from gaitforge.body.plan import get_plan
from gaitforge.config import ConfigError
from gaitforge.run.config import resolve


@pytest.mark.slow
def test_a_run_of_one_given_body_trains_that_body_only(tmp_path, run_cli):
    g = sample_mutated_default(np.random.default_rng(4))
    out = tmp_path / "run"
    run_cli("train", "--preset", "tiny", "--set", f"start_body={json.dumps(g.to_dict())}", "--set",
            "search.ga.mutate=false", "--out", out, "--no-progress", check=True)
    pop = [Genome.from_dict(json.loads(x)["genome"]) for x in (out / "population.jsonl").read_text().splitlines()]
    assert len(pop) == 20 and all(p == g for p in pop)
    # with mutation the first generation is drawn around it, not around the default body
    out2 = tmp_path / "run2"
    run_cli("train", "--preset", "tiny", "--steps", "400", "--set", f"start_body={json.dumps(g.to_dict())}",
            "--out", out2, "--no-progress", check=True)
    first = [Genome.from_dict(json.loads(x)["genome"]) for x in (out2 / "population.jsonl").read_text().splitlines()]
    near_g = np.mean([np.abs(np.log(p.scales / g.scales)).mean() for p in first])
    near_default = np.mean([np.abs(np.log(p.scales)).mean() for p in first])
    assert near_g < near_default


def test_a_start_body_that_is_not_a_valid_genome_of_the_plan_is_named():
    bad = Genome.default().to_dict()
    bad["sections"]["front_lower_leg"] = [1.0, 2.5, 1.0]
    for value, needle in ((bad, "start_body: invalid genome, violates: equal_leg_length"),
                          (Genome.default(get_plan("hexapod")).to_dict(), "a genome of body plan 'hexapod'"),
                          ({"format": "nope"}, "start_body: not a genome file"), ([1, 2], "start_body")):
        with pytest.raises(ConfigError, match=needle.replace("(", r"\(")):
            resolve("default", overrides={"start_body": value})
    assert resolve("default").start_body == {}
