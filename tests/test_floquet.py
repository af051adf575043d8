"""Floquet analysis of the blade in forward flight (rotorflutter.solvers.periodic, solvers.floquet,
studies.floquet, studies.floquet_sweep) and of the classic rigid flapping blade (rotorflutter.rigid_flap).

Reference values and tolerances: tests/data/benchmarks.yaml, section ``floquet``.
"""
import json

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm as sp_expm

import rotorflutter as rf
from rotorflutter import rigid_flap as rfl
from rotorflutter.blade import chord_percent_to_cg_offset
from rotorflutter.results import KNOT
from rotorflutter.solvers import floquet as fq
from rotorflutter.solvers.periodic import periodic_matrix, periodic_matrix_reference, strip_speeds
from rotorflutter.studies.floquet import PeriodicBlade
from rotorflutter.studies.prepare import merged_options, prepare

from blade_generator import generate_blade, write_blade


@pytest.fixture(scope="module")
def default_blade(root):
    return rf.load_blade(str(root / "parameters" / "uh60a.yaml"))


def _periodic(blade, cg_percent, **options):
    prep = prepare(blade, **merged_options({"method": "p", "modes": "2+2", "elements": 20, **options}))
    return PeriodicBlade(prep, float(chord_percent_to_cg_offset(cg_percent, blade.elastic_axis)))


@pytest.fixture(scope="module")
def small(default_blade):
    return _periodic(default_blade, 30.0)


# -- the core ------------------------------------------------------------------------------------


def test_expm_matches_scipy():
    rng = np.random.default_rng(3)
    for scale in (1e-3, 0.4, 3.0, 40.0):
        A = rng.normal(size=(12, 12)) * scale
        assert np.allclose(fq.expm(A), sp_expm(A), rtol=1e-12, atol=1e-12 * np.abs(sp_expm(A)).max())


def test_frozen_azimuth_is_the_snapshot(small, benchmarks):
    """ψ = 90° frozen: the z-form's eigenvalues are the snapshot state space's (similarity transform)."""
    tol = benchmarks["floquet"]["frozen_snapshot"]["tolerance"]
    for kt in (5.0, 80.0, 160.0):
        v = kt * KNOT
        a = np.sort_complex(small.space.eigenvalues(v))
        b = np.sort_complex(small.frozen_eigenvalues(v, 0.5 * np.pi))
        assert np.max(np.abs(a - b)) <= tol * np.max(np.abs(a)) * 10


def test_hover_floquet_is_the_state_space(small, benchmarks):
    """V → 0: Φ(T) = exp(A T), so every exponent (modulo Ω) is a state-space eigenvalue."""
    tol = benchmarks["floquet"]["hover_limit"]["tolerance"]
    r = small.roots(0.0)
    ev = small.space.eigenvalues(0.0)
    for e, rep in zip(r.exponents, r.reported):
        if rep:
            d = np.min(np.abs(ev - e)) if e.imag else np.min(np.abs(ev - e.real))
            assert d <= tol * max(abs(e), 1.0) * 1e3  # the resolved frequency is the state space's own
    # the largest growth rate exactly
    assert r.sigma.max() == pytest.approx(ev.real.max(), abs=tol * np.abs(ev).max())


def test_fast_path_matches_reference(small):
    v = 120 * KNOT
    a, ka = small.monodromy(v, 24, "exponential", keep=True)
    b, kb = small.monodromy(v, 24, "reference", keep=True)
    assert np.allclose(a, b, rtol=1e-10, atol=1e-10 * np.abs(b).max())
    assert np.allclose(ka, kb, rtol=1e-10, atol=1e-10 * np.abs(kb).max())


def test_periodic_matrix_reference_with_reversed_flow(small):
    """Compiled and NumPy periodic matrices agree where some strips see reversed flow."""
    m, s = small.model, small.space
    shapes, kinds, d, b, a, _, pirho = m.strip
    V = 0.6 * small.omega * small.prep.blade.radius  # μ = 0.6: reversed flow inboard on the retreating blade
    U, beta, nU, nbeta = strip_speeds(small.U0, small.share(V), -1.0, s.left, s.right, s.frac, True, 340.0, 0.95)
    assert (U < 0).any() and (U > 0).any()
    args = (s.mt_inv, m.stiffness(V), pirho, shapes, kinds, d, b, a, U, beta, s.node_shapes, s.node_weights, s.node_b,
            s.node_a, nU, nbeta, s.lag_A, s.lag_b)
    assert np.allclose(periodic_matrix(*args), periodic_matrix_reference(*args), rtol=1e-12, atol=1e-9)


