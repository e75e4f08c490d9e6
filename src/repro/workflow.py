"""Glue the Snakemake rules call: an area's outputs registry -> plotting or table function -> files.

Kept out of the Snakefile so the rules stay a few lines and the glue is
importable (and tested) like everything else.
"""

from __future__ import annotations

import contextlib
import importlib
import logging
import os
import time
import traceback
from pathlib import Path, PurePosixPath

from repro.progress import job_label, note

#: The folder of the package this process imported (first line of every job's log).
PACKAGE_DIR = Path(__file__).resolve().parent


def area_outputs(area: str):
    """An area's ``outputs`` module, ``repro.<area>.outputs``: what its figure, table and computed-values rules make.

    Every area exposes the same three registries there:

    - ``FIGURES``: figure name -> ``f(inputs, params) -> (args, kwargs)``, the
      arguments of the plotting function ``repro.<area>.figures.<name>``;
    - ``TABLES``: table name -> ``f(inputs, params) -> repro.io.TableOutput``;
    - ``COMPUTED``: ``f(inputs, params) -> {registry id: SI value}``.

    ``inputs`` maps a rule's input names to a path or a list of paths,
    ``params`` its parameter names to values; the functions read the files
    they are given and nothing else.

    Parameters
    ----------
    area : str
        Dotted package below ``repro``, e.g. ``"ch4_levitation"`` or
        ``"ch2_thrust.linear"``.

    Returns
    -------
    module
        The area's ``outputs`` module.
    """
    return importlib.import_module(f"repro.{area}.outputs")


def draw_figure(area: str, name: str, inputs: dict, params: dict, pdf: str | Path, png: str | Path) -> None:
    """Compute figure ``name`` of ``area`` from its inputs, plot it and write it as PDF and PNG.

    Parameters
    ----------
    area : str
        As in :func:`area_outputs`.
    name : str
        Figure name, e.g. ``"ch4_fig06_anchoring_force"``: a key of the area's
        ``FIGURES`` and the plotting function's name.
    inputs, params : dict
        The rule's named inputs (paths) and parameters.
    pdf, png : str or Path
        Output files.

    Returns
    -------
    None
        Writes ``pdf`` and ``png``.

    Raises
    ------
    KeyError
        If the area has no figure ``name``.
    """
    # imported here, not at the top: a job imports only what it uses (matplotlib, pandas), which is
    # most of a small job's start-up
    import matplotlib

    from repro.figstyle import save_figure

    # A job draws several figures in one process: each starts from the style a fresh process has
    # (the package style is applied inside the plotting function), so a parameter one figure sets
    # never reaches the next one and the files do not depend on the batch.
    with matplotlib.rc_context():
        args, kwargs = area_outputs(area).FIGURES[name](inputs, params)
        figures = importlib.import_module(f"repro.{area}.figures")
        save_figure(getattr(figures, name)(*args, **kwargs), pdf, png)


def write_area_table(area: str, name: str, inputs: dict, params: dict, csv: str | Path, md: str | Path) -> None:
    """Compute table ``name`` of ``area`` and write it as CSV and Markdown (:func:`repro.io.write_table`).

    Parameters
    ----------
    area : str
        As in :func:`area_outputs`.
    name : str
        Table name, a key of the area's ``TABLES``.
    inputs, params : dict
        The rule's named inputs (paths) and parameters.
    csv, md : str or Path
        Output files.

    Returns
    -------
    None
        Writes ``csv`` and ``md``.

    Raises
    ------
    KeyError
        If the area has no table ``name``.
    """
    from repro.io import write_table

    table = area_outputs(area).TABLES[name](inputs, params)
    write_table(table.frame, csv, md, title=table.title, floatfmt=table.floatfmt)


def figure(name: str, inputs: dict | None = None, **params) -> tuple[str, dict]:
    """One figure of an area's rules, for :func:`output_batches`.

    Parameters
    ----------
    name : str
        Figure name, a key of the area's ``FIGURES``.
    inputs : dict, optional
        Input name -> a path or a list of paths (none: parameters only).
    **params
        The parameters its registry function reads.

    Returns
    -------
    tuple
        ``(name, {"kind": "figure", "inputs": ..., "params": ...})``.
    """
    return name, {"kind": "figure", "inputs": dict(inputs or {}), "params": params}


