"""The rigid flap–lag blade's stability (rotorflutter.studies.rigid_flap_lag) in sentences: where in (ν_ζ, θ₀) it is
unstable for each structural coupling R. Nothing here computes."""
from __future__ import annotations

import math


def _runs(values, flags):
    """Consecutive runs of ``values`` where ``flags`` is true: [(first, last), …]."""
    runs, start, prev = [], None, None
    for v, f in zip(values, flags):
        if f and start is None:
            start = v
        if not f and start is not None:
            runs.append((start, prev))
            start = None
        prev = v
    if start is not None:
        runs.append((start, prev))
    return runs


def _range(a, b) -> str:
    return f"ν_ζ = {a:.2f}/rev" if math.isclose(a, b) else f"ν_ζ from {a:.2f} to {b:.2f}/rev"


def boundary_sentence(lag_frequencies, critical: dict, theta_max: float) -> str:
    """``critical``: {R: [critical collective (rad) or None per lag frequency]}. Where each R is unstable below
    ``theta_max`` (rad), and its lowest critical collective, in degrees."""
    parts, stable = [], [r for r, crit in critical.items() if all(c is None for c in crit)]
    for r, crit in critical.items():
        if r in stable:
            if r == stable[0]:
                which = " and ".join(f"{x:g}" for x in stable)
                parts.append(f"with R = {which} the blade is stable at every lag frequency studied up to θ₀ = "
                             f"{math.degrees(theta_max):.0f}°")
            continue
        runs = _runs(list(lag_frequencies), [c is not None for c in crit])
        low_i = min((i for i, c in enumerate(crit) if c is not None), key=lambda i: crit[i])
        where = " and ".join(_range(a, b) for a, b in runs)
        parts.append(f"with R = {r:g} the blade is unstable for {where}, from θ₀ = {math.degrees(crit[low_i]):.1f}° at "
                     f"lowest (at ν_ζ = {lag_frequencies[low_i]:.2f}/rev)")
    text = "; ".join(parts)
    return text[0].upper() + text[1:] + "."


def forward_sentence(ranges: dict, mu_max: float, hover_unstable: dict) -> str:
    """``ranges``: {collective (deg): [(lo, hi or None), …]} of :func:`~rotorflutter.studies.flap_lag_forward.
    unstable_ranges`; ``hover_unstable``: {collective: whether the blade grows already at μ = 0}. Collectives with the
    same answer share a clause."""
    def answer(deg):
        rs = ranges[deg]
        if not rs:
            return f"it stays stable up to μ = {mu_max:g}"
        bits = []
        for lo, hi in rs:
            head = "it is unstable already in hover" if (lo == 0.0 and hover_unstable[deg]) else \
                f"it is unstable from μ = {lo:.3f}"
            bits.append(head + (f" up to μ = {mu_max:g}" if hi is None else f" to μ = {hi:.3f}, stable again above"))
        return ", and ".join(bits)

    groups: dict[str, list] = {}
    for deg in ranges:
        groups.setdefault(answer(deg), []).append(deg)
    parts = []
    for text, degs in groups.items():
        which = " and ".join(f"{d:g}°" for d in degs)
        parts.append(f"at θ₀ = {which} {text}")
    s = "; ".join(parts)
    return s[0].upper() + s[1:] + "."


def own_lag_sentence(name: str, lag_frequency: float, damper: float, collective_deg: float, from_file: bool, ranges,
                     growth_with_lag: float, growth_flap_only: float, mu_max: float) -> str:
    """What a blade's own lag adds in forward flight: its rigid flap–lag blade's unstable advance-ratio ranges
    (``ranges`` of :func:`~rotorflutter.studies.flap_lag_forward.unstable_ranges`) against its flapping alone."""
    where = "its file's collective" if from_file else "the chapter's collective"
    damp = f", lag damper {damper:.3f} I_bΩ" if damper else ", no lag damper"
    head = (f"With its own lag (ν_ζ = {lag_frequency:.3f}/rev{damp}) at {where}, θ₀ = {collective_deg:.1f}°, the "
            f"rigid flap–lag blade of the {name} ")
    if not ranges:
        head += (f"stays stable up to μ = {mu_max:g}, its largest Floquet real part {growth_with_lag:.4f} per rev")
    else:
        bits = [f"from μ = {lo:.3f}" + (f" to {hi:.3f}" if hi is not None else f" up to {mu_max:g}")
                for lo, hi in ranges]
        head += "is unstable " + " and ".join(bits)
    flap = ("stable" if growth_flap_only < 0 else "unstable")
    return (head + f". Its flapping alone, without lag, is {flap} over the same advance ratios (largest real part "
            f"{growth_flap_only:.4f} per rev).")
