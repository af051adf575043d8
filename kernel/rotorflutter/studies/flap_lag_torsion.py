"""Studies of the elastic flap–lag–torsion blade in hover (:mod:`rotorflutter.studies.elastic_flap_lag`): the
blade of a blade file, the labels of its roots, the first lag mode followed through the collective, and the
critical collective (the first root of any kind, real ones too, with a positive real part).
"""
from __future__ import annotations

import numpy as np

from .elastic_flap_lag import PARTS, ElasticBlade, ElasticRoots, roots
from .rigid_flap_lag import DEFAULT_BLADES

#: A root grows when its real part exceeds this, per rev: a neutral root's round-off (1e-14) is not growth.
GROWTH_TOLERANCE = 1e-9
#: The label letter of each part: f flap, l lag, F torsion (as the book's f1, l1, F1).
LETTERS = {"flap": "f", "lag": "l", "torsion": "F"}


def lag_branch(blade: ElasticBlade, collectives, modes=(5, 5, 3)):
    """Follow the first lag mode from zero pitch through the collectives (rad, ascending from 0): at each step the
    root nearest the last one. Returns (roots, shares) along the branch — the branch keeps its identity where its
    energy turns mostly to flap (the labels of :meth:`ElasticRoots.part` name what dominates at each point)."""
    thetas = np.asarray(collectives, float)
    if thetas.size == 0 or thetas[0] != 0.0 or np.any(np.diff(thetas) <= 0):
        raise ValueError("lag_branch: the collectives must start at 0 and ascend")
    out, shares, last = [], [], None
    for th in thetas:
        r = roots(blade, th, modes)
        upper = np.flatnonzero(r.roots.imag >= -1e-12)
        if last is None:
            i = upper[[r.part(j) for j in upper].index("lag")]
        else:
            i = upper[np.argmin(np.abs(r.roots[upper] - last))]
        last = r.roots[i]
        out.append(complex(last))
        shares.append(r.shares[i])
    return np.array(out), np.array(shares)


def from_blade(blade, drag: float | None = None, lag_damper: float | None = None, lift_slope: float = 2.0 * np.pi,
               torsion: bool = True) -> ElasticBlade:
    """The elastic blade of a blade file's uniform blade (hinge-to-tip beam L = R − e): EI₁, EI₂ = the file's
    ``flap_stiffness``, ``lag_stiffness`` over m L⁴ Ω²; a hinged file is hinged in flap and lag at its hinge offset
    (its ``lag_spring`` over I_b Ω², its ``lag_damper`` over I_b Ω, I_b = m L³/3), a cantilevered one clamped in
    both; ν_φ from GJ and I_α with the torsion root clamped (a control spring is not modelled here);
    k_m = √(I_α/m); γ over L; σ from the blade count; c_d0 the file's ``profile_drag``. ``drag`` and
    ``lag_damper`` (over I_b Ω) replace the file's. A one-line error where the file has no lag stiffness or no
    rotor."""

    if blade.lag_stiffness is None:
        raise ValueError(f"{blade.source}: lag_stiffness is not given, so the blade has no lag to model (give EIyy, "
                         "the in-plane bending stiffness, in N·m² or lbf·in²)")
    length = blade.radius - blade.hinge_offset
    if blade.rotor_speed <= 0 or length <= 0:
        raise ValueError(f"{blade.source}: the elastic flap–lag blade needs a rotor (rotor_speed above 0) and a "
                         "span from the hinge to the tip")
    scale = blade.mass_per_length * length ** 4 * blade.rotor_speed ** 2
    k_m = np.sqrt(blade.pitch_inertia / blade.mass_per_length)
    nu_phi = np.sqrt(1.0 + blade.torsional_stiffness * (0.5 * np.pi) ** 2
                     / (blade.pitch_inertia * length ** 2 * blade.rotor_speed ** 2))
    n = blade.blade_count or DEFAULT_BLADES
    inertia_rate = blade.mass_per_length * length ** 3 / 3.0 * blade.rotor_speed  # I_b Ω
    hinged = blade.root == "hinged"
    if lag_damper is None:
        lag_damper = (blade.lag_damper or 0.0) / inertia_rate if hinged else 0.0
    springs = (0.0, (blade.lag_spring or 0.0) / (inertia_rate * blade.rotor_speed) if hinged else 0.0)
    lock = 3.0 * blade.air_density * lift_slope * blade.chord * length / blade.mass_per_length
    try:
        return _elastic_blade(blade, scale, k_m, nu_phi, torsion, length, lock, n, lift_slope, drag, hinged, springs,
                              lag_damper)
    except ValueError as exc:
        raise ValueError(f"{blade.source}: {exc}") from None


