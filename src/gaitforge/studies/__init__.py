"""Studies: experiments over many runs, each a page regenerated from committed small files.

A study is data plus a template: its module reads the run folders and computes every figure, and the page's
prose lives in ``templates/<page>.md`` (``page_templates``), filled with those figures.
"""

from __future__ import annotations

import functools
from fractions import Fraction
from importlib import resources
from pathlib import Path
from string import Template
from typing import Callable, Iterable

import numpy as np

#: A line ``%% NAME`` starts the block NAME of a page template; the block runs to the next such line.
BLOCK_MARK = "%% "


@functools.cache
def page_templates(page: str) -> dict[str, Template]:
    """The blocks of ``templates/<page>.md``, by name, as ``string.Template``.

    A block is the text between its ``%% NAME`` line and the next, its blank lines at the end dropped: it ends in one
    newline.  Text before the first block is a comment for whoever edits the file.
    """
    text = resources.files(__package__).joinpath("templates", f"{page}.md").read_text(encoding="utf-8")
    blocks: dict[str, list[str]] = {}
    current: list[str] | None = None
    for line in text.splitlines(keepends=True):
        if line.startswith(BLOCK_MARK):
            current = blocks.setdefault(line[len(BLOCK_MARK):].strip(), [])
        elif current is not None:
            current.append(line)
    return {name: Template("".join(lines).rstrip("\n") + "\n") for name, lines in blocks.items()}


def fill(page: str, block: str, **fields: object) -> str:
    """Block `block` of page template `page` with its ``$fields`` filled (KeyError names a field left out)."""
    return page_templates(page)[block].substitute(fields)


def paragraphs(parts: Iterable[str]) -> str:
    """Blocks (each ending in a newline) one blank line apart, without the last newline: one ``$field``'s text."""
    return "\n".join(parts)[:-1]


def share_word(x: float) -> str:
    """A fraction as the page says it: 'quarter', 'third', 'half', else a percentage."""
    words = {Fraction(1, 4): "quarter", Fraction(1, 3): "third", Fraction(1, 2): "half"}
    return words.get(Fraction(x).limit_denominator(12), f"{100 * x:g} %")


def md_table(head: list[str], rows: Iterable[list[str]]) -> str:
    """A Markdown table."""
    return "\n".join(["| " + " | ".join(head) + " |", "|" + "---|" * len(head)] +
                     ["| " + " | ".join(r) + " |" for r in rows])


def pct(x: float | None) -> str:
    """A share as a whole percentage; '–' for none."""
    return "–" if x is None else f"{100 * x:.0f} %"


def num(x: float | None) -> str:
    """A number in its shortest form ('%g'); '–' for none."""
    return "–" if x is None else f"{x:g}"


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
