r"""The elastic flap–lag–torsion blade in forward flight: periodic coefficients, Floquet theory.

The blade of :mod:`rotorflutter.studies.elastic_flap_lag` at advance ratio μ. The strip at radius x (in the beam
length L) of a blade at azimuth ψ meets the free stream μ(1 + e) (over ΩL) turned by the local lag slope v′ (as
the rigid blade's by its lag angle, :mod:`rotorflutter.studies.flap_lag_forward`):

.. math:: u_T = x - \dot v + \mu\sin(\psi - v'),\qquad u_P = \lambda + \dot w + \mu w'\cos(\psi - v')
          - \tfrac{\bar c}{2}\dot\phi,

so the perturbations add :math:`-\mu\cos\psi\,v'` to u_T and :math:`\mu\cos\psi\,w' + \mu w_0'\sin\psi\,v'` to
u_P (the radial flow over the flap slope, turned by the lag slope). The loads are the hover model's strips with
the pitch :math:`\Theta(s) + \theta_{1c}\cos\psi + \theta_{1s}\sin\psi + \phi`; the bending stiffness and the root
springs turn with the instantaneous pitch. Signed u_T: reversed flow is not treated (a small region for μ ≲ 0.5).

**Trim rule** (the rigid blade's, for the elastic one). Collective θ₀ is given; the cyclic pitch cancels the first
harmonics of the first flap function's generalised force (for a hinged blade the flap moment about the hinge: no
first-harmonic flapping); the inflow is uniform, from momentum theory with the shaft upright,
:math:`2\lambda\sqrt{\mu^2 + \lambda^2} = C_T`, :math:`C_T` from the blade elements; the flap, lag and twist
deflections balance the loads averaged over the revolution (at the collective). Higher harmonics of the trim
deflections are left out, so the perturbation is about a constant deflected shape, as the rigid blade's about a
constant β₀, ζ₀.

The Floquet exponents η = ln Λ / 2π of the monodromy matrix (fourth-order piecewise exponentials,
:mod:`rotorflutter.solvers.floquet`) are per rev, their frequencies known modulo 1/rev. Checked: at μ = 0 they are
the hover roots; with one rigid flap and lag function they are the rigid flap–lag blade's; by Liouville's formula
their real parts sum to minus the mean trace of M⁻¹C.
"""
from __future__ import annotations

import numpy as np

from .elastic_flap_lag import TRIM_TWIST_LIMIT, ElasticBlade, ElasticTrim, TrimLimitError, _GW, _Model
from .elastic_flap_lag_trim import twist_step
from .flap_lag_forward import _inflow, advance_ratio_ranges
from ..structure.ritz_bases import bending_basis, torsion_basis

#: Azimuths of the trim's averages and harmonics (midpoints), as the rigid blade's trim.
TRIM_AZIMUTHS = 64


def trim(blade: ElasticBlade, theta0: float, mu: float, modes=(3, 3, 2), iterations: int = 100,
         tolerance: float = 1e-13) -> ElasticTrim:
    """The trim at collective θ₀ (rad) and advance ratio μ (see the module's trim rule); at μ = 0 the hover trim."""
    model = _Model(blade, theta0, tuple(modes))
    if mu == 0.0:
        return model.trim()
    return _forward_trim(model, float(mu), iterations, tolerance)


def _forward_trim(model: _Model, mu: float, iterations: int, tolerance: float) -> ElasticTrim:
    b, (nw, nv, nt) = model.blade, model.sizes
    g6, delta = b.lock / 6.0, b.drag / b.lift_slope
    (pp, dp, _), (ps, _, _), (ch, _) = model.phi, model.psi, model.chi
    psi = (np.arange(TRIM_AZIMUTHS) + 0.5) * (2.0 * np.pi / TRIM_AZIMUTHS)
    cps, sps = np.cos(psi)[:, None], np.sin(psi)[:, None]  # (azimuth, strip)
    e, x = b.offset, model.x[None, :]
    mu_l = mu * (1.0 + e)
    sa = b.solidity * b.lift_slope
    q, twist = np.zeros(nw + nv), np.zeros(nt)
    t1c = t1s = lam = 0.0

    def loads(theta, lam_, slope):
        """F_w, F_v (azimuth, strip) over m L Ω² at the trim shape of slope w₀′ and pitch ``theta``."""
        lp = lam_ * (1.0 + e)
        ut, up = x + mu_l * sps, lp + mu_l * slope[None, :] * cps
        return g6 * (theta * ut ** 2 - up * ut), g6 * (theta * up * ut - up ** 2 + delta * ut ** 2)

    for _ in range(iterations):
        theta_s = model.theta0 + ch @ twist  # Θ(s): collective and trim twist
        slope = dp @ q[:nw]

        def thrust(lam_, a=t1c, bb=t1s):  # C_T: the blade elements averaged over the revolution, in R units
            theta = theta_s[None, :] + a * cps + bb * sps
            ut, up = (x + mu_l * sps) / (1.0 + e), lam_ + mu * slope[None, :] * cps
            return float(0.5 * sa * np.mean((theta * ut ** 2 - up * ut) @ _GW) / (1.0 + e))
        lam = _inflow(thrust, mu)

        def harmonics(a, bb):  # the first flap function's generalised force: its first harmonics
            fw, _ = loads(theta_s[None, :] + a * cps + bb * sps, lam, slope)
            g = fw @ (_GW * pp[:, 0])
            return np.array([np.mean(g * cps[:, 0]), np.mean(g * sps[:, 0])])

        if b.lock == 0.0:
            t1c_new = t1s_new = 0.0
        else:
            h0 = harmonics(0.0, 0.0)
            jac = np.column_stack([harmonics(1.0, 0.0) - h0, harmonics(0.0, 1.0) - h0])
            t1c_new, t1s_new = np.linalg.solve(jac, -h0)
        fw, fv = loads(theta_s[None, :] + t1c_new * cps + t1s_new * sps, lam, slope)
        f = np.concatenate([(fw.mean(axis=0) * _GW) @ pp, (fv.mean(axis=0) * _GW) @ ps])
        q_new = np.linalg.solve(model.bending_stiffness(theta_s), f)
        twist_new = twist_step(model, q_new, twist, theta_s) if nt else twist
        change = max(np.max(np.abs(q_new - q)), np.max(np.abs(twist_new - twist), initial=0.0),
                     abs(t1c_new - t1c), abs(t1s_new - t1s))
        q, twist, t1c, t1s = q_new, twist_new, float(t1c_new), float(t1s_new)
        if change < tolerance:
            break
        if nt and np.abs(ch @ twist).max() > 2.0 * TRIM_TWIST_LIMIT:
            model.check_trim(q, twist)  # raises: the iteration has left the moderate twists
    else:
        raise TrimLimitError(f"elastic flap–lag blade: at θ₀ = {np.degrees(model.theta0):.1f}° and μ = {mu:g} the "
                             "trim does not settle, beyond the linear model")
    model.check_trim(q, twist)
    one = np.ones(1)
    tip = [(bending_basis(model.basis, nw, one)[0] @ q[:nw])[0], (bending_basis(model.basis, nv, one)[0] @ q[nw:])[0],
           (torsion_basis(nt, one)[0] @ twist)[0] if nt else 0.0]
    return ElasticTrim(float(lam), q[:nw], q[nw:], twist, *map(float, tip), theta_1c=t1c, theta_1s=t1s)


