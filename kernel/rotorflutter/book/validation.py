"""Verification and validation rows: the kernel against every published or independent value of the project's
benchmarks file (``tests/data/benchmarks.yaml``).

:func:`validation_rows` turns the benchmarks into comparison rows (layer, case, kernel value, published or reference
value, source, error, tolerance, pass). ``tests/test_validation.py`` asserts each layer's rows and
``book/validation.md`` renders the same rows, so the book's table and the test suite cannot disagree.

Rows with ``expected == "exceeds"`` document where an approximation (the first-order Southwell formula) is known
to leave its tolerance: the test asserts that it does. Shipped blade files are found in the checkout
(:func:`rotorflutter.io.bladefile.find_blade_file`): this module reads files, an edge of the kernel like the blade
file reader.
"""
from __future__ import annotations

import functools
import warnings

import numpy as np

from ..io.bladefile import find_blade_file, load_blade
from ..structure.modes import beam_roots
from ..structure.rotating import rotating_bending_frequencies, southwell_first_order
from ..studies import UnrealizableSectionWarning, cg_study, natural_frequencies, sweep
from ..studies.typical_section import typical_section_flutter

from .validation_base import _num, _row, _shipped, short  # noqa: F401  (short: the chapter's)
from .validation_flap_lag import elastic_flap_lag_rows, flap_lag_rows

FT = 0.3048


# -- layers -----------------------------------------------------------------------------
def _beam_roots(b):
    rows = []
    cant = b["beam_roots"]["cantilever"]
    src = short(cant["source"])
    for i, (v, v2) in enumerate(zip(cant["values"], cant["values_squared"])):
        rows.append(_row("beam roots", f"cantilever βL, mode {i+1}", beam_roots("cantilever", 3)[i], v, src,
                         cant["tolerance"], cant["tolerance_reason"]))
        rows.append(_row("rotating beam", f"cantilever Ritz ω̄ at λ = 0, mode {i+1} (= (βL)²)",
                         rotating_bending_frequencies("cantilever", 3, 0.0)[i], v2, src,
                         cant["tolerance"], cant["tolerance_reason"]))
    pin = b["beam_roots"]["pinned_free"]
    for i, v2 in enumerate(pin["values_squared"][1:]):
        rows.append(_row("beam roots", f"hinged (pinned-free) (βL)², elastic mode {i+1}",
                         beam_roots("hinged", 2)[i] ** 2, v2, short(pin["source"]),
                         pin["tolerance"], pin["tolerance_reason"]))
    return rows


def _rotating(b):
    rows = []
    for t in b["rotating_beam_tables"]:
        src = short(t["source"]) + (" [quoted; primary not seen]" if not t.get("primary_source_verified") else "")
        n_basis = int(t.get("solver", {}).get("n_basis", 12))
        mode = int(t["mode"])
        for lam, ref in zip(t["rotation_parameter"], t["frequency"]):
            ritz = rotating_bending_frequencies(t["root"], mode, lam, t["offset_ratio"], n_basis)[mode - 1]
            rows.append(_row("rotating beam", f"{t['root']} mode {mode}, λ = {lam:g}, e = {t['offset_ratio']:g}: Ritz (N = {n_basis})",
                             ritz, ref, src, t["tolerance"], t["tolerance_reason"]))
            sw = southwell_first_order(t["root"], mode, lam, t["offset_ratio"])[mode - 1]
            rows.append(_row("rotating beam", f"{t['root']} mode {mode}, λ = {lam:g}: first-order Southwell",
                             sw, ref, src, t["southwell_tolerance"], t["southwell_reason"],
                             expected="pass" if lam <= t["southwell_valid_up_to"] else "exceeds"))
    return rows


