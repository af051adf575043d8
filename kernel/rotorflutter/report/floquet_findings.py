"""Sentences and tables of the Floquet chapter and the summary's Floquet row: snapshot against Floquet.

Every function takes :class:`~rotorflutter.studies.floquet_sweep.FloquetSweep` results (or their first
instabilities) and states only what they hold; the tests run them on generated blades.
"""
from __future__ import annotations

import math

from .facts_findings import MACH_VALID, mach_limit_kt
from .words import number_text

#: Two first instabilities are "the same speed" within this many knots (the bisection's tolerance is 0.01 kt).
SAME_KT = 0.5


def instability_text(f, omega: float, last_kt: float) -> str:
    """"flutter at 181.8 kt (μ = 0.42; f0 at 0.50/rev)", "divergence at 42.2 kt (μ = 0.10; f0)", "unstable from the
    lowest speed (σ = +10.8 1/s; f0)", or "none up to 534 kt" (``last_kt`` the sweep's last speed)."""
    if f is None:
        return f"none up to {last_kt:.0f} kt"
    if f.from_lowest:
        what = "divergent" if f.real else "unstable"
        return f"{what} from the lowest speed (σ = {f.decay_rate_1_s:+.3g} 1/s; {f.mode})"
    tail = f"{f.mode}" if f.real else f"{f.mode} at {f.frequency_rad_s / omega:.2f}/rev"
    return f"{f.kind} at {f.forward_speed_kt:.1f} kt (μ = {f.advance_ratio:.2f}; {tail})"


def _speed(f, limit_kt: float = math.inf) -> float:
    """A first instability's speed for comparisons: −1 from the lowest speed, +inf where none (or beyond
    ``limit_kt``, the model's Mach range)."""
    if f is None:
        return math.inf
    if f.from_lowest:
        return -1.0
    return f.forward_speed_kt if f.forward_speed_kt <= limit_kt else math.inf


def conservative(snapshot, floquet, limit_kt: float = math.inf) -> str:
    """Which answer is conservative (predicts the instability no later than the other) up to ``limit_kt`` (the
    model's Mach range; an instability beyond it does not count): a short phrase."""
    a, b = _speed(snapshot, limit_kt), _speed(floquet, limit_kt)
    if a == b == math.inf:
        return "neither finds one" + ("" if limit_kt == math.inf else f" up to {limit_kt:.0f} kt (the Mach range)")
    if a == b == -1.0:
        return "both: unstable from the lowest speed"
    if abs(a - b) <= SAME_KT:
        return "the same speed"
    if a < b:
        gap = "" if b == math.inf or a < 0 else f", by {b - a:.0f} kt"
        return "the snapshot" + gap
    gap = "" if a == math.inf or b < 0 else f", by {a - b:.0f} kt"
    return "Floquet (the snapshot is not conservative" + gap + ")"


def checks_text(checks: dict | None) -> str:
    """"converged, confirmed" where every check agrees, else what did not ("not converged in modes"), "—" unchecked."""
    if checks is None:
        return "—"
    names = {"steps_agree": "azimuth steps", "modes_agree": "modes", "elements_agree": "strips",
             "second_method_agree": "the second integration"}
    failed = [names.get(k, k) for k, v in checks.items() if not v]
    return "converged, confirmed" if not failed else "not converged: " + ", ".join(failed)


