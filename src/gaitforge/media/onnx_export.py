"""The final policy as one ONNX graph: raw observation in, the deterministic action out.

The graph computes what ``learn.policy.load_policy`` does with the saved files:

    x = clip((obs - mean) / sqrt(var + eps), -clip_obs, clip_obs)   VecNormalize's observation scaling,
                                                                    in float64 as SB3 computes it, then float32
    action = clip(policy_net(x) -> action_net, low, high)           the Gaussian's mean, clipped to the action
                                                                    space ([-1, 1]) as SB3's predict and the env do

Input ``observation`` (batch, obs_size) float32; output ``action`` (batch, nu) float32.  The normalisation
statistics are constants of the graph, so the file is the whole policy.  The sidecar JSON names the
observation's slices (``task.walk.observation_structure``) and the actions (the model's actuators).
"""

from __future__ import annotations

import contextlib
import io
import json
import logging
import warnings
from pathlib import Path
from typing import Any

import numpy as np

#: Names of the graph's input and output.
INPUT, OUTPUT = "observation", "action"
SIDECAR_FORMAT = "gaitforge.onnx_policy"
SIDECAR_VERSION = 1
#: ONNX operator set of the graph (onnxruntime of the pinned version runs it).
OPSET = 18


def policy_module(policy_zip: str | Path, vecnorm_pkl: str | Path | None):
    """A torch module ``obs (N, d) float32 -> action (N, nu) float32``: the saved policy's deterministic action."""
    from ..learn.policy import load_policy

    p = load_policy(policy_zip, vecnorm_pkl)
    m = p.torch_module()
    m.obs_size, m.nu = p.obs_size, p.nu
    return m


def export_onnx(policy_zip: str | Path, vecnorm_pkl: str | Path | None, out: str | Path) -> dict[str, int]:
    """Write the graph (module docstring) to `out`; returns its {"obs_size", "nu"}.  Checked with onnx.checker."""
    import onnx
    import torch

    m = policy_module(policy_zip, vecnorm_pkl)
    dummy = torch.zeros(2, m.obs_size, dtype=torch.float32)
    quiet = io.StringIO()
    log = logging.getLogger("torch.onnx")
    level = log.level
    log.setLevel(logging.ERROR)  # the exporter's notes (missing torchvision ops, progress) are not for the user
    try:
        with torch.no_grad(), contextlib.redirect_stdout(quiet), contextlib.redirect_stderr(quiet), \
                warnings.catch_warnings():
            warnings.simplefilter("ignore")
            prog = torch.onnx.export(m, (dummy,), input_names=[INPUT], output_names=[OUTPUT], opset_version=OPSET,
                                     dynamo=True, external_data=False, verbose=False,
                                     dynamic_shapes=({0: torch.export.Dim("batch")},))
    finally:
        log.setLevel(level)
    proto = prog.model_proto
    proto.doc_string = ("gaitforge policy: raw observation -> deterministic action (VecNormalize scaling and "
                        "clip, policy mean, action clip)")
    onnx.checker.check_model(proto, full_check=True)
    Path(out).write_bytes(proto.SerializeToString())
    return {"obs_size": m.obs_size, "nu": m.nu}


def onnx_actions(path: str | Path):
    """``act(obs (d,) or (N, d)) -> action (nu,) or (N, nu)`` float64, running the ONNX file in onnxruntime."""
    import onnxruntime as ort

    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    opts.inter_op_num_threads = 1
    sess = ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])

    def act(obs: np.ndarray) -> np.ndarray:
        o = np.asarray(obs, dtype=np.float32)
        one = o.ndim == 1
        a = sess.run([OUTPUT], {INPUT: o[None] if one else o})[0].astype(np.float64)
        return a[0] if one else a

    return act


def sidecar(structure: dict[str, slice], actions: list[str], *, run: str, control_dt: float,
            normalised: bool) -> dict[str, Any]:
    """The sidecar JSON document: the graph's input and output, the observation table, the action names."""
    obs_size = max(s.stop for s in structure.values())
    return {
        "format": SIDECAR_FORMAT, "version": SIDECAR_VERSION, "run": run,
        "input": {"name": INPUT, "shape": ["batch", obs_size], "dtype": "float32",
                  "note": "raw observation, as the env returns it (the normalisation is inside the graph)"
                  if normalised else "raw observation (the run did not normalise observations)"},
        "output": {"name": OUTPUT, "shape": ["batch", len(actions)], "dtype": "float32", "range": [-1.0, 1.0],
                   "note": "deterministic action (the policy's mean), clipped as the env clips it"},
        "control_dt_s": control_dt,
        "observation": [{"name": k, "start": s.start, "stop": s.stop} for k, s in structure.items()],
        "actions": list(actions),
    }


def write_sidecar(doc: dict[str, Any], path: str | Path) -> None:
    Path(path).write_text(json.dumps(doc, indent=2) + "\n")
