"""The helical-spring theory of braided stents (braidsim_analysis.bench)."""
import numpy as np

from braidsim_analysis.bench import BraidTheory


def quick():
    return BraidTheory.for_wire(12, 5e-3, 22.7e-3, np.pi / 4, 40e-6, 225e9, 98e9)


def test_stress_free_at_nominal_diameter():
    t = quick()
    assert abs(t.radial_force(t.d0)) < 1e-15
    assert np.isclose(t.length(t.d0), t.l0)
    assert np.isclose(t.wire_length, 32.103e-3, rtol=1e-4)


def test_force_is_minus_twice_the_energy_derivative():
    t = quick()
    for d in (4.5e-3, 3.96e-3, 3e-3):
        h = 1e-8
        assert np.isclose(t.radial_force(d), -2 * (t.energy(d + h) - t.energy(d - h)) / (2 * h), rtol=1e-6)


def test_crimping_lengthens_and_pushes_out():
    t = quick()
    d = np.linspace(2.5e-3, t.d0 * 0.999, 20)
    assert np.all(np.diff(t.length(d)) < 0)       # smaller diameter, longer stent
    assert np.all(np.diff(t.radial_force(d)) < 0)  # smaller diameter, larger force
    assert np.isclose(t.radial_force(3.96e-3), 0.0538, rtol=1e-2)


def test_bending_rigidity_limits():
    t = quick()
    assert np.isclose(t.bending_rigidity(), 2.3136e-7, rtol=1e-3)
    straight = BraidTheory(1, t.d0, t.l0, 0.0, t.ei, t.gj)
    assert np.isclose(straight.bending_rigidity(), t.ei)  # a straight wire: EI
