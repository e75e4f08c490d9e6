# Thesis Ch. 2, part 2 (§2.7-2.9): linear measurement model, polynomial chaos,
# uncertainty maps and measurement timing (src/repro/ch2_thrust/).
# Append figures and tables to ALL_OUTPUTS and results/computed/ch2_linear.csv
# to COMPUTED_VALUES (see common.smk).

CH2L = config["ch2_linear"]
CH2L_SIZES = run_sizes(config, "ch2_linear")
CH2L_VERIFICATION = {
    "ch2_fig16_one_acceleration_sensitivity": "results/ch2_linear/verification.npz",
    "ch2_fig17_a1_sensitivity": "results/ch2_linear/verification.npz",
    "ch2_fig18_a2_sensitivity": "results/ch2_linear/verification.npz",
    "ch2_fig19_enkf_comparison": "results/ch2_linear/fig19.npz",
    "ch2_fig20_semi_analytical_comparison": "results/ch2_linear/fig20.npz",
    "ch2_fig21_kalman_gain": "results/ch2_linear/timing.npz",
}
CH2L_MAPS = ["ch2_tab05_uncertainty_map_410km", "ch2_tab06_uncertainty_map_700km"]
CH2L_TABLES = ["ch2_tab04_uncertainty_comparison", "ch2_s2_9_timing"] + CH2L_MAPS
#: Shape of Tables 2.4-2.6: computed/printed per cell, drawn from each table's CSV.
CH2L_RATIOS = {
    "ch2_tab04_ratio": "ch2_tab04_uncertainty_comparison",
    "ch2_tab05_ratio_410km": "ch2_tab05_uncertainty_map_410km",
    "ch2_tab06_ratio_700km": "ch2_tab06_uncertainty_map_700km",
}
ALL_OUTPUTS += [f for name in list(CH2L_VERIFICATION) + CH2L_MAPS + list(CH2L_RATIOS) for f in figure_outputs("ch2", name)]
ALL_OUTPUTS += [f for name in CH2L_TABLES for f in table_outputs("ch2", name)]
COMPUTED_VALUES.append("results/computed/ch2_linear.csv")
#: The EnKF ("numerical") column of Table 2.4: one job per case.
CH2L_TABLE2_4 = [f"results/ch2_linear/table2_4/{i}.npz" for i in range(len(CH2L["table2_4"]["cases"]))]


# compute once (solve_ivp verification samples, SLSQP multi-start, Fig. 2-19 EnKF), plot many
for _what in ["verification", "timing", "fig19"]:

    rule:
        name:
            f"ch2_linear_{_what}"
        output:
            f"results/ch2_linear/{_what}.npz",
        log:
            f"logs/ch2/ch2_linear_{_what}.log",
        benchmark:
            f"results/benchmarks/ch2_linear_{_what}.tsv",
        params:
            what=_what,
            cfg=CH2L,
            sizes=CH2L_SIZES,
            seed=config["seed"],
        script:
            "../scripts/ch2_linear_compute.py"


# Table 2.4's numerical column: the Part-1 EnKF (satkit data, GP process noise) per case
rule ch2_table2_4_case:
    output:
        "results/ch2_linear/table2_4/{index}.npz",
    log:
        "logs/ch2/ch2_table2_4_case_{index}.log",
    benchmark:
        "results/benchmarks/ch2_table2_4_case/{index}.tsv",
    wildcard_constraints:
        index=r"\d+",
    params:
        kind="table2_4",
        index=lambda wc: int(wc.index),
        cfg=CH2,
        linear_cfg=CH2L,
        members=CH2L_SIZES["table2_4_members"],
        seed=config["seed"],
    script:
        "../scripts/ch2_thrust_compute.py"


# Fig. 2-20: the Fig. 2-11 EnKF duration sweep against the semi-analytical prediction
rule ch2_linear_fig20:
    input:
        model_error="results/ch2/model_error.npz",
        sweep=ch2_sweep_files(CH2_SIZES, "duration"),
    output:
        "results/ch2_linear/fig20.npz",
    log:
        "logs/ch2/ch2_linear_fig20.log",
    benchmark:
        "results/benchmarks/ch2_linear_fig20.tsv",
    params:
        what="fig20",
        cfg=CH2L,
        thrust_cfg=CH2,
        sizes=CH2L_SIZES,
        seed=config["seed"],
    script:
        "../scripts/ch2_linear_compute.py"


# Figures and tables that read the same files are one job (repro.workflow.output_batches): the heat
# maps of Tables 2.5 and 2.6 and the computed/printed maps of Tables 2.4-2.6 (with their one fitted
# scale factor) are drawn from the tables' CSV.
CH2L_BATCHES = output_batches("ch2_linear", area="ch2_thrust.linear", area_dir="ch2", outputs=[
    *(figure(name, {"data": data}, cfg=CH2L) for name, data in CH2L_VERIFICATION.items()),
    *(table(name, {"registry": "data/published.csv", "timing": "results/ch2_linear/timing.npz",
                   **({"enkf": CH2L_TABLE2_4} if name == "ch2_tab04_uncertainty_comparison" else {})},
            cfg=CH2L, sizes=CH2L_SIZES, seed=config["seed"])
      for name in CH2L_TABLES),
    *(figure(name, {"table": f"tables/ch2/{name}.csv"}, cfg=CH2L) for name in CH2L_MAPS),
    *(figure(name, {"table": f"tables/ch2/{tab}.csv"}, cfg=CH2L) for name, tab in CH2L_RATIOS.items()),
])

for _rule, _batch in CH2L_BATCHES.items():

    rule:
        name:
            _rule
        input:
            _batch["input"],
        output:
            batch_output(_batch, "ch2", "Thesis Ch. 2"),
        log:
            f"logs/ch2/{_rule}.log",
        benchmark:
            f"results/benchmarks/{_rule}.tsv",
        params:
            outputs=_batch["outputs"],
        script:
            "../scripts/outputs.py"


rule ch2_linear_computed_values:
    input:
        verification="results/ch2_linear/verification.npz",
        timing="results/ch2_linear/timing.npz",
        enkf=CH2L_TABLE2_4,
    output:
        "results/computed/ch2_linear.csv",
    log:
        "logs/ch2/ch2_linear_computed_values.log",
    benchmark:
        "results/benchmarks/ch2_linear_computed_values.tsv",
    params:
        area="ch2_thrust.linear",
        cfg=CH2L,
    script:
        "../scripts/computed_values.py"
