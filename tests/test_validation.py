"""Verification and validation: every row of tests/data/benchmarks.yaml against the kernel.

The rows are built by :mod:`rotorflutter.book.validation` (the book's validation chapter renders the same rows); the
tests here assert them layer by layer, then check the rotating-beam solver, the Goland wing and the listing's
model beyond the tables.
"""
from __future__ import annotations

import functools
import warnings
from pathlib import Path

import numpy as np
import pytest
import yaml
from collocation import beam_frequencies, chebyshev

from rotorflutter import beam_roots, load_blade, sweep
from rotorflutter.book import validation
from rotorflutter.book.validation import _goland_point, _thesis_sweep
from rotorflutter.structure.rotating import (
    rigid_flap_frequency,
    ritz_matrices,
    rotating_bending_frequencies,
    southwell_first_order,
)
from rotorflutter.studies import CompressibilityLimitWarning, UnrealizableSectionWarning

ROOT = Path(__file__).resolve().parents[1]
BENCHMARKS = ROOT / "tests" / "data" / "benchmarks.yaml"
FT = 0.3048


@functools.lru_cache(maxsize=None)
def _benchmarks() -> dict:
    return yaml.safe_load(BENCHMARKS.read_text())


@pytest.mark.parametrize("layer", [name for name, _ in validation.LAYERS])
def test_benchmark_rows(layer):
    """Every row of the layer within its tolerance (or, for a documented drift, still outside it); all failing rows
    of the layer are reported at once. The layers are named without computing anything at collection."""
    rows = validation.layer_rows(_benchmarks(), layer)
    assert rows, layer
    bad = []
    for r in rows:
        what = (f"{r['case']}: kernel {r['kernel']:.8g} vs {r['published']:.8g} ({r['source']}), "
                f"{r['error_kind']} error {r['error']:.3g}, tolerance {r['tolerance']:.3g} ({r['tolerance_reason']})")
        if r["expected"] == "pass" and not r["passed"]:
            bad.append(what)
        elif r["expected"] != "pass" and r["passed"]:  # a documented drift must still be outside its tolerance
            bad.append("now within tolerance, update southwell_valid_up_to: " + what)
    assert bad == [], "\n".join(bad)


def test_the_layers_give_the_whole_table_in_order():
    from rotorflutter.book.validation import _row

    r = _row("x", "y", 1.05, 1.0, "s", 0.1, "r")
    assert r["passed"] and r["ok"] and r["error_kind"] == "rel" and abs(r["error"] - 0.05) < 1e-12
    r = _row("x", "y", 1.5, 1.0, "s", 0.1, "r", absolute=True, expected="exceeds")
    assert not r["passed"] and r["ok"] and r["error_kind"] == "abs"
    names = [name for name, _ in validation.LAYERS]
    assert len(set(names)) == len(names) == 11 and names[-2:] == ["flap–lag", "flap–lag–torsion"]


# -- rotating-beam solver: verification beyond the tables ---------------------------------
@pytest.mark.parametrize("root", ["cantilever", "hinged"])
def test_ritz_at_rest_is_beta_squared(root):
    np.testing.assert_allclose(rotating_bending_frequencies(root, 6, 0.0), beam_roots(root, 6) ** 2, rtol=1e-12)


@pytest.mark.parametrize("root", ["cantilever", "hinged"])
def test_basis_orthogonal_and_stiffness_diagonal(root):
    """M off-diagonals vanish (the shapes are the beam's eigenfunctions), so K = diag((βL)⁴ M_ii)
    is exact; checked against ∫φ''² from a finite difference of the shapes' slopes."""
    from rotorflutter.structure.modes import bending_shape

    M, K, _ = ritz_matrices(root, 0.0, 8)
    assert np.max(np.abs(M - np.diag(np.diag(M)))) < 1e-10 * np.max(np.diag(M))
    x, w = np.polynomial.legendre.leggauss(400)
    x, w = 0.5 * (x + 1), 0.5 * w
    h = 1e-5
    for j, bt in enumerate(beam_roots(root, 4)):
        d2 = (bending_shape(root, bt, x + h, 1) - bending_shape(root, bt, x - h, 1)) / (2 * h)
        jj = j + (1 if root == "hinged" else 0)
        assert np.sum(w * d2**2) == pytest.approx(K[jj, jj], rel=1e-6)