def _elastic_blade(blade, scale, k_m, nu_phi, torsion, length, lock, n, lift_slope, drag, hinged, springs,
                   lag_damper):
    return ElasticBlade(flap_stiffness=float(blade.flap_stiffness / scale),
                        lag_stiffness=float(blade.lag_stiffness / scale),
                        torsion_frequency=float(nu_phi) if torsion else None, torsion_inertia=float(k_m / length),
                        chord=float(blade.chord / length), lock=float(lock),
                        solidity=float(n * blade.chord / (np.pi * blade.radius)), lift_slope=float(lift_slope),
                        drag=float(blade.profile_drag if drag is None else drag), root=blade.root,
                        offset=float(blade.hinge_offset / length), root_springs=(0.0, float(springs[1])),
                        lag_damper=float(lag_damper) if hinged else 0.0)


def labels(r: ElasticRoots, hinged: bool) -> list[str]:
    """A label for each root of ``r`` (its order): the part holding the largest share of its energy and its rank by
    frequency among that part's roots of non-negative frequency — f0, l0 the rigid flap and lag modes of a hinged
    blade (its lowest flap- and lag-dominated roots), f1, l1 … the elastic ones, F1 … torsion; a real root adds
    "(real)", a root of negative frequency the label of its conjugate."""
    rank = {p: (0 if hinged and p != "torsion" else 1) for p in PARTS}
    out = [""] * len(r.roots)
    upper = [i for i in np.argsort(r.roots.imag, kind="stable") if r.roots[i].imag >= -1e-12]
    for i in upper:
        part = r.part(i)
        out[i] = f"{LETTERS[part]}{rank[part]}" + (" (real)" if abs(r.roots[i].imag) < 1e-9 else "")
        rank[part] += 1
    for i, s in enumerate(r.roots):
        if not out[i]:
            j = int(np.argmin(np.abs(r.roots - s.conjugate())))
            out[i] = out[j]
    return out


def critical_collective(blade: ElasticBlade, theta_max: float, modes=(5, 5, 3), points: int = 41,
                        tolerance: float = 1e-5):
    """The first instability on the way up from zero collective: the lowest θ₀ (rad, up to ``theta_max``) at which
    any root — oscillatory or real — has a positive real part, bracketed on ``points`` collectives and bisected to
    ``tolerance``; a real part counts from :data:`GROWTH_TOLERANCE` (below it, round-off of a neutral root).

    Returns None (stable throughout) or a dict: ``theta`` (rad; 0 when already unstable at zero pitch), ``root``
    (per rev, just past the boundary), ``shares`` (its flap, lag and torsion energy), ``part`` and ``label``. Where
    the trim leaves the linear model's moderate deflections first (:func:`valid_collective`), ``theta`` is None and
    ``limit`` (rad) says where: stable up to there, unknown beyond."""
    from .elastic_flap_lag import TrimLimitError

    grid = np.linspace(0.0, theta_max, int(points))
    found = None
    for k, t in enumerate(grid):
        try:
            growth = roots(blade, t, modes).growth
        except TrimLimitError:  # the trim leaves the linear model between the last grid point and this one
            limit = 0.0 if k == 0 else valid_collective(blade, t, modes, points=2, low=grid[k - 1])
            if k and roots(blade, limit, modes).growth > GROWTH_TOLERANCE:  # unstable just inside: bisect there
                grid, found = np.array([grid[k - 1], limit]), 1
                break
            return {"theta": None, "limit": float(limit), "root": None, "shares": None, "part": None, "label": None}
        if growth > GROWTH_TOLERANCE:
            found = k
            break
    if found is None:
        return None
    lo, hi = (0.0, 0.0) if found == 0 else (grid[found - 1], grid[found])
    while hi - lo > tolerance:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if roots(blade, mid, modes).growth > GROWTH_TOLERANCE else (mid, hi)
    r = roots(blade, hi, modes)
    i = int(np.argmax(r.roots.real + 1e-12 * (r.roots.imag >= 0)))
    return {"theta": float(0.5 * (lo + hi)) if found else 0.0, "root": complex(r.roots[i]),
            "shares": r.shares[i].copy(), "part": r.part(i), "label": labels(r, blade.root == "hinged")[i],
            "limit": None}


def reduced_frequency(blade: ElasticBlade, frequency: float, station: float = 0.75) -> float:
    """k = ω b / U of a root of ``frequency`` (per rev) at the fraction ``station`` of the beam: ν c̄ / (2(e + s)).
    The quasi-steady strips (C(k) = 1) hold for k well below 0.1."""
    return float(abs(frequency) * blade.chord / (2.0 * (blade.offset + station)))