def table(name: str, inputs: dict | None = None, **params) -> tuple[str, dict]:
    """One table of an area's rules, for :func:`output_batches`.

    Parameters
    ----------
    name : str
        Table name, a key of the area's ``TABLES``.
    inputs : dict, optional
        Input name -> a path or a list of paths (none: parameters only).
    **params
        The parameters its registry function reads.

    Returns
    -------
    tuple
        ``(name, {"kind": "table", "inputs": ..., "params": ...})``.
    """
    return name, {"kind": "table", "inputs": dict(inputs or {}), "params": params}


def output_files(kind: str, area_dir: str, name: str) -> dict[str, str]:
    """Format -> path of one output: ``figures/<area_dir>/<name>.pdf|png``, ``tables/<area_dir>/<name>.csv|md``.

    Parameters
    ----------
    kind : {"figure", "table"}
    area_dir : str
        Folder of the area's files under ``figures/`` and ``tables/``.
    name : str
        Output name.

    Returns
    -------
    dict
    """
    folder, formats = {"figure": ("figures", ("pdf", "png")), "table": ("tables", ("csv", "md"))}[kind]
    return {suffix: f"{folder}/{area_dir}/{name}.{suffix}" for suffix in formats}


def input_files(inputs: dict) -> frozenset[str]:
    """The set of paths of named inputs (each value a path or a list of paths).

    Parameters
    ----------
    inputs : dict
        Input name -> str or list of str.

    Returns
    -------
    frozenset of str
    """
    return frozenset(p for value in inputs.values() for p in ([value] if isinstance(value, str) else value))


def batch_label(path: str, prefixes: tuple[str, ...] = ()) -> str:
    """Short name of an input file, for the name of the batch that reads it.

    ``results/coulomb/expansion_summary.csv`` -> ``expansion``,
    ``results/ch2/sweep/duration/3.npz`` -> ``sweep_duration`` (a sweep's points
    are named by the sweep), ``data/ch4_quoted_measurements.csv`` with prefix
    ``ch4`` -> ``quoted_measurements``.

    Parameters
    ----------
    path : str
        Input file, relative to the working directory.
    prefixes : tuple of str
        Leading ``<prefix>_`` removed (the area's, already in the rule name).

    Returns
    -------
    str
    """
    parts = list(PurePosixPath(path).with_suffix("").parts)
    # below results/<area>/ or tables/<area>/, or below data/
    parts = parts[2:] if parts[0] in ("results", "tables", "figures") and len(parts) > 2 else (parts[1:] or parts)
    if len(parts) > 1 and parts[-1].isdigit():
        parts = parts[:-1]
    label = "_".join(parts).removesuffix("_summary")
    for prefix in prefixes:
        label = label.removeprefix(f"{prefix}_")
    return label


def output_batches(prefix: str, area: str, area_dir: str, outputs) -> dict[str, dict]:
    """Group an area's figures and tables into jobs: one per set of input files.

    Outputs that read exactly the same workflow-made files (under ``results/``,
    ``tables/``, ``figures/``) share a job; source files (``data/``) split none.

    Parameters
    ----------
    prefix : str
        Start of the rules' names (``"ch4"``, ``"ch2_linear"``), the area key of
        ``benchmarks/build_summary.py``.
    area : str
        As in :func:`area_outputs`.
    area_dir : str
        Folder of the files under ``figures/`` and ``tables/``.
    outputs : iterable of tuple
        ``(name, spec)`` pairs from :func:`figure` and :func:`table`.

    Returns
    -------
    dict
        Rule name -> ``{"input": sorted union of the files read, "outputs":
        {name: spec with "area", "files" and "params"}}``, outputs in the order
        given (what :func:`write_outputs` takes). The name is ``<prefix>_<figures|tables|outputs>``
        and the :func:`batch_label` of each workflow file read (``<n>_results`` for more than two).

    Raises
    ------
    ValueError
        If an output's kind is neither ``"figure"`` nor ``"table"``, an output
        is listed twice, a figure and a table of the same name read the same
        files, or two batches would get the same name.
    """
    groups: dict[frozenset, dict] = {}
    seen = set()
    for name, spec in outputs:
        if spec.get("kind") not in ("figure", "table"):
            raise ValueError(f"output {name!r} of {prefix}: kind must be 'figure' or 'table', got {spec.get('kind')!r}")
        # a figure may share its table's name (a heat map of it), never another figure's or table's
        if (spec["kind"], name) in seen:
            raise ValueError(f"{spec['kind']} {name!r} of {prefix} is listed twice")
        seen.add((spec["kind"], name))
        files = output_files(spec["kind"], area_dir, name)
        # area and name first among the parameters: the registries' functions read them there
        full = dict(spec, area=area, files=files, params={"area": area, "name": name, **spec["params"]})
        # grouped by the workflow's own files they read: a source file (data/, a user's file) is
        # there from the start and delays no job
        group = groups.setdefault(frozenset(p for p in input_files(spec["inputs"]) if _made_by_the_workflow(p)), {})
        if name in group:
            raise ValueError(f"figure and table {name!r} of {prefix} read the same files: they cannot share a job")
        group[name] = full
    batches = {}
    for made, members in groups.items():
        kinds = {spec["kind"] for spec in members.values()}
        kind = "outputs" if len(kinds) > 1 else f"{kinds.pop()}s"
        labels = list(dict.fromkeys(batch_label(p, (prefix, area_dir)) for p in sorted(made)))
        rule = "_".join([prefix, kind, *(labels if len(labels) <= 2 else [f"{len(labels)}_results"])])
        if rule in batches:
            raise ValueError(f"two batches of {prefix} outputs would both be rule {rule!r}: {sorted(made)}")
        files = sorted(set().union(*(input_files(spec["inputs"]) for spec in members.values())))
        batches[rule] = {"input": files, "outputs": members}
    return batches


