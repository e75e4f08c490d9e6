# Thesis Ch. 3 -- proximity operations of an underactuated spacecraft (src/repro/ch3_proxops).
# Expensive results (plume maps, LQR runs) are compute rules writing results/ch3/*.npz;
# figures reading the same result are one job; cheap figures sample the maneuver library directly.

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


# figures that read the same result (or none: they sample the maneuver library) are one job
CH3_BATCHES = output_batches("ch3", area="ch3_proxops", area_dir="ch3", outputs=[
    figure(name, {"result": f"results/ch3/{data}.npz"} if data else {}, cfg=CH3_MODEL, sizes=CH3_SIZES)
    for name, data in CH3_FIGURES.items()
])

for _rule, _batch in CH3_BATCHES.items():

    rule:
        name:
            _rule
        input:
            _batch["input"],
        output:
            batch_output(_batch, "ch3", "Thesis Ch. 3"),
        log:
            f"logs/ch3/{_rule}.log",
        benchmark:
            f"results/benchmarks/{_rule}.tsv",
        params:
            outputs=_batch["outputs"],
        script:
            "../scripts/outputs.py"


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
