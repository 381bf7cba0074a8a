"""The HTML report's 3-D replay: the glTF walk of a run's best body (and of milestone generations' best bodies),
played by three.js in the page.

``replay_section`` records one deterministic episode per body with the final policy (``media.episode``), writes
``<slug>_replay.js`` (the .glb files, base64, in ``window.GAITFORGE_REPLAYS``) and copies the bundled player
(``assets/replay.bundle.js``: web/replay.js with three.js, built by scripts/setup.sh) beside index.html.  Both are
classic scripts, so the page works opened from disk, offline.  ``run`` is a ``run.store.RunData`` (read by
duck typing: this room does not import the report).
"""

from __future__ import annotations

import base64
import html
import json
import shutil
from pathlib import Path

BUNDLE = Path(__file__).with_name("assets") / "replay.bundle.js"
BUNDLE_NAME = "replay.bundle.js"

#: Inline CSS of the section (the report's stylesheet is left alone); ``.gf-solo``: the page-test view.
STYLE = """<style>
.gf-replay{position:relative;width:720px;max-width:100%;background:#fff;border:1px solid #ddd;border-radius:6px;padding:6px}
.gf-replay canvas{width:100%;height:420px;display:block;border-radius:4px;touch-action:none}
.gf-bar{display:flex;gap:8px;align-items:center;margin-top:6px;font-size:13px}
.gf-bar input[type=range]{flex:1}.gf-clock{font-variant-numeric:tabular-nums;min-width:8em;color:#555}
.gf-replay.gf-solo{position:fixed;inset:0;width:auto;max-width:none;z-index:1000;border:0;border-radius:0;padding:0}
.gf-replay.gf-solo canvas{height:100vh;border-radius:0}.gf-replay.gf-solo .gf-bar{display:none}
</style>"""


def _root_name(genome) -> str:
    return genome.plan.root


def replay_section(run, outdir: Path, *, seed: int = 0, steps: int | None = None, milestones: int = 4,
                   log=print) -> str:
    """The replay's HTML for `run` (files written into `outdir`); a note instead where it cannot be made."""
    e = lambda x: html.escape(str(x), quote=True)  # noqa: E731
    if not BUNDLE.is_file():
        return ("<p class='note'>No 3-D replay: its player is not built (bash scripts/setup.sh builds "
                f"{e(BUNDLE.name)} with npm).</p>")
    best = run.best_genome()
    if best is None:
        return "<p class='note'>No 3-D replay: the run has no best body yet.</p>"
    try:
        act, which = run.load_policy()
    except Exception as err:  # no policy: the report still builds
        return f"<p class='note'>No 3-D replay: {e(err)}</p>"
    from .episode import record
    from .gltf import glb_bytes

    lesson = run.final_lesson
    task = run.cfg.task_config(lesson)
    bodies = [(best, "best body, end of run")] + [(b, f"best of generation {b.generation}")
                                                     for b in reversed(run.milestones(milestones))]
    log(f"recording {run.name}: {len(bodies)} glTF walk{'s' if len(bodies) > 1 else ''} for the 3-D replay ...")
    items, facts = [], []
    for body, label in bodies:
        rec = record(body.genome, run.cfg.body_config(), task, act, seed=seed, steps=steps,
                     world=run.cfg.world_model())
        items.append({"label": f"{label}: {rec.outcome}, {rec.steps * rec.dt:.1f} s",
                      "root": _root_name(body.genome),
                      "glb": base64.b64encode(glb_bytes(rec, extras={"run": run.name, "body": label})).decode()})
        facts.append((label, rec))
    data = f"{run.slug}_replay.js"
    (outdir / data).write_text(
        "window.GAITFORGE_REPLAYS = window.GAITFORGE_REPLAYS || {};\n"
        f"window.GAITFORGE_REPLAYS[{json.dumps(run.slug)}] = {json.dumps(items)};\n")
    shutil.copyfile(BUNDLE, outdir / BUNDLE_NAME)
    first = facts[0][1]
    return (f"{STYLE}<h3 id='replay-{e(run.slug)}'>3-D replay</h3>"
            f"<div class='gf-replay' data-run='{e(run.slug)}'><canvas></canvas><div class='gf-bar'>"
            "<button class='gf-play' type='button'>play</button><input class='gf-time' type='range' min='0' "
            f"max='{first.steps * first.dt:.2f}' step='0.04' value='0'><span class='gf-clock'></span>"
            "<select class='gf-body' aria-label='body'></select></div></div>"
            f"<p class='note'>The glTF animation of one deterministic episode per body (lesson {lesson}, goal "
            f"{task.goal_distance:g} m away, seed {seed}, {e(which)}): drag to orbit, wheel to zoom; the picker "
            "shows a milestone generation's best body walking with the same policy. <code>gaitforge export RUN "
            "--gltf walk.glb</code> writes one for Blender or Unity (docs/EXPORT.md).</p>"
            f"<script src='{e(data)}'></script><script src='{BUNDLE_NAME}'></script>")
