"""The elastic flap–lag–torsion blade in hover (rotorflutter.studies.flap_lag_torsion) in tables and sentences: the
first instability of each configuration against the number of Ritz functions, and what lag adds to a blade's.
Nothing here computes; the results come in as the dicts of ``critical_collective`` (None: stable)."""
from __future__ import annotations

import math

#: Two mode sets agree on a first instability when both are stable, or both give the same root within this much
#: collective (deg) or this fraction of it, whichever is larger.
AGREE_DEG, AGREE_FRACTION = 0.25, 0.03


def critical_cell(c, theta_max: float) -> str:
    """One result: 'stable to 20°' or '8.42° (l2, 9.30/rev)' (a real root: 'divergence')."""
    if c is None:
        return f"stable to {math.degrees(theta_max):.0f}°"
    if c["theta"] is None:
        return f"stable to {math.degrees(c['limit']):.1f}° (the trim's limit)"
    if c["theta"] == 0.0:
        where = "unstable at zero pitch"
    else:
        where = f"{math.degrees(c['theta']):.2f}°"
    freq = abs(c["root"].imag)
    what = f"{c['label']}, divergence" if freq < 1e-9 else f"{c['label']}, {freq:.2f}/rev"
    return f"{where} ({what})"


def agree(a, b) -> bool:
    """Whether two mode sets' first instabilities are the same (see :data:`AGREE_DEG`)."""
    if a is None or b is None:
        return a is None and b is None
    if a["theta"] is None or b["theta"] is None:  # stable up to a trim limit: the same limit
        return a["theta"] is None and b["theta"] is None and abs(a["limit"] - b["limit"]) <= math.radians(AGREE_DEG)
    if a["label"] != b["label"]:
        return False
    tol = max(math.radians(AGREE_DEG), AGREE_FRACTION * abs(b["theta"]))
    return abs(a["theta"] - b["theta"]) <= tol


def critical_table(rows, mode_sets, theta_max: float, first: str = "lag") -> str:
    """``rows``: [(in-plane words, torsion words, [result per mode set])]: a Markdown table with a column per mode
    set and whether the two largest agree; ``first`` heads the first column."""
    head = f"| {first} | torsion | " + " | ".join(f"{a}+{b}+{c} functions" for a, b, c in mode_sets) + \
        " | the two largest agree |"
    out = [head, "|" + "---|" * (3 + len(mode_sets))]
    for lag, torsion, results in rows:
        cells = [critical_cell(c, theta_max) for c in results]
        ok = "yes" if agree(results[-2], results[-1]) else "**no**"
        out.append(f"| {lag} | {torsion} | " + " | ".join(cells) + f" | {ok} |")
    return "\n".join(out)


def study_sentence(rows, theta_max: float) -> str:
    """What the table says, from the largest mode set: the stable configurations, and each unstable one's first
    instability with whether it is converged."""
    top = max(math.degrees(theta_max), 0.0)
    stable = [f"{lag} and {torsion}" for lag, torsion, res in rows if res[-1] is None and agree(res[-2], res[-1])]
    # rows: [(lag words, torsion words, [result per mode set])], e.g. ("ν_ζ = 1.5/rev", "rigid torsion", …)
    parts = []
    if stable:
        parts.append(f"Up to θ₀ = {top:.0f}° no root of any kind grows for the blade with " + "; ".join(stable))
    for lag, torsion, res in rows:
        c = res[-1]
        if c is None and agree(res[-2], res[-1]):
            continue
        if c is not None and c["theta"] is None:
            parts.append(f"the blade with {lag} and {torsion} is stable up to θ₀ = {math.degrees(c['limit']):.1f}°, "
                         "where its trim leaves the moderate deflections of the linear model")
            continue
        if c is None:
            parts.append(f"the blade with {lag} and {torsion} is stable with the most functions, but not with fewer "
                         f"({critical_cell(res[-2], theta_max)}): not converged")
            continue
        conv = "converged in the functions" if agree(res[-2], c) else "not converged in the functions"
        parts.append(f"the blade with {lag} and {torsion} {_onset(c)} ({conv})")
    return ". ".join(p[0].upper() + p[1:] for p in parts) + "."


