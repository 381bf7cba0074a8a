"""The sweep's Ray task body (``sweep/runner.py``'s ``train_job``) run in this process, without Ray."""

from __future__ import annotations

import json

import pytest

from gaitforge import numerics
from gaitforge.sweep.runner import Job, train_job


@pytest.mark.parametrize("mode", ["portable", "native"])
def test_a_job_trains_in_the_drivers_numerics_whatever_its_worker_says(tmp_path, monkeypatch, mode):
    """A worker on another machine has its own environment: the run takes the driver's mode from the job."""
    monkeypatch.setenv("GAITFORGE_NUMERICS", "native" if mode == "portable" else "portable")
    for key in numerics.PORTABLE_ENV:  # the variables a portable run sets for itself
        monkeypatch.delenv(key, raising=False)
    run = tmp_path / "run"
    job = Job("r", str(run), ["--preset", "tiny", "--out", str(run)], None, 1, str(tmp_path / "r.log"), mode)
    res = train_job(job)
    assert res["rc"] == 0, res
    saved = json.loads((run / "run.json").read_text())["numerics"]
    assert saved["mode"] == mode
    want = numerics.PORTABLE_ENV if mode == "portable" else numerics.NATIVE_ENV
    assert {k: saved[k] for k in want} == want


def test_a_job_whose_worker_contradicts_portable_fails_in_one_line(tmp_path, monkeypatch):
    """A worker whose environment pins another kernel family cannot give a portable run: the run fails, saying why."""
    monkeypatch.setenv("OPENBLAS_CORETYPE", "SkylakeX")
    run = tmp_path / "run"
    res = train_job(Job("r", str(run), ["--preset", "tiny", "--out", str(run)], None, 1, str(tmp_path / "r.log"),
                        "portable"))
    assert res["rc"] == 2 and "GAITFORGE_NUMERICS=portable needs" in res["tail"], res
    assert not (run / "run.json").exists()


def test_a_finished_run_is_kept_extended_or_refused_by_what_the_sweep_asks(tiny_run, tmp_path):
    """Where a sweep finds a run: the same config is finished, more steps resume it, another setting of the
    same name is refused in one line, and so is a folder that is not a run."""
    from gaitforge.errors import UserError
    from gaitforge.run.config import resolve
    from gaitforge.sweep.runner import existing_state

    want = resolve("tiny").to_dict()
    assert existing_state(tiny_run, want) == ("finished", None)
    assert existing_state(tiny_run, {**want, "total_steps": 4000}) == ("resume", 4000)
    assert existing_state(tmp_path / "absent", want) == ("new", None)
    with pytest.raises(UserError, match=r"was trained with ppo\.n_epochs=5, not 1 \(the sweep changed\)"):
        existing_state(tiny_run, {**want, "ppo": {**want["ppo"], "n_epochs": 1}})
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("keep")
    with pytest.raises(UserError, match="is not a gaitforge run.*move it away"):
        existing_state(tmp_path / "mine", want)
    assert (tmp_path / "mine" / "notes.txt").read_text() == "keep"
