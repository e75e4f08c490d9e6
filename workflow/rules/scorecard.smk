# The reproduction scorecard: every registry row beside its computed value.

# COMPUTED_VALUES holds one computed-values file per area (see common.smk).


rule scorecard:
    input:
        registry="data/published.csv",
        computed=COMPUTED_VALUES,
    output:
        csv=report("tables/scorecard.csv", caption="../report/scorecard.rst", category="Scorecard"),
        md="tables/scorecard.md",
    log:
        "logs/scorecard.log",
    script:
        "../scripts/scorecard.py"


# Its totals as a page of the Snakemake report (the report shows the CSV, not the totals).
rule scorecard_summary:
    input:
        "tables/scorecard.csv",
    output:
        report("reports/scorecard_summary.html", caption="../report/scorecard_summary.rst", category="Scorecard"),
    log:
        "logs/scorecard_summary.log",
    script:
        "../scripts/scorecard_summary.py"
