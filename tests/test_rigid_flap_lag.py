"""rotorflutter.studies.rigid_flap_lag: the rigid flap–lag blade with root springs in hover (Ormiston & Hodges'
problem), checked against its closed-form limits (derived in the module): no published table of the problem could
be opened (the validation chapter lists what was searched), so every reference value here is derived."""
from dataclasses import replace

import numpy as np
import pytest

from rotorflutter import load_blade as rf_load
from rotorflutter.studies import rigid_flap_lag as fl

BLADE = fl.FlapLagBlade(flap_frequency=1.15, lag_frequency=1.5, lock=5.0, solidity=0.1, drag=0.01)


def test_at_zero_pitch_flap_and_lag_decouple_with_their_closed_form_damping():
    r = fl.roots(BLADE, 0.0)
    g, nb, nz, delta = BLADE.lock, BLADE.flap_frequency, BLADE.lag_frequency, BLADE.drag / BLADE.lift_slope
    assert r.flap_root == pytest.approx(complex(-g / 16, np.sqrt(nb ** 2 - (g / 16) ** 2)), rel=1e-12)
    lag = r.lag_root
    assert lag.real == pytest.approx(-g * delta / 8, rel=1e-12)
    assert abs(lag) == pytest.approx(nz, rel=1e-6)
    assert fl.lag_damping_ratio(BLADE, 0.0) == pytest.approx(g * BLADE.drag / (8 * BLADE.lift_slope * nz), rel=1e-6)
    assert set(np.round(r.lag_share, 12)) == {0.0, 1.0}  # each root all flap or all lag


def test_the_flap_root_is_the_rigid_flapping_blades_in_hover():
    from rotorflutter.studies import rigid_flap

    r = fl.roots(replace(BLADE, coupling=0.0), 0.0)
    eta = rigid_flap.exponents(BLADE.lock, 0.0, BLADE.flap_frequency)  # its Floquet exponents at μ = 0
    assert max(eta.real) == pytest.approx(r.flap_root.real, abs=1e-8)
    # a Floquet exponent's frequency is known modulo 1/rev
    assert min(abs((e.imag - r.flap_root.imag + 0.5) % 1.0 - 0.5) for e in eta) < 1e-8


@pytest.mark.parametrize("coning", [0.0, 0.05, 0.2])
def test_in_vacuum_the_coriolis_pair_does_no_work(coning):
    vac = replace(BLADE, lock=0.0)
    for theta in (0.0, 0.2):
        r = fl.roots(vac, theta, coning=coning)
        assert np.allclose(r.roots.real, 0.0, atol=1e-12)  # gyroscopic: every root on the imaginary axis
        c, _ = fl.matrices(vac, theta, coning=coning)
        assert np.allclose(c, -c.T)


def test_the_roots_sum_to_minus_the_damping_trace():
    for theta in (0.05, 0.2, 0.35):
        for R in (0.0, 0.4, 1.0):
            b = replace(BLADE, coupling=R)
            c, _ = fl.matrices(b, theta)
            assert fl.roots(b, theta).roots.sum().real == pytest.approx(-np.trace(c), rel=1e-10)


def test_the_springs_turn_with_the_pitch_only_as_far_as_the_blade_holds_them():
    d = np.diag([BLADE.flap_frequency ** 2 - 1, BLADE.lag_frequency ** 2])
    assert np.allclose(fl.structural_stiffness(replace(BLADE, coupling=0.0), 0.3), d)
    for R in (0.3, 1.0):
        k = fl.structural_stiffness(replace(BLADE, coupling=R), 0.3)
        assert np.allclose(k, k.T) and np.all(np.linalg.eigvalsh(k) > 0)
        assert np.allclose(fl.structural_stiffness(replace(BLADE, coupling=R), 0.0), d)
    k1 = fl.structural_stiffness(replace(BLADE, coupling=1.0), 0.3)
    assert np.allclose(np.sort(np.linalg.eigvalsh(k1)), np.sort(np.diag(d)))  # R = 1: the springs only turn
    c, s = np.cos(0.3), np.sin(0.3)
    assert k1[0, 1] == pytest.approx(c * s * (d[0, 0] - d[1, 1]))  # a stiff lag spring couples negatively


