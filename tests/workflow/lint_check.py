"""Check the JSON of `snakemake --lint json`: every lint must be the advice to give each
rule a conda environment or container (conda is not reachable here: rules get their
software from the project's Debian setup).  Anything else fails, with the lint printed.

    /usr/bin/python3 tests/workflow/lint_check.py LINT.json
"""

import json
import sys

ALLOWED = ("Specify a conda environment or container for each rule.",)


def unexpected_lints(report):
    bad = []
    for group in ("snakefiles", "rules"):
        for item in report.get(group, []):
            for lint in item.get("lints", []):
                if lint.get("title") not in ALLOWED:
                    bad.append(f"{group} {item.get('for')}: {lint.get('title')}")
    return bad


def main(path):
    try:
        with open(path) as f:
            report = json.load(f)
    except ValueError as err:
        # Snakemake 7.21 cannot serialise snakefile-level lints to JSON (it crashes with
        # "LocalSourceFile is not JSON serializable"), so an unreadable report is a lint.
        print(f"lint: no JSON report ({err}); run --lint text to see the lints")
        return 1
    bad = unexpected_lints(report)
    for line in bad:
        print("lint:", line)
    n = sum(len(i.get("lints", [])) for g in ("snakefiles", "rules") for i in report.get(g, []))
    print(f"lint: {n} lints, {n - len(bad)} of them the conda/container advice, {len(bad)} other")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