def _made_by_the_workflow(path: str) -> bool:
    """Whether ``path`` (relative to the working directory) is written by a rule: under results/, tables/ or figures/."""
    return PurePosixPath(path).parts[0] in ("results", "tables", "figures")


def write_outputs(outputs: dict) -> None:
    """Make a batch of figures and tables, each from its own inputs and parameters (one job of the workflow).

    A line per output names it, with its time, in the job's log and on the
    terminal (:func:`repro.progress.note`); an output that fails names itself
    in the exception.

    Parameters
    ----------
    outputs : dict
        Output name -> ``{"kind": "figure" or "table", "area": str, "inputs":
        dict, "params": dict, "files": dict}``: the area (as in
        :func:`area_outputs`), the named input paths and the parameters its
        registry function reads, and the files to write (``pdf``, ``png`` for a
        figure; ``csv``, ``md`` for a table).

    Returns
    -------
    None
        Writes every output's files.

    Raises
    ------
    ValueError
        If an output's ``kind`` is neither ``"figure"`` nor ``"table"``.
    """
    writers = {
        "figure": lambda name, spec: draw_figure(spec["area"], name, spec["inputs"], spec["params"], spec["files"]["pdf"],
                                                 spec["files"]["png"]),
        "table": lambda name, spec: write_area_table(spec["area"], name, spec["inputs"], spec["params"],
                                                     spec["files"]["csv"], spec["files"]["md"]),
    }
    for index, (name, spec) in enumerate(outputs.items(), 1):
        if spec["kind"] not in writers:
            raise ValueError(f"outputs[{name!r}]['kind'] must be 'figure' or 'table', got {spec['kind']!r}")
        started = time.perf_counter()
        try:
            writers[spec["kind"]](name, spec)
        except Exception as error:
            error.add_note(f"while making {spec['kind']} {name} ({index}/{len(outputs)})")
            raise
        note(f"{spec['kind']} {name} ({index}/{len(outputs)}), {time.perf_counter() - started:.2f} s")


def write_area_computed(area: str, inputs: dict, params: dict, path: str | Path) -> None:
    """Compute every registry number of ``area`` (its ``COMPUTED``) and write them for the scorecard.

    Parameters
    ----------
    area : str
        As in :func:`area_outputs`.
    inputs, params : dict
        The rule's named inputs (paths) and parameters.
    path : str or Path
        Output CSV (``id,value_si``, :func:`repro.scorecard.write_computed_values`).

    Returns
    -------
    None
        Writes ``path``.
    """
    from repro.scorecard import write_computed_values

    write_computed_values(area_outputs(area).COMPUTED(inputs, params), path)


def rule_arguments(smk) -> tuple[dict, dict]:
    """A Snakemake job's named inputs and parameters as plain dicts (what :func:`area_outputs`' functions take).

    Parameters
    ----------
    smk : snakemake.script.Snakemake
        The script's ``snakemake`` object.

    Returns
    -------
    tuple of dict
        ``(inputs, params)``: input name -> path (or list of paths), parameter
        name -> value.
    """
    return dict(smk.input.items()), dict(smk.params.items())


