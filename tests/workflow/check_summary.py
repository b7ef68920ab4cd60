"""Sanity checks of the summary.json files of a sweep (braid-post's format,
docs/postprocessing.md): every number finite, every quantity in its physical range.

    /usr/bin/python3 tests/workflow/check_summary.py results/quick/manifest.json

Ranges: 0 <= phi <= 1; diameters in (0, 10) mm; fish-mouth ratios > 0 and equal to the
end diameter over the mid-section diameter (a flattened, nearly crimped mid-section at
high curvature gives ratios well above 1, e.g. 5-6 for the quick stent at 0.094/mm);
energies finite and >= 0 (strain, kinetic, dissipated); steps > 0; wall time >= 0;
kinetic/strain ratio finite and >= 0; a curvature case's curvature_per_mm equals the
curvature of its id.  Exit 1 and a list of the failures when any check fails.
"""

import json
import math
import sys

NONNEGATIVE_ENERGIES = ("stretch", "bend", "twist", "kinetic", "contact",
                        "friction_dissipated", "contact_damping_dissipated", "damping_dissipated")


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def check_summary(s, curvature_per_mm=None):
    """List of failure messages for one summary.json (empty: sane)."""
    bad = []

    def need(cond, msg):
        if not cond:
            bad.append(msg)

    def in_range(name, x, lo, hi, lo_open=False):
        ok = finite(x) and (x > lo if lo_open else x >= lo) and x <= hi
        need(ok, f"{name} = {x!r} not in {'(' if lo_open else '['}{lo}, {hi}]")

    if curvature_per_mm is not None:
        k = s.get("curvature_per_mm")
        need(finite(k) and abs(k - curvature_per_mm) <= 1e-9 + 1e-6 * curvature_per_mm,
             f"curvature_per_mm = {k!r}, case says {curvature_per_mm}")
    mesh = s.get("mesh", {})
    need(isinstance(mesh.get("wires"), int) and mesh["wires"] > 0, f"mesh.wires = {mesh.get('wires')!r}")
    need(isinstance(mesh.get("elements"), int) and mesh["elements"] > 0, f"mesh.elements = {mesh.get('elements')!r}")
    in_range("mesh.element_length_mm", mesh.get("element_length_mm"), 0, 5, lo_open=True)
    need(isinstance(s.get("steps"), int) and s["steps"] > 0, f"steps = {s.get('steps')!r}")
    in_range("wall_time_s", s.get("wall_time_s"), 0, 1e7)
    if s.get("crimp_wall_time_s") is not None:  # absent in a bench or rods file
        in_range("crimp_wall_time_s", s.get("crimp_wall_time_s"), 0, 1e7)
    in_range("max_kinetic_strain_ratio", s.get("max_kinetic_strain_ratio"), 0, 1e6)
    if s.get("nodes_touching_catheter_at_withdrawal_end") is not None:  # a deployment's; -1: not measured
        in_range("nodes_touching_catheter_at_withdrawal_end", s["nodes_touching_catheter_at_withdrawal_end"], -1, 1e7)
    if s.get("catheter_withdrawal_extension_mm") is not None:  # a deployment's (session 26 on)
        in_range("catheter_withdrawal_extension_mm", s["catheter_withdrawal_extension_mm"], 0, 1e3)

    phi = s.get("final_phi")
    dia = s.get("final_diameter_mm")
    sm = s.get("final_s_mm")
    need(isinstance(phi, list) and isinstance(dia, list) and isinstance(sm, list)
         and len(phi) == len(dia) == len(sm), "final_s_mm, final_phi, final_diameter_mm: lists of one length")
    if isinstance(phi, list) and isinstance(dia, list):
        present = [i for i, v in enumerate(phi) if v is not None]
        need(len(present) > 0, "final_phi: no station has a value")
        for i in present:
            in_range(f"final_phi[{i}]", phi[i], 0, 1)
        for i, d in enumerate(dia):
            if d is not None:
                in_range(f"final_diameter_mm[{i}]", d, 0, 10, lo_open=True)
        vals = [phi[i] for i in present if finite(phi[i])]
        in_range("final_phi_max", s.get("final_phi_max"), 0, 1)
        if vals and finite(s.get("final_phi_max")):
            need(abs(max(vals) - s["final_phi_max"]) <= 1e-9,
                 f"final_phi_max {s['final_phi_max']} != max(final_phi) {max(vals)}")
    rng = s.get("final_stent_s_range_mm")
    need(isinstance(rng, list) and len(rng) == 2 and all(finite(v) for v in rng) and rng[0] < rng[1]
         and -100 < rng[0] and rng[1] < 100, f"final_stent_s_range_mm = {rng!r}")

    fm = s.get("fish_mouth", {})
    for key in ("proximal_diameter_mm", "distal_diameter_mm", "mid_diameter_mm"):
        in_range(f"fish_mouth.{key}", fm.get(key), 0, 10, lo_open=True)
    for key, end in (("proximal_ratio", "proximal_diameter_mm"), ("distal_ratio", "distal_diameter_mm")):
        r, d, mid = fm.get(key), fm.get(end), fm.get("mid_diameter_mm")
        in_range(f"fish_mouth.{key}", r, 0, 1e3, lo_open=True)
        if finite(r) and finite(d) and finite(mid) and mid > 0:
            need(abs(r - d / mid) <= 1e-6 * abs(r), f"fish_mouth.{key} = {r} is not {end} / mid_diameter_mm = {d / mid}")

    ec = s.get("final_end_contacts")  # braid-post --stent: counts; null without the stent file
    if ec is not None:
        for end in ("proximal", "distal"):
            n, same = ec.get(end), ec.get(f"{end}_same_hand")
            need(isinstance(n, int) and isinstance(same, int) and 0 <= same <= n,
                 f"final_end_contacts.{end} = {n!r}, {end}_same_hand = {same!r}")

    for which in ("energy_initial_J", "energy_final_J"):
        e = s.get(which, {})
        need(isinstance(e, dict) and e, f"{which} missing")
        for key in NONNEGATIVE_ENERGIES:
            if key in ("stretch", "bend", "twist", "kinetic") or e.get(key) is not None:
                in_range(f"{which}.{key}", e.get(key), 0, 1e3)
        if e.get("external_work") is not None:
            need(finite(e["external_work"]), f"{which}.external_work = {e['external_work']!r}")
    ef = s.get("energy_final_J", {})
    if all(finite(ef.get(k)) for k in ("stretch", "bend", "twist")):
        need(ef["stretch"] + ef["bend"] + ef["twist"] > 0, "final elastic energy is zero")
    return bad


def main(manifest_path):
    with open(manifest_path) as f:
        manifest = json.load(f)
    failures = 0
    for case in manifest["cases"]:
        with open(case["summary"]) as f:
            summary = json.load(f)
        k = case["curvature_per_mm"] if case["kind"] == "curvature" else None
        bad = check_summary(summary, k)
        print(f"summary {case['id']}: {'ok' if not bad else f'{len(bad)} failures'}"
              f" (phi_max {summary.get('final_phi_max')}, steps {summary.get('steps')})")
        for msg in bad:
            print(f"  {case['id']}: {msg}")
        failures += len(bad)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
