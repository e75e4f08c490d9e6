# Helpers shared by the area rule files.
#
# An area's rule file (workflow/rules/<area>.smk) appends every figure and
# table it makes to ALL_OUTPUTS (built by `rule all`) and the CSV of values it
# computes for the registry (columns id,value_si) to COMPUTED_VALUES (read by
# `rule scorecard`).
#
# Figures and tables are made in batches: the outputs of an area that read
# exactly the same files written by the workflow are one job (workflow/scripts/outputs.py, a
# loop over repro.workflow.write_outputs), since most of a small figure job is
# a fresh interpreter importing matplotlib, pandas and the area's modules. An
# output never waits for a file it does not read, so the DAG keeps its
# parallelism (a source file under data/ is there from the start and does not
# split a batch). An area lists its outputs with figure()/table() and hands them
# to output_batches() (both in repro.workflow); one rule per batch, whose
# params carry each output's own inputs and parameters.

from repro.config import run_sizes
from repro.workflow import figure, output_batches, output_files, table

ALL_OUTPUTS = []
COMPUTED_VALUES = []


def figure_outputs(area_dir, name):
    """PDF and PNG paths of a figure (the PNG goes into the report)."""
    return list(output_files("figure", area_dir, name).values())


def table_outputs(area_dir, name):
    """CSV and Markdown paths of a table."""
    return list(output_files("table", area_dir, name).values())


def report_caption(area_dir, name):
    """Caption file of a figure, relative to workflow/rules/."""
    return f"../report/{area_dir}/{name}.rst"


def batch_output(batch, area_dir, category):
    """Output files of a batch (repro.workflow.output_batches), each PNG in the report with its caption."""
    return [report(path, caption=report_caption(area_dir, name), category=category) if key == "png" else path
            for name, spec in batch["outputs"].items() for key, path in spec["files"].items()]
