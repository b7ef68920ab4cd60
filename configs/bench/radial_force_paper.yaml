# Radial-force bench test (ISO 25539 style) of the paper stent (24 wires, 0.15 mm elements), mass-scaled.
# Keys and units: docs/bench_tests.md.  The stent path is relative to this file;
# `braid-sim ... --stent FILE` overrides it.
scene: radial-force
stent: ../../results/paper/stent.h5
cylinder:
  initial_diameter_mm: 5.2     # above the stent OD (raised to envelope + 0.1 mm if smaller)
  minimum_diameter_mm: 3.0
  final_diameter_mm: 5.2
  chronic_diameter_mm: 4.0     # the paper's artery: chronic outward force on unloading
procedure:                     # choice: 0.1 s ramps are quasi-static (kinetic/strain <= 0.08, docs/bench_tests.md)
  settle_duration_s: 0.002
  loading_duration_s: 0.1
  hold_duration_s: 0.002
  unloading_duration_s: 0.1
  samples_per_phase: 41
contact:
  wire_wire: {mu_stick: 0.8, restitution: 0.1, stiffness_fraction: 0.01}   # paper
  cylinder: {mu_stick: 0.0, restitution: 0.1, stiffness_fraction: 0.01}    # frictionless (ISO)
solver:
  mass_scaling: 100            # as deploy_paper.yaml
  sphere_radius_mm: 0.075      # l/2, as deploy_paper.yaml (was the wire radius until 2026-12-17: 1.46x
                               #   more steps; quick stent: COF -1.5 %, RRF -0.9 %, EI -0.2 %, docs/bench_tests.md)
  integrator:
    mode: adaptive
    tolerance: 1.0e-3
    psi_per_s: 100             # paper
