"""``gaitforge report``: one HTML page (index.html) with its PNGs and videos beside it, for one or more runs.

Sections: a summary per run; learning curves with every run overlaid (seed Figure 4);
the steps spent in each lesson beside the seed's Table 2 where the run reproduces one
of its models; per run a video of the best body walking to a goal with the trained
policy, a gallery of bodies (the default body, the first generation's mutations, the
best body at milestones and at the end, each with its genome) and a chart of how each
genome section evolved.
"""

from __future__ import annotations

import html
import json
import math
import os
import time
from pathlib import Path

from ..body.genome import Genome
from ..errors import UserError
from ..media.stills import STILL_H, STILL_W, Still, render_stills, strip_image
from ..render import write_image
from ..run.store import Body, RunData
from . import plots
from .runs import SEED_MODEL_TITLE, lesson_rows, seed_column, summary


def prepare_out(out: str | Path) -> Path:
    """Create the output directory or raise UserError (exists as a file, not writable)."""
    p = Path(out)
    if p.exists() and not p.is_dir():
        raise UserError(f"--out {p} exists and is not a directory")
    try:
        p.mkdir(parents=True, exist_ok=True)
        probe = p / ".gaitforge_write_test"
        probe.write_text("")
        probe.unlink()
    except OSError as e:
        raise UserError(f"cannot write to --out {p}: {e.strerror or e}") from None
    return p


# --------------------------------------------------------------------------- HTML pieces

def _e(x) -> str:
    return html.escape(str(x), quote=True)


def _num(x, fmt: str = "{:,.1f}", none: str = "–") -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return none
    return fmt.format(x)


def genome_table(genome: Genome) -> str:
    """The sections x 3 scales as a compact table; cells tinted red above 1 and blue below."""
    rows = []
    for i, sec in enumerate(genome.plan.sections):
        cells = []
        for v in genome.scales[i]:
            t = math.log(v) / math.log(3.0)  # -2 .. 1
            if t >= 0:
                bg = f"rgba(214,39,40,{min(1.0, t) * 0.55:.2f})"
            else:
                bg = f"rgba(31,119,180,{min(1.0, -t / 2) * 0.55:.2f})"
            cells.append(f'<td style="background:{bg}">{v:.2f}</td>')
        rows.append(f"<tr><th>{_e(sec.replace('_', ' ').replace(' leg', ''))}</th>{''.join(cells)}</tr>")
    return ('<table class="genome"><tr><th></th><th>x</th><th>y</th><th>z</th></tr>'
            + "".join(rows) + "</table>")


def card(still: Still) -> str:
    b = still.body
    facts = []
    if b.generation is not None:
        facts.append(f"generation {b.generation}")
    if b.ident is not None:
        facts.append(f"id {b.ident}")
    if b.fitness is not None:
        facts.append(f"fitness {b.fitness:.1f}")
    facts.append(f"{still.mass:.0f} kg, torso {still.height:.2f} m up")
    return (f'<figure class="card"><img src="{_e(still.file)}" alt="{_e(b.title)}" width="{STILL_W}" '
            f'height="{STILL_H}"><figcaption><b>{_e(b.title)}</b><br><span class="facts">'
            f'{_e(" · ".join(facts))}</span>{genome_table(b.genome)}</figcaption></figure>')


def summary_table(runs: list[RunData]) -> str:
    sums = [summary(r) for r in runs]
    fields = [
        ("preset", lambda s: _e(s["preset"])),
        ("status", lambda s: _e(s["status"])),
        ("steps", lambda s: f"{s['steps']:,} of {s['total_steps']:,}"),
        ("generations", lambda s: f"{s['generations']:,} (population {s['population']})"),
        ("torque multiplier T", lambda s: f"{s['torque_multiplier']:g} ({_e(s['actuation'])})"),
        ("mutation", lambda s: "on" if s["mutation"] else "off (default bodies)"),
        ("final lesson", lambda s: f"{s['final_lesson']} of {s['lessons']}"),
        ("best fitness, any generation", lambda s: _num(s["best_fitness"])),
        ("last generation: best / mean",
         lambda s: f"{_num(s['last_best_fitness'])} / {_num(s['last_mean_fitness'])}"),
        ("last generation: goal / fall rate",
         lambda s: f"{_num(s['goal_rate'], '{:.0%}')} / {_num(s['fall_rate'], '{:.0%}')}"),
        ("training speed", lambda s: f"{_num(s['steps_per_s'], '{:,.0f}')} steps/s "
                                     f"({_num(s['wall_time'], '{:,.0f}')} s of training)"),
        ("directory", lambda s: f"<code>{_e(s['path'])}</code>"),
    ]
    head = "".join(f"<th>{_e(s['run'])}</th>" for s in sums)
    body = "".join(f"<tr><th>{_e(k)}</th>{''.join(f'<td>{f(s)}</td>' for s in sums)}</tr>" for k, f in fields)
    return f'<table class="summary"><tr><th></th>{head}</tr>{body}</table>'