def test_reversed_flow_is_the_mirrored_airfoil(small):
    """A strip in reversed flow is the airfoil seen from its trailing edge: at a speed −U the steady aerodynamic
    stiffness of the twist equals that of the mirrored airfoil (elastic axis −a) at +U with the twist's sign flipped;
    the lift due to twist changes sign."""
    m, s = small.model, small.space
    shapes, kinds, d, b, a, _, pirho = m.strip
    n = m.n
    K = m.stiffness(0.0)

    def stiffness(U, a_):
        nU = (1 - s.frac) * U[s.left] + s.frac * U[s.right]
        one, none = np.ones_like(U), np.ones_like(nU)
        D = periodic_matrix_reference(s.mt_inv, K, pirho, shapes, kinds, d, b, a_, U, one, s.node_shapes,
                                      s.node_weights, s.node_b, np.full_like(nU, a_), nU, none, s.lag_A, s.lag_b)
        # steady: q̇ = 0, z = W → generalised stiffness of the air: −Mt (D_qq + D_qz · dz/dq) with z = B0 q
        Mt = np.linalg.inv(s.mt_inv)
        lam = -np.diag(D[2 * n:, 2 * n:])
        B0 = D[2 * n:, :n] / lam[:, None]
        return -Mt @ (D[n:2 * n, :n] + D[n:2 * n, 2 * n:] @ B0) - K

    U = np.full(shapes.shape[0], 150.0)
    rev = stiffness(-U, float(a))
    mir = stiffness(U, -float(a))
    S = np.diag(np.where(np.asarray(kinds) == 1, -1.0, 1.0))
    assert np.allclose(rev, S @ mir @ S, rtol=1e-10, atol=1e-8 * np.abs(mir).max())
    bend, tors = np.flatnonzero(kinds == 0)[0], np.flatnonzero(kinds == 1)[0]
    fwd = stiffness(U, float(a))
    assert np.sign(rev[bend, tors]) == -np.sign(fwd[bend, tors]) != 0  # lift due to twist reverses


def test_rk4_agrees_with_exponentials(small):
    """Two independent integrations of Φ(T) give the same largest growth rate."""
    V = 170 * KNOT
    a = small.max_growth(V, 48)
    P, _ = small.monodromy(V, small.rk4_steps(V, 2.0), "rk4")
    b = float(np.log(np.max(np.abs(np.linalg.eigvals(P)))) / small.period)
    assert a == pytest.approx(b, abs=1e-4 * max(1.0, abs(a)))


def test_converges_in_azimuth_steps(small):
    V = 170 * KNOT
    N = small.steps_needed(V, 0)
    a, b, c = (small.max_growth(V, k * N) for k in (1, 2, 4))
    assert abs(a - c) < 1e-4  # 1/s: well below any σ the book quotes
    assert abs(b - c) < abs(a - c) / 4  # and falling (fourth order: about 1/15)


# -- the rigid flapping blade ---------------------------------------------------------------------


def test_rigid_flap_hover_closed_form(benchmarks):
    c = benchmarks["floquet"]["rigid_flap"]
    g, nu = c["lock"], c["nu"]
    eta = rfl.exponents(g, 0.0, nu)
    w = np.sqrt(nu**2 - (g / 16) ** 2)
    assert eta.real == pytest.approx([-g / 16] * 2, abs=c["tolerance"])
    assert sorted(np.abs(eta.imag)) == pytest.approx(sorted([abs(w - round(w)), abs(w - round(w))]), abs=1e-9)


@pytest.mark.parametrize("mu", [0.3, 0.8, 1.2])
def test_rigid_flap_constant_damping(benchmarks, mu):
    """Liouville: σ = −γ/16 for both roots while they are a complex pair; the sum −γ/8 always."""
    c = benchmarks["floquet"]["rigid_flap"]
    g = c["lock"]
    eta = rfl.exponents(g, mu)
    assert eta.real.sum() == pytest.approx(-g / 8, abs=c["tolerance"])
    assert rfl.mean_damping(g, mu) == pytest.approx(g / 8, rel=1e-12)
    if abs(eta[0].imag) > 1e-6 and abs(abs(eta[0].imag) - 0.5) > 1e-6:
        assert eta.real == pytest.approx([-g / 16] * 2, abs=c["tolerance"])