def _typical(b):
    rows = []
    ts = b["typical_section"]
    kf = b["validation_tolerances"]["typical_section_reduced_frequency"]
    c = ts[0]
    res = typical_section_flutter(c["mu"], c["a"], c["x_alpha"], c["r_alpha_sq"], c["sigma"])
    src = short(c["source"])
    rows.append(_row("typical section", "Perry (NACA Rep. 496 case): U/(b ωα)", res.flutter_speed, c["flutter_speed"],
                     src, c["tolerance"], c["tolerance_reason"]))
    rows.append(_row("typical section", "Perry (NACA Rep. 496 case): k", res.reduced_frequency, c["reduced_frequency"],
                     src, kf["tolerance_abs"], kf["tolerance_reason"], absolute=True))
    c = ts[1]
    m, S, I = _num(c["mass_per_span"]), _num(c["static_moment"]), _num(c["I_alpha"])
    kh, ka, rho, bb = _num(c["k_h"]), _num(c["k_alpha"]), _num(c["density"]), _num(c["semichord"])
    wh, wa = np.sqrt(kh / m), np.sqrt(ka / I)
    res = typical_section_flutter(m / (np.pi * rho * bb**2), c["a"], S / (m * bb), I / (m * bb**2), wh / wa)
    rows.append(_row("typical section", "Kaiser & Quero 2-DOF section: U_f", res.flutter_speed * bb * wa,
                     _num(c["flutter_speed_dimensional"]), short(c["source"]), c["tolerance"], c["tolerance_reason"], unit="m/s"))
    c = ts[2]
    res = typical_section_flutter(c["mu"], c["a"], c["x_alpha"], c["r_alpha_sq"], c["sigma"])
    rows.append(_row("typical section", "Hodges & Pierce example: U/(b ωθ) ('around 2.2')", res.flutter_speed,
                     c["flutter_speed"], short(c["source"]), c["tolerance"], c["tolerance_reason"]))
    return rows


@functools.lru_cache(maxsize=None)
def _goland_point(modes="4+4", elements=100):
    g = load_blade(_shipped("goland_wing.yaml"))
    # the published values are incompressible strip theory: the listing's model
    return sweep(g, modes=modes, elements=elements, speed_range_ft_s=(100, 800), method="k",
                 model="listing").first_flutter()


def _fixed_wing(b):
    ref = b["fixed_wing"]["goland"]
    f = _goland_point()
    src = short(ref["source"]) + " [quoted; primary not seen]"
    rows = [
        _row("fixed wing", "Goland wing: flutter speed (4+4 modes, 100 elements)", f.tip_speed_ft_s * FT,
             _num(ref["flutter_speed"]), src, ref["tolerance"], ref["tolerance_reason"], unit="m/s"),
        _row("fixed wing", "Goland wing: flutter frequency", f.frequency_rad_s, _num(ref["flutter_frequency"]),
             src, ref["tolerance"], ref["tolerance_reason"], unit="rad/s"),
    ]
    ex = ref["recomputations"][0]
    tol = b["validation_tolerances"]["goland_recomputation"]
    rows += [
        _row("fixed wing", "Goland wing: flutter speed vs exact recomputation", f.tip_speed_ft_s * FT,
             _num(ex["flutter_speed"]), short(ex["source"]), tol["tolerance"], tol["tolerance_reason"], unit="m/s"),
        _row("fixed wing", "Goland wing: flutter frequency vs exact recomputation", f.frequency_rad_s,
             _num(ex["flutter_frequency"]), short(ex["source"]), tol["tolerance"], tol["tolerance_reason"], unit="rad/s"),
    ]
    return rows


