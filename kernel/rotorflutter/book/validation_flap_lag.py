"""The validation table's flap–lag layers: the rigid flap–lag blade in hover and forward flight, and the elastic
flap–lag–torsion blade in hover, each against its closed-form limits or the independent solution it reduces to (no
published table of these problems could be opened; the validation chapter lists what was searched)."""
from __future__ import annotations

import numpy as np

from ..io.bladefile import load_blade
from .validation_base import _row, _shipped, short


def flap_lag_rows(b):
    """The rigid flap–lag blade in hover: its closed-form limits (no published table could be opened) and the
    UH-60A's lag frequency from its hinge offset against the digitized fan plot."""
    from ..studies import rigid_flap_lag as fl

    c = b["rigid_flap_lag"]
    blade = fl.FlapLagBlade(**c["blade"])
    src = "closed form (rotorflutter.studies.rigid_flap_lag); " + short(c["source"])
    r0 = fl.roots(blade, 0.0)
    delta = blade.drag / blade.lift_slope
    rows = [_row("flap–lag", "rigid flap–lag blade in hover, θ₀ = 0: lag decay rate (= γ c_d0/(8a))",
                 -r0.lag_root.real, blade.lock * delta / 8.0, src, c["tolerance"], c["tolerance_reason"], unit="/rev"),
            _row("flap–lag", "rigid flap–lag blade in hover, θ₀ = 0: flap decay rate (= γ/16)", -r0.flap_root.real,
                 blade.lock / 16.0, src, c["tolerance"], c["tolerance_reason"], unit="/rev")]
    vac = fl.roots(fl.FlapLagBlade(**{**c["blade"], "lock": 0.0}), 0.3, coning=c["vacuum_coning"])
    rows.append(_row("flap–lag", f"in vacuum, coning {c['vacuum_coning']:g} rad: largest |Re s| (the Coriolis pair "
                     "does no work)", float(np.max(np.abs(vac.roots.real))), 0.0, src, c["tolerance"],
                     c["tolerance_reason"], absolute=True, unit="/rev"))
    from ..studies import flap_lag_forward as ff

    theta, mu = 0.2, 0.3
    eta0 = ff.exponents(blade, theta, 0.0)
    rows.append(_row("flap–lag", f"forward flight at μ = 0, θ₀ = {theta:g}: largest Floquet real part = the hover root's",
                     float(eta0.real.max()), float(fl.roots(blade, theta).roots.real.max()), src, 1e-8,
                     "a Floquet solution of a constant-coefficient system (fourth-order piecewise exponentials, exact "
                     "for constant coefficients up to round-off)", absolute=True, unit="/rev"))
    eta = ff.exponents(blade, theta, mu)
    rows.append(_row("flap–lag", f"forward flight at μ = {mu:g}: sum of the Floquet real parts (= −mean tr C, "
                     "Liouville)", float(eta.real.sum()), -ff.mean_damping_trace(blade, theta, mu), src, 1e-8,
                     "Liouville's formula against the monodromy matrix's eigenvalues (the quadratures of the mean and "
                     "of the steps agree to round-off)", unit="/rev"))
    fp = b["uh60a_fan_plot"]
    bl = load_blade(_shipped("uh60a.yaml"))
    rows.append(_row("flap–lag", "UH-60A 1st lag frequency, hinge offset only (√(3e/(2(R − e)))) vs published fan plot",
                     fl.hinged_lag_frequency(bl), fp["per_rev"]["lag_1"],
                     short(fp["source"]) + " [digitized, computed fan plot]", fp["tolerance_lag"],
                     fp["tolerance_lag_reason"], unit="/rev"))
    return rows