@pytest.mark.parametrize("root,offset", [("cantilever", 0.0), ("cantilever", 1.0), ("hinged", 0.0), ("hinged", 0.1)])
def test_ritz_converges_with_basis_size(root, offset):
    """12 functions against 30 up to λ = 12, monotone from above: hinged 1e-8; cantilever 2e-5
    (e = 0) and 1e-4 (e = 1), slower because every clamped basis function has φ⁗(0) = 0
    while the rotating solution has w⁗(0) = λ²τ(0)w''(0) ≠ 0."""
    for lam in (1.0, 4.0, 12.0):
        f12 = rotating_bending_frequencies(root, 3, lam, offset, 12)
        f20 = rotating_bending_frequencies(root, 3, lam, offset, 20)
        f30 = rotating_bending_frequencies(root, 3, lam, offset, 30)
        assert np.all(f12 >= f20 * (1 - 1e-10)) and np.all(f20 >= f30 * (1 - 1e-10))
        np.testing.assert_allclose(f12, f30, rtol={0.0: 2e-5, 1.0: 1e-4}[offset] if root == "cantilever" else 1e-8)


def _collocation(root, lam, e, n=60):
    """Independent check: Chebyshev collocation of w'''' − λ²(τ w')' = ω̄² w (tests only)."""
    x, D = chebyshev(n)
    D2, D3 = D @ D, D @ D @ D
    A = D3 @ D - lam**2 * (np.diag(0.5 * (1 - x**2) + e * (1 - x)) @ D2 + np.diag(-x - e) @ D)
    return beam_frequencies(A, np.eye(n + 1), D, root)


@pytest.mark.parametrize("root,offset", [("cantilever", 0.0), ("cantilever", 0.5), ("hinged", 0.0), ("hinged", 0.1)])
def test_ritz_matches_independent_collocation(root, offset):
    for lam in (3.0, 12.0):
        hinged = root == "hinged"
        ritz = rotating_bending_frequencies(root, 3, lam, offset, 30, include_rigid=hinged)
        col = _collocation(root, lam, offset)
        np.testing.assert_allclose(ritz, col[: len(ritz)], rtol=2e-6)


@pytest.mark.parametrize("offset", [0.0, 0.05, 0.3])
def test_hinged_rigid_flapping_mode(offset):
    """e = 0: φ = x is an exact mode, ω̄ = λ. e > 0: the centrifugal stiffness couples φ = x to
    the elastic modes, the first flap frequency falls slightly below the rigid λ√(1 + 3e/2)."""
    for lam in (0.5, 3.0, 10.0):
        f = rotating_bending_frequencies("hinged", 2, lam, offset, include_rigid=True)[0]
        rigid = rigid_flap_frequency(lam, offset)
        if offset == 0.0:
            assert f == pytest.approx(rigid, rel=1e-12)
        else:
            assert rigid * (1 - 2e-3) < f < rigid


@pytest.mark.parametrize("root", ["cantilever", "hinged"])
def test_southwell_is_upper_bound_and_drifts(root):
    """First elastic mode: first-order Southwell ≥ Ritz (Rayleigh's principle; for the hinged
    root because φ1 is orthogonal to the exact rigid mode at e = 0) and the gap grows with λ.
    Higher modes have no such bound (the cantilever's 2nd mode at λ = 1 is 2e-7 below)."""
    gaps = []
    for lam in (1.0, 3.0, 6.0, 12.0):
        ritz = rotating_bending_frequencies(root, 1, lam, 0.0, 24)
        sw = southwell_first_order(root, 1, lam)
        assert sw[0] >= ritz[0] * (1 - 1e-12)
        gaps.append((sw[0] - ritz[0]) / ritz[0])
    assert np.all(np.diff(gaps) > 0)


# -- flutter: convergence and invariances beyond the table rows ---------------------------
def test_goland_unchanged_beyond_mode_convergence():
    """Requesting more modes than needed must not move the flutter point (8+8 vs 10+10)."""
    a, b = _goland_point("8+8", 400), _goland_point("10+10", 400)
    assert a.mode == b.mode == "F1"
    assert b.tip_speed_ft_s == pytest.approx(a.tip_speed_ft_s, rel=1e-6)
    assert b.frequency_rad_s == pytest.approx(a.frequency_rad_s, rel=1e-6)