def _state(model: _Model, tr: ElasticTrim, mu: float, psi: float) -> np.ndarray:
    m, c, k = model.matrices(tr, mu, psi)
    n = m.shape[0]
    a = np.zeros((2 * n, 2 * n))
    a[:n, n:] = np.eye(n)
    a[n:, :n] = -np.linalg.solve(m, k)
    a[n:, n:] = -np.linalg.solve(m, c)
    return a


def monodromy(blade: ElasticBlade, theta0: float, mu: float, modes=(3, 3, 2), steps: int = 64):
    """(Φ(2π), trim): the monodromy matrix of the perturbation about the trim, by fourth-order piecewise
    exponentials over ``steps`` azimuth steps."""
    from ..solvers.floquet import GAUSS, expm, step_product

    model = _Model(blade, theta0, tuple(modes))
    tr = model.trim() if mu == 0.0 else _forward_trim(model, float(mu), 100, 1e-13)
    h = 2.0 * np.pi / steps
    phi = np.eye(2 * sum(model.sizes))
    for n in range(steps):
        a1 = _state(model, tr, mu, (n + GAUSS[0]) * h)
        a2 = _state(model, tr, mu, (n + GAUSS[1]) * h)
        phi = step_product(a1, a2, h, expm) @ phi
    return phi, tr


def exponents(blade: ElasticBlade, theta0: float, mu: float, modes=(3, 3, 2), steps: int = 64) -> np.ndarray:
    """The Floquet exponents η = ln Λ / 2π, per rev (frequencies in (−½, ½]), real part descending."""
    phi, _ = monodromy(blade, theta0, mu, modes, steps)
    eta = np.log(np.linalg.eigvals(phi).astype(complex)) / (2.0 * np.pi)
    return eta[np.argsort(-eta.real)]


def mean_damping_trace(blade: ElasticBlade, theta0: float, mu: float, modes=(3, 3, 2), points: int = 128) -> float:
    """The azimuthal mean of tr(M⁻¹C), per rev: minus the sum of the exponents' real parts (Liouville)."""
    model = _Model(blade, theta0, tuple(modes))
    tr = model.trim() if mu == 0.0 else _forward_trim(model, float(mu), 100, 1e-13)
    psi = (np.arange(points) + 0.5) * (2.0 * np.pi / points)
    total = 0.0
    for p in psi:
        m, c, _ = model.matrices(tr, mu, p)
        total += np.trace(np.linalg.solve(m, c))
    return float(total / points)


def growth_against_advance_ratio(blade: ElasticBlade, theta0: float, advance_ratios, modes=(3, 3, 2),
                                 steps: int = 64) -> np.ndarray:
    """The largest real part of the Floquet exponents (per rev; > 0: unstable) at each advance ratio."""
    return np.array([float(exponents(blade, theta0, float(mu), modes, steps).real.max()) for mu in advance_ratios])


def unstable_ranges(blade: ElasticBlade, theta0: float, advance_ratios, modes=(3, 3, 2), steps: int = 64,
                    tolerance: float = 1e-3, growth=None):
    """The advance-ratio intervals on which a Floquet exponent grows, as
    :func:`rotorflutter.studies.flap_lag_forward.unstable_ranges` (each end bisected to ``tolerance``)."""
    return advance_ratio_ranges(lambda mu: float(exponents(blade, theta0, mu, modes, steps).real.max()),
                                advance_ratios, tolerance, growth)