def _solvers(b):
    """p-k and p-method: published exact roots, a damping curve, divergence, and agreement with the k-method."""
    from rotorflutter.solvers.branches import solve_branches
    from rotorflutter.studies.typical_section import typical_section_model, typical_section_roots

    rows = []
    ref = b["pmethod_roots"][0]
    sec = ref["section"]
    args = (sec["mu"], sec["a"], sec["x_alpha"], sec["r_alpha_sq"], sec["sigma"])
    src = short(ref["source"]) + " [computed there; Perry's report not seen]"
    tol = 100.0 * ref["tolerance"]  # 1/s and rad/s with omega_alpha = 100 rad/s
    for row in ref["roots"]:
        _, P, _ = typical_section_roots(*args, [row["speed_ft_s"] / 100.0], method="p")
        found = P[0][np.isfinite(P[0])] * 100.0
        want = complex(*row["root"])
        p = found[np.argmin(np.abs(found - want))]
        what = f"Perry section, p-method root at {row['speed_ft_s']:g} ft/s ({row['mode']})"
        rows.append(_row("p-k and p", what + ": decay rate σ", p.real, want.real, src, tol, ref["tolerance_reason"],
                         absolute=True, unit="1/s"))
        rows.append(_row("p-k and p", what + ": frequency", p.imag, want.imag, src, tol, ref["tolerance_reason"],
                         absolute=True, unit="rad/s"))
    _, P, _ = typical_section_roots(*args, [1.7], method="pk")
    found = P[0][np.isfinite(P[0])] * 100.0
    want = complex(*ref["roots"][0]["root"])
    p = found[np.argmin(np.abs(found - want))]
    rows.append(_row("p-k and p", "Perry section at 170 ft/s: p-k decay rate of the flutter mode (Hassig's approximation)",
                     p.real, want.real, src, ref["pk_tolerance"], ref["pk_tolerance_reason"], unit="1/s"))
    ts = b["typical_section"][0]
    for method in ("pk", "p"):
        r = typical_section_flutter(*args, method=method)
        rows.append(_row("p-k and p", f"Perry section: flutter U/(b ωα) by {method}", r.flutter_speed, ts["flutter_speed"],
                         short(ts["source"]), ts["tolerance"], ts["tolerance_reason"]))
    k = typical_section_flutter(*args)
    r = typical_section_flutter(*args, method="pk")
    rows.append(_row("verification", "Perry section: p-k flutter speed equals the k-method's (g = σ = 0)", r.flutter_speed,
                     k.flutter_speed, "kernel, k-method", 1e-8, "the same equation at sigma = 0; Brent tolerances"))
    model = typical_section_model(*args, (0.05, 4.0))
    div = [c.speed for c in solve_branches(model, np.linspace(0.05, 4.0, 40)).crossings if c.kind == "divergence"]
    rows.append(_row("p-k and p", "Perry section: static divergence speed", 100.0 * div[0], ref["divergence_speed_ft_s"],
                     src, 5e-3, "printed to 2 decimals (ft/s); also the closed form b omega_alpha sqrt(mu r^2/(1+2a))",
                     absolute=True, unit="ft/s"))
    hp = b["damping_curves"][0]
    sec = hp["section"]
    hargs = (sec["mu"], sec["a"], sec["x_alpha"], sec["r_alpha_sq"], sec["sigma"])
    hsrc = short(hp["source"]) + " [Peters N=6, not Theodorsen]"
    speeds = np.array(hp["speeds_m_s"])
    _, P, _ = typical_section_roots(*hargs, speeds / 25.0, method="p")
    for j in (0, len(speeds) - 1):
        row = P[j][np.isfinite(P[j])]
        for mode in ("pitch", "plunge"):
            p = row[np.argmin(np.abs(row.imag - hp[f"{mode}_frequency"][j]))]
            rows.append(_row("p-k and p", f"HP-1 section at {speeds[j]:g} m/s: p-method {mode}-mode decay rate / ωα",
                             p.real, hp[f"{mode}_decay"][j], hsrc, hp["tolerance_decay"], hp["tolerance_reason"]))
    f = typical_section_flutter(*hargs, method="p")
    rows.append(_row("p-k and p", "HP-1 section: p-method flutter speed", 25.0 * f.flutter_speed, hp["flutter_speed_m_s"],
                     hsrc, hp["tolerance_flutter_speed"], hp["tolerance_reason"], unit="m/s"))
    g = load_blade(_shipped("goland_wing.yaml"))
    ex = b["fixed_wing"]["goland"]["recomputations"][0]
    tol = b["validation_tolerances"]["goland_recomputation"]
    fk = _goland_point()
    for method in ("pk", "p"):
        fm = sweep(g, modes="4+4", speed_range_ft_s=(300, 600), points=31, method=method, model="listing").first_flutter()
        rows.append(_row("p-k and p", f"Goland wing: flutter speed by {method} vs exact recomputation", fm.tip_speed_ft_s * FT,
                         _num(ex["flutter_speed"]), short(ex["source"]), tol["tolerance"], tol["tolerance_reason"],
                         unit="m/s"))
        rows.append(_row("verification", f"Goland wing: {method} flutter speed equals the k-method's", fm.tip_speed_ft_s,
                         fk.tip_speed_ft_s, "kernel, k-method", 1e-7, "the same equation at sigma = 0 (fixed wing)",
                         unit="ft/s"))
    return rows