def comparison_table(sweeps: dict, tip_speed_m_s: float, speed_of_sound_m_s: float, checks: dict | None = None) -> str:
    """A Markdown table: per model and CG, the ψ = 90° snapshot's first instability, Floquet's, which is
    conservative and (``checks``: (model, CG) → the checks of
    :func:`~rotorflutter.studies.floquet_sweep.floquet_checks` within the Mach range) whether the Floquet answer is
    converged and confirmed. ``sweeps`` maps a model's name to its FloquetSweep list. Speeds beyond the Mach range
    (the advancing tip above :data:`MACH_VALID`) are marked †."""
    checks = checks or {}
    rows = ["| model | CG (% chord) | snapshot, ψ = 90° | Floquet, around the azimuth | conservative | Floquet checked |",
            "|---|---|---|---|---|---|"]
    marked = False
    for name, ss in sweeps.items():
        for s in ss:
            last = float(s.speeds_kt[-1])
            cells = []
            for f in (s.snapshot, s.first):
                t = instability_text(f, s.rotor_speed_rad_s, last)
                if f is not None and not f.from_lowest and beyond_mach(f.forward_speed_kt, tip_speed_m_s,
                                                                       speed_of_sound_m_s):
                    t += " †"
                    marked = True
                cells.append(t)
            ck = checks_text(checks.get((name, round(s.cg_chord_percent, 6))))
            rows.append(f"| {name} | {s.cg_chord_percent:.1f} | {cells[0]} | {cells[1]} | "
                        f"{conservative(s.snapshot, s.first, valid_kt(tip_speed_m_s, speed_of_sound_m_s))} | {ck} |")
    text = "\n".join(rows)
    if marked:
        text += (f"\n\n† beyond the model's Mach range: the advancing tip passes Mach {MACH_VALID:g} "
                 f"({valid_kt(tip_speed_m_s, speed_of_sound_m_s):.0f} kt and above), where the Prandtl–Glauert "
                 "strips are not valid; not a flutter statement. The checks cover the speeds below it.")
    return text


def valid_kt(tip_speed_m_s: float, speed_of_sound_m_s: float) -> float:
    """The forward speed (kt) at which the advancing tip reaches Mach :data:`MACH_VALID`
    (:func:`~rotorflutter.report.facts_findings.mach_limit_kt`)."""
    return mach_limit_kt(tip_speed_m_s, speed_of_sound_m_s)


def beyond_mach(speed_kt: float, tip_speed_m_s: float, speed_of_sound_m_s: float) -> bool:
    return speed_kt > valid_kt(tip_speed_m_s, speed_of_sound_m_s)


def summary_sentence(sweep, checks: dict, tip_speed_m_s: float, speed_of_sound_m_s: float) -> str:
    """The summary's Floquet row: the first instability around the azimuth at one CG against the snapshot's, with
    the checks behind it (``checks``: ``steps_agree``, ``modes_agree``, ``elements_agree``, ``second_method_agree``
    booleans)."""
    s = sweep
    last = float(s.speeds_kt[-1])
    f, n = s.first, s.snapshot
    ft = instability_text(f, s.rotor_speed_rad_s, last)
    nt = instability_text(n, s.rotor_speed_rad_s, last)
    head = (f"Around the azimuth (Floquet, {s.model} model, {s.modes} modes) the first instability at the CG of "
            f"{s.cg_chord_percent:.1f}% chord is {ft}; the advancing-blade snapshot (ψ = 90°) gives {nt}; the "
            f"conservative answer: {conservative(n, f, valid_kt(tip_speed_m_s, speed_of_sound_m_s))}.")
    ok = all(checks.values())
    if f is not None and not f.from_lowest and beyond_mach(f.forward_speed_kt, tip_speed_m_s, speed_of_sound_m_s):
        lim = valid_kt(tip_speed_m_s, speed_of_sound_m_s)
        below = (f"no Floquet root grows below {lim:.0f} kt, converged in azimuth steps, modes and strips and "
                 "confirmed by a second integration (Runge–Kutta)" if ok else
                 f"the answer below {lim:.0f} kt is not yet a flutter statement ({checks_text(checks)})")
        return head + f" That speed is beyond the model's Mach range, so it is not a flutter statement; {below}."
    if ok:
        return head + (" The Floquet answer is converged in azimuth steps, modes and strips, and a second "
                       "integration (Runge–Kutta) confirms it.")
    failed = [k.replace("_agree", "").replace("_", " ") for k, v in checks.items() if not v]
    return head + f" It is not yet a flutter statement: the check(s) of {', '.join(failed)} did not agree."


def steps_table(rows) -> str:
    """Markdown table of the convergence in azimuth steps: rows (steps, σ 1/s, change)."""
    out = ["| azimuth steps per revolution | largest Floquet σ (1/s) | change from the previous |", "|---|---|---|"]
    prev = None
    for n, sig in rows:
        change = "—" if prev is None else number_text(abs(sig - prev), 2)
        out.append(f"| {n} | {sig:+.6f} | {change} |")
        prev = sig
    return "\n".join(out)


