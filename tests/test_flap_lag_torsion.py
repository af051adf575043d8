"""rotorflutter.studies.flap_lag_torsion and its sentences (rotorflutter.book.report.flap_lag_torsion_findings):
the critical collective against the rigid flap–lag blade's (the reduction the validation chapter checks), the
labels, and every sentence on results it was not written for."""
import math

import numpy as np
import pytest

from rotorflutter.book.report import flap_lag_torsion_findings as fd
from rotorflutter.studies import elastic_flap_lag as el
from rotorflutter.studies import flap_lag_torsion as flt
from rotorflutter.studies import rigid_flap_lag as fl


def test_the_critical_collective_of_the_rigid_reduction_is_the_rigid_blades():
    rigid = fl.FlapLagBlade(flap_frequency=1.15, lag_frequency=1.1, lock=5.0)
    want = fl.critical_collective(rigid, 0.4, points=41, tolerance=1e-6)
    got = flt.critical_collective(el.rigid_equivalent(rigid), 0.4, (1, 1, 0), points=41, tolerance=1e-6)
    assert want is not None and got["theta"] == pytest.approx(want, abs=2e-6)
    assert got["root"].real > 0 and got["label"].startswith(("f0", "l0"))
    # just below it every root decays, just above one grows
    assert el.roots(el.rigid_equivalent(rigid), got["theta"] - 1e-4, (1, 1, 0)).growth < 0
    assert el.roots(el.rigid_equivalent(rigid), got["theta"] + 1e-4, (1, 1, 0)).growth > 0


def test_a_stable_blade_has_no_critical_collective_and_one_unstable_at_zero_pitch_is_caught(monkeypatch):
    rigid = fl.FlapLagBlade(flap_frequency=1.15, lag_frequency=1.5, lock=5.0, coupling=1.0)
    assert flt.critical_collective(el.rigid_equivalent(rigid), 0.4, (1, 1, 0), points=11) is None
    real = flt.roots

    def growing(blade, theta, modes):  # every root shifted right: unstable from zero pitch on
        r = real(blade, theta, modes)
        return el.ElasticRoots(r.theta0, r.roots + 1.0, r.shares, r.trim)
    monkeypatch.setattr(flt, "roots", growing)
    c = flt.critical_collective(el.rigid_equivalent(rigid), 0.4, (1, 1, 0), points=11)
    assert c["theta"] == 0.0 and c["root"].real > 0


@pytest.mark.parametrize("root, first", [("hinged", ("f0", "l0")), ("cantilever", ("f1", "l1"))])
def test_labels_name_the_dominant_part_ranked_by_frequency(root, first):
    blade = el.ElasticBlade(0.02, 0.2, torsion_frequency=5.0, root=root, lock=0.0,
                            root_springs=(0.2, 0.5) if root == "hinged" else (0.0, 0.0))
    r = el.roots(blade, 0.0, (3, 3, 2))
    lab = flt.labels(r, root == "hinged")
    upper = [i for i in np.argsort(r.roots.imag) if r.roots[i].imag > 0]
    flap = [lab[i] for i in upper if r.part(i) == "flap"]
    lag = [lab[i] for i in upper if r.part(i) == "lag"]
    tors = [lab[i] for i in upper if r.part(i) == "torsion"]
    assert flap[0] == first[0] and lag[0] == first[1] and tors == ["F1", "F2"]
    for i, s in enumerate(r.roots):  # a conjugate pair shares its label
        j = int(np.argmin(np.abs(r.roots - s.conjugate())))
        assert lab[i] == lab[j]


def test_the_reduced_frequency_is_omega_b_over_u():
    b = el.ElasticBlade(0.02, 0.2, chord=0.08, offset=0.05)
    assert flt.reduced_frequency(b, 4.0) == pytest.approx(4.0 * 0.08 / (2 * 0.8))


def _c(theta_deg, label="l2", freq=9.3, shares=(0.02, 0.97, 0.01)):
    return {"theta": math.radians(theta_deg), "root": complex(1e-4, freq), "label": label, "shares": np.array(shares),
            "part": "lag"}


