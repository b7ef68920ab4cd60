# Stage 3, braid-sim (docs/pipeline.md, docs/deployment.md): each case's scene YAML is
# the template with the case's files and the config's scene_overrides; braid-sim runs
# crimp -> bend -> deploy on one node with --threads.  Cases that crimp the same stent in
# the same catheter (a curvature sweep) share one crimp (rule crimp).


rule scene:
    input:
        template=config["scene"],
    output:
        scene=f"{OUT}/cases/{{case}}/scene.yaml",
    params:
        overrides=config["scene_overrides"],
        case_overrides=case_scene_overrides,
        stent=case_stent_h5,
        artery=f"{OUT}/cases/{{case}}/artery.h5",
        sdf=f"{OUT}/cases/{{case}}/sdf.h5",
    log:
        f"{LOGS}/scene/{{case}}.log",
    script:
        "../scripts/case_scene.py"


# The crimp shared by a group of cases (common.smk, CRIMP_GROUPS): run once with the
# first case's scene and files; every case of the group starts from it.
rule crimp:
    input:
        scene=lambda w: f"{OUT}/cases/{crimp_case(w)}/scene.yaml",
        stent=lambda w: stent_h5(stent_name(CASES[crimp_case(w)]["stent"])),
        artery=lambda w: f"{OUT}/cases/{crimp_case(w)}/artery.h5",
        sdf=lambda w: f"{OUT}/cases/{crimp_case(w)}/sdf.h5",
        exe=exe("braid-sim"),
    output:
        h5=f"{OUT}/crimps/{{crimp}}/crimp.h5",
    threads: max_threads()
    params:
        omp=OMP_ENV,
    # every case of the group waits for it
    priority: 10
    log:
        f"{LOGS}/crimp/{{crimp}}.log",
    benchmark:
        f"{OUT}/benchmarks/crimp/{{crimp}}.tsv"
    shell:
        "{params.omp} {input.exe} {input.scene} -o {output.h5} --crimp-only --stent {input.stent}"
        " --artery {input.artery} --sdf {input.sdf} --threads {threads} --resume > {log} 2>&1"


rule sim:
    input:
        scene=f"{OUT}/cases/{{case}}/scene.yaml",
        stent=case_stent_h5,
        artery=f"{OUT}/cases/{{case}}/artery.h5",
        sdf=f"{OUT}/cases/{{case}}/sdf.h5",
        exe=exe("braid-sim"),
        crimp=case_crimp,
    output:
        h5=f"{OUT}/cases/{{case}}/sim.h5",
    threads: max_threads()
    params:
        omp=OMP_ENV,
    log:
        f"{LOGS}/sim/{{case}}.log",
    benchmark:
        f"{OUT}/benchmarks/sim/{{case}}.tsv"
    # A killed run continues from its checkpoint (<sim.h5>.ckpt, not a declared output, so
    # Snakemake keeps it) if that was written for the same inputs (--resume; one of other
    # inputs is moved to <sim.h5>.ckpt.stale); otherwise a case of a crimp group starts
    # from the shared crimp.
    # OpenMP waiting: config omp_wait_policy (rules/common.smk; libgomp's default unless set).
    shell:
        "if [ -n '{input.crimp}' ]; then crimp='--from-crimp {input.crimp}'; else crimp=; fi; "
        "{params.omp} {input.exe} {input.scene} -o {output.h5} --stent {input.stent}"
        " --artery {input.artery} --sdf {input.sdf} --threads {threads} --resume $crimp > {log} 2>&1"
