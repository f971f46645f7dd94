"""An mdof HTML page as a fragment for a notebook's output: the page's ``<main>`` in a
``<div class="mdof">`` with the page's own stylesheet scoped to it, so that the key looks as
the page does and the notebook's own styles are left alone. Still nothing external: the
formulas are MathML, the figures inline SVG, and there is no script."""

from __future__ import annotations

import itertools
import re
from typing import List

SCOPE = ".mdof"

_STYLE = re.compile(r"<style>\n?(.*?)</style>", re.S)
_MAIN = re.compile(r"<main>\n?(.*?)</main>", re.S)


def _selector(sel: str) -> str:
    sel = sel.strip()
    if sel in (":root", "html", "body", "main"):
        return SCOPE
    if sel == "*":
        return f"{SCOPE}, {SCOPE} *"
    for outer in ("html ", "body ", "main "):
        if sel.startswith(outer):
            sel = sel[len(outer):]
    return f"{SCOPE} {sel}"


def _rules(css: str) -> List[str]:
    """The top-level rules and at-rules of a stylesheet, by matching braces."""
    rules, depth, start = [], 0, 0
    for i, c in enumerate(css):
        if c == "{":
            depth += 1
        elif c == "}":
            depth -= 1
            if depth == 0:
                rules.append(css[start : i + 1].strip())
                start = i + 1
    return rules


def scope(css: str) -> str:
    """A stylesheet with each selector confined to ``.mdof``; ``@media print`` is left out
    (a notebook is printed by its own styles), other ``@media`` rules keep their inner
    rules scoped."""
    out = []
    for rule in _rules(css):
        head, _, body = rule.partition("{")
        head = head.strip()
        if head.startswith("@media"):
            if "print" in head:
                continue
            inner = "\n".join(scope_rule(r) for r in _rules(body[: body.rfind("}")]))
            out.append(f"{head} {{\n{inner}\n}}")
        else:
            out.append(scope_rule(rule))
    return "\n".join(out) + "\n"


def scope_rule(rule: str) -> str:
    head, _, body = rule.partition("{")
    selectors = ", ".join(_selector(s) for s in head.split(","))
    return f"{selectors} {{{body}"


_FIGURE_IDS = re.compile(r'(\bid="|url\(#|href="#)fig-')
_shown = itertools.count(1)


def fragment(page: str) -> str:
    """The fragment of a whole mdof page (``mdof solve --format html``). The ids of its
    figures' parts (``fig-modes-c``) get a prefix of their own (``k3-fig-modes-c``), so
    that two keys in one notebook do not draw each other's clip paths."""
    style = _STYLE.search(page)
    main = _MAIN.search(page)
    if style is None or main is None:
        raise ValueError("not an mdof HTML page: no <style> or no <main>")
    body = _unique_ids(main.group(1))
    return (
        f'<div class="mdof">\n<style>\n{scope(style.group(1))}'
        f"{SCOPE} {{ max-width: 52rem; margin: 0; padding: 0.5rem 1rem; }}\n</style>\n"
        f"{body}</div>\n"
    )


def _unique_ids(body: str) -> str:
    prefix = f"k{next(_shown)}-fig-"
    return _FIGURE_IDS.sub(lambda m: m.group(1) + prefix, body)


FEEDBACK_STYLE = """.mdof-feedback .part { border-left: 4px solid #d0d7de; padding: 0.1em 0.9em; margin: 0.8em 0; }
.mdof-feedback .part.correct { border-color: #1a7f37; }
.mdof-feedback .part.incorrect, .mdof-feedback .part.invalid { border-color: #cf222e; }
.mdof-feedback .part.carried_forward { border-color: #bf8700; }
.mdof-feedback .part.missing { border-color: #8c959f; }
.mdof-feedback .verdict { font-weight: normal; font-style: italic; }
.mdof-feedback .marks { float: right; font-weight: normal; }
.mdof-feedback table { border-collapse: collapse; }
.mdof-feedback th, .mdof-feedback td { padding: 0.3em 0.7em; border-bottom: 1px solid #d0d7de; text-align: left; vertical-align: top; }
"""


def feedback(section: str) -> str:
    """The feedback fragment of a marked answer file, with a small stylesheet of its own."""
    return f'<div class="mdof-feedback">\n<style>\n{FEEDBACK_STYLE}</style>\n{section}</div>\n'