@functools.lru_cache(maxsize=None)
def thesis_cg_limit(blade_path="parameters/uh60a.yaml", max_kt=180.0):
    """Most forward CG (% chord, 0.5% grid from 50 to 90%) whose thesis-fidelity sweep
    flutters within 0…``max_kt`` knots, and that flutter point."""
    bl = load_blade(find_blade_file(blade_path))
    cgs = np.arange(50.0, 90.01, 0.5)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UnrealizableSectionWarning)
        study = cg_study(bl, fidelity="thesis", cg_chord_percent=cgs)
    for cg, f in zip(cgs, study.first_flutter(max_forward_speed_kt=max_kt)):
        if f is not None and f.forward_speed_kt >= 0:
            return float(cg), f
    return None, None


def _thesis(b):
    ref = b["rotor_blade_flutter_thesis"]
    cg, f = thesis_cg_limit()
    src = short(ref["source"])
    tol = b["validation_tolerances"]["thesis_cg_limit"]
    return [
        _row("rotor blade (thesis)", "UH-60A uniform blade, thesis fidelity: CG stability limit (0–180 kt)",
             cg, ref["cg_stability_limit"].split("%")[0], src, tol["tolerance_abs"], tol["tolerance_reason"],
             absolute=True, unit="% chord"),
        _row("rotor blade (thesis)", "coupled F1/f1 flutter frequency at that CG",
             f.frequency_rad_s, _num(ref["coalescence_frequency"]), src, ref["tolerance"], ref["tolerance_reason"], unit="rad/s"),
    ]


def _thesis_sweep(blade, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UnrealizableSectionWarning)
        return sweep(blade, fidelity="thesis", cg_chord_percent=75, **kw)