def test_the_table_and_its_sentence_say_what_each_configuration_does():
    theta_max = math.radians(20)
    rows = [("ν_ζ = 0.7/rev", "rigid torsion", [None, None]),
            ("ν_ζ = 1.5/rev", "ν_φ = 5/rev", [_c(8.2), _c(8.4)]),
            ("ν_ζ = 1.5/rev", "ν_φ = 10/rev", [None, _c(12.7, "l5", 82.0)]),
            ("ν_ζ = 1.1/rev", "rigid torsion", [_c(3.0), None]),
            ("ν_ζ = 1.2/rev", "rigid torsion", [_c(0.0, "f1 (real)", 0.0), _c(0.0, "f1 (real)", 0.0)])]
    table = fd.critical_table(rows, [(3, 3, 2), (5, 5, 3)], theta_max)
    assert table.count("\n") == 6 and "8.40° (l2, 9.30/rev)" in table and "stable to 20°" in table
    assert "unstable at zero pitch (f1 (real), divergence)" in table
    text = fd.study_sentence(rows, theta_max)
    assert "no root of any kind grows for the blade with ν_ζ = 0.7/rev and rigid torsion" in text
    assert "8.40° through l2 at 9.30/rev (converged in the functions)" in text
    assert "through l5 at 82.00/rev (not converged in the functions)" in text
    assert "is stable with the most functions, but not with fewer (3.00° (l2, 9.30/rev)): not converged" in text
    assert "is unstable already at zero pitch, by divergence of f1 (real) (converged" in text
    assert "np." not in text and ".." not in text


def test_agreement_needs_the_same_root_and_a_close_collective():
    assert fd.agree(None, None) and not fd.agree(None, _c(5.0)) and not fd.agree(_c(5.0), None)
    assert fd.agree(_c(8.2), _c(8.4)) and not fd.agree(_c(8.0), _c(8.6))
    assert not fd.agree(_c(8.4, "l1"), _c(8.4, "l2"))


def test_the_lag_effect_sentence_covers_every_case():
    t = math.radians(20)
    assert fd.lag_effect_sentence(None, None, t, "X") == \
        "With and without its lag degrees of freedom, the X is stable in hover up to θ₀ = 20°."
    s = fd.lag_effect_sentence(_c(8.4), None, t, "X")
    assert s.startswith("With its lag degrees of freedom the X first loses stability at θ₀ = 8.40° through l2")
    assert s.endswith("it is stable in hover up to θ₀ = 20°.")
    s = fd.lag_effect_sentence(None, _c(0.0, "F1", 5.0), t, "X")
    assert "X is stable in hover up to θ₀ = 20°; without them" in s and "is unstable already at zero pitch" in s


@pytest.mark.parametrize("coupling", [0.3, 0.8])
def test_hub_and_blade_keeps_the_frequencies_and_splits_the_compliance(coupling):
    b = flt.hub_and_blade(1.15, 1.5, coupling, functions=5)
    r = el.roots(el.ElasticBlade(**{**b.__dict__, "lock": 0.0}), 0.0, (5, 5, 0))
    first = {p: min(s.imag for i, s in enumerate(r.roots) if s.imag > 0 and r.part(i) == p) for p in ("flap", "lag")}
    assert first["flap"] == pytest.approx(1.15, rel=1e-9) and first["lag"] == pytest.approx(1.5, rel=1e-9)
    for ei, k in zip((b.flap_stiffness, b.lag_stiffness), b.root_springs):  # R = (1/(3EI)) / (1/(3EI) + 1/k̄), k̄ = k/3
        assert (1 / (3 * ei)) / (1 / (3 * ei) + 3 / k) == pytest.approx(coupling, rel=1e-12)


