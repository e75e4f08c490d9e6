"""Every jupytext notebook executes headless, top to bottom: the build renders each to HTML (a failing
cell fails its rule, and so the session build), and each page shows its figures and no error."""

from __future__ import annotations

import re
from pathlib import Path
from types import SimpleNamespace

import nbclient
import pytest

from repro.workflow import logged, render_notebook

REPO_ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((REPO_ROOT / "notebooks").glob("*.py"))


def test_there_are_notebooks():
    assert NOTEBOOKS, "no notebooks found"


@pytest.mark.notebook
def test_failing_cell_fails_the_rendering_with_its_error_in_the_log(tmp_path):
    # what the notebook rules run: render_notebook inside logged(), as workflow/scripts/render_notebook.py does
    source = tmp_path / "broken.py"
    source.write_text('# %%\nx = 1\n\n# %%\nraise ValueError("cell-error-marker")\n', encoding="utf-8")
    log = tmp_path / "logs" / "broken.log"
    with pytest.raises(nbclient.exceptions.CellExecutionError, match="cell-error-marker"):
        with logged(SimpleNamespace(log=[str(log)])):
            render_notebook(source, tmp_path / "broken.html", workdir=tmp_path, pythonpath=REPO_ROOT / "src")
    text = log.read_text(encoding="utf-8")
    assert "cell-error-marker" in text and 'raise ValueError("cell-error-marker")' in text
    assert not (tmp_path / "broken.html").exists()


@pytest.mark.dag
@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_rendered_page_embeds_its_figures_and_has_no_error(path, default_build):
    page = default_build / "reports" / "notebooks" / f"{path.stem}.html"
    html = page.read_text(encoding="utf-8")
    images = re.findall(r"<img\b[^>]*>", html)
    embedded = [tag for tag in images if 'src="data:image/png;base64,' in tag]
    # a notebook that draws (ch2_thrust only prints numbers and tables) shows its figures
    if re.search(r"\bfigures\.\w+\(|\bplt\.", path.read_text(encoding="utf-8")):
        assert embedded, f"{page.name}: no figure on the page"
    assert len(embedded) == len(images), f"{page.name}: an image is linked, not embedded"
    # an error output carries IPython's traceback header; warnings on stderr do not
    assert "Traceback (most recent call last)" not in html
    assert "jp-OutputArea-output" in html  # the cells were executed, not just converted