def test_the_trim_balances_thrust_and_moments():
    theta = 0.2
    tr = fl.trim(BLADE, theta)
    ct_blade = BLADE.solidity * BLADE.lift_slope / 2 * (theta / 3 - tr.inflow / 2)
    assert ct_blade == pytest.approx(2 * tr.inflow ** 2, rel=1e-12)  # momentum theory
    k = fl.stiffness(BLADE, theta)
    g8, delta = BLADE.lock / 8, BLADE.drag / BLADE.lift_slope
    lam = tr.inflow
    assert k @ [tr.coning, tr.lag] == pytest.approx([g8 * (theta - 4 * lam / 3),
                                                      g8 * (4 * theta * lam / 3 - 2 * lam ** 2 + delta)])
    assert tr.coning > 0 and tr.lag > 0  # the thrust cones the blade up, the drag lags it back


def test_the_boundary_is_a_lag_instability_near_matched_frequencies_when_the_hub_holds_the_flexibility():
    """R = 0: the instability needs ν_ζ near ν_β and a high collective; at θ₀ = 0 every root is damped."""
    nz = [0.7, 1.15, 1.6]
    crit = fl.stability_boundary(BLADE, nz, theta_max=0.6)
    assert crit[0] is None and crit[2] is None and crit[1] is not None and 0.1 < crit[1] < 0.6
    b = replace(BLADE, lag_frequency=1.15)
    above = fl.roots(b, crit[1] + 0.01)
    unstable = above.roots[np.argmax(above.roots.real)]
    i = int(np.argmax(above.roots.real))
    assert unstable.real > 0 and above.lag_share[i] > 0.3  # a root with a large lag share grows
    assert fl.roots(b, crit[1] - 0.01).growth < 0


@pytest.mark.parametrize("field, value, text", [("lag_frequency", 0.0, "lag_frequency must be above 0"),
                                                ("coupling", 1.5, "coupling must be from 0 to 1"),
                                                ("flap_frequency", 0.9, "flap_frequency must be at least 1"),
                                                ("lock", float("nan"), "lock must be 0 or more")])
def test_bad_parameters_are_refused_in_one_line(field, value, text):
    with pytest.raises(ValueError, match=text):
        replace(BLADE, **{field: value})


def test_a_hinge_without_a_flap_spring_cannot_share_flexibility():
    with pytest.raises(ValueError, match="needs a flap spring"):
        fl.FlapLagBlade(flap_frequency=1.0, coupling=0.5)
    assert fl.roots(fl.FlapLagBlade(flap_frequency=1.0), 0.1).growth < 0.5


def test_the_build_blades_nondimensional_parameters():
    import rotorflutter as rf

    bl = rf.uniform_idealisation(rf.load_blade(rf.find_blade_file("parameters/uh60a.yaml")))
    b = fl.from_blade(bl, 1.5)
    span = bl.radius - bl.hinge_offset
    assert b.lock == pytest.approx(bl.air_density * 2 * np.pi * bl.chord * span ** 4 / (bl.mass_per_length * span ** 3 / 3))
    assert b.flap_frequency ** 2 == pytest.approx(1 + 1.5 * bl.hinge_offset / span)
    assert b.solidity == pytest.approx((bl.blade_count or 4) * bl.chord / (np.pi * bl.radius))
    with pytest.raises(ValueError, match="needs a rotor"):
        fl.from_blade(bl.with_(rotor_speed=0.0), 1.5)