def hub_and_blade(flap_frequency: float, lag_frequency: float, coupling: float, functions: int = 5,
                  **parameters) -> ElasticBlade:
    """Hodges and Ormiston's variable structural coupling: an elastic blade on hub springs (flap and lag, inboard of
    the pitch bearing, so they do not turn with the pitch; the blade's stiffness does) whose first rotating flap and
    lag frequencies at zero pitch are ``flap_frequency`` and ``lag_frequency`` (per rev), with the blade's share R =
    ``coupling`` of the root-to-tip compliance. R is the rigid model's: a tip force P bends the blade by
    PL³/(3EI) and turns the hub spring k by PL/k, so R = (L/(3EI)) / (L/(3EI) + 1/k) in each direction. R = 1 is
    the cantilever (:func:`~rotorflutter.studies.elastic_flap_lag.stiffness_for_frequencies`); as R → 0 the blade
    stiffens into the rigid flap–lag blade on its springs. ``functions`` Ritz functions per bending direction (the
    rigid mode among them) set the frequencies; ``parameters`` are the other :class:`ElasticBlade` fields."""
    from dataclasses import replace

    from scipy.optimize import brentq

    from .elastic_flap_lag import stiffness_for_frequencies

    if not 0.0 < coupling <= 1.0:
        raise ValueError(f"hub_and_blade: the coupling R must be above 0 and at most 1, got {coupling!r} (R = 0 is "
                         "the rigid blade of rotorflutter.studies.rigid_flap_lag)")
    if coupling == 1.0:
        return ElasticBlade(*stiffness_for_frequencies(flap_frequency, lag_frequency), **parameters)
    ratio = 9.0 * coupling / (1.0 - coupling)  # the hub spring (per rev² over I_bΩ²) per unit EI/(m L⁴Ω²)
    probe = ElasticBlade(1.0, 1.0, root="hinged", root_springs=(ratio, ratio), lock=0.0)

    def first(part, log_ei):
        ei = float(np.exp(log_ei))
        b = replace(probe, flap_stiffness=ei, lag_stiffness=ei, root_springs=(ratio * ei, ratio * ei))
        r = roots(b, 0.0, (functions, functions, 0))
        return min(s.imag for i, s in enumerate(r.roots) if s.imag > 1e-9 and r.part(i) == part)

    ei_flap = float(np.exp(brentq(lambda x: first("flap", x) - flap_frequency, -12.0, 12.0, xtol=1e-13)))
    ei_lag = float(np.exp(brentq(lambda x: first("lag", x) - lag_frequency, -12.0, 12.0, xtol=1e-13)))
    return ElasticBlade(ei_flap, ei_lag, root="hinged", root_springs=(ratio * ei_flap, ratio * ei_lag),
                        **{"coupling": 0.0, **parameters})



def valid_collective(blade: ElasticBlade, theta_max: float, modes=(5, 5, 3), points: int = 41,
                     tolerance: float = 1e-4, low: float = 0.0) -> float:
    """The highest collective (rad, at most ``theta_max``) up to which the trim stays within the linear model's
    moderate deflections (:class:`~rotorflutter.studies.elastic_flap_lag.TrimLimitError` beyond), bracketed on
    ``points`` collectives from ``low`` (0, or a collective known to be within them) and bisected; ``low`` if even
    it passes them."""
    from .elastic_flap_lag import TrimLimitError

    def ok(t):
        try:
            roots(blade, t, modes)
        except TrimLimitError:
            return False
        return True

    grid = np.linspace(low, theta_max, int(points))
    bad = next((k for k, t in enumerate(grid) if not ok(t)), None)
    if bad is None:
        return float(theta_max)
    if bad == 0:
        return float(low)
    lo, hi = grid[bad - 1], grid[bad]
    while hi - lo > tolerance:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ok(mid) else (lo, mid)
    return float(lo)


def hover_lag_effect(blade, theta_max: float = np.radians(20.0), mode_sets=((5, 5, 3), (7, 7, 4)),
                     points: int = 41) -> dict:
    """What the lag adds in hover, for a blade file: the elastic blade's first instability up to ``theta_max``
    (rad) with and without its lag functions, for each of ``mode_sets`` (the last the check of the others).
    Returns {'with_lag': [result per set], 'without_lag': [...], 'sets': mode_sets} (results as
    :func:`critical_collective`'s), or {'reason': one line} where the file gives no lag to model."""
    try:
        eb = from_blade(blade)
    except ValueError as exc:
        return {"reason": str(exc).removeprefix(f"{blade.source}: ").removeprefix("elastic flap–lag blade: ")}
    sets = [tuple(int(n) for n in m) for m in mode_sets]
    return {"with_lag": [critical_collective(eb, theta_max, m, points) for m in sets],
            "without_lag": [critical_collective(eb, theta_max, (m[0], 0, m[2]), points) for m in sets],
            "sets": sets, "theta_max": float(theta_max)}