@pytest.mark.parametrize("treatment", rfl.TREATMENTS)
def test_rigid_flap_independent_integration(benchmarks, treatment):
    c = benchmarks["floquet"]["rigid_flap"]
    g, mu = c["lock"], 1.3

    def f(t, x):
        return (rfl.flap_matrix(t, g, mu, 1.0, treatment) @ x.reshape(2, 2)).ravel()

    s = solve_ivp(f, (0, 2 * np.pi), np.eye(2).ravel(), method="DOP853", rtol=1e-12, atol=1e-14)
    assert np.allclose(rfl.monodromy(g, mu, 1.0, treatment), s.y[:, -1].reshape(2, 2),
                       atol=c["independent_integration_tolerance"])


def test_rigid_flap_instability_and_reversed_flow():
    """The signed equation loses stability where the mirrored treatment (lift due to flapping always damps) keeps
    it longer; at the boundary one exponent crosses σ = 0 as a real (locked) root."""
    a = rfl.instability_advance_ratio(12.0, step=0.05)
    b = rfl.instability_advance_ratio(12.0, reversed_flow="mirrored", step=0.05)
    assert a is not None and b is not None and 1.0 < a < b
    eta = rfl.exponents(12.0, a + 1e-3)
    assert eta[0].real > 0 > eta[1].real
    assert rfl.mean_damping(12.0, 2.0, "mirrored") > rfl.mean_damping(12.0, 2.0, "signed")


# -- the sweep, the API, the CLI ----------------------------------------------------------------


@pytest.fixture(scope="module")
def sweep30(default_blade):
    return rf.floquet(default_blade, cg_chord_percent=30.0, modes="2+2", elements=20, speeds=np.linspace(1, 260, 14))


def test_floquet_sweep_first_instability(sweep30):
    s = sweep30
    assert s.first is not None and s.snapshot is not None
    # the snapshot's first instability is the frozen state space's largest-σ crossing
    assert s.snapshot_sigma[np.searchsorted(s.speeds_kt, s.snapshot.forward_speed_kt)] > 0
    # no Floquet root grows below the Floquet first instability
    below = s.speeds_kt < s.first.forward_speed_kt
    assert np.all(s.max_sigma[below] <= 0)
    assert np.any(s.max_sigma[~below] > 0)
    # a sentence-ready record
    d = json.loads(s.to_json())
    assert d["first_instability"]["method"] == "floquet"
    assert s.to_csv().splitlines()[0].startswith("forward_speed_kt,advance_ratio,sigma_1_s")


def test_floquet_cg_study_same_in_processes(default_blade):
    kw = dict(cg_chord_percent=[28.0, 32.0], modes="2+1", elements=12, speeds=[1.0, 120.0, 240.0])
    here = rf.floquet_cg_study(default_blade, **kw)
    pool = rf.floquet_cg_study(default_blade, workers=2, **kw)
    assert [a.to_json() for a in here] == [b.to_json() for b in pool]


@pytest.mark.parametrize("seed", [26, 1])
def test_generated_blades_frozen_and_hover(tmp_path, seed):
    """Blades not designed for: ψ = 90° frozen is the snapshot, hover is the state space, Liouville holds."""
    bl = rf.load_blade(str(write_blade(generate_blade(seed), tmp_path)))
    pb = _periodic(bl, float(bl.cg_chord_percent()))
    v = 100 * KNOT
    a = np.sort_complex(pb.space.eigenvalues(v))
    b = np.sort_complex(pb.frozen_eigenvalues(v, 0.5 * np.pi))
    assert np.max(np.abs(a - b)) <= 1e-11 * np.max(np.abs(a))
    assert pb.roots(0.0).sigma.max() == pytest.approx(pb.space.eigenvalues(0.0).real.max(), abs=1e-8)


def test_listing_model(default_blade):
    s = rf.floquet(default_blade, cg_chord_percent=30.0, model="listing", modes="2+1", elements=12, speeds=[1, 100])
    assert s.model == "listing" and len(s.roots) == 2


def test_bad_input(default_blade):
    with pytest.raises(ValueError, match="speeds"):
        rf.floquet(default_blade, speeds=[-5.0], modes="2+1", elements=12)
    with pytest.raises(ValueError, match="forward flight"):
        rf.floquet(default_blade, condition="overspeed", modes="2+1", elements=12)
    with pytest.raises(ValueError, match="scheme"):
        rf.floquet(default_blade, speeds=[1.0], scheme="euler", modes="2+1", elements=12)


# -- the chapter's sentences and tables ------------------------------------------------------------

from rotorflutter.report import floquet_findings as ff  # noqa: E402
from rotorflutter.studies.floquet_sweep import FloquetInstability  # noqa: E402


def _inst(kind, kt, mode="f0", sigma=0.0, w=0.0):
    return FloquetInstability(kind, kt, sigma, w, mode, kt * KNOT / 221.0, "floquet")


