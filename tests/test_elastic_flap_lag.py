"""rotorflutter.studies.elastic_flap_lag: the elastic flap–lag–torsion blade in hover. No published table of Hodges &
Ormiston's problem (NASA TN D-8192) could be opened (the validation chapter lists what was searched), so the
reference values here are the model's own limits: the rigid flap–lag blade it reduces to, the rotating beam's flap
and lag frequencies (rotorflutter.structure.rotating, itself checked against Wright et al. 1982), the uniform rod's
torsion frequency, and the work the Coriolis pair does (none)."""
from dataclasses import replace

import numpy as np
import pytest

from rotorflutter.studies import elastic_flap_lag as el
from rotorflutter.studies import flap_lag_torsion as flt
from rotorflutter.studies import rigid_flap_lag as fl
from rotorflutter.structure.rotating import rotating_bending_frequencies, rotating_lag_frequencies

K1, K2 = el.stiffness_for_frequencies(1.15, 1.5)
STIFF = el.ElasticBlade(K1, K2, torsion_frequency=5.0)
SOFT = el.ElasticBlade(*el.stiffness_for_frequencies(1.15, 0.7), torsion_frequency=5.0)


@pytest.mark.parametrize("coupling", [0.0, 0.5, 1.0])
@pytest.mark.parametrize("theta0", [0.0, 0.12, 0.3])
def test_with_one_rigid_flap_and_lag_function_it_is_the_rigid_flap_lag_blade(coupling, theta0):
    rigid = fl.FlapLagBlade(flap_frequency=1.15, lag_frequency=1.5, coupling=coupling, lag_damper=0.03)
    r = el.roots(el.rigid_equivalent(rigid), theta0, modes=(1, 1, 0))
    assert np.allclose(np.sort_complex(r.roots), np.sort_complex(fl.roots(rigid, theta0).roots), atol=1e-12)
    assert r.trim.tip_flap == pytest.approx(fl.trim(rigid, theta0).coning, abs=1e-13)
    assert r.trim.tip_lag == pytest.approx(fl.trim(rigid, theta0).lag, abs=1e-13)


def test_a_stiff_elastic_blade_on_root_springs_tends_to_the_rigid_blade():
    rigid = fl.FlapLagBlade(flap_frequency=1.15, lag_frequency=1.1, lock=5.0)
    reference = fl.roots(rigid, 0.25).roots
    reference = np.sort_complex(reference[reference.imag > 0])
    assert reference.real.max() > 0  # R = 0 and ν_ζ near ν_β: the rigid blade's flap–lag instability
    error = []
    for stiffness in (1e2, 1e4):  # EI over m L⁴ Ω²: the elastic modes far above the root-spring ones
        r = el.roots(replace(el.rigid_equivalent(rigid), flap_stiffness=stiffness, lag_stiffness=stiffness), 0.25,
                     modes=(4, 4, 0))
        low = np.sort_complex(r.roots[(r.roots.imag > 0) & (r.roots.imag < 2)])
        error.append(np.abs(low - reference).max())
    # the error is the elastic blade's share of the root-to-tip compliance, L/(3EI) against the hub spring's 1/k
    share = (1 / 3e4) / (1 / 3e4 + 3 / (rigid.flap_frequency ** 2 - 1))
    assert error[1] < 2 * share and 50 < error[0] / error[1] < 200


def test_in_vacuum_at_zero_pitch_the_frequencies_are_the_rotating_beams():
    blade = replace(STIFF, lock=0.0)
    r = el.roots(blade, 0.0, modes=(12, 12, 3))  # stiffness_for_frequencies' 12 Ritz functions
    lam_f, lam_l = 1 / np.sqrt(K1), 1 / np.sqrt(K2)
    by_part = {p: sorted(r.roots[i].imag for i in range(len(r.roots)) if r.roots[i].imag > 0 and r.part(i) == p)
               for p in el.PARTS}
    flap = rotating_bending_frequencies("cantilever", 3, lam_f, n_basis=12) / lam_f
    lag = rotating_lag_frequencies("cantilever", 3, lam_l, n_basis=12) / lam_l
    assert np.allclose(by_part["flap"][:3], flap, rtol=1e-10)
    assert np.allclose(by_part["lag"][:3], lag, rtol=1e-10)
    assert by_part["flap"][0] == pytest.approx(1.15, rel=1e-9) and by_part["lag"][0] == pytest.approx(1.5, rel=1e-9)
    # the uniform rod's torsion modes ν² = 1 + (2n − 1)²(ν_φ² − 1) with the propeller moment
    assert np.allclose(by_part["torsion"], np.sqrt(1 + np.array([1, 9, 25]) * (5.0 ** 2 - 1)), rtol=1e-12)
    assert np.allclose(r.roots.real, 0.0, atol=1e-12)


def test_a_hinged_blades_rigid_lag_mode_has_only_the_offsets_stiffness():
    e = 0.06
    blade = el.ElasticBlade(0.01, 0.05, root="hinged", offset=e, lock=0.0)
    r = el.roots(blade, 0.0, modes=(3, 3, 0))
    lag = min(r.roots[i].imag for i in range(len(r.roots)) if r.roots[i].imag > 0 and r.part(i) == "lag")
    lam = 1 / np.sqrt(0.05)
    assert lag == pytest.approx(rotating_lag_frequencies("hinged", 1, lam, e, n_basis=2, include_rigid=True)[0] / lam,
                                rel=1e-10)
    assert lag == pytest.approx(np.sqrt(1.5 * e), rel=2e-3)  # the rigid blade's √(3e/2), lowered by the coupling