def process_age() -> float | None:
    """Seconds since this process started (Linux ``/proc``), or None where that is not readable.

    Returns
    -------
    float or None
        Wall time since the process was created, at the kernel clock's
        resolution (10 ms); None off Linux.
    """
    try:
        with open("/proc/self/stat", encoding="ascii") as stat:
            # field 22, after the parenthesised command name (which may hold spaces)
            started = int(stat.read().rsplit(")", 1)[1].split()[19]) / os.sysconf("SC_CLK_TCK")
        with open("/proc/uptime", encoding="ascii") as uptime:
            return max(0.0, float(uptime.read().split()[0]) - started)
    except (OSError, ValueError, IndexError):
        return None


@contextlib.contextmanager
def logged(smk):
    """Send a Snakemake script's stdout, stderr and warnings to its ``log:`` file.

    The log's first line names the package folder the job imported, so a build
    shows whether its jobs ran the checkout's code (the Snakefile hands them
    its ``src/`` through ``PYTHONPATH``) or an installed copy. The next line,
    ``start-up: <s> s``, is the time from the process's start to this block
    (the interpreter and the script's imports), and the last, ``work: <s> s``,
    the time inside it; ``benchmarks/build_summary.py`` reads both. Progress
    lines (:class:`repro.progress.Progress`) inside the block name the job and
    reach the terminal as well as the log.

    An exception is written to the log too before it propagates: Snakemake
    prints it only after the redirection ends, to its own terminal.

    Parameters
    ----------
    smk : snakemake.script.Snakemake
        The script's ``snakemake`` object; ``smk.log[0]`` is the log file.

    Yields
    ------
    None
        Inside the block, stdout, stderr and warnings go to the log file.
    """
    log_path = Path(smk.log[0])
    log_path.parent.mkdir(parents=True, exist_ok=True)
    with open(log_path, "w", encoding="utf-8") as log, contextlib.redirect_stdout(log), contextlib.redirect_stderr(log):
        logging.captureWarnings(True)
        print(f"repro: {PACKAGE_DIR}")
        age = process_age()
        if age is not None:
            print(f"start-up: {age:.2f} s")
        started = time.perf_counter()
        wildcards = ",".join(f"{k}={v}" for k, v in dict(getattr(smk, "wildcards", {}) or {}).items())
        label = f"{getattr(smk, 'rule', '') or log_path.stem}{f'[{wildcards}]' if wildcards else ''}"
        try:
            with job_label(label):
                yield
        except BaseException:
            traceback.print_exc()
            raise
        print(f"work: {time.perf_counter() - started:.2f} s")


#: Seconds one notebook cell may run before the rendering fails (the slowest cells solve a
#: Coulomb reconfiguration or run an ensemble, well under a minute each).
NOTEBOOK_CELL_TIMEOUT = 600


def render_notebook(source: str | Path, html: str | Path, workdir: str | Path, pythonpath: str | Path) -> None:
    """Execute a jupytext notebook headless and write it as one HTML page with its figures embedded.

    Parameters
    ----------
    source : str or Path
        Notebook in jupytext's percent format (``notebooks/<name>.py``).
    html : str or Path
        Output page.
    workdir : str or Path
        The kernel's working directory: the build's, so relative paths in a
        notebook read the build's own files.
    pythonpath : str or Path
        Put first on the kernel's ``PYTHONPATH`` (the checkout's ``src/``, so
        the notebook imports the code the build used).

    Returns
    -------
    None
        The page is written to ``html``.

    Raises
    ------
    nbclient.exceptions.CellExecutionError
        A cell raised; the message carries the cell's source and traceback.
    """
    # Imported here: the outputs script imports this module and needs none of them.
    import jupytext
    import nbclient
    import nbconvert

    notebook = jupytext.read(source)
    # jupytext draws random cell ids, which the page carries; number them instead, so the
    # same notebook and build give the same page
    for index, cell in enumerate(notebook.cells):
        cell["id"] = f"cell-{index}"
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(pythonpath), env.get("PYTHONPATH")]))
    # The inline backend puts each figure in its cell's outputs, whatever the caller's
    # MPLBACKEND says (CI sets Agg, which would leave the page without figures).
    env["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"
    client = nbclient.NotebookClient(
        notebook,
        timeout=NOTEBOOK_CELL_TIMEOUT,
        kernel_name="python3",
        # no execution timestamps in the cells, so the same build gives the same page
        record_timing=False,
        resources={"metadata": {"path": str(workdir)}},
        shutdown_kernel="immediate",  # every cell's outputs are in by then: a graceful stop only waits
    )
    client.execute(env=env)
    body, _ = nbconvert.HTMLExporter(embed_images=True).from_notebook_node(notebook)
    Path(html).parent.mkdir(parents=True, exist_ok=True)
    Path(html).write_text(body, encoding="utf-8")