def lesson_table(runs: list[RunData]) -> str:
    """Rows: lessons; columns: each run's steps in that lesson, and the seed's where the preset reproduces it."""
    base = lesson_rows(runs[0])
    cols = []
    for r in runs:
        rows = {x.lesson: x for x in lesson_rows(r)}
        cols.append((_e(r.name), {k: (_e(v.cell()), "na" if v.entered_step is None else "")
                                  for k, v in rows.items()}))
        seed = seed_column(r)
        if seed is not None:
            start = r.cfg.curriculum.start_lesson
            cells = {start + i: (f"{v:,}" if v is not None else "not reached", "seed" + (" na" if v is None else ""))
                     for i, v in enumerate(seed)}
            cols.append((_e(SEED_MODEL_TITLE[r.preset]) + "<br><small>seed Table 2</small>", cells))
    head = ("<tr><th>lesson</th><th>goal at</th><th>angle ≤</th><th>radius</th><th>pass mark</th>"
            + "".join(f"<th>{c[0]}</th>" for c in cols) + "</tr>")
    body = []
    for x in base:
        mark = "–" if x.is_last else f"{x.threshold:g}"
        cells = "".join(f'<td class="{c[1].get(x.lesson, ("", ""))[1]}">{c[1].get(x.lesson, ("–", ""))[0]}</td>'
                        for c in cols)
        body.append(f"<tr><th>{x.lesson}</th><td>{x.distance:g} m</td><td>{x.angle:g}°</td><td>{x.radius:g} m</td>"
                    f"<td>{mark}</td>{cells}</tr>")
    return f'<table class="lessons">{head}{"".join(body)}</table>'


CSS = """
body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,sans-serif;margin:0 auto;max-width:1240px;padding:16px 24px;
color:#222;background:#fafafa;line-height:1.4}
h1{margin:.2em 0 0}h2{border-bottom:2px solid #ddd;padding-bottom:4px;margin-top:1.6em}h3{margin:1.2em 0 .4em}
p.lead{color:#555;margin-top:.2em}small,.facts,.note{color:#666}
table{border-collapse:collapse;background:#fff;font-size:14px}
table.summary td,table.summary th,table.lessons td,table.lessons th{border:1px solid #ddd;padding:3px 8px;text-align:left}
table.summary th{background:#f0f0f0;font-weight:600}
table.lessons td{text-align:right}table.lessons td.seed{background:#f4f1ea}table.lessons td.na{color:#999}
img.chart{max-width:100%;height:auto;background:#fff;border:1px solid #ddd}
.gallery{display:flex;flex-wrap:wrap;gap:6px 28px}.group h4{margin:.6em 0 .3em;color:#444}
.row{display:flex;flex-wrap:wrap;gap:10px}
figure.card{margin:0;background:#fff;border:1px solid #ddd;border-radius:6px;padding:6px;width:272px}
figure.card img{width:272px;height:auto;display:block;border-radius:4px}
figcaption{font-size:12.5px;margin-top:4px}
table.genome{font-size:11px;margin-top:4px;font-variant-numeric:tabular-nums}
table.genome td,table.genome th{padding:0 6px;text-align:right;border:0}
table.genome th{font-weight:500;color:#555;text-align:left}
.walk{display:flex;flex-wrap:wrap;gap:16px;align-items:flex-start}
video{background:#000;border-radius:6px;max-width:100%}
img.strip{width:520px;max-width:100%;height:auto;border:1px solid #ddd}
code{font-size:12px}
.overview{display:flex;flex-wrap:wrap;gap:0 40px;align-items:flex-start}
.overview section{max-width:100%}
.overview p.note{max-width:560px}
"""