@pytest.mark.parametrize("theta0", [0.1, 0.3])
def test_the_coriolis_pair_does_no_work(theta0):
    model = el._Model(replace(STIFF, lock=0.0), theta0, (4, 4, 2))
    trim = el._Model(STIFF, theta0, (4, 4, 2)).trim()  # a real coning, imposed on the blade in vacuum
    m, c, k = model.matrices(trim)
    assert np.abs(trim.flap).max() > 0.01
    assert np.allclose(c, -c.T, atol=1e-14) and np.abs(c).max() > 0.01
    n = m.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])
    assert np.allclose(np.linalg.eigvals(a).real, 0.0, atol=1e-9)


def test_the_roots_sum_to_minus_the_damping_trace():
    for theta0 in (0.05, 0.25):
        model = el._Model(SOFT, theta0, (3, 3, 2))
        m, c, _ = model.matrices(model.trim())
        assert el.roots(SOFT, theta0, (3, 3, 2)).roots.sum().real == pytest.approx(-np.trace(np.linalg.solve(m, c)),
                                                                                     rel=1e-10)


def test_without_drag_at_zero_pitch_the_lag_modes_are_undamped_and_the_flap_modes_are_not():
    r = el.roots(replace(STIFF, drag=0.0, torsion_frequency=None), 0.0, (4, 4, 0))
    for i, s in enumerate(r.roots):
        if r.part(i) == "lag":
            assert abs(s.real) < 1e-12
        else:
            assert s.real < -0.1


def test_the_trim_balances_thrust_with_momentum_and_twists_the_blade_nose_down():
    r = el.roots(STIFF, 0.2, (4, 4, 3))
    assert r.trim.tip_flap > 0 and r.trim.tip_lag > 0 and r.trim.tip_twist < 0  # cones up, lags, propeller moment
    # without twist the inflow is the rigid blade's momentum value
    flat = el.roots(replace(STIFF, torsion_frequency=None), 0.2, (4, 4, 0))
    assert flat.trim.inflow == pytest.approx(fl.inflow_ratio(0.2, 0.1, 2 * np.pi), rel=1e-12)
    # a torsionally stiffer blade twists less
    stiffer = el.roots(replace(STIFF, torsion_frequency=10.0), 0.2, (4, 4, 3))
    assert 0 > stiffer.trim.tip_twist > r.trim.tip_twist


def test_the_lag_damping_is_converged_in_modes():
    for blade in (STIFF, SOFT):
        for theta0 in (0.1, 0.2):
            a = el.lag_damping_ratio(blade, theta0, (5, 5, 3))
            b = el.lag_damping_ratio(blade, theta0, (7, 7, 4))
            assert abs(a - b) < 2e-4 * max(1.0, abs(b) / 0.01)


def test_the_lag_branch_is_followed_where_its_energy_turns_to_flap():
    thetas = np.linspace(0.0, 0.32, 17)
    branch, shares = flt.lag_branch(STIFF, thetas, (4, 4, 2))
    assert shares[0, 1] > 0.99 and shares[-1, 0] > 0.5  # starts as lag, ends mostly flap
    assert np.all(np.abs(np.diff(branch)) < 0.05)  # a continuous branch
    assert branch[0].imag == pytest.approx(1.5, rel=1e-3)


def test_from_blade_builds_the_uh60a_with_its_own_lag_and_torsion():
    from rotorflutter.io.bladefile import load_blade
    from rotorflutter.studies.lag_modes import lag_frequencies

    blade = load_blade("parameters/uh60a.yaml")
    eb = flt.from_blade(blade)
    assert eb.root == "hinged" and eb.torsion_frequency == pytest.approx(4.99, abs=0.01)
    r = el.roots(replace(eb, lock=0.0), 0.0, (4, 4, 2))
    lag = sorted(r.roots[i].imag for i in range(len(r.roots)) if r.roots[i].imag > 0 and r.part(i) == "lag")
    expected = lag_frequencies(blade, 2)
    assert lag[0] == pytest.approx(expected["rigid"], rel=1e-6)
    assert lag[1] == pytest.approx(expected["elastic"][0], rel=1e-4)
    with pytest.raises(ValueError, match="lag_stiffness is not given"):
        flt.from_blade(replace(blade, lag_stiffness=None))


def test_bad_parameters_get_one_line_errors():
    with pytest.raises(ValueError, match="torsion_frequency must be above 1"):
        el.ElasticBlade(K1, K2, torsion_frequency=0.5)
    with pytest.raises(ValueError, match="need a hinged root"):
        el.ElasticBlade(K1, K2, lag_damper=0.1)
    with pytest.raises(ValueError, match="exceeds"):
        el.stiffness_for_frequencies(0.9, 1.5)
    with pytest.raises(ValueError, match="start at 0"):
        flt.lag_branch(STIFF, [0.1, 0.2])