def test_the_boundary_sentence_names_each_couplings_unstable_range():
    from rotorflutter.book.report.flap_lag_findings import boundary_sentence

    nz = [0.8, 1.0, 1.2, 1.4]
    text = boundary_sentence(nz, {0.0: [None, 0.3, 0.25, None], 1.0: [None] * 4}, 0.6)
    assert text == ("With R = 0 the blade is unstable for ν_ζ from 1.00 to 1.20/rev, from θ₀ = 14.3° at lowest (at ν_ζ = "
                    "1.20/rev); with R = 1 the blade is stable at every lag frequency studied up to θ₀ = 34°.")


def test_couplings_stable_throughout_share_one_clause():
    from rotorflutter.book.report.flap_lag_findings import boundary_sentence

    text = boundary_sentence([1.0, 1.2], {0.0: [0.3, None], 0.5: [None, None], 1.0: [None, None]}, 0.6)
    assert text.endswith("with R = 0.5 and 1 the blade is stable at every lag frequency studied up to θ₀ = 34°.")


def test_an_offset_hinge_gives_the_lag_its_only_stiffness():
    import rotorflutter as rf

    bl = rf.load_blade(rf.find_blade_file("parameters/uh60a.yaml"))
    e, span = bl.hinge_offset, bl.radius - bl.hinge_offset
    nz = fl.hinged_lag_frequency(bl)
    assert nz ** 2 == pytest.approx(1.5 * e / span)
    assert nz ** 2 == pytest.approx(fl.from_blade(bl, 1.0).flap_frequency ** 2 - 1.0)  # flap's offset term, no 1/rev
    assert fl.hinged_lag_frequency(bl.with_(hinge_offset=0.0)) == 0.0


def test_the_lag_modes_are_the_flap_modes_of_the_lag_stiffness_less_the_rotation():
    import rotorflutter as rf
    from scipy.linalg import eigh

    from rotorflutter.structure.rotating import ritz_matrices, rotating_lag_frequencies
    from rotorflutter.studies.lag_modes import lag_frequencies

    lam, e = 4.0, 0.05
    M, K, G = ritz_matrices("hinged", e, 12)
    direct = np.sqrt(np.clip(eigh(K + lam ** 2 * G - lam ** 2 * M, M, eigvals_only=True), 0, None))
    assert rotating_lag_frequencies("hinged", 3, lam, e, include_rigid=True) == pytest.approx(direct[:4], rel=1e-10)
    assert rotating_lag_frequencies("hinged", 1, lam, e, include_rigid=True)[0] / lam == pytest.approx(
        np.sqrt(1.5 * e), rel=2e-3)  # the rigid lag's offset stiffness (the Ritz blade bends a little)
    assert rotating_lag_frequencies("hinged", 1, lam, 0.0, include_rigid=True)[0] == pytest.approx(0.0, abs=1e-6)
    bl = rf.load_blade(rf.find_blade_file("parameters/uh60a.yaml"))
    lm = lag_frequencies(bl, 2)
    assert lm["rigid"] == pytest.approx(fl.hinged_lag_frequency(bl), rel=1e-3) and lm["elastic"][0] > 1.0
    with pytest.raises(ValueError, match="lag_stiffness is not given"):
        lag_frequencies(bl.with_(lag_stiffness=None))


