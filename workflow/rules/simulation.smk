# Stage 3, braid-sim (docs/pipeline.md, docs/deployment.md): each case's scene YAML is
# the template with the case's files and the config's scene_overrides; braid-sim runs
# crimp -> bend -> deploy on one node with --threads.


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


rule sim:
    input:
        scene=f"{OUT}/cases/{{case}}/scene.yaml",
        stent=case_stent_h5,
        artery=f"{OUT}/cases/{{case}}/artery.h5",
        sdf=f"{OUT}/cases/{{case}}/sdf.h5",
        exe=exe("braid-sim"),
    output:
        h5=f"{OUT}/cases/{{case}}/sim.h5",
    threads: max_threads()
    log:
        f"{LOGS}/sim/{{case}}.log",
    benchmark:
        f"{OUT}/benchmarks/sim/{{case}}.tsv"
    # A killed run continues from its checkpoint (<sim.h5>.ckpt, not a declared output, so
    # Snakemake keeps it).  Passive OpenMP waiting: spinning threads slow a run many times
    # over when the cores are shared with other jobs.
    shell:
        "if [ -f {output.h5}.ckpt ]; then restart=--restart; else restart=; fi; "
        "OMP_WAIT_POLICY=passive {input.exe} {input.scene} -o {output.h5} --stent {input.stent}"
        " --artery {input.artery} --sdf {input.sdf} --threads {threads} $restart > {log} 2>&1"
