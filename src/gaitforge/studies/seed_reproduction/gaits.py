"""Claim (d): the runs' gait labels and descriptors (their gait.json), and the classifier's rules as the
page states them."""

from __future__ import annotations

import numpy as np

from .. import fill, md_table, paragraphs, share_word
from .cells import DASH
from .runs import Run
from .tables import cell_runs
from .verdicts import verdict_word


#: The order the page counts gait labels in; analysis/gait.py's other labels (LABELS) come after these.
GAIT_ORDER = ("steps", "spins", "slithers", "topples", "still", "fell", "unstable", "other")


def _label_counts(gaits: list[dict]) -> str:
    from ...analysis.gait import LABELS

    order = GAIT_ORDER + tuple(k for k in LABELS if k not in GAIT_ORDER)
    c = {k: sum(1 for g in gaits if g["label"] == k) for k in order}
    return ", ".join(f"{k} {n}" for k, n in c.items() if n) or DASH


def gait_section(runs: list[Run], models: list[str], modes: list[str]) -> str:
    """Claim (d): each run's gait label and descriptors, then what they say about spinning and slithering."""
    gait = {r.name: r.gait() for r in runs}  # folder names are unique
    have = [(r, gait[r.name]) for r in runs if gait[r.name] is not None]
    if not have:
        return fill("results", "gaits_not_measured")[:-1]
    head = ["run", "label (episodes)", "speed m/s", "yaw rate °/s", "turns per m", "torso height / rest",
            "foot duty factor", "landings per foot, Hz", "falls"]
    rows = []
    for m in models:
        for mode in modes:
            for r in cell_runs(runs, m, mode):
                g = gait[r.name]
                if g is None:
                    rows.append([f"`{r.name}`{r.mark()}", "no gait.json"] + [DASH] * 7)
                    continue
                x = g["metrics"]
                eps = ", ".join(f"{k} {n}" for k, n in g["labels"].items() if n)
                rows.append([f"`{r.name}`{r.mark()}", f"**{g['label']}** ({eps})", f"{x['speed_mps']:.2f}",
                             f"{x['yaw_rate_dps']:.0f}", f"{x['turns_per_metre']:.2f}", f"{x['torso_height_rel']:.2f}",
                             f"{x['duty_factor']:.2f}", f"{x['touchdown_hz']:.2f}", f"{x['fall_rate']:.0%}"])
    out = [md_table(head, rows) + "\n"]
    lines = []
    lt = [g for r, g in have if r.mode == "limb_torque"]
    jm = [g for r, g in have if r.mode == "joint_motor"]
    if lt:
        spin = sum(g["label"] == "spins" for g in lt)
        step = sum(g["label"] == "steps" for g in lt)
        verdict = verdict_word(spin, len(lt))
        yaw = np.mean([g["metrics"]["yaw_rate_dps"] for g in lt])
        jm_txt = (f"; joint_motor: {_label_counts(jm)} (mean yaw rate "
                  f"{np.mean([g['metrics']['yaw_rate_dps'] for g in jm]):.0f} °/s)") if jm else ""
        lines.append(f"- **\"Limb-torque gaits spin rather than step\": {verdict}** in our runs: of {len(lt)} "
                     f"limb_torque run{'s' if len(lt) != 1 else ''}, {spin} spin{'s' if spin == 1 else ''} and {step} "
                     f"step{'s' if step == 1 else ''} (labels: {_label_counts(lt)}; mean yaw rate {yaw:.0f} °/s)"
                     f"{jm_txt}.")
    else:
        lines.append("- \"Limb-torque gaits spin rather than step\": **not measured yet** (no limb_torque run "
                     "with a gait.json).")
    m4 = [g for r, g in have if r.model == "seed-model4"]
    if m4:
        sl = sum(g["label"] == "slithers" for g in m4)
        verdict = verdict_word(sl, len(m4))
        lines.append(f"- **\"The unmutated body slithers\": {verdict}** in our runs: of {len(m4)} model-4 "
                     f"run{'s' if len(m4) != 1 else ''} (the default body, no mutation), {sl} slither "
                     f"(labels: {_label_counts(m4)}; torso height / rest "
                     f"{np.mean([g['metrics']['torso_height_rel'] for g in m4]):.2f}, foot duty factor "
                     f"{np.mean([g['metrics']['duty_factor'] for g in m4]):.2f}, "
                     f"{np.mean([g['metrics']['touchdown_hz'] for g in m4]):.2f} landings per second per foot).")
    else:
        lines.append("- \"The unmutated body slithers\": **not measured yet** (no model-4 run with a gait.json).")
    out.append("\n".join(lines) + "\n")
    return paragraphs(out)


def gait_rules(run: Run) -> dict[str, str]:
    """The gait labels' thresholds as the page states them, read from the classifier (analysis/gait.py)."""
    from ...analysis import gait

    lo, hi = gait.STEP_DUTY_RANGE
    dt = control_dt(run)
    min_air = f"{gait.MIN_AIR_STEPS} control steps" if dt is None else f"{1000 * gait.MIN_AIR_STEPS * dt:.0f} ms"
    return {"early_fall": share_word(gait.EARLY_FALL_FRACTION), "early": share_word(gait.EARLY_FRACTION),
            "topple_path": f"{100 * gait.TOPPLE_PATH_FRACTION:.0f} %", "still_speed": f"{gait.STILL_SPEED:g} m/s",
            "topple_tilt": f"{gait.TOPPLE_TILT_DEG:g}°", "spin_yaw_rate": f"{gait.SPIN_YAW_RATE:g} °/s",
            "spin_turns": f"{gait.SPIN_TURNS_PER_METRE:g}", "slither_duty": f"{100 * gait.SLITHER_DUTY:.0f} %",
            "touchdown_hz": f"{gait.STEP_TOUCHDOWN_HZ:g}", "step_feet": str(gait.STEP_FEET),
            "step_duty": f"{100 * lo:.0f}–{100 * hi:.0f} %", "min_air": min_air}


def control_dt(run: Run) -> float | None:
    """The run's control step (s): its frame skip times the physics step of its scene (best/body.xml); None
    without a readable body.xml."""
    import xml.etree.ElementTree as ET

    try:
        option = ET.parse(run.data.path / "best" / "body.xml").getroot().find("option")
        return int(run.data.cfg.task.frame_skip) * float(option.get("timestep"))
    except (OSError, ET.ParseError, AttributeError, TypeError, ValueError):
        return None
