# Thesis Ch. 3 -- proximity operations of an underactuated spacecraft (src/repro/ch3_proxops).
# Expensive results (plume maps, LQR runs) are compute rules writing results/ch3/*.npz;
# every figure is its own rule; cheap figures sample the maneuver library directly.

from repro.ch3_proxops.curves import FIGURE_RESULTS as CH3_FIGURES
from repro.ch3_proxops.curves import RESULTS as CH3_RESULTS

CH3 = config["ch3_proxops"]
# the claims sweeps feed only the registry numbers: a figure or result rule does not rerun when they change
CH3_MODEL = {key: value for key, value in CH3.items() if key != "claims"}
CH3_SIZES = run_sizes(config, "ch3_proxops")
ALL_OUTPUTS += [f for name in CH3_FIGURES for f in figure_outputs("ch3", name)]
COMPUTED_VALUES.append("results/computed/ch3_proxops.csv")


for _name in CH3_RESULTS:

    rule:
        name:
            _name
        output:
            f"results/ch3/{_name}.npz",
        log:
            f"logs/ch3/{_name}.log",
        benchmark:
            f"results/benchmarks/{_name}.tsv",
        params:
            name=_name,
            cfg=CH3_MODEL,
            sizes=CH3_SIZES,
        script:
            "../scripts/ch3_compute.py"


for _name, _data in CH3_FIGURES.items():

    rule:
        name:
            _name
        input:
            **({"result": f"results/ch3/{_data}.npz"} if _data else {}),
        output:
            pdf=f"figures/ch3/{_name}.pdf",
            png=report(f"figures/ch3/{_name}.png", caption=report_caption("ch3", _name), category="Thesis Ch. 3"),
        log:
            f"logs/ch3/{_name}.log",
        benchmark:
            f"results/benchmarks/{_name}.tsv",
        params:
            area="ch3_proxops",
            name=_name,
            cfg=CH3_MODEL,
            sizes=CH3_SIZES,
        script:
            "../scripts/figure.py"


rule ch3_computed_values:
    input:
        # Fig. 3-9's "most of the shading is radially outward" is measured on the map itself
        plume="results/ch3/ch3_plume_point_to_point.npz",
    output:
        "results/computed/ch3_proxops.csv",
    log:
        "logs/ch3/ch3_computed_values.log",
    benchmark:
        "results/benchmarks/ch3_computed_values.tsv",
    params:
        area="ch3_proxops",
        cfg=CH3,
    script:
        "../scripts/computed_values.py"
