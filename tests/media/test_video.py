"""An episode filmed (``media.video``): frames, format, and the same episode the other recorders play."""

import imageio.v3 as iio
import numpy as np

from gaitforge.run.store import RunData


def test_episode_to_gif(tiny_run, tmp_path):
    from gaitforge.media.episode import record
    from gaitforge.media.video import record_episode

    run = RunData(tiny_run)
    res = record_episode(run.best_genome().genome, run.cfg.body_config(), run.cfg.task_config(1),
                         lambda obs: np.zeros(33), tmp_path / "still.gif", steps=8, progress=False)
    assert res.format == "gif" and res.path == tmp_path / "still.gif"
    frames = iio.imread(res.path, index=None)
    assert len(frames) == res.frames == res.steps + 1 == 9
    assert frames.shape[1:3] == (240, 320)
    assert res.outcome == "time out"  # cut at 8 steps, standing still
    again = record(run.best_genome().genome, run.cfg.body_config(), run.cfg.task_config(1), lambda obs: np.zeros(33),
                   steps=8)
    assert again.ret == res.ret and again.steps == res.steps  # the glTF recording plays the same episode
