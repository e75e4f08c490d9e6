# repro: every figure and table of the three works, and the reproduction scorecard.
#   snakemake --cores 2                          # default (laptop/CI) profile
#   snakemake --cores 2 --config profile=paper   # published sizes
#   snakemake --cores 2 figures/ch4/ch4_fig06_anchoring_force.pdf   # one figure (and its batch: the
#                                                 # outputs of its area that read the same files)
#   snakemake --report report.html               # browsable report with captions

import os
import sys
from pathlib import Path

from snakemake.utils import min_version, validate

min_version("8.20")

# The Snakefile and every job use the checkout's code, never a stale installed copy: the scripts
# (run by a Python of their own, locally or on a cluster node) inherit PYTHONPATH.
SRC = str(Path(workflow.basedir) / "src")
sys.path.insert(0, SRC)
# (set, not read: nothing here depends on the caller exporting it)
os.environ.update(PYTHONPATH=os.pathsep.join([SRC, *filter(None, [os.environ.get("PYTHONPATH")])]))


configfile: "config/config.yaml"


# The front page of `snakemake --report`: links to the scorecard, the notebooks and the figures.
report: "workflow/report/workflow.rst"


# A bad value stops the run here, before any rule, naming the key.
validate(config, "config/schema.yaml")

from repro.config import validate_config

validate_config(config)


# common.smk starts ALL_OUTPUTS and COMPUTED_VALUES; each area file appends to both.
include: "workflow/rules/common.smk"
include: "workflow/rules/ch2_thrust.smk"
include: "workflow/rules/ch2_linear.smk"
include: "workflow/rules/ch3_proxops.smk"
include: "workflow/rules/ch4_levitation.smk"
include: "workflow/rules/airbearing.smk"
include: "workflow/rules/coulomb.smk"
include: "workflow/rules/scorecard.smk"
include: "workflow/rules/notebooks.smk"


rule all:
    input:
        ALL_OUTPUTS,
        "tables/scorecard.csv",
        "tables/scorecard.md",
        "reports/scorecard_summary.html",
