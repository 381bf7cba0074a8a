"""The ONNX policy: equal to the SB3 policy's deterministic actions, and it walks the body to the goal as SB3's does."""

import json

import numpy as np
import pytest

from conftest import episode_task


@pytest.fixture(scope="module")
def onnx_file(walk_run, tmp_path_factory):
    from gaitforge.media.onnx_export import export_onnx
    from gaitforge.run.store import RunData

    z, vn, _ = RunData(walk_run).policy_files()
    out = tmp_path_factory.mktemp("onnx") / "policy.onnx"
    sizes = export_onnx(z, vn, out)
    assert sizes == {"obs_size": 140, "nu": 33}
    return out


def test_graph_is_named_and_checks(onnx_file):
    import onnx

    m = onnx.load(str(onnx_file))
    onnx.checker.check_model(m, full_check=True)
    assert [i.name for i in m.graph.input] == ["observation"]
    assert [o.name for o in m.graph.output] == ["action"]
    dims = m.graph.input[0].type.tensor_type.shape.dim
    assert dims[0].dim_param and dims[1].dim_value == 140  # any batch of 140-number observations


def test_actions_equal_sb3_on_1000_observations_of_a_real_episode(walk_run, onnx_file):
    """1001 observations of one 40 s deterministic episode (a goal 60 m ahead, never reached in it)."""
    from gaitforge.media.episode import record
    from gaitforge.media.onnx_export import onnx_actions
    from gaitforge.analysis.evaluate import load_body
    from gaitforge.run.store import RunData

    run = RunData(walk_run)
    act, _ = run.load_policy()
    rec = record(load_body(run, "best"), run.cfg.body_config(), episode_task(run, 60.0, 0.0, 1000), act,
                 seed=1, world=run.cfg.world_model())
    assert rec.outcome == "time out" and len(rec.obs) == 1001
    sb3 = act(rec.obs)
    ours = onnx_actions(onnx_file)(rec.obs)
    assert np.abs(ours - sb3).max() < 1e-5
    assert np.abs(sb3).max() <= 1.0 and np.abs(ours).max() <= 1.0  # clipped as the env clips
    assert (np.abs(sb3) == 1.0).any()  # some actions were clipped: the clip is exercised
    # The observation normalisation's clip too: raw observations far outside the statistics give the SB3 action.
    wild = rec.obs[:50] * 40.0
    assert np.abs(onnx_actions(onnx_file)(wild) - act(wild)).max() < 1e-5


def test_onnx_policy_walks_to_the_goal_as_sb3_does(walk_run, walk_episode, onnx_file):
    from gaitforge.media.episode import record
    from gaitforge.media.onnx_export import onnx_actions
    from gaitforge.analysis.evaluate import load_body

    run, act, ref = walk_episode
    ox = onnx_actions(onnx_file)
    rec = record(load_body(run, "best"), run.cfg.body_config(), episode_task(run), ox, seed=0,
                 world=run.cfg.world_model())
    assert ref.outcome == rec.outcome == "reached goal"
    assert abs(rec.steps - ref.steps) <= 0.03 * ref.steps
    # Step for step: SB3's action on each observation of the ONNX-driven episode.
    assert np.abs(act(rec.obs[:-1]) - rec.actions).max() < 1e-5
    # The two episodes start identical; float32 round-off (~1e-7 in an action) grows as a walk's chaos does,
    # so their torsos stay within 1 mm for the first 3 s, and end at the goal both.
    torso = 2
    gap = np.linalg.norm(rec.xpos[:76, torso] - ref.xpos[:76, torso], axis=1)
    assert gap.max() < 1e-3
    for r in (rec, ref):
        assert np.linalg.norm(r.xpos[-1, torso, :2] - r.goal[:2]) <= r.goal_radius


def test_sidecar_names_the_observation(walk_run, tmp_path, run_cli):
    from gaitforge.task.walk import observation_structure
    from gaitforge.body.plan import get_plan

    out = tmp_path / "policy.onnx"
    p = run_cli("export", walk_run, "--onnx", out, "--seconds", "1")
    assert p.returncode == 0, p.stderr
    doc = json.loads((tmp_path / "policy.json").read_text())
    want = observation_structure(get_plan("quadruped"))
    assert [(o["name"], o["start"], o["stop"]) for o in doc["observation"]] == \
        [(k, s.start, s.stop) for k, s in want.items()]
    assert doc["input"]["name"] == "observation" and doc["output"]["name"] == "action"
    assert len(set(doc["actions"])) == 33 and all(isinstance(a, str) and a for a in doc["actions"])
    assert "onnxruntime agrees with the policy within" in p.stdout


def test_a_film_policy_exports_and_its_genome_still_moves_the_action(tmp_path):
    """ppo.genome_film: the graph reads the genome columns through the films as the saved policy does."""
    import torch

    from gaitforge.body.genome import Genome
    from gaitforge.learn import sb3_adapter
    from gaitforge.learn.config import PPOConfig
    from gaitforge.learn.policy import load_policy
    from gaitforge.media.onnx_export import export_onnx, onnx_actions
    from gaitforge.sim.vec_env import PopulationVecEnv

    venv = PopulationVecEnv([Genome.default()] * 2, nthread=0, seed=0)
    try:
        model = sb3_adapter.new_ppo(venv, PPOConfig(minibatches=2, genome_film=True), 8, 0, None, genome=(116, 140))
    finally:
        venv.close()
    torch.manual_seed(0)
    with torch.no_grad():  # films away from their zero start, as after training
        for film in model.policy.mlp_extractor.policy_net.films:
            film.weight.normal_(0.0, 0.3)
    model.save(tmp_path / "policy.zip")
    assert export_onnx(tmp_path / "policy.zip", None, tmp_path / "film.onnx") == {"obs_size": 140, "nu": 33}
    saved, ours = load_policy(tmp_path / "policy.zip", None), onnx_actions(tmp_path / "film.onnx")
    obs = np.random.default_rng(0).standard_normal((200, 140)).astype(np.float32)
    assert np.abs(ours(obs) - saved(obs)).max() < 1e-5
    other = obs.copy()
    other[:, 116:140] += 1.0  # the same state, another body
    assert np.abs(ours(other) - ours(obs)).max() > 1e-3
