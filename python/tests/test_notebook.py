"""The notebook `examples/mdof.ipynb` executed by nbclient with ipykernel: every cell runs,
the solution's output holds the HTML key (MathML, inline SVG, no script) beside its
Markdown and LaTeX, and the marking's its feedback. The executed notebook is written to
$MDOF_NOTEBOOK_OUT when that is set (CI keeps it for a reviewer)."""

from __future__ import annotations

import os

import nbformat
from nbclient import NotebookClient

from conftest import ROOT

NOTEBOOK = ROOT / "examples" / "mdof.ipynb"


def _bundles(cell):
    return [o.get("data", {}) for o in cell.get("outputs", []) if o.get("output_type") in ("execute_result", "display_data")]


def test_the_notebook_runs_and_shows_the_keys():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(NOTEBOOK.parent)}}).execute()
    out = os.environ.get("MDOF_NOTEBOOK_OUT")
    if out:
        nbformat.write(nb, out)
    code = [c for c in nb.cells if c.cell_type == "code"]
    for c in code:
        assert not [o for o in c.outputs if o.get("output_type") == "error"], c.source
    key = _bundles(code[0])[0]
    html = key["text/html"]
    assert html.startswith('<div class="mdof">') and "<math" in html and "<svg" in html
    assert "<script" not in html
    assert "Three sledges" in html or "sledge" in html.lower()
    assert key["text/markdown"].startswith("# ")
    assert key["text/latex"].startswith("$$\\det(")
    assert "text/latex" in _bundles(code[3])[0]  # SymPy's own LaTeX
    latex = _bundles(code[4])[0]
    assert latex["text/latex"].startswith("$$")
    feedback = _bundles(code[6])[0]["text/html"]
    assert 'id="feedback"' in feedback and 'data-verdict="incorrect"' in feedback
    assert "(" in _bundles(code[7])[0]["text/plain"]
