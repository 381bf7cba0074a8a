"""Studies: experiments over many runs, each a page regenerated from committed small files."""

from __future__ import annotations

from pathlib import Path
from typing import Callable, Iterable

import numpy as np


def md_table(head: list[str], rows: Iterable[list[str]]) -> str:
    """A Markdown table."""
    return "\n".join(["| " + " | ".join(head) + " |", "|" + "---|" * len(head)] +
                     ["| " + " | ".join(r) + " |" for r in rows])


def pct(x: float | None) -> str:
    """A share as a whole percentage; '–' for none."""
    return "–" if x is None else f"{100 * x:.0f} %"


def spread(values: Iterable[float | None], fmt: Callable[[float], str] = pct) -> str:
    """`median (min–max)` over the values present; '–' when none."""
    v = [x for x in values if x is not None]
    if not v:
        return "–"
    if len(v) == 1:
        return fmt(v[0])
    return f"{fmt(float(np.median(v)))} ({fmt(min(v))}–{fmt(max(v))})"


def add_study_command(sub, name: str, build: Callable[..., Path], *, help: str, description: str,
                      default_dir: str | None, default_out: str, video: str | None = None) -> None:
    """Add ``gaitforge NAME DIR [--out FILE.md] [--no-video]``: ``build(DIR, OUT[, video=...])`` writes the page.

    ``default_dir`` None makes DIR required; ``video`` (the help of ``--no-video``) None leaves the flag out.
    """
    r = sub.add_parser(name, help=help, description=description)
    if default_dir is None:
        r.add_argument("dir", metavar="DIR", help="folder of run folders (e.g. results/seed-reproduction)")
    else:
        r.add_argument("dir", nargs="?", default=default_dir, metavar="DIR",
                       help=f"folder of run folders (default {default_dir})")
    stem = Path(default_out).stem.lower()
    r.add_argument("--out", default=default_out, metavar="FILE.md",
                   help=f"the page to write (default {default_out}); figures go to a folder beside it named "
                        f"after it in lower case (docs/{stem}/)")
    if video is not None:
        r.add_argument("--no-video", action="store_true", help=video)

    def run(args) -> int:
        kwargs = {"video": not args.no_video} if video is not None else {}
        out = build(args.dir, args.out, **kwargs)
        print(f"wrote {out} and its figures in {out.parent / out.stem.lower()}/")
        return 0

    r.set_defaults(func=run)
