# The jupytext notebooks (notebooks/<name>.py), executed headless and rendered to one HTML page
# each with its figures embedded (reports/notebooks/<name>.html), so a reader sees them without
# Jupyter. The kernel runs in the build's working directory on the checkout's code; a page waits
# for its area's registry values, so it renders after the numbers it explains. A failing cell
# fails the rule, with the cell and its traceback in the rule's log.

#: Notebook -> the computed-values files of the areas it walks through.
NOTEBOOK_AREAS = {
    "airbearing": ["airbearing"],
    "ch2_thrust": ["ch2_thrust", "ch2_linear"],
    "ch3_proxops": ["ch3_proxops"],
    "ch4_levitation": ["ch4_levitation"],
    "coulomb": ["coulomb"],
}
ALL_OUTPUTS += [f"reports/notebooks/{name}.html" for name in NOTEBOOK_AREAS]


for _name, _areas in NOTEBOOK_AREAS.items():

    rule:
        name:
            f"notebook_{_name}"
        input:
            notebook=str(Path(workflow.basedir) / "notebooks" / f"{_name}.py"),
            computed=[f"results/computed/{area}.csv" for area in _areas],
        output:
            report(f"reports/notebooks/{_name}.html", caption=f"../report/notebooks/{_name}.rst", category="Notebooks"),
        log:
            f"logs/notebooks/{_name}.log",
        benchmark:
            f"results/benchmarks/notebook_{_name}.tsv",
        params:
            src=str(Path(workflow.basedir) / "src"),
        script:
            "../scripts/render_notebook.py"
