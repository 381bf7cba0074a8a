"""A search's training run killed between checkpoints and resumed writes what an uninterrupted run does: the
check the GA-free searches (CMA-ES, MAP-Elites) share, with ``train`` for their other subprocess runs."""

from __future__ import annotations

from pathlib import Path

from cli_process import kill_at_rows, run_gaitforge, start_gaitforge


def train(*args, wait_rows: int | None = None) -> None:
    """``gaitforge train ARGS`` on one thread, without a MAP-Elites run's map (``--no-map``: no check here reads
    it); with wait_rows, in a process SIGKILLed once metrics.csv holds that many rows."""
    argv = ["train", *args, "--no-progress", "--no-map", "--threads", "1"]
    if wait_rows is None:
        p = run_gaitforge(*argv, timeout=600)
        assert p.returncode == 0, p.stderr
        return
    kill_at_rows(start_gaitforge(*argv), Path(args[args.index("--out") + 1]) / "metrics.csv", wait_rows)


def killed_and_resumed(tmp_path: Path, algorithm: str, *extra: str) -> tuple[Path, Path]:
    """(an uninterrupted tiny run of ``algorithm``, the same run killed after its checkpoint of generation 2 and
    resumed), once their metrics (less timings) and populations are checked equal; for further checks.  extra:
    more ``train`` arguments of both."""
    from gaitforge.run.store import RunDir

    args = ["--preset", "tiny", "--steps", "2400", "--set", f"search.algorithm={algorithm}", "--set", "checkpoint_every=3",
            *extra]
    ref, run = tmp_path / "ref", tmp_path / "run"
    train(*args, "--out", str(ref))
    train(*args, "--out", str(run), wait_rows=4)  # generation 3 written after the checkpoint of generation 2 (the next: 5)
    assert 4 <= len(RunDir(run).metrics()) < 6 and RunDir.open(run).latest_checkpoint()[0] == 2
    train("--resume", str(run))
    strip = lambda rows: [{k: v for k, v in r.items() if k not in ("steps_per_s", "wall_time")} for r in rows]  # noqa: E731
    assert strip(RunDir(run).metrics()) == strip(RunDir(ref).metrics())
    assert len(RunDir(ref).metrics()) == 6
    assert (run / "population.jsonl").read_bytes() == (ref / "population.jsonl").read_bytes()
    assert RunDir(run).config()["search"]["algorithm"] == algorithm
    return ref, run
