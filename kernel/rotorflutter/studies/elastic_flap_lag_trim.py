"""The trim of the elastic flap–lag–torsion blade (:mod:`rotorflutter.studies.elastic_flap_lag`): the state its
perturbations are linearised about, in hover by the rule of that module (momentum inflow, the deflections that
balance the steady loads, the twist that balances the propeller and bending–torsion moments, to a fixed point), and
the limits of moderate deflection the linear model is taken to hold for.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..structure.ritz_bases import bending_basis, torsion_basis, turned_stiffness

#: Gauss–Legendre points and weights on the beam [0, 1], the strips and integrals of the elastic blade.
_GX, _GW = np.polynomial.legendre.leggauss(120)
_GX, _GW = 0.5 * (_GX + 1.0), 0.5 * _GW

#: The largest trim slope (rad) of the flap or the lag, and the largest trim twist (rad), that the linear trim and
#: the moderate-deflection couplings are taken to hold for: beyond them :class:`TrimLimitError`.
TRIM_SLOPE_LIMIT, TRIM_TWIST_LIMIT = 0.5, 0.3


class TrimLimitError(ValueError):
    """The trim deflects the blade beyond :data:`TRIM_SLOPE_LIMIT` or :data:`TRIM_TWIST_LIMIT`: the linear model
    does not describe it."""


@dataclass(frozen=True)
class ElasticTrim:
    """The trim: inflow λ (over ΩR), the Ritz coordinates of the steady flap, lag and twist, the tip values (flap
    and lag over L, twist in rad), and in forward flight the cyclic pitch θ1c, θ1s (rad; 0 in hover)."""

    inflow: float
    flap: np.ndarray
    lag: np.ndarray
    twist: np.ndarray
    tip_flap: float
    tip_lag: float
    tip_twist: float
    theta_1c: float = 0.0
    theta_1s: float = 0.0


def _inflow(blade, theta_x):
    """Momentum inflow λ (over ΩR) for the pitch Θ at the Gauss points: 2λ² = C_T (blade-element thrust)."""
    e = blade.offset
    xr = (e + _GX) / (1.0 + e)
    k = 0.5 * blade.solidity * blade.lift_slope / (1.0 + e)
    b, c = k * np.sum(_GW * xr), k * np.sum(_GW * theta_x * xr ** 2)
    s = np.sign(c)
    return float(s * (-b + np.sqrt(b * b + 8.0 * abs(c))) / 4.0)


def hover_trim(model, iterations: int = 100, tolerance: float = 1e-13) -> ElasticTrim:
    """The hover trim of a :class:`rotorflutter.studies.elastic_flap_lag._Model` (the module's rule)."""
    b, nw, nv, nt = model.blade, *model.sizes
    g6, delta = b.lock / 6.0, b.drag / b.lift_slope
    (pp, _, _), (ps, _, _), (ch, _) = model.phi, model.psi, model.chi
    twist = np.zeros(nt)
    for _ in range(iterations):
        theta_x = model.theta0 + ch @ twist
        lam = _inflow(b, theta_x)
        lp = lam * (1.0 + b.offset)
        f = np.concatenate([model.integral(pp, (theta_x * model.x ** 2 - lp * model.x)[:, None], g6)[:, 0],
                            model.integral(ps, (theta_x * lp * model.x - lp ** 2 + delta * model.x ** 2)[:, None],
                                           g6)[:, 0]])
        q = np.linalg.solve(model.bending_stiffness(theta_x), f)
        if nt == 0:
            break
        new = twist_step(model, q, twist, theta_x)
        done = np.max(np.abs(new - twist)) < tolerance
        twist = new
        if done:
            break
        if np.abs(ch @ twist).max() > 2.0 * TRIM_TWIST_LIMIT:
            check_trim(model, q, twist)  # raises: the iteration has left the moderate twists
    else:
        raise TrimLimitError(f"elastic flap–lag blade: at θ₀ = {np.degrees(model.theta0):.1f}° the trim's twist "
                             "does not settle: the bending–torsion moment of the trim outgrows the torsion "
                             "stiffness, beyond the linear model")
    check_trim(model, q, twist)
    one = np.ones(1)
    tip = [(bending_basis(model.basis, nw, one)[0] @ q[:nw])[0], (bending_basis(model.basis, nv, one)[0] @ q[nw:])[0],
           (torsion_basis(nt, one)[0] @ twist)[0] if nt else 0.0]
    return ElasticTrim(lam, q[:nw], q[nw:], twist, *map(float, tip))


def twist_step(model, q, twist, theta_x):
    """One Newton step on the trim twist: GJ φ″ balances the propeller moment ½k_m² sin 2Θ and the bending–torsion
    moment ½κ₀ᵀK′κ₀ of the deflection ``q`` at the pitch Θ(s) = ``theta_x``; the slope of both in the twist (the
    propeller moment's k_m² cos 2Θ and ½κ₀ᵀK″κ₀) makes the step."""
    b, nw = model.blade, model.sizes[0]
    (_, _, cp), (_, _, cq), (ch, dch) = model.phi, model.psi, model.chi
    gj, k2 = b.torsion_stiffness, b.torsion_inertia ** 2
    kappa = np.column_stack([cp @ q[:nw], cq @ q[nw:]])
    _, d, dd = turned_stiffness(b.flap_stiffness, b.lag_stiffness, theta_x)
    torque = 0.5 * k2 * np.sin(2 * theta_x) + 0.5 * np.einsum("ni,nij,nj->n", kappa, d, kappa)
    slope = k2 * np.cos(2 * theta_x) + 0.5 * np.einsum("ni,nij,nj->n", kappa, dd, kappa)
    kt = gj * model.integral(dch, dch) + model.integral(ch, ch, slope)
    return twist + np.linalg.solve(kt, -(gj * model.integral(dch, dch) @ twist
                                         + model.integral(ch, torque[:, None])[:, 0]))


def check_trim(model, q, twist):
    """:class:`TrimLimitError` where the trim's slopes or twist pass the limits of the linear model."""
    nw = model.sizes[0]
    slope = max(np.abs(model.phi[1] @ q[:nw]).max(), np.abs(model.psi[1] @ q[nw:]).max(initial=0.0))
    turn = np.abs(model.chi[0] @ twist).max(initial=0.0)
    if slope > TRIM_SLOPE_LIMIT or turn > TRIM_TWIST_LIMIT:
        raise TrimLimitError(
            f"elastic flap–lag blade: at θ₀ = {np.degrees(model.theta0):.1f}° the trim turns the blade by "
            f"{slope:.2f} rad in bending and {turn:.2f} rad in twist, beyond the moderate deflections "
            f"({TRIM_SLOPE_LIMIT:g} and {TRIM_TWIST_LIMIT:g} rad) the linear model holds for")