def _verification(b):
    v = b["verification"]
    rows = []
    u = v["units_invariance"]
    a, s = (load_blade(find_blade_file(p)) for p in u["blades"])
    fa = _thesis_sweep(a).first_flutter()
    fs = _thesis_sweep(s).first_flutter()
    rows.append(_row("verification", "same blade, SI vs inch-pound file: forward flutter speed (thesis, 75%)",
                     fs.forward_speed_kt, fa.forward_speed_kt, "kernel, parameters/uh60a.yaml", u["tolerance"], u["tolerance_reason"], unit="kt"))
    rows.append(_row("verification", "same blade, SI vs inch-pound file: flutter frequency",
                     fs.frequency_rad_s, fa.frequency_rad_s, "kernel, parameters/uh60a.yaml", u["tolerance"], u["tolerance_reason"], unit="rad/s"))
    sc = v["scaling_invariance"]
    sfac = float(sc["scale"])
    scaled = a.with_(flap_stiffness=a.flap_stiffness * sfac**2, torsional_stiffness=a.torsional_stiffness * sfac**2,
                     rotor_speed=a.rotor_speed * sfac)
    fsc = _thesis_sweep(scaled, speed_range_ft_s=(1.0 * sfac, 901.0 * sfac)).first_flutter()
    src = f"kernel, unscaled blade × s = {sfac:g}"
    rows.append(_row("verification", "EI, GJ × s², Ω × s: tip flutter speed / s (thesis, 75%)", fsc.tip_speed_ft_s / sfac,
                     fa.tip_speed_ft_s, src, sc["tolerance"], sc["tolerance_reason"], unit="ft/s"))
    rows.append(_row("verification", "EI, GJ × s², Ω × s: flutter frequency / s", fsc.frequency_rad_s / sfac,
                     fa.frequency_rad_s, src, sc["tolerance"], sc["tolerance_reason"], unit="rad/s"))
    rows.append(_row("verification", "EI, GJ × s², Ω × s: flutter reduced frequency (unchanged)", fsc.reduced_frequency,
                     fa.reduced_frequency, src, sc["tolerance"], sc["tolerance_reason"]))
    g = load_blade(_shipped("goland_wing.yaml"))
    gs = g.with_(flap_stiffness=g.flap_stiffness * sfac**2, torsional_stiffness=g.torsional_stiffness * sfac**2)
    f0 = _goland_point()
    f1 = sweep(gs, modes="4+4", speed_range_ft_s=(100 * sfac, 800 * sfac), method="k", model="listing").first_flutter()
    rows.append(_row("verification", "Goland wing, EI, GJ × s²: flutter speed / s (corrected)", f1.tip_speed_ft_s / sfac,
                     f0.tip_speed_ft_s, src, sc["tolerance"], sc["tolerance_reason"], unit="ft/s"))
    rows.append(_row("verification", "Goland wing, EI, GJ × s²: flutter reduced frequency (unchanged)", f1.reduced_frequency,
                     f0.reduced_frequency, src, sc["tolerance"], sc["tolerance_reason"]))
    ec = v["element_convergence"]
    p_ref = int(ec["reference_elements"])
    rows.append(_row("verification", f"Goland wing: flutter speed, 100 vs {p_ref} elements", _goland_point("4+4", 100).tip_speed_ft_s,
                     _goland_point("4+4", p_ref).tip_speed_ft_s, f"kernel, {p_ref} elements", ec["tolerance_at_100"]["goland"],
                     ec["tolerance_reason"], unit="ft/s"))
    rows.append(_row("verification", f"thesis blade (75%): forward flutter speed, 100 vs {p_ref} elements",
                     _thesis_sweep(a, elements=100).first_flutter().forward_speed_kt,
                     _thesis_sweep(a, elements=p_ref).first_flutter().forward_speed_kt, f"kernel, {p_ref} elements",
                     ec["tolerance_at_100"]["thesis_blade"], ec["tolerance_reason"], unit="kt"))
    mc = v["mode_convergence"]
    gm = mc["goland_modes"]
    rows.append(_row("verification", f"Goland wing: flutter speed, {gm[-2]} vs {gm[-1]} modes (400 elements)",
                     _goland_point(gm[-2], 400).tip_speed_ft_s, _goland_point(gm[-1], 400).tip_speed_ft_s,
                     f"kernel, {gm[-1]} modes", mc["goland_tolerance"], mc["goland_reason"], unit="ft/s"))
    rows += _rigid_divergence(a)
    tm = [_thesis_sweep(a, modes=m).first_flutter().forward_speed_kt for m in mc["thesis_bending_modes"]]
    rows.append(_row("verification", f"thesis blade (75%): forward flutter speed, {mc['thesis_bending_modes'][0]} vs "
                     f"{mc['thesis_bending_modes'][-1]} modes", tm[0], tm[-1], f"kernel, {mc['thesis_bending_modes'][-1]} modes",
                     mc["thesis_tolerance"], mc["thesis_reason"], unit="kt"))
    return rows


def _rigid_divergence(blade):
    """The rigid blade's pitch–flap divergence in hover (a closed form derived from the model's energies, see
    rotorflutter.studies.divergence) against the kernel reduced to the rigid flap and the rigid pitch."""
    from rotorflutter.studies.divergence import critical_control_stiffness, rigid_divergence

    b = blade.with_(control_stiffness=52715.0)  # the book's illustrative control spring (4.30/rev)
    closed = rigid_divergence(b, cg_chord_percent=40.0).critical_control_stiffness
    kernel = critical_control_stiffness(b, cg_chord_percent=40.0, modes="0+0", elements=2000,
                                        physics={"compressibility": False})
    return [_row("verification", "rigid blade in hover, 40% chord: critical control stiffness, kernel on f0 + F0 vs "
                 "closed form", kernel, closed, "closed form (rotorflutter.studies.divergence)", 1e-6,
                 "the kernel's lift is a midpoint sum over 2000 strips; the closed form integrates", unit="N·m/rad")]


