"""rotorflutter.studies.elastic_flap_lag_forward: the elastic flap–lag–torsion blade in forward flight by Floquet
theory, checked by its reductions (no published boundary of the problem could be opened): with one rigid flap and
lag function it is the rigid flap–lag blade of rotorflutter.studies.flap_lag_forward (its trim and its exponents),
at μ = 0 it is the hover model, and Liouville's formula holds."""
import numpy as np
import pytest

from rotorflutter.studies import elastic_flap_lag as el
from rotorflutter.studies import elastic_flap_lag_forward as ef
from rotorflutter.studies import flap_lag_forward as ff
from rotorflutter.studies import rigid_flap_lag as fl

K1, K2 = el.stiffness_for_frequencies(1.15, 1.5)
ELASTIC = el.ElasticBlade(K1, K2, torsion_frequency=5.0)


def _modulo(eta):
    """Floquet exponents with their frequencies folded into [0, 1), sorted: comparable across methods."""
    return np.sort_complex(np.round(eta.real, 11) + 1j * np.round(np.mod(eta.imag, 1.0), 11))


@pytest.mark.parametrize("coupling", [0.0, 1.0])
@pytest.mark.parametrize("mu", [0.1, 0.35])
def test_one_rigid_flap_and_lag_function_is_the_rigid_blade_in_forward_flight(coupling, mu):
    rigid = fl.FlapLagBlade(flap_frequency=1.15, lag_frequency=1.0, coupling=coupling, lag_damper=0.02)
    blade = el.rigid_equivalent(rigid)
    got, want = ef.trim(blade, 0.2, mu, (1, 1, 0)), ff.trim(rigid, 0.2, mu)
    assert (got.inflow, got.theta_1c, got.theta_1s, got.tip_flap, got.tip_lag) == pytest.approx(
        (want.inflow, want.theta_1c, want.theta_1s, want.coning, want.lag), abs=1e-13)
    a = ef.exponents(blade, 0.2, mu, (1, 1, 0), steps=64)
    b = ff.exponents(rigid, 0.2, mu, steps=64)
    assert np.abs(_modulo(a) - _modulo(b)).max() < 1e-10


def test_in_hover_the_exponents_are_the_hover_roots():
    eta = ef.exponents(ELASTIC, 0.15, 0.0, (3, 3, 2), steps=32)
    roots = el.roots(ELASTIC, 0.15, (3, 3, 2)).roots
    assert np.allclose(np.sort(eta.real), np.sort(roots.real), atol=1e-11)


def test_liouville_and_the_azimuth_steps():
    eta = ef.exponents(ELASTIC, 0.15, 0.3, (3, 3, 2), steps=64)
    assert eta.real.sum() == pytest.approx(-ef.mean_damping_trace(ELASTIC, 0.15, 0.3, (3, 3, 2)), rel=1e-10)
    fine = ef.exponents(ELASTIC, 0.15, 0.3, (3, 3, 2), steps=128)
    assert abs(eta.real.max() - fine.real.max()) < 1e-6


def test_the_forward_trim_flies_the_blade():
    tr = ef.trim(ELASTIC, 0.15, 0.3, (3, 3, 2))
    hover = ef.trim(ELASTIC, 0.15, 0.0, (3, 3, 2))
    assert tr.theta_1s < 0 < abs(tr.theta_1c)  # the advancing side's extra lift cut by the cyclic pitch
    assert 0 < tr.inflow < hover.inflow  # forward flight lowers the induced inflow at the same collective
    assert tr.tip_flap > 0 and tr.tip_twist < 0


def test_in_vacuum_the_exponents_stay_on_the_imaginary_axis():
    vac = el.ElasticBlade(K1, K2, torsion_frequency=5.0, lock=0.0)
    assert np.abs(ef.exponents(vac, 0.1, 0.3, (3, 3, 2), steps=32).real).max() < 1e-10


def test_the_unstable_ranges_are_bracketed_and_bisected():
    def top(mu):  # grows where (μ − 0.2)(0.45 − μ) > 0.01: from μ = 0.25 to 0.4
        return 0.1 * ((mu - 0.2) * (0.45 - mu) - 0.01)
    assert ff.advance_ratio_ranges(top, np.linspace(0.0, 0.5, 11), 1e-7) == [pytest.approx((0.25, 0.4), abs=1e-6)]
    assert ff.advance_ratio_ranges(lambda mu: mu - 0.45, np.linspace(0.0, 0.5, 11), 1e-7) == \
        [(pytest.approx(0.45, abs=1e-6), None)]
    assert ff.advance_ratio_ranges(lambda mu: 1.0, [0.0, 0.1], 1e-7) == [(0.0, None)]