def _onset(c) -> str:
    """'first loses stability at θ₀ = 8.45° through l2 at 9.30/rev' (or already at zero pitch, or a divergence)."""
    freq = abs(c["root"].imag)
    how = f"through {c['label']} at {freq:.2f}/rev" if freq >= 1e-9 else f"by divergence of {c['label']}"
    if c["theta"] == 0.0:
        return f"is unstable already at zero pitch, {how}"
    return f"first loses stability at θ₀ = {math.degrees(c['theta']):.2f}° {how}"


def lag_effect_sentence(with_lag, without_lag, theta_max: float, blade_name: str) -> str:
    """What the lag degrees of freedom change in a blade's first instability in hover."""
    top = f"{math.degrees(theta_max):.0f}°"
    if with_lag is None and without_lag is None:
        return f"With and without its lag degrees of freedom, the {blade_name} is stable in hover up to θ₀ = {top}."

    def does(c):
        if c is not None and c["theta"] is None:
            return (f"is stable in hover up to θ₀ = {math.degrees(c['limit']):.1f}°, where its trim leaves the "
                    "moderate deflections of the linear model")
        return f"is stable in hover up to θ₀ = {top}" if c is None else _onset(c) + " in hover"
    return (f"With its lag degrees of freedom the {blade_name} {does(with_lag)}; without them (flap and torsion "
            f"only) it {does(without_lag)}.")


def _ranges_text(ranges, mu_max: float) -> str:
    if not ranges:
        return f"stable up to μ = {mu_max:g}"
    bits = []
    for lo, hi in ranges:
        start = "already in hover" if lo == 0.0 else f"from μ = {lo:.3f}"
        bits.append(start + (f" up to μ = {mu_max:g}" if hi is None else f" to μ = {hi:.3f}"))
    return "unstable " + " and ".join(bits)


def _same_ranges(a, b, tolerance: float = 0.02) -> bool:
    if len(a) != len(b):
        return False
    return all(abs(x0 - y0) <= tolerance and ((x1 is None) == (y1 is None)) and (x1 is None or abs(x1 - y1) <= tolerance)
               for (x0, x1), (y0, y1) in zip(a, b))


def forward_sentence(name: str, collective_deg: float, with_lag, without_lag, mu_max: float, more=None,
                     more_sets=None) -> str:
    """A blade's Floquet answer in forward flight with and without its lag: ``with_lag``, ``without_lag`` the
    unstable advance-ratio ranges of :func:`rotorflutter.studies.elastic_flap_lag_forward.unstable_ranges`;
    ``more`` the ranges with lag and the Ritz functions ``more_sets`` (whether the answer is converged)."""
    text = (f"at θ₀ = {collective_deg:.1f}° {name} is {_ranges_text(with_lag, mu_max)} with its lag, and "
            f"{_ranges_text(without_lag, mu_max)} without it (flap and torsion only)")
    if more is not None:
        n = "+".join(str(k) for k in more_sets)
        if _same_ranges(with_lag, more):
            text += f"; with {n} functions the answer with lag is the same"
        else:
            text += (f"; with {n} functions it is {_ranges_text(more, mu_max)} with its lag, so that answer is not "
                     "converged in the functions")
    return text[0].upper() + text[1:] + "."


def summary_lag_sentence(effect: dict, blade_name: str) -> str:
    """The summary's sentence on the lag (``effect`` of
    :func:`rotorflutter.studies.flap_lag_torsion.hover_lag_effect`): the hover answer with and without lag where
    both sets of Ritz functions agree, or why there is none."""
    if "reason" in effect:
        return f"The elastic flap–lag–torsion model has nothing to say about the {blade_name}: {effect['reason']}."
    w, wo = effect["with_lag"], effect["without_lag"]
    n = "+".join(str(k) for k in effect["sets"][-1])
    if not (agree(w[-2], w[-1]) and agree(wo[-2], wo[-1])):
        return (f"For the {blade_name} its first instability in hover changes with the number of Ritz functions "
                f"(checked with {n}), so it gives no statement here.")
    return lag_effect_sentence(w[-2], wo[-2], effect["theta_max"], blade_name) + \
        f" Both are the same with {n} functions."