def _full_model(b):
    """The full model's inputs and the real blade: ISA speed of sound, UH-60A fan plot values."""
    from rotorflutter.atmosphere import isa_speed_of_sound

    c = b["isa_speed_of_sound"]
    rows = [_row("full model", "ISA speed of sound at sea level", isa_speed_of_sound(0.0), _num(c["speed_of_sound"]),
                 short(c["source"]) + " [quoted]", c["tolerance"], c["tolerance_reason"], unit="m/s")]
    fp = b["uh60a_fan_plot"]
    bl = load_blade(_shipped("uh60a.yaml"))
    nf = natural_frequencies(bl)  # the full model at the blade's own rotor speed and CG
    per_rev = dict(zip(nf.coupled_labels, nf.coupled_rad_s / bl.rotor_speed))
    src = short(fp["source"]) + " [digitized, computed fan plot]"
    for label, key, what in (("f0", "flap_rigid", "rigid flap"), ("f1", "flap_2", "2nd flap (1st elastic)"),
                             ("f2", "flap_3", "3rd flap"), ("F1", "torsion_1", "1st torsion (clamped root)")):
        rigid = key == "flap_rigid"
        rows.append(_row("full model", f"UH-60A {what} frequency, uniform blade vs published fan plot", per_rev[label],
                         fp["per_rev"][key], src, fp["tolerance_rigid_flap" if rigid else "tolerance_elastic"],
                         fp["tolerance_rigid_flap_reason" if rigid else "tolerance_elastic_reason"], unit="/rev"))
    return rows


def _forward_flight(b):
    """The flapping blade in forward flight (Floquet): the instability advance ratio of the rigid centre-hinged
    blade with |u_T| in reversed flow — the equation the blade model reduces to — against Wilde, Bramwell &
    Summerscales' "about μ = 2.3", over Lock numbers (the report's own is not known), and the hover exponents."""
    from ..studies import rigid_flap

    c = b["floquet"]["rigid_flap"]
    src = short(c["published_boundary"])
    rows = []
    for lock in c["published_boundary_locks"]:
        mu = rigid_flap.instability_advance_ratio(float(lock), reversed_flow="mirrored")
        rows.append(_row("forward flight", f"rigid flapping blade, Lock number {lock:g}: instability advance ratio",
                         float("nan") if mu is None else mu, c["published_boundary_mu"], src,
                         c["published_boundary_tolerance"], c["published_boundary_tolerance_reason"], absolute=True))
    lock = float(c["lock"])
    eta = rigid_flap.exponents(lock, 0.0)
    rows.append(_row("forward flight", f"rigid flapping blade in hover, Lock number {lock:g}: σ per rev (= −γ/16)",
                     float(eta.real.max()), -lock / 16.0, short(c["equation_source"]), c["tolerance"],
                     c["tolerance_reason"], absolute=True, unit="/rev"))
    return rows


#: The layers of the table, in its order: (name, the function that builds its rows from the benchmarks).
LAYERS = (("beam roots", _beam_roots), ("rotating beam", _rotating), ("typical section", _typical),
          ("fixed wing", _fixed_wing), ("solvers", _solvers), ("thesis", _thesis), ("verification", _verification),
          ("full model", _full_model), ("forward flight", _forward_flight), ("flap–lag", flap_lag_rows),
          ("flap–lag–torsion", elastic_flap_lag_rows))


def layer_rows(benchmarks: dict, layer: str) -> list[dict]:
    """The comparison rows of one layer of ``LAYERS``."""
    return dict(LAYERS)[layer](benchmarks)


def validation_rows(benchmarks: dict) -> list[dict]:
    """All comparison rows, one per benchmark value, in the table's order.

    Parameters
    ----------
    benchmarks : dict
        The parsed ``tests/data/benchmarks.yaml`` (published values with their sources and tolerances).

    Returns
    -------
    list of dict
        Rows with keys layer, case, kernel, published, unit, source, error, error_kind ('rel' or 'abs'),
        tolerance, tolerance_reason, passed, expected ('pass' or 'exceeds') and ok (passed as expected).
    """
    return [r for _, rows_of in LAYERS for r in rows_of(benchmarks)]