@pytest.mark.parametrize("fidelity, model", [("thesis", "listing"), ("corrected", "listing"), ("corrected", "full")])
def test_scaling_scales_whole_vg_diagram(fidelity, model):
    """EI, GJ × s², Ω × s: uncoupled and coupled frequencies × s, damping unchanged (the whole
    V-g diagram is compared). With compressibility (full model) the speed of sound × s keeps every
    strip's Mach number, and the similarity is exact again."""
    s = 1.3
    a = load_blade(ROOT / "parameters" / "uh60a.yaml")
    b = a.with_(flap_stiffness=a.flap_stiffness * s**2, torsional_stiffness=a.torsional_stiffness * s**2,
                rotor_speed=a.rotor_speed * s, speed_of_sound=a.speed_of_sound * s)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UnrealizableSectionWarning)
        warnings.simplefilter("ignore", CompressibilityLimitWarning)
        kw = dict(fidelity=fidelity, cg_chord_percent=75, method="k", modes=3, model=model)
        ra = sweep(a, **kw)
        rb = sweep(b, **kw, speed_range_ft_s=(s, 901 * s))
    np.testing.assert_allclose(rb.tip_mach, ra.tip_mach, rtol=1e-12)
    np.testing.assert_allclose(rb.uncoupled_frequency_rad_s, s * ra.uncoupled_frequency_rad_s, rtol=1e-12)
    np.testing.assert_allclose(rb.frequency_rad_s, s * ra.frequency_rad_s, rtol=1e-9)
    np.testing.assert_allclose(rb.damping, ra.damping, rtol=1e-8, atol=1e-10)
    np.testing.assert_allclose(rb.reduced_frequency, ra.reduced_frequency, rtol=1e-12)


def test_element_convergence_is_second_order():
    """Midpoint-rule strips: the Goland flutter-speed error falls ~4× per doubling (5…400)."""
    v = {p: _goland_point("4+4", p).tip_speed_ft_s for p in (25, 50, 100, 200, 400)}
    ref = v[400] + (v[400] - v[200]) / 3.0  # Richardson
    ratios = [(v[p] - ref) / (v[2 * p] - ref) for p in (25, 50, 100)]
    assert all(3.0 < r < 5.0 for r in ratios), ratios
    assert abs(_goland_point("4+4", 5).tip_speed_ft_s - ref) / ref < 5e-3


def test_thesis_model_is_ill_posed_with_two_torsion_modes():
    """Recorded finding: with I_alpha about the EA held fixed (thesis) the mass matrix is
    positive definite with one torsion mode at every CG, but indefinite for CG >= 50% chord
    once 2+2 or more modes are used; such sweeps are refused (no flutter points), and the
    crossing the listing's behaviour produces there is far outside the forward-flight range."""
    from rotorflutter.studies.notes import mass_definiteness
    from rotorflutter.studies.prepare import prepare, structure
    from rotorflutter.options import DEFAULTS
    from rotorflutter.blade import chord_percent_to_cg_offset

    a = load_blade(ROOT / "parameters" / "uh60a.yaml")
    for modes, cg, positive in [("2+1", 90, True), ("4+1", 90, True), ("2+2", 45, True), ("2+2", 50, False),
                                ("3+2", 75, False), ("4+4", 60, False)]:
        prep = prepare(a, **{**DEFAULTS, "fidelity": "thesis", "modes": modes})
        M = structure(prep, chord_percent_to_cg_offset(cg, a.elastic_axis)).M
        assert (mass_definiteness(M) > 0) == positive, (modes, cg)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        refused = _thesis_sweep(a, modes="4+4")
        listing_like = _thesis_sweep(a, modes="4+4", ill_posed="solve")
    assert refused.ill_posed and refused.flutter == [] and any("ill-posed" in n for n in refused.notes)
    f = listing_like.first_flutter()
    # the k-method's recovered speed of that crossing is low, but the crossing's own
    # frequency puts its local flow far beyond forward flight
    assert f.frequency_rad_s > 400 and f.forward_speed_kt < 100

def test_the_flapping_blade_in_forward_flight_meets_the_published_boundary():
    """Wilde, Bramwell & Summerscales (ARC C.P. 877, 1966): "unstable at about μ = 2.3" — the |u_T| rigid flap
    equation over Lock numbers 6–12 (the report's is not known), within 0.1; and the hover exponents −γ/16."""
    rows = validation._forward_flight(_benchmarks())
    assert len(rows) == 5 and all(r["passed"] and r["ok"] for r in rows)
    assert all(2.2 < r["kernel"] < 2.4 for r in rows[:4])
