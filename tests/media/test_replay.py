"""The report's 3-D replay: three.js, bundled into the report, draws the creature in headless Chromium, offline,
and the creature moves between two times of the walk."""

import shutil
import subprocess

import numpy as np
import pytest

#: a report with its replay, shot in headless Chromium; its tests on one worker (the group), which builds it once
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("replay")]


@pytest.fixture(scope="module")
def report(walk_run, build_once):
    """A report of the walking run with its replay, built once per test session."""
    from gaitforge.report.build import build_report

    def build(out):
        build_report([walk_run], out, video_steps=150, milestones=1, progress=False, log=lambda *_: None)
        return {}

    return build_once("walk-report", build)[0]


def shoot(index, png, t):
    """A headless Chromium screenshot of the replay alone, paused at t s (software WebGL: SwiftShader)."""
    chromium = shutil.which("chromium")
    assert chromium, "chromium missing: bash scripts/setup.sh --test installs it"
    subprocess.run([chromium, "--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                    "--hide-scrollbars", "--window-size=800,600", "--virtual-time-budget=8000",
                    f"--screenshot={png}", f"{index.as_uri()}?replay=coevo-s0&t={t}"],
                   capture_output=True, timeout=180, check=True)
    import imageio.v3 as iio

    return iio.imread(png)[..., :3].astype(int)


def creature(img):
    """Pixels of the creature: its colours are saturated (orange torso, blue legs); sky and ground are grey."""
    return (img.max(axis=-1) - img.min(axis=-1)) > 60


def test_page_is_offline_and_has_the_player(report):
    page = (report / "index.html").read_text()
    assert "class='gf-replay' data-run='coevo-s0'" in page
    assert "<script src='replay.bundle.js'></script>" in page and "src='http" not in page
    data = (report / "coevo-s0_replay.js").read_text()
    assert data.count('"glb": "Z2xURg') == 2  # base64 of b"glTF": the best body and one milestone's
    assert (report / "replay.bundle.js").stat().st_size > 100_000  # three.js inside


def test_replay_draws_the_creature_and_it_moves(report, tmp_path):
    a = shoot(report / "index.html", tmp_path / "t0.png", 0)
    b = shoot(report / "index.html", tmp_path / "t4.png", 4)
    ma, mb = creature(a), creature(b)
    assert ma.sum() > 3000 and mb.sum() > 3000, (ma.sum(), mb.sum())  # the creature fills part of the canvas
    assert ma.mean() < 0.5  # ... and not all of it
    assert (ma ^ mb).sum() > 1000  # its pose changed between 0 s and 4 s
    assert np.abs(a - b).sum(axis=-1).astype(bool).sum() > 1000