@pytest.mark.parametrize("snap,flo,expect", [
    (None, None, "neither finds one"),
    (_inst("divergence", 42.2), _inst("flutter", 181.8, w=13.5), "the snapshot, by 140 kt"),
    (None, _inst("flutter", 100.0, w=13.5), "Floquet (the snapshot is not conservative)"),
    (_inst("divergent from the lowest speed", 1.0, sigma=45.0), _inst("divergent from the lowest speed", 1.0, sigma=44.0),
     "both: unstable from the lowest speed"),
    (_inst("flutter", 100.0, w=10.0), _inst("flutter", 100.2, w=10.0), "the same speed"),
])
def test_conservative(snap, flo, expect):
    assert ff.conservative(snap, flo) == expect


def test_conservative_counts_only_the_mach_range():
    assert ff.conservative(None, _inst("flutter", 400.0), limit_kt=166.0).startswith("neither finds one up to 166 kt")
    assert ff.conservative(_inst("divergence", 42.0), _inst("flutter", 400.0), limit_kt=166.0) == "the snapshot"


def test_instability_text():
    assert ff.instability_text(None, 27.0, 534.0) == "none up to 534 kt"
    assert ff.instability_text(_inst("flutter", 181.8, w=13.5), 27.0, 534.0).endswith("f0 at 0.50/rev)")
    t = ff.instability_text(_inst("divergent from the lowest speed", 0.6, sigma=45.3), 27.0, 534.0)
    assert t == "divergent from the lowest speed (σ = +45.3 1/s; f0)"


def test_sentences_on_generated_blades(tmp_path):
    """The table and the summary sentence on blades not designed for: each statement is what its sweep holds."""
    import re

    for seed in (26, 38):
        bl = rf.load_blade(str(write_blade(generate_blade(seed), tmp_path / str(seed))))
        sw = rf.floquet_cg_study(bl, cg_chord_percent=[25.0, 35.0], modes="2+1", elements=12,
                                 speeds=np.linspace(1, 300, 7), steps=16)
        tip, a = bl.rotor_speed * bl.radius, bl.speed_of_sound
        table = ff.comparison_table({"full": sw}, tip, a)
        assert table.count("\n| full |") == 2 and "nan" not in table
        for s in sw:
            for f in (s.first, s.snapshot):
                if f is not None and not f.from_lowest:
                    assert f"{f.forward_speed_kt:.1f} kt" in table
        checks = {"steps_agree": True, "modes_agree": False, "second_method_agree": True}
        text = ff.summary_sentence(sw[0], checks, tip, a)
        f = sw[0].first
        if f is None or f.from_lowest or not ff.beyond_mach(f.forward_speed_kt, tip, a):
            assert "not yet a flutter statement" in text and "modes" in text
        assert not re.search(r"\bnan\b|\binf\b", text)


def test_steps_table_and_azimuth_sentence():
    t = ff.steps_table([(48, -0.05), (96, -0.0500032)])
    assert "3.2×10⁻⁶" in t
    s = ff.azimuth_sentence([0, 90, 180, 270], [-1.0, 2.0, -0.5, -3.0], -0.2, 120.0)
    assert "1 of 4 azimuths" in s and "decays" in s


def test_cli_floquet(root):
    import io
    from contextlib import redirect_stdout

    from rotorflutter.cli import main

    buf = io.StringIO()
    with redirect_stdout(buf):
        rc = main(["floquet", str(root / "parameters" / "uh60a.yaml"), "--cg-percent", "30", "--modes", "2+1",
                   "--elements", "12", "--speeds", "1", "150", "--json"])
    assert rc == 0
    d = json.loads(buf.getvalue())
    assert d[0]["cg_chord_percent"] == pytest.approx(30.0) and len(d[0]["speeds"]) == 2
    buf = io.StringIO()
    with redirect_stdout(buf):
        rc = main(["floquet", str(root / "parameters" / "uh60a.yaml"), "--cg-percent", "30", "--modes", "2+1",
                   "--elements", "12", "--speeds", "1", "150", "--csv", "-"])
    assert rc == 0 and buf.getvalue().startswith("forward_speed_kt,")
    assert main(["floquet", str(root / "parameters" / "uh60a.yaml"), "--steps", "2"]) == 2
    assert main(["floquet", str(root / "parameters" / "goland_wing.yaml"), "--modes", "2+1", "--elements", "12",
                 "--speeds", "1"]) == 2  # a fixed wing: one line, no traceback


