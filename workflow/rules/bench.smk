# Virtual bench tests (docs/bench_tests.md), when the config names them under
# bench_tests: the radial-force (crimp/expand, foreshortening) and flexural-rigidity
# scenes of braid-sim on every stent of the sweep, then one figure/table rule whose
# output the report shows.  For a design study (several stents) the table also lists
# each stent's deployment flatness.

wildcard_constraints:
    test="radial_force|flexural",


rule bench_test:
    input:
        scene=lambda wc: BENCH_TESTS[wc.test],
        stent=lambda wc: stent_h5(wc.stent),
        exe=exe("braid-sim"),
    output:
        h5=f"{OUT}/bench/{{stent}}/{{test}}.h5",
    threads: max_threads()
    params:
        omp=OMP_ENV,
    log:
        f"{LOGS}/bench/{{stent}}_{{test}}.log",
    benchmark:
        f"{OUT}/benchmarks/bench/{{stent}}_{{test}}.tsv"
    # A killed run continues from its checkpoint, as rule sim does (--resume).
    shell:
        "{params.omp} {input.exe} {input.scene} -o {output.h5} --stent {input.stent}"
        " --threads {threads} --resume > {log} 2>&1"


rule bench_figures:
    input:
        bench=bench_outputs(),
        summaries=case_files("summary.json"),
        script=analysis_script("bench_figures.py"),
    output:
        directory(f"{OUT}/bench/figures"),
    params:
        args=bench_figure_args,
    log:
        f"{LOGS}/bench_figures.log",
    shell:
        f"PYTHONPATH={ANALYSIS} {PY} {{input.script}} -o {{output}} {{params.args}} > {{log}} 2>&1"
