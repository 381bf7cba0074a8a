"""Body checks shared by the plan, tapered-limb and world tests (every body plan and world passes them)."""

from __future__ import annotations


def check_standing_at_reset(batch, feet_up_to: float | None = None) -> None:
    """Reset every env of a ``GoalReachBatch``: no foot sunk into the ground and the lowest on it (the others at
    most ``feet_up_to`` m above: the reset noise lifts some), the feet observed as the clearances say, no contact
    deeper than 5 mm, only feet on the ground, and the torso at its standing height over the terrain."""
    import mujoco
    import numpy as np

    from gaitforge.sim.batch import SINK_TOL
    from gaitforge.world.base import FOOT_TOL, foot_clearance

    up_to = FOOT_TOL if feet_up_to is None else feet_up_to
    b = batch
    for i in range(b.n):
        b.reset_env(i)
        m, d = b.models[i], b.data(i)
        # a foot its genome folds away (plans/segmented.py) is no foot: it sits inside the body, observed off the floor
        folded = b.plan.placement(b.genomes[i].scales).folded
        active = np.array([f not in folded for f in b.plan.feet])
        clear = np.array([foot_clearance(m, d, b.world, g) if b.world.terrain else
                          mujoco.mj_geomDistance(m, d, g, b._floor_geom, 1e-2, None) for g in b._foot_geoms])
        assert -SINK_TOL <= clear[active].min() <= FOOT_TOL and clear[active].max() <= up_to, (i, clear)
        assert b.feet[i].tolist() == ((clear <= FOOT_TOL) & active).astype(float).tolist(), (i, clear, b.feet[i])
        assert np.all(clear[~active] > FOOT_TOL), (i, clear)
        depth = [d.contact[k].dist for k in range(d.ncon)]
        assert min(depth, default=0.0) > -5e-3, (i, depth)
        on_ground = {m.geom_bodyid[c.geom[1] if c.geom[0] == b._floor_geom else c.geom[0]]
                     for c in d.contact[:d.ncon] if b._floor_geom in (c.geom[0], c.geom[1])}
        names = {mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, k) for k in on_ground}
        assert names <= set(b.plan.feet), (i, names)
        over = d.qpos[2] - b.world.height(m, d.qpos[0], d.qpos[1])
        assert abs(over - b.start_z[i]) <= 1e-9, (i, over, b.start_z[i])


def check_random_steps(batch, steps: int = 1000, min_ends: int = 1, seed: int = 0) -> None:
    """Uniform random actions for ``steps`` control steps, resetting ended envs: the simulation never diverges,
    the state stays finite with speeds under 1e3, and at least ``min_ends`` episodes end (random actions fall)."""
    import numpy as np

    b = batch
    for i in range(b.n):
        b.reset_env(i)
    rng = np.random.default_rng(seed)
    ends = 0
    for _ in range(steps):
        r = b.step(rng.uniform(-1, 1, (b.n, b.nu)))
        assert not r.unstable.any()
        assert np.isfinite(b.state).all() and np.abs(b.state[:, b._iv:b._iv + b.nv]).max() < 1e3
        for i in np.flatnonzero(r.terminated | r.truncated):
            ends += 1
            b.reset_env(i)
    assert ends >= min_ends, ends


def check_evaluates_and_refuses(run_cli, one_line_error, out, bad_genome: dict, tmp_path) -> None:
    """A trained run ``out`` evaluates (2 episodes, JSON written, through the real CLI), and ``bad_genome`` (a
    genome document out of its plan's bounds) is refused by ``eval --body`` and ``body --genome`` with exit 2, one
    line, nothing written (in-process: ``one_line_error``)."""
    import json

    p = run_cli("eval", out, "--episodes", "2", "--json", tmp_path / "e.json", check=True, timeout=600)
    doc = json.loads((tmp_path / "e.json").read_text())
    assert doc["episodes"] == 2 and 0.0 <= doc["arrivals"] <= 1.0 and "arrivals" in p.stdout
    (tmp_path / "bad.json").write_text(json.dumps(bad_genome))
    for args in (("eval", out, "--body", tmp_path / "bad.json", "--episodes", "1"),
                 ("body", "--genome", tmp_path / "bad.json", "--out", tmp_path / "bad.xml")):
        assert "bounds" in one_line_error(args), args
    assert not (tmp_path / "bad.xml").exists()