def build_report(paths: list[str | Path], out: str | Path, *, video: bool = True, video_steps: int | None = None,
                 seed: int = 0, milestones: int = 4, progress: bool = True, log=print) -> Path:
    """Write ``out/index.html`` and its images for the runs at `paths`; returns the HTML path."""
    runs = [RunData(p) for p in paths]
    slugs: dict[str, int] = {}
    for r in runs:  # two runs with the same folder name get distinct file names
        n = slugs.get(r.slug, 0)
        slugs[r.slug] = n + 1
        if n:
            r.slug = f"{r.slug}-{n + 1}"
    if video_steps is not None and video_steps < 1:
        raise UserError(f"--video-steps must be >= 1, got {video_steps}")
    if milestones < 0:
        raise UserError(f"--milestones must be >= 0, got {milestones}")
    outdir = prepare_out(out)
    t0 = time.perf_counter()

    # ---------------- charts
    plots.learning_curves(runs, outdir / "learning_curves.png")
    for r in runs:
        if r.population:
            plots.genome_evolution(r, outdir / f"{r.slug}_genome_evolution.png")

    # ---------------- bodies
    per_run = {r.slug: _gallery(r, milestones) for r in runs}
    todo = [it for groups in per_run.values() for _, items in groups for it in items]  # each still once, by name
    n = len({name for _, name in todo})
    log(f"rendering {n} bod{'y' if n == 1 else 'ies'} ...")
    body_cfg = runs[0].cfg.body_config()  # only the shape matters for a still
    stills = render_stills(todo, body_cfg, outdir, progress=progress)

    # ---------------- videos
    walks: dict[str, str] = {}
    episodes: dict[str, dict] = {}
    if video:
        from ..media.video import record_episode

        for r in runs:
            walks[r.slug], episodes[r.slug] = _walk_section(r, outdir, record_episode, video_steps, seed,
                                                            progress, log)

    # ---------------- page
    chunks = [f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
             f"<title>gaitforge report: {_e(', '.join(r.name for r in runs))}</title><style>{CSS}</style></head><body>",
             "<h1>gaitforge report</h1>",
             f"<p class='lead'>{len(runs)} run{'s' if len(runs) > 1 else ''}: "
             f"{_e(', '.join(r.name for r in runs))}. Made {_e(time.strftime('%Y-%m-%d %H:%M'))}.</p>",
             "<div class='overview'><section><h2 id='summary'>Summary</h2>", summary_table(runs), "</section>",
             "<section><h2 id='lessons'>Steps spent in each lesson</h2>",
             lesson_table(runs),
             "<p class='note'>Steps from entering a lesson to entering the next (not a running total, as in the "
             "seed's Table 2). '≥ n (not passed)': the run ended in that lesson after n steps in it.</p>",
             "</section></div>",
             "<h2 id='curves'>Learning curves</h2>",
             "<p class='note'>One point per generation. Fitness is the return of each body's last episode in the "
             "round. Lesson: the curriculum lesson each generation trained in; dotted: where the seed's model "
             "entered each lesson (Table 2), for runs that reproduce one.</p>",
             '<img class="chart" src="learning_curves.png" alt="learning curves" width="1200" height="720">']
    for r in runs:
        chunks.append(f"<h2 id='run-{_e(r.slug)}'>Run {_e(r.name)}</h2>")
        if video:
            chunks.append(walks[r.slug])
            from ..media.replay import replay_section  # the glTF walk in three.js (issue 31)

            chunks.append(replay_section(r, outdir, seed=seed, steps=video_steps, milestones=milestones, log=log))
        chunks += _gallery_html(per_run[r.slug], stills)
        chunks.append("<h3>Genome over generations</h3>")
        chunks.append(f"<img class='chart' src='{_e(r.slug)}_genome_evolution.png' alt='genome evolution' "
                     "width='1200' height='560'>" if r.population else "<p class='note'>No generation yet.</p>")
    chunks.append(f"<p class='note'>Rendered with MuJoCo offscreen ({_e(os.environ.get('MUJOCO_GL', 'default GL'))}) "
                 f"in {time.perf_counter() - t0:.0f} s.</p></body></html>")
    index = outdir / "index.html"
    index.write_text("\n".join(chunks))
    (outdir / "report.json").write_text(json.dumps(_facts(runs, per_run, episodes), indent=2) + "\n")
    return index


def _facts(runs: list[RunData], per_run, episodes: dict[str, dict]) -> dict:
    """report.json: per run its summary, lesson table, stills and video episode."""
    facts = {"format": "gaitforge.report", "version": 1, "runs": []}
    for r in runs:
        facts["runs"].append({
            "summary": summary(r), "slug": r.slug,
            "lessons": [{"lesson": x.lesson, "entered_step": x.entered_step, "steps": x.steps, "so_far": x.so_far,
                         "cell": x.cell()} for x in lesson_rows(r)],
            "seed_table2": seed_column(r),
            "stills": {title: [n for _, n in items] for title, items in per_run[r.slug]},
            "video": episodes.get(r.slug),
        })
    return facts


