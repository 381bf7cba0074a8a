"""Studies as data plus templates: the pages' prose in templates/*.md, the thresholds it states read from the code."""

from __future__ import annotations

import re
import shutil
from pathlib import Path
from string import Template

import pytest

from gaitforge.analysis import gait
from gaitforge.studies import fill, page_templates, paragraphs, share_word
from gaitforge.studies import seed_reproduction
from gaitforge.studies.worlds import world_kinds

ROOT = Path(__file__).resolve().parents[2]
TEMPLATES = ROOT / "src" / "gaitforge" / "studies" / "templates"


@pytest.mark.parametrize("page", ["results", "walking", "worlds", "generalisation"])
def test_every_block_ends_in_one_newline_and_names_its_fields(page):
    blocks = page_templates(page)
    text = (TEMPLATES / f"{page}.md").read_text()
    assert list(blocks) == re.findall(r"^%% (\S+)$", text, flags=re.M)
    for name, t in blocks.items():
        assert t.template.endswith("\n") and not t.template.endswith("\n\n"), name
        assert "%% " not in t.template
    with pytest.raises(KeyError):
        fill(page, next(iter(blocks)))  # every first block has fields: one left out is an error, not a blank


def test_blocks_join_one_blank_line_apart():
    assert paragraphs(["a\n", "b\n"]) == "a\n\nb"
    assert paragraphs([]) == ""
    assert Template("x $y\n").substitute(y="$z") == "x $z\n"  # a figure holding '$' is not read as a field


def test_shares_read_as_words():
    assert [share_word(x) for x in (0.25, 1 / 3, 0.5, 0.3)] == ["quarter", "third", "half", "30 %"]


@pytest.fixture(scope="module")
def one_seed_run(tmp_path_factory):
    """One committed run of the seed study, alone in a folder."""
    src = ROOT / "results" / "seed-reproduction" / "seed-model4-limb_torque-s0"
    dest = tmp_path_factory.mktemp("seed") / src.name
    shutil.copytree(src, dest)
    return seed_reproduction.load_runs(dest.parent)[0]


def test_the_gait_rules_on_the_page_are_the_classifiers(one_seed_run, monkeypatch):
    rules = seed_reproduction.gait_rules(one_seed_run)
    assert rules["still_speed"] == f"{gait.STILL_SPEED:g} m/s"
    assert rules["spin_yaw_rate"] == f"{gait.SPIN_YAW_RATE:g} °/s"
    assert rules["step_feet"] == str(gait.STEP_FEET) and rules["early_fall"] == "quarter"
    assert rules["min_air"] == "80 ms"  # 2 samples of the seed's 0.04 s control step (frame skip 4 x 0.01 s)
    monkeypatch.setattr(gait, "STILL_SPEED", 0.2)
    monkeypatch.setattr(gait, "STEP_DUTY_RANGE", (0.05, 0.9))
    monkeypatch.setattr(gait, "EARLY_FALL_FRACTION", 0.5)
    rules = seed_reproduction.gait_rules(one_seed_run)
    assert (rules["still_speed"], rules["step_duty"], rules["early_fall"]) == ("0.2 m/s", "5–90 %", "half")
    assert "*still* (under 0.2 m/s)" in fill("results", "page", **{**_blank_fields(), **rules})


def test_the_control_step_is_the_runs_own(one_seed_run, tmp_path):
    assert seed_reproduction.control_dt(one_seed_run) == pytest.approx(0.04)
    (one_seed_run.data.path / "best" / "body.xml").rename(tmp_path / "body.xml")
    try:
        assert seed_reproduction.control_dt(one_seed_run) is None
        assert seed_reproduction.gait_rules(one_seed_run)["min_air"] == f"{gait.MIN_AIR_STEPS} control steps"
    finally:
        (tmp_path / "body.xml").rename(one_seed_run.data.path / "best" / "body.xml")


def _blank_fields() -> dict[str, str]:
    page = page_templates("results")["page"].template
    names = {m.group("named") or m.group("braced") for m in Template.pattern.finditer(page)}
    names.discard(None)
    return {n: "" for n in names}


def test_every_world_is_listed_after_the_world_it_extends_with_its_own_words():
    worlds = world_kinds()
    assert list(worlds)[0] == "flat" and set(worlds) >= {"rough", "slope", "steps", "water", "amphibious"}
    order = list(worlds)
    for kind, w in worlds.items():
        assert w.about and w.about == type(w).about, kind
        for parent in type(w).__mro__[1:]:
            if getattr(parent, "kind", None) in worlds and parent.kind != kind:
                assert order.index(parent.kind) < order.index(kind), (parent.kind, kind)
    assert list(worlds).index("water") < list(worlds).index("amphibious")
