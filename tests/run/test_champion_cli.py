"""``gaitforge champion RUN``: best/ picked again by the champion rule, as training's end picks it."""

from __future__ import annotations

import json
import shutil

import pytest

from gaitforge.cli import main


@pytest.fixture()
def copy(tiny_run, tmp_path):
    """The tiny run (trained with champions) with its champion forgotten: best/ as a run without champions."""
    dest = tmp_path / "tiny"
    shutil.copytree(tiny_run, dest)
    (dest / "best" / "champion.json").unlink()
    (dest / "best" / "genome.json").write_text("{}")
    return dest


def test_picking_again_writes_the_champion_training_picked(tiny_run, copy, capsys):
    assert main(["champion", str(copy)]) == 0
    trained = json.loads((tiny_run / "best" / "champion.json").read_text())
    again = json.loads((copy / "best" / "champion.json").read_text())
    # The saved policy (float32 zip) acts as training's live copy did, up to float rounding: the same bodies,
    # arrivals and champion, returns within 1e-5.
    assert {k: v for k, v in again.items() if k != "bodies"} == {k: v for k, v in trained.items() if k != "bodies"}
    assert [(b["id"], b["fitness"], b["arrivals"]) for b in again["bodies"]] == \
        [(b["id"], b["fitness"], b["arrivals"]) for b in trained["bodies"]]
    assert [b["mean_return"] for b in again["bodies"]] == pytest.approx([b["mean_return"] for b in trained["bodies"]],
                                                                       abs=1e-5)
    assert (copy / "best" / "genome.json").read_bytes() == (tiny_run / "best" / "genome.json").read_bytes()
    assert (copy / "best" / "body.xml").read_bytes() == (tiny_run / "best" / "body.xml").read_bytes()
    me = next(b for b in again["bodies"] if b["id"] == again["champion"])
    assert capsys.readouterr().out.strip() == (f"tiny: body {me['id']} ({me['arrivals']} of 4 arrivals, "
                                               f"lesson {again['lesson']})")


def test_episodes_per_body_is_the_flag(copy):
    assert main(["champion", str(copy), "--episodes", "2"]) == 0
    doc = json.loads((copy / "best" / "champion.json").read_text())
    last = [json.loads(line) for line in (copy / "population.jsonl").read_text().splitlines()]
    gen = max(r["generation"] for r in last)
    assert doc["episodes_per_body"] == 2 and doc["generation"] == gen
    assert [b["id"] for b in doc["bodies"]] == [r["id"] for r in last if r["generation"] == gen]
    assert all(0 <= b["arrivals"] <= 2 for b in doc["bodies"])


@pytest.mark.parametrize("how", ["not a run", "unfinished", "no policy", "no episodes"])
def test_bad_input_exits_2_with_one_line(copy, tmp_path, how, one_line_error):
    if how == "not a run":
        line = one_line_error(["champion", str(tmp_path / "nowhere")])
    elif how == "unfinished":
        meta = json.loads((copy / "run.json").read_text())
        (copy / "run.json").write_text(json.dumps({**meta, "status": "running"}))
        line = one_line_error(["champion", str(copy)])
        assert "not a finished run" in line
    elif how == "no policy":
        (copy / "best" / "policy.zip").unlink()
        line = one_line_error(["champion", str(copy)])
        assert "best/policy.zip" in line
    else:
        line = one_line_error(["champion", str(copy), "--episodes", "0"])
        assert "--episodes must be >= 1" in line