def elastic_flap_lag_rows(b):
    """The elastic flap–lag–torsion blade in hover (:mod:`rotorflutter.studies.elastic_flap_lag`): reduced to one
    rigid flap and lag function it is the rigid flap–lag blade; stiffened, on root springs, it tends to it; in vacuum
    its frequencies are the rotating beam's and the rod's, and its Coriolis pair does no work; the UH-60A's rigid
    lag mode against the digitized fan plot."""
    from dataclasses import replace

    from ..structure.rotating import rotating_bending_frequencies, rotating_lag_frequencies
    from ..studies import elastic_flap_lag as el
    from ..studies import flap_lag_torsion as flt
    from ..studies import rigid_flap_lag as fl

    c = b["elastic_flap_lag"]
    src = short(c["source"])
    rigid = fl.FlapLagBlade(**c["rigid_blade"])
    theta = float(c["collective"])
    rows = []
    for coupling in (0.0, 1.0):
        rb = replace(rigid, coupling=coupling)
        got = np.sort_complex(el.roots(el.rigid_equivalent(rb), theta, (1, 1, 0)).roots)
        rows.append(_row("flap–lag–torsion", f"one rigid flap and lag function, R = {coupling:g}, θ₀ = {theta:g}: "
                         "largest |Δs| from the rigid flap–lag blade", float(np.abs(got - np.sort_complex(
                             fl.roots(rb, theta).roots)).max()), 0.0, "rotorflutter.studies.rigid_flap_lag",
                         c["tolerance"], c["tolerance_reason"], absolute=True, unit="/rev"))
    unstable = replace(rigid, lag_frequency=float(c["stiffened_lag_frequency"]))
    ref = fl.roots(unstable, theta).roots
    ref = np.sort_complex(ref[ref.imag > 0])
    stiff = float(c["stiffened_stiffness"])
    r = el.roots(replace(el.rigid_equivalent(unstable), flap_stiffness=stiff, lag_stiffness=stiff), theta, (4, 4, 0))
    low = np.sort_complex(r.roots[(r.roots.imag > 0) & (r.roots.imag < 2)])
    rows.append(_row("flap–lag–torsion", f"elastic blade of stiffness {stiff:g} m L⁴ Ω² on the rigid blade's root "
                     f"springs (ν_ζ = {unstable.lag_frequency:g}, unstable): largest |Δs| from the rigid blade",
                     float(np.abs(low - ref).max()), 0.0, "rotorflutter.studies.rigid_flap_lag",
                     c["stiffened_tolerance"], c["stiffened_tolerance_reason"], absolute=True, unit="/rev"))
    e = c["elastic_blade"]
    k1, k2 = el.stiffness_for_frequencies(e["flap_frequency"], e["lag_frequency"])
    blade = el.ElasticBlade(k1, k2, torsion_frequency=e["torsion_frequency"], lock=0.0)
    vac = el.roots(blade, 0.0, (12, 12, 2))
    first = {p: min(s.imag for i, s in enumerate(vac.roots) if s.imag > 0 and vac.part(i) == p) for p in el.PARTS}
    lam_f, lam_l = 1.0 / np.sqrt(k1), 1.0 / np.sqrt(k2)
    rsrc = "the rotating beam's Ritz solution (rotorflutter.structure.rotating, layer 'rotating beam')"
    rows += [_row("flap–lag–torsion", "cantilever in vacuum, θ₀ = 0: 1st flap frequency", first["flap"],
                  rotating_bending_frequencies("cantilever", 1, lam_f)[0] / lam_f, rsrc, c["tolerance"],
                  c["tolerance_reason"], unit="/rev"),
             _row("flap–lag–torsion", "cantilever in vacuum, θ₀ = 0: 1st lag frequency (flap's of EI₂ less 1/rev)",
                  first["lag"], rotating_lag_frequencies("cantilever", 1, lam_l)[0] / lam_l, rsrc, c["tolerance"],
                  c["tolerance_reason"], unit="/rev"),
             _row("flap–lag–torsion", "cantilever in vacuum, θ₀ = 0: 1st torsion frequency (uniform rod with the "
                  "propeller moment)", first["torsion"], e["torsion_frequency"], "closed form; " + src, c["tolerance"],
                  c["tolerance_reason"], unit="/rev")]
    model = el._Model(replace(blade, lock=0.0), theta, (4, 4, 2))
    m, cc, k = model.matrices(el._Model(replace(blade, lock=e["lock"]), theta, (4, 4, 2)).trim())
    n = m.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-np.linalg.solve(m, k), -np.linalg.solve(m, cc)]])
    rows.append(_row("flap–lag–torsion", f"in vacuum about the trim deflection at θ₀ = {theta:g}: largest |Re s| (the "
                     "Coriolis pair does no work)", float(np.abs(np.linalg.eigvals(a).real).max()), 0.0,
                     "closed form; " + src, c["vacuum_tolerance"], c["vacuum_tolerance_reason"], absolute=True, unit="/rev"))
    from ..studies import elastic_flap_lag_forward as ef
    from ..studies import flap_lag_forward as ff

    mu = float(c["advance_ratio"])
    rb = replace(rigid, lag_frequency=1.0)
    got = ef.exponents(el.rigid_equivalent(rb), theta, mu, (1, 1, 0), steps=64)
    want = ff.exponents(rb, theta, mu, steps=64)

    def folded(eta):
        return np.sort_complex(np.round(eta.real, 11) + 1j * np.round(np.mod(eta.imag, 1.0), 11))
    rows.append(_row("flap–lag–torsion", f"forward flight μ = {mu:g}, one rigid flap and lag function: largest |Δη| "
                     "from the rigid flap–lag blade's Floquet exponents", float(np.abs(folded(got) - folded(want)).max()),
                     0.0, "rotorflutter.studies.flap_lag_forward", c["tolerance"], c["tolerance_reason"], absolute=True,
                     unit="/rev"))
    fb = replace(blade, lock=float(e["lock"]))
    eta = ef.exponents(fb, theta, mu, (3, 3, 2), steps=64)
    rows.append(_row("flap–lag–torsion", f"forward flight μ = {mu:g}, 3+3+2 functions: sum of the Floquet real parts "
                     "(= −mean tr M⁻¹C, Liouville)", float(eta.real.sum()),
                     -ef.mean_damping_trace(fb, theta, mu, (3, 3, 2)), "closed form; " + src, 1e-8,
                     "Liouville's formula against the monodromy matrix's eigenvalues (round-off of the quadratures)",
                     unit="/rev"))
    fp = b["uh60a_fan_plot"]
    uh = flt.from_blade(load_blade(_shipped("uh60a.yaml")))
    r = el.roots(replace(uh, lock=0.0), 0.0, (4, 4, 2))
    lag0 = min(s.imag for i, s in enumerate(r.roots) if s.imag > 0 and r.part(i) == "lag")
    rows.append(_row("flap–lag–torsion", "UH-60A elastic blade hinged in flap and lag, in vacuum: 1st lag frequency vs "
                     "published fan plot", lag0, fp["per_rev"]["lag_1"],
                     short(fp["source"]) + " [digitized, computed fan plot]", fp["tolerance_lag"],
                     fp["tolerance_lag_reason"], unit="/rev"))
    return rows