def test_the_modes_command_lists_the_lag_modes_in_vacuum_where_the_file_gives_a_lag_stiffness(capsys):
    import json

    from rotorflutter.cli import main

    assert main(["modes", "parameters/uh60a.yaml"]) == 0
    text = capsys.readouterr().out
    assert "lag modes in vacuum" in text and "[l0]" in text and "[l1]" in text
    assert main(["modes", "parameters/uh60a.yaml", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert set(d["lag_modes_in_vacuum_per_rev"]) == {"l0", "l1", "l2"}
    assert main(["modes", "parameters/goland_wing.yaml"]) == 0
    assert "lag modes" not in capsys.readouterr().out


def test_a_hingeless_blade_takes_its_first_rotating_flap_frequency_and_a_centre_hinge_none():
    import rotorflutter as rf

    bl = rf.uniform_idealisation(rf.load_blade(rf.find_blade_file("parameters/uh60a.yaml")))
    stiff = fl.from_blade(bl.with_(root="cantilever"), 1.5)
    assert 1.0 < stiff.flap_frequency < 1.5  # a hingeless blade's first flap mode, per rev
    centre = fl.from_blade(bl.with_(hinge_offset=0.0), 1.5)
    assert centre.flap_frequency == 1.0 and fl.hinged_lag_frequency(bl.with_(hinge_offset=0.0)) == 0.0


def test_a_lag_damper_adds_half_its_coefficient_to_the_lag_decay_at_zero_pitch():
    c = 0.04
    damped = replace(BLADE, lag_damper=c)
    delta = BLADE.drag / BLADE.lift_slope
    assert fl.roots(damped, 0.0).lag_root.real == pytest.approx(-(BLADE.lock * delta / 8 + c / 2), rel=1e-12)
    assert fl.roots(damped, 0.3).growth < fl.roots(BLADE, 0.3).growth + 1e-12
    with pytest.raises(ValueError, match="lag_damper must be 0 or more"):
        replace(BLADE, lag_damper=-0.1)


def test_the_blade_parameters_are_plain_floats_for_the_book():
    import rotorflutter as rf

    bl = rf.uniform_idealisation(rf.load_blade(rf.find_blade_file("parameters/uh60a.yaml")))
    b = fl.from_blade(bl, 1.0)
    assert all(type(getattr(b, k)) is float for k in ("flap_frequency", "lock", "solidity"))  # glued as text
    assert type(fl.hinged_lag_frequency(bl)) is float


def test_a_blade_files_own_lag_frequency():
    from rotorflutter.studies.lag_modes import lag_frequencies

    bl = rf_load("parameters/uh60a.yaml")
    assert fl.blade_lag_frequency(bl) == pytest.approx(fl.hinged_lag_frequency(bl), rel=1e-12)
    span = bl.radius - bl.hinge_offset
    ib_omega2 = bl.mass_per_length * span ** 3 / 3 * bl.rotor_speed ** 2
    sprung = bl.with_(lag_spring=0.1 * ib_omega2)
    assert fl.blade_lag_frequency(sprung) ** 2 == pytest.approx(fl.hinged_lag_frequency(bl) ** 2 + 0.1, rel=1e-12)
    stiff = bl.with_(root="cantilever")
    assert fl.blade_lag_frequency(stiff) == pytest.approx(lag_frequencies(stiff, 1)["elastic"][0], rel=1e-12)
    with pytest.raises(ValueError, match="lag hinge at the rotor centre needs a lag_spring"):
        fl.blade_lag_frequency(bl.with_(hinge_offset=0.0))
    with pytest.raises(ValueError, match="lag_stiffness is not given"):
        fl.blade_lag_frequency(stiff.with_(lag_stiffness=None))


def test_the_own_lag_sentence_reads_for_every_answer():
    from rotorflutter.book.report.flap_lag_findings import own_lag_sentence

    s = own_lag_sentence("X", 0.271, 0.0, 12.0, False, [], -0.0087, -0.31, 0.5)
    assert s.startswith("With its own lag (ν_ζ = 0.271/rev, no lag damper) at the chapter's collective, θ₀ = 12.0°")
    assert "stays stable up to μ = 0.5" in s and "without lag, is stable" in s
    s = own_lag_sentence("X", 1.0, 0.05, 8.0, True, [(0.031, 0.119), (0.4, None)], 0.01, -0.3, 0.5)
    assert "lag damper 0.050 I_bΩ) at its file's collective" in s
    assert "is unstable from μ = 0.031 to 0.119 and from μ = 0.400 up to 0.5." in s
