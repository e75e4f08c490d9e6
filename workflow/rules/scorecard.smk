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
    benchmark:
        "results/benchmarks/scorecard.tsv",
    script:
        "../scripts/scorecard.py"


# The scorecard as a page of the Snakemake report: totals per work, then the Markdown's summaries
# and per-area tables with their notes (the report shows the CSV, not these).
rule scorecard_summary:
    input:
        csv="tables/scorecard.csv",
        md="tables/scorecard.md",
    output:
        report("reports/scorecard_summary.html", caption="../report/scorecard_summary.rst", category="Scorecard"),
    log:
        "logs/scorecard_summary.log",
    benchmark:
        "results/benchmarks/scorecard_summary.tsv",
    script:
        "../scripts/scorecard_summary.py"
