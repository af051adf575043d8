r"""The rigid flap–lag blade in forward flight: periodic coefficients, Floquet theory (the problem of Peters, J. AHS
20(4), 1975).

The blade of :mod:`rotorflutter.studies.rigid_flap_lag` (centre hinges, root springs, quasi-steady strips, uniform
inflow) at advance ratio μ. The strip at x = r/R of a blade at azimuth ψ, flapping β and lagging ζ, meets

.. math:: u_T = x(1 - \zeta') + \mu\sin(\psi - \zeta),\qquad u_P = \lambda + x\beta' + \mu\beta\cos(\psi - \zeta),

(over ΩR; the lag turns the blade, so the free stream's components are those at ψ − ζ). The flap and lag moments
are those of the hover model, :math:`\tfrac{\gamma}{2}\int_0^1 x(\theta u_T^2 - u_Pu_T)dx` and
:math:`\tfrac{\gamma}{2}\int_0^1 x(\theta u_Pu_T - u_P^2 + \delta u_T^2)dx`, with the pitch
:math:`\theta = \theta_0 + \theta_{1c}\cos\psi + \theta_{1s}\sin\psi` (signed :math:`u_T`: reversed flow is not
treated, a small region for μ ≲ 0.5). Their perturbations are integrated over the span by Gauss–Legendre
quadrature at every azimuth, so no term is expanded by hand.

**Trim rule.** Collective θ₀ is given; the cyclic pitch holds the tip-path plane perpendicular to the shaft (no
first-harmonic flapping: the first harmonics of the flap moment vanish with β = β₀); the inflow is uniform, from
momentum theory with the shaft upright, :math:`\lambda = C_T / (2\sqrt{\mu^2 + \lambda^2})`, :math:`C_T` from the
blade elements; the coning β₀ and steady lag ζ₀ balance the mean moments through the springs (at θ₀). Higher
harmonics of the trim flapping and lag are left out, so the perturbation is about a constant β₀, ζ₀.

**Perturbation.** Flap: :math:`\beta'' + C_{11}\beta' + C_{12}\zeta' + K_{11}\beta + K_{12}\zeta = 0`, lag
likewise, with the hover model's Coriolis pair :math:`\mp 2\beta_0` and springs (evaluated at the instantaneous
pitch where the blade carries flexibility, R > 0), and the aerodynamic coefficients now periodic in ψ. The Floquet
exponents η = ln Λ / 2π of the monodromy matrix (fourth-order piecewise exponentials) are per rev, their
frequencies known modulo 1/rev.

**Closed-form limits** (the tests check them): at μ = 0 the exponents are the hover model's roots (mod i); by
Liouville's formula the four exponents' real parts sum to minus the azimuthal mean of the damping matrix's trace;
in vacuum they lie on the imaginary axis.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .rigid_flap_lag import FlapLagBlade, stiffness, structural_stiffness

_X, _W = np.polynomial.legendre.leggauss(24)
_X, _W = 0.5 * (_X + 1.0), 0.5 * _W  # Gauss–Legendre on [0, 1]


@dataclass(frozen=True)
class ForwardTrim:
    """The trim of the rule above: inflow λ, cyclic pitch θ1c, θ1s (rad), coning β₀ and steady lag ζ₀ (rad),
    thrust coefficient C_T."""

    inflow: float
    theta_1c: float
    theta_1s: float
    coning: float
    lag: float
    thrust: float


def _moments(blade: FlapLagBlade, psi, theta, lam, beta0, mu):
    """Mean-state flap and lag moments (per I_bΩ²) at the azimuths ``psi`` (arrays), β = β₀, no perturbation."""
    x = _X[None, :]
    ut = x + mu * np.sin(psi)[:, None]
    up = lam + mu * beta0 * np.cos(psi)[:, None]
    th = theta[:, None]
    delta = blade.drag / blade.lift_slope
    mb = 0.5 * blade.lock * ((x * (th * ut ** 2 - up * ut)) @ _W)
    mz = 0.5 * blade.lock * ((x * (th * up * ut - up ** 2 + delta * ut ** 2)) @ _W)
    return mb, mz


def _inflow(ct_of, mu: float) -> float:
    """λ ≥ 0 with 2λ√(μ² + λ²) = C_T(λ) (momentum theory, shaft upright; C_T decreases with λ)."""
    from scipy.optimize import brentq

    f = lambda lam: 2.0 * lam * np.sqrt(mu ** 2 + lam ** 2) - ct_of(lam)  # noqa: E731
    if f(0.0) >= 0.0:  # no thrust: no induced inflow
        return 0.0
    hi = 0.1
    while f(hi) < 0.0:
        hi *= 2.0
    return float(brentq(f, 0.0, hi, xtol=1e-15))


def trim(blade: FlapLagBlade, theta0: float, mu: float, iterations: int = 50) -> ForwardTrim:
    """The trim state at collective θ₀ (rad) and advance ratio μ (see the module's trim rule)."""
    psi = (np.arange(64) + 0.5) * (2.0 * np.pi / 64)
    c, s = np.cos(psi), np.sin(psi)
    sa = blade.solidity * blade.lift_slope
    k = stiffness(blade, theta0)
    t1c = t1s = beta0 = 0.0
    lam = 0.0

    def thrust(lam_, t1s_):
        return 0.5 * sa * (theta0 * (1.0 / 3.0 + 0.5 * mu ** 2) + 0.5 * mu * t1s_ - 0.5 * lam_)

    for _ in range(iterations):
        lam = _inflow(lambda lam_: thrust(lam_, t1s), mu)

        def harmonics(a, b):  # the flap moment's first harmonics, linear in the cyclic pitch
            mb, _ = _moments(blade, psi, theta0 + a * c + b * s, lam, beta0, mu)
            return np.array([np.mean(mb * c), np.mean(mb * s)])

        h0 = harmonics(0.0, 0.0)
        jac = np.column_stack([harmonics(1.0, 0.0) - h0, harmonics(0.0, 1.0) - h0])
        if blade.lock == 0.0:  # in vacuum no air moment to trim: no cyclic pitch
            t1c_new = t1s_new = 0.0
        else:
            t1c_new, t1s_new = np.linalg.solve(jac, -h0)
        mb, mz = _moments(blade, psi, theta0 + t1c_new * c + t1s_new * s, lam, beta0, mu)
        beta0_new, zeta0 = np.linalg.solve(k, [np.mean(mb), np.mean(mz)])
        done = max(abs(t1s_new - t1s), abs(t1c_new - t1c), abs(beta0_new - beta0)) < 1e-13
        t1c, t1s, beta0 = float(t1c_new), float(t1s_new), float(beta0_new)
        if done:
            break
    return ForwardTrim(float(lam), t1c, t1s, beta0, float(zeta0), float(thrust(lam, t1s)))


def matrices(blade: FlapLagBlade, tr: ForwardTrim, theta0: float, mu: float, psi: float, coning: float | None = None):
    """(C, K) of the perturbation in (β, ζ) at azimuth ψ (per rev, per rev²) about the trim ``tr``; ``coning``
    replaces β₀ (to check the Coriolis pair in vacuum)."""
    b0 = tr.coning if coning is None else float(coning)
    x, w = _X, _W
    th = theta0 + tr.theta_1c * np.cos(psi) + tr.theta_1s * np.sin(psi)
    cp, sp = np.cos(psi), np.sin(psi)
    ut = x + mu * sp
    up = tr.inflow + mu * b0 * cp
    g2, delta = 0.5 * blade.lock, blade.drag / blade.lift_slope
    # δu_T = −x ζ' − μ cosψ ζ;  δu_P = x β' + μ cosψ β + μ β₀ sinψ ζ
    fa = 2.0 * th * ut - up  # ∂(θu_T² − u_Pu_T)/∂u_T
    fb = -ut  # … /∂u_P
    ga = th * up + 2.0 * delta * ut  # ∂(θu_Pu_T − u_P² + δu_T²)/∂u_T
    gb = th * ut - 2.0 * up  # … /∂u_P
    i = lambda f: g2 * float(np.sum(w * x * f))  # noqa: E731  (γ/2)∫x f dx
    a_bb1, a_bb = i(fb * x), i(fb * mu * cp)
    a_bz1, a_bz = i(fa * -x), i(fa * -mu * cp + fb * mu * b0 * sp)
    a_zb1, a_zb = i(gb * x), i(gb * mu * cp)
    a_zz1, a_zz = i(ga * -x), i(ga * -mu * cp + gb * mu * b0 * sp)
    c = np.array([[-a_bb1, -a_bz1 - 2.0 * b0], [2.0 * b0 - a_zb1, -a_zz1 + blade.lag_damper]])
    ks = structural_stiffness(blade, th) + np.diag([1.0, 0.0])
    k = ks - np.array([[a_bb, a_bz], [a_zb, a_zz]])
    return c, k


def state_matrix(blade, tr, theta0, mu, psi, coning=None) -> np.ndarray:
    """The 4 × 4 state matrix of x = (β, ζ, β′, ζ′) at azimuth ψ."""
    c, k = matrices(blade, tr, theta0, mu, psi, coning)
    a = np.zeros((4, 4))
    a[:2, 2:] = np.eye(2)
    a[2:, :2] = -k
    a[2:, 2:] = -c
    return a


def monodromy(blade: FlapLagBlade, theta0: float, mu: float, steps: int = 128, coning: float | None = None):
    """Φ(2π) of the perturbation about the trim, by the fourth-order piecewise exponentials of
    :mod:`rotorflutter.solvers.floquet`, and the trim."""
    from ..solvers.floquet import GAUSS, expm, step_product

    tr = trim(blade, theta0, mu)
    h = 2.0 * np.pi / steps
    phi = np.eye(4)
    for n in range(steps):
        a1 = state_matrix(blade, tr, theta0, mu, (n + GAUSS[0]) * h, coning)
        a2 = state_matrix(blade, tr, theta0, mu, (n + GAUSS[1]) * h, coning)
        phi = step_product(a1, a2, h, expm) @ phi
    return phi, tr


def exponents(blade: FlapLagBlade, theta0: float, mu: float, steps: int = 128, coning: float | None = None):
    """The four Floquet exponents η = ln Λ / 2π, per rev (frequencies in (−½, ½]), real part descending."""
    phi, _ = monodromy(blade, theta0, mu, steps, coning)
    eta = np.log(np.linalg.eigvals(phi).astype(complex)) / (2.0 * np.pi)
    return eta[np.argsort(-eta.real)]


def mean_damping_trace(blade: FlapLagBlade, theta0: float, mu: float, points: int = 256) -> float:
    """The azimuthal mean of tr C (per rev): minus the sum of the exponents' real parts (Liouville's formula)."""
    tr = trim(blade, theta0, mu)
    psi = (np.arange(points) + 0.5) * (2.0 * np.pi / points)
    return float(np.mean([np.trace(matrices(blade, tr, theta0, mu, p)[0]) for p in psi]))


def growth_against_advance_ratio(blade: FlapLagBlade, theta0: float, advance_ratios, steps: int = 128):
    """The largest real part of the Floquet exponents (per rev; > 0: unstable) at each advance ratio."""
    return np.array([float(exponents(blade, theta0, float(mu), steps).real.max()) for mu in advance_ratios])


def first_unstable_advance_ratio(blade: FlapLagBlade, theta0: float, mu_max: float = 0.6, step: float = 0.02,
                                 steps: int = 128, tolerance: float = 1e-4):
    """The lowest advance ratio (0 … ``mu_max``) at which a Floquet exponent's real part turns positive, bracketed on
    a ``step`` grid and bisected to ``tolerance`` (the first of :func:`unstable_ranges`): 0 if the blade is already
    unstable in hover, None if it stays stable."""
    ranges = unstable_ranges(blade, theta0, np.arange(0.0, mu_max + 0.5 * step, step), steps, tolerance)
    return ranges[0][0] if ranges else None


def unstable_ranges(blade: FlapLagBlade, theta0: float, advance_ratios, steps: int = 128,
                    tolerance: float = 1e-4, growth=None) -> list[tuple[float, float | None]]:
    """The advance-ratio intervals (lo, hi) on which a Floquet exponent grows, each end bisected to ``tolerance``
    between the grid's ``advance_ratios``; lo = the first grid value where the grid starts unstable, hi = None where
    the blade is still unstable at the last one. ``growth``: the grid's :func:`growth_against_advance_ratio`, if
    the caller has it already."""
    return advance_ratio_ranges(lambda mu: float(exponents(blade, theta0, mu, steps).real.max()), advance_ratios,
                                tolerance, growth)


def advance_ratio_ranges(top, advance_ratios, tolerance: float, growth=None) -> list[tuple[float, float | None]]:
    """The intervals of the advance ratios on which ``top(μ)`` (the largest real part) is positive, each end bisected
    to ``tolerance`` (see :func:`unstable_ranges`)."""
    mus = [float(m) for m in advance_ratios]

    def cross(a, b, rising):
        while b - a > tolerance:
            mid = 0.5 * (a + b)
            if (top(mid) > 0.0) == rising:
                b = mid
            else:
                a = mid
        return 0.5 * (a + b)

    g = [top(m) for m in mus] if growth is None else [float(x) for x in growth]
    out, start = [], (mus[0] if g[0] > 0 else None)
    for (m0, g0), (m1, g1) in zip(zip(mus, g), zip(mus[1:], g[1:])):
        if g0 <= 0.0 < g1:
            start = cross(m0, m1, rising=True)
        elif g0 > 0.0 >= g1 and start is not None:
            out.append((start, cross(m0, m1, rising=False)))
            start = None
    if start is not None:
        out.append((start, None))
    return out