def azimuth_sentence(psi_deg, sigma, floquet_sigma: float, speed_kt: float) -> str:
    """What the frozen-azimuth snapshots say against the Floquet exponent at one speed."""
    import numpy as np

    psi_deg, sigma = np.asarray(psi_deg, float), np.asarray(sigma, float)
    i = int(np.argmax(sigma))
    k = int(np.sum(sigma > 0))
    span = (f"none of the {sigma.size} frozen azimuths has a growing root (largest σ = {sigma[i]:+.3g} 1/s, at "
            f"ψ = {psi_deg[i]:.0f}°)" if k == 0 else
            f"the frozen snapshot has a growing root at {k} of {sigma.size} azimuths (largest σ = {sigma[i]:+.3g} 1/s, "
            f"at ψ = {psi_deg[i]:.0f}°)")
    verdict = "grows" if floquet_sigma > 0 else "decays"
    return (f"At {speed_kt:.0f} kt {span}; averaged over the revolution by Floquet's theorem the least stable motion "
            f"{verdict}, σ = {floquet_sigma:+.3g} 1/s.")


def _matches(snap, point) -> bool:
    """A frozen-snapshot first instability and a p-method FlutterPoint (or None) say the same: both none, or the
    same kind and the same speed within the facts' agreement rule (2% or 1 kt; from the lowest speed: kind only)."""
    from ..studies.build_facts import AGREE_KT, AGREE_RELATIVE

    if snap is None or point is None:
        return snap is None and point is None
    if snap.kind != point.kind:
        return False
    if snap.from_lowest:
        return True
    a, b = snap.forward_speed_kt, point.forward_speed_kt
    return abs(a - b) <= max(AGREE_RELATIVE * max(a, b), AGREE_KT)


def snapshot_agreement_sentence(full_sweeps, facts) -> str:
    """How the full model's ψ = 90° snapshot column (the state space frozen, its rational lags unpolished) compares
    with the p-method's first-instability table of the build's facts, at the CGs both have; and that the listing's
    model's snapshot column has no second method here."""
    from ..studies.build_facts import as_point

    rows = {round(r.cg_chord_percent, 6): as_point(r.p) for r in facts.rows}
    both = [(s.cg_chord_percent, s.snapshot, rows[round(s.cg_chord_percent, 6)]) for s in full_sweeps
            if round(s.cg_chord_percent, 6) in rows]
    tail = (" The listing's model's snapshot column is that state space alone: no second method checks it here "
            "(the summary's table is of the full model).")
    if not both:
        return "No CG of this table is in the summary page's first-instability table, so no second method checks " \
               "the snapshot column here." + tail
    differ = [cg for cg, snap, pt in both if not _matches(snap, pt)]
    if not differ:
        return (f"For the full model the snapshot column agrees with the p-method's first-instability table of the "
                f"summary page (the exact roots, with p-k beside them) "
                f"{'at the one CG both have' if len(both) == 1 else f'at all {len(both)} CGs both have'}." + tail)
    cgs = ", ".join(f"{cg:.1f}%" for cg in differ)
    return (f"For the full model the snapshot column differs from the p-method's first-instability table of the "
            f"summary page at {len(differ)} of {len(both)} CGs ({cgs}): the state space's rational approximation of "
            f"Theodorsen's function is not exact there, and those rows are not flutter statements." + tail)


def steps_sentence(rows, rk4_difference: float, tolerance: float = 1e-4) -> str:
    """Whether the largest Floquet σ has settled in azimuth steps (``rows`` (steps, σ), the last change within
    ``tolerance`` 1/s) and how far the Runge–Kutta integration is from the finest (1/s)."""
    from .words import difference_text

    change = abs(rows[-1][1] - rows[-2][1])
    rk = difference_text(rk4_difference)
    if change <= tolerance and rk4_difference <= tolerance:
        return (f"The monodromy has converged in the number of azimuth steps (same speed and CG; the last doubling "
                f"changes σ by {difference_text(change)} 1/s), and the Runge–Kutta integration differs from the "
                f"finest exponential one by {rk} 1/s:")
    return (f"The monodromy has not settled to {difference_text(tolerance)} 1/s here (the last doubling of the azimuth "
            f"steps changes σ by {difference_text(change)} 1/s; Runge–Kutta differs by {rk} 1/s): read the "
            f"chapter's σ to that accuracy only:")