def test_floquet_checks(default_blade, sweep30):
    from rotorflutter.studies.floquet_sweep import floquet_checks

    c = floquet_checks(default_blade, sweep30, larger_modes="3+2", modes="2+2", elements=20)
    assert set(c) == {"steps_agree", "modes_agree", "elements_agree", "second_method_agree"}
    assert c["steps_agree"] and c["second_method_agree"]


def test_table_blade(root):
    """A blade with a spanwise table (each strip its own semichord and elastic axis): frozen ψ = 90° is the
    snapshot, hover is the state space, and the sweep runs."""
    bl = rf.load_blade(str(root / "parameters" / "uh60a_spanwise.yaml"))
    pb = _periodic(bl, 30.0)
    assert np.ndim(pb.model.strip[3]) == 1  # per-strip semichords
    v = 100 * KNOT
    a = np.sort_complex(pb.space.eigenvalues(v))
    b = np.sort_complex(pb.frozen_eigenvalues(v, 0.5 * np.pi))
    assert np.max(np.abs(a - b)) <= 1e-11 * np.max(np.abs(a))
    s = rf.floquet(bl, cg_chord_percent=30.0, modes="2+1", elements=12, speeds=[1.0, 150.0], steps=16)
    assert len(s.roots) == 2 and np.isfinite(s.max_sigma).all()


def test_first_only_is_the_full_sweeps_first(default_blade, sweep30):
    fo = rf.floquet(default_blade, cg_chord_percent=30.0, modes="2+2", elements=20, speeds=np.linspace(1, 260, 14),
                    first_only=True)
    assert fo.roots == [] and fo.first.kind == sweep30.first.kind and fo.first.mode == sweep30.first.mode
    assert fo.first.forward_speed_kt == pytest.approx(sweep30.first.forward_speed_kt, abs=0.02)
    k = int(np.sum(np.isfinite(fo.max_sigma)))
    assert np.allclose(fo.max_sigma[:k], sweep30.max_sigma[:k], atol=1e-9)


def test_checks_text_and_beyond_mach_sentence(sweep30):
    assert ff.checks_text(None) == "—"
    assert ff.checks_text({"steps_agree": True, "modes_agree": True}) == "converged, confirmed"
    assert ff.checks_text({"steps_agree": True, "modes_agree": False, "elements_agree": False}) == \
        "not converged: modes, strips"
    ok = {"steps_agree": True, "modes_agree": True, "elements_agree": True, "second_method_agree": True}
    f = sweep30.first
    # a speed of sound that puts the Floquet first instability beyond the Mach range, and one that does not
    low = (221.0 + f.forward_speed_kt * KNOT * 0.5) / 0.9
    high = (221.0 + f.forward_speed_kt * KNOT * 2.0) / 0.9
    assert "not a flutter statement; no Floquet root grows below" in ff.summary_sentence(sweep30, ok, 221.0, low)
    assert "converged in azimuth steps, modes and strips" in ff.summary_sentence(sweep30, ok, 221.0, high)
    bad = {**ok, "modes_agree": False}
    assert "not yet a flutter statement" in ff.summary_sentence(sweep30, bad, 221.0, high)


def test_snapshot_column_agrees_with_the_p_method(default_blade):
    """The chapter's statement that the full model's snapshot column matches the p-method's table is computed:
    true for the default blade, and it names the CGs where a row is changed."""
    from dataclasses import replace

    settings = dict(cg_first=25.0, cg_last=90.0, cg_step=32.5, points=21, elements=20, full_mode_sets=["2+2", "3+3"],
                    listing_mode_sets=["2+1", "3+3"], element_counts=[20, 30], tolerance=0.05)
    facts = rf.compute_facts(default_blade, **settings)
    opts = {k: v for k, v in facts.options("full").items() if k not in ("method", "points")}
    speeds = np.linspace(1.0, 901.0, 21) * 0.3048 / KNOT
    full = rf.floquet_cg_study(default_blade, cg_chord_percent=facts.cgs, speeds=speeds, first_only=True, **opts)
    text = ff.snapshot_agreement_sentence(full, facts)
    assert f"at all {len(facts.rows)} CGs both have" in text and "no second method checks it" in text
    moved = [replace(full[0], snapshot=None if full[0].snapshot else _inst("flutter", 50.0, w=10.0))] + full[1:]
    assert f"at 1 of {len(facts.rows)} CGs ({full[0].cg_chord_percent:.1f}%)" in ff.snapshot_agreement_sentence(moved, facts)


def test_steps_sentence():
    assert ff.steps_sentence([(48, -0.05), (96, -0.050001)], 2e-6).startswith("The monodromy has converged")
    assert "has not settled" in ff.steps_sentence([(48, -0.05), (96, -0.06)], 2e-6)
