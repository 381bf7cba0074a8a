"""The glTF walk: read back with pygltflib and played, it puts every body where the simulation had it; the Khronos
validator finds no error in it for the walking run and for a hexapod, a biped, a segmented and a tapered body."""

import numpy as np
import pygltflib
import pytest

from gaitforge.cli import main


def test_played_animation_matches_the_simulation(walk_episode, tmp_path):
    from gaitforge.media.gltf import body_names, played_world_poses, quat_angle_deg, write_glb

    _, _, rec = walk_episode
    path = write_glb(rec, tmp_path / "walk.glb")
    names, times, pos, quat = played_world_poses(path)
    model = rec.model
    assert names == body_names(model) and names[0] == "world" and "goal" in names and "torso" in names
    assert len(times) == rec.steps + 1 and np.allclose(times, rec.times, atol=1e-6)
    assert np.allclose(np.diff(times), 0.04, atol=1e-5)  # one key per control step (25 Hz)
    bodies = slice(1, model.nbody)  # every body but the world, the goal marker included
    pos_err = np.linalg.norm(pos[:, bodies] - rec.xpos[:, bodies], axis=-1)
    ang_err = quat_angle_deg(quat[:, bodies], rec.xquat[:, bodies])
    assert pos_err.max() < 1e-3  # m, at every frame
    assert ang_err.max() < 0.5  # deg
    # The body walked (the check is not of a body standing still) and the goal marker is at the goal.
    assert np.linalg.norm(rec.xpos[-1, 2, :2] - rec.xpos[0, 2, :2]) > 5.0
    assert np.allclose(pos[0, names.index("goal"), :2], rec.goal[:2], atol=1e-3)


def test_tree_meshes_and_axes(walk_episode, tmp_path):
    from gaitforge.media.gltf import write_glb

    _, _, rec = walk_episode
    doc = pygltflib.GLTF2().load_binary(str(write_glb(rec, tmp_path / "walk.glb")))
    model = rec.model
    parent = {c: i for i, n in enumerate(doc.nodes) for c in (n.children or [])}
    assert all(parent[b] == model.body_parentid[b] for b in range(1, model.nbody))
    assert doc.scenes[doc.scene].nodes == [0]
    # Y-up: the torso's rest height (MuJoCo z) is the node's y.
    torso = doc.nodes[2]
    assert doc.nodes[2].name == "torso" and abs(torso.translation[1] - rec.xpos[0, 2, 2]) < 1e-5
    # a capsule mesh per part, as wide as the part: the torso's vertices lie at most r + h from its axis' centre
    acc = doc.accessors[doc.meshes[torso.mesh].primitives[0].attributes.POSITION]
    r, h = model.geom_size[np.flatnonzero(model.geom_bodyid == 2)[0]][:2]
    assert max(np.abs(acc.max).max(), np.abs(acc.min).max()) == pytest.approx(r + h, abs=1e-4)
    # materials carry the geoms' colours (linear): the torso's orange
    mat = doc.materials[doc.meshes[torso.mesh].primitives[0].material].pbrMetallicRoughness.baseColorFactor
    assert mat[0] > mat[1] > mat[2] and mat[3] == 1.0
    assert len(doc.animations) == 1 and len(doc.animations[0].channels) == 2 * (model.nbody - 1)


@pytest.mark.parametrize("rel, seconds", [("walking/coevo-s0", None), ("worlds/hexapod-s2", "2"),
                                          ("worlds/biped-s0", "2"), ("worlds/segmented-s0", "2"),
                                          ("worlds/tapered-s0", "2")])
def test_validator_finds_no_error(rel, seconds, collect, gltf_validator, tmp_path, capsys):
    out = tmp_path / "walk.glb"
    argv = ["export", str(collect(rel)), "--gltf", str(out)] + (["--seconds", seconds] if seconds else [])
    assert main(argv) == 0, capsys.readouterr().err
    [rep] = gltf_validator(out)
    assert rep["errors"] == 0, rep["messages"]
    assert rep["warnings"] == 0, rep["messages"]
    doc = pygltflib.GLTF2().load_binary(str(out))
    if "segmented" in rel:  # the folded segments (invisible in MuJoCo) have nodes but no mesh
        import json

        scales = json.loads((collect(rel) / "best" / "genome.json").read_text())
        meshless = [n.name for n in doc.nodes if n.mesh is None]
        assert "world" in meshless and len(meshless) > 1, (meshless, scales)