def _gallery(r: RunData, milestones: int) -> list[tuple[str, list[tuple[Body, str]]]]:
    """The run's bodies to show, in groups (title, [(body, still file name)]): the default body, the best at the end,
    the first generation's and the best at ``milestones`` generations."""
    default = Body(Genome.default(), "default body (every scale 1)")
    first = r.first_generation()
    groups = [("default body", [(default, "body_default.png")])]
    fin = r.best_genome()
    if fin is not None:
        groups.append(("the best body at the end", [(fin, f"{r.slug}_best_final.png")]))
    if first:
        groups.append((f"sample mutations: generation {first[0].generation}'s bodies",
                       [(b, f"{r.slug}_gen{b.generation}_id{b.ident}.png") for b in first]))
    miles = r.milestones(milestones)
    if miles:
        groups.append(("the best body at milestones",
                       [(b, f"{r.slug}_best_gen{b.generation}.png") for b in miles]))
    return groups


def _gallery_html(groups, stills: dict[str, Still]) -> list[str]:
    """The HTML of a run's gallery (``_gallery``'s groups, each still a card)."""
    chunks = ["<h3>Bodies</h3><p class='note'>All stills share one camera distance, so sizes compare "
              "(checker squares are 0.5 m). Genome tables: scales per section, x lateral, y along the "
              "capsule, z; red above 1, blue below.</p><div class='gallery'>"]
    for title, items in groups:
        chunks.append(f"<div class='group'><h4>{_e(title)}</h4><div class='row'>"
                      + "".join(card(stills[n]) for _, n in items) + "</div></div>")
    if len(groups) == 1:
        chunks.append("<p class='note'>No generation finished yet.</p>")
    chunks.append("</div>")
    return chunks


def _walk_section(r: RunData, outdir: Path, record_episode, video_steps, seed, progress, log) -> tuple[str, dict | None]:
    """The video block's HTML and the episode's facts (None when there is no video)."""
    best = r.best_genome()
    if best is None:
        return "<p class='note'>No video: the run has no best body yet.</p>", None
    try:
        act, which = r.load_policy()
    except UserError as e:
        return f"<p class='note'>No video: {_e(e)}</p>", None
    lesson = r.final_lesson
    task = r.cfg.task_config(lesson)
    log(f"rendering {r.name}: best body walking in lesson {lesson} ...")
    res = record_episode(best.genome, r.cfg.body_config(), task, act, outdir / f"{r.slug}_walk.mp4", seed=seed,
                         world=r.cfg.world_model(),
                         steps=video_steps, label=f"{r.name} · lesson {lesson} · best body", progress=progress)
    poster = f"{r.slug}_walk_poster.png"
    write_image(outdir / poster, res.poster)
    strip = f"{r.slug}_walk_strip.png"
    write_image(outdir / strip, strip_image(res.strip))
    h, w = res.poster.shape[:2]
    if res.format == "mp4":
        player = (f'<video controls preload="metadata" poster="{_e(poster)}" width="{w}" height="{h}">'
                  f'<source src="{_e(res.path.name)}" type="video/mp4">'
                  f'<img src="{_e(poster)}" alt="first frame"></video>')
    else:
        player = f'<img src="{_e(res.path.name)}" alt="walk (GIF)" width="{w}" height="{h}">'
    note = f"<br><span class='note'>{_e(res.note)}</span>" if res.note else ""
    html_ = (f"<h3>The best body walking to a goal</h3><div class='walk'><div>{player}"
             f"<p>Lesson {lesson}: goal {task.goal_distance:g} m away (within ±{task.max_goal_angle:g}°), "
             f"radius {task.goal_radius:g} m; {_e(which)}, deterministic. "
             f"<b>{_e(res.describe())}</b>.{note}</p></div>"
             f"<div><img class='strip' src='{_e(strip)}' alt='frames of the walk'>"
             f"<br><small>{len(res.strip)} frames spread over the episode.</small></div></div>")
    facts = {"file": res.path.name, "format": res.format, "frames": res.frames, "steps": res.steps,
             "outcome": res.outcome, "return": res.ret, "distance": res.distance,
             "start_distance": res.start_distance, "fps": res.fps, "lesson": lesson, "poster": poster,
             "strip": strip, "policy": which, "seed": seed}
    return html_, facts
