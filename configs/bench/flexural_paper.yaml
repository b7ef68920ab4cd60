# Flexural-rigidity bench test of the paper stent (24 wires, 0.15 mm elements): the nodes within
# clamp_length_mm of each end are rotated rigidly by -/+ end_angle_deg about y.
# Keys and units: docs/bench_tests.md.  `braid-sim ... --stent FILE` overrides the stent.
scene: flexural-rigidity
stent: ../../results/paper/stent.h5
bending:
  end_angle_deg: 10            # each end; mean curvature 2 phi / L0 (~0.015 1/mm)
  clamp_length_mm: 0.5
procedure:                     # choice; quasi-static check: kinetic/strain in the output
  settle_duration_s: 0.002
  loading_duration_s: 0.03
  hold_duration_s: 0.002
  unloading_duration_s: 0.03
  samples_per_phase: 21
contact:
  wire_wire: {mu_stick: 0.8, restitution: 0.1, stiffness_fraction: 0.01}   # paper
solver:
  mass_scaling: 100
  sphere_radius_mm: 0.075      # l/2, as deploy_paper.yaml (was the wire radius until 2026-12-17: 1.46x
                               #   more steps; quick stent: COF -1.5 %, RRF -0.9 %, EI -0.2 %, docs/bench_tests.md)
  integrator:
    mode: adaptive
    tolerance: 1.0e-3
    psi_per_s: 100             # paper