def test_hub_and_blade_tends_to_its_limits():
    cantilever = flt.hub_and_blade(1.15, 1.5, 1.0)
    assert cantilever.root == "cantilever" and (cantilever.flap_stiffness, cantilever.lag_stiffness) == \
        pytest.approx(el.stiffness_for_frequencies(1.15, 1.5))
    near = flt.hub_and_blade(1.15, 1.5, 0.995)  # nearly all in the blade: the cantilever's stiffness
    assert near.flap_stiffness == pytest.approx(cantilever.flap_stiffness, rel=0.05)
    rigid_like = flt.hub_and_blade(1.15, 1.5, 1e-4)  # nearly all in the hub: the rigid blade's springs
    assert rigid_like.root_springs == pytest.approx((1.15 ** 2 - 1, 1.5 ** 2), rel=2e-3)
    with pytest.raises(ValueError, match="coupling R must be above 0"):
        flt.hub_and_blade(1.15, 1.5, 0.0)


def test_the_forward_sentence_says_whether_the_answer_is_converged():
    s = fd.forward_sentence("the X", 8.0, [], [], 0.4, more=[(0.136, None)], more_sets=(7, 7, 4))
    assert s == ("At θ₀ = 8.0° the X is stable up to μ = 0.4 with its lag, and stable up to μ = 0.4 without it (flap "
                 "and torsion only); with 7+7+4 functions it is unstable from μ = 0.136 up to μ = 0.4 with its lag, so "
                 "that answer is not converged in the functions.")
    s = fd.forward_sentence("the X", 6.0, [(0.0, 0.21)], [(0.3, None)], 0.4, more=[(0.0, 0.215)], more_sets=(5, 5, 3))
    assert "is unstable already in hover to μ = 0.210 with its lag" in s and "unstable from μ = 0.300 up to μ = 0.4" in s
    assert s.endswith("with 5+5+3 functions the answer with lag is the same.")


def test_a_trim_beyond_moderate_deflections_is_refused_and_bounds_the_search():
    # a soft lag spring at the rotor centre: the drag swings the blade far back as the collective rises
    soft = el.ElasticBlade(0.0007, 0.02, torsion_frequency=4.0, torsion_inertia=0.01, chord=0.05, lock=7.0,
                           root="hinged", root_springs=(0.0, 0.02))
    with pytest.raises(el.TrimLimitError, match="beyond the moderate deflections"):
        el.roots(soft, math.radians(20), (3, 3, 2))
    limit = flt.valid_collective(soft, math.radians(20), (3, 3, 2), points=11)
    assert 0 < limit < math.radians(20)
    el.roots(soft, limit, (3, 3, 2))  # just inside: a trim
    c = flt.critical_collective(soft, math.radians(20), (3, 3, 2), points=11)
    assert c is None or c["theta"] is None or c["theta"] <= limit
    if c is not None and c["theta"] is None:
        assert fd.critical_cell(c, math.radians(20)) == f"stable to {math.degrees(limit):.1f}° (the trim's limit)"
    cell = fd.critical_cell({"theta": None, "limit": math.radians(12.34)}, math.radians(20))
    assert cell == "stable to 12.3° (the trim's limit)"
    text = fd.lag_effect_sentence({"theta": None, "limit": math.radians(12.34)}, None, math.radians(20), "X")
    assert "stable in hover up to θ₀ = 12.3°, where its trim leaves the moderate deflections" in text


def test_the_summary_sentence_states_only_a_converged_answer(monkeypatch):
    t = math.radians(20)
    same = {"with_lag": [_c(8.2), _c(8.3)], "without_lag": [None, None], "sets": [(5, 5, 3), (7, 7, 4)],
            "theta_max": t}
    s = fd.summary_lag_sentence(same, "X")
    assert s.startswith("With its lag degrees of freedom the X first loses stability at θ₀ = 8.20°")
    assert s.endswith("Both are the same with 7+7+4 functions.")
    differ = {**same, "with_lag": [None, _c(12.7, "l5", 82.0)]}
    assert "changes with the number of Ritz functions (checked with 7+7+4)" in fd.summary_lag_sentence(differ, "X")
    assert fd.summary_lag_sentence({"reason": "lag_stiffness is not given"}, "X") == \
        "The elastic flap–lag–torsion model has nothing to say about the X: lag_stiffness is not given."
    import rotorflutter as rf

    goland = rf.load_blade("parameters/goland_wing.yaml")
    assert "lag_stiffness is not given" in flt.hover_lag_effect(goland)["reason"]
