"""Write one case's deployment scene: the template (configs/scenes/deploy_*.yaml) with
the config's scene_overrides and then the case's own deep-merged in, and the case's
stent/artery/sdf files.

Run by Snakemake (rule scene).  The paths in the written scene are relative to the
scene file, as docs/deployment.md says; braid-sim also gets them on its command line.
"""

import copy
import os
import sys

import yaml


def deep_merge(base, overrides, where="scene_overrides"):
    """base updated by overrides; nested mappings merge, everything else replaces."""
    out = copy.deepcopy(base)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value, f"{where}.{key}")
        else:
            out[key] = copy.deepcopy(value)
    return out


def case_scene(template, overrides, files, scene_path):
    if template.get("scene") != "deployment":
        raise ValueError(f"scene template is not 'scene: deployment' (got {template.get('scene')!r})")
    scene = deep_merge(template, overrides)
    here = os.path.dirname(os.path.abspath(scene_path))
    for key, path in files.items():
        scene[key] = os.path.relpath(os.path.abspath(path), here)
    return scene


def main(smk):
    with open(smk.input.template) as f:
        template = yaml.safe_load(f)
    files = dict(stent=smk.params.stent, artery=smk.params.artery, sdf=smk.params.sdf)
    # the sweep's overrides, then the case's own (a case of a work-precision or design
    # study changes one knob)
    overrides = deep_merge(dict(smk.params.overrides), dict(smk.params.case_overrides))
    scene = case_scene(template, overrides, files, smk.output.scene)
    with open(smk.output.scene, "w") as f:
        f.write(f"# written by workflow/scripts/case_scene.py from {smk.input.template}\n")
        yaml.safe_dump(scene, f, sort_keys=False)
    with open(smk.log[0], "w") as log:
        print(f"scene {smk.output.scene} from {smk.input.template}", file=log)
        print(f"overrides: {overrides}", file=log)


if __name__ == "__main__" and "snakemake" in globals():
    main(snakemake)  # noqa: F821  (injected by Snakemake's script: directive)
elif __name__ == "__main__":
    sys.exit("run by Snakemake (rule scene)")
