r"""The blade's state matrix at one azimuth in forward flight: periodic coefficients, reversed flow, varying speed.

In forward flight the strip at radius r and azimuth ψ meets the tangential speed
:math:`U_T(r, \psi) = \Omega r + V\sin\psi` (ψ = 90° is the advancing blade the thesis freezes). The perturbation
equations of :mod:`rotorflutter.solvers.statespace` then have coefficients that repeat every revolution:

* **Lag states with a varying free stream.** The lag states are written in the *reduced-time* form of Wagner's
  indicial response (Duhamel's integral in :math:`s = \int U\,dt/b`, with R. T. Jones' exponential approximation):
  :math:`z_l = \lambda_l y_l` and

  .. math:: \dot z_l = \lambda_l(t)\,\bigl(W(t) - z_l\bigr),\qquad
            \lambda_l = \beta_l\beta_e^2 |U_T|/b,\qquad
            \text{circulatory force} = \bigl(W/2 + \textstyle\sum_l A_l z_l\bigr)/\beta_e ,

  the form of Leishman (*Principles of Helicopter Aerodynamics*, 2nd ed., 2006, ch. 8) and of van der Wall &
  Leishman (J. AHS 39(4), 1994) for a time-varying speed. For a constant speed it is the state space of
  :mod:`~rotorflutter.solvers.statespace` exactly: :math:`z = \Lambda y` is a similarity transform
  (:math:`\mathbf D_z = \mathbf T\mathbf D\mathbf T^{-1}`, :math:`\mathbf T = \operatorname{diag}(\mathbf I,
  \mathbf I, \Lambda)`), so the eigenvalues are the same. The z-form stays regular where :math:`U_T \to 0`.
* **Reversed flow** (:math:`U_T < 0`, on the retreating side inside the circle of diameter μR): the strip is
  Theodorsen's airfoil seen from its trailing edge. The air comes from the geometric trailing edge at speed
  :math:`|U_T|`; in that mirrored frame the elastic axis is at :math:`-a`, a nose-up twist θ is a nose-down one, and
  the pitching moment changes sign, while the heave and the lift keep theirs. So the lift due to twist reverses
  (a nose-up twist lifts downward), the lift due to heave velocity still damps, the aerodynamic centre moves to the
  geometric three-quarter chord, and the wake (the lag states' memory) is shed from the geometric leading edge.
  Theodorsen's theory does not cover this well: the Kutta condition is placed at a rounded leading edge, and the
  separated flow of a real reversed-flow region is not modelled. The lag states keep their values across
  :math:`U_T = 0`, where their rate :math:`\lambda_l` vanishes.
* **Compressibility**: the Prandtl–Glauert factor of each strip from its instantaneous Mach number
  :math:`|U_T|/a` (capped at 0.95, as in the snapshot).

Left out: the apparent-mass terms in :math:`\dot U_T` (the lift :math:`\pi\rho b^2\dot U_T\theta`, of relative order
:math:`V\Omega\cos\psi/(U_T\omega)`), the radial flow :math:`V\cos\psi` along the blade, and the trim state
(coning, cyclic pitch, the blade's steady deflections): the motion is about the undeflected blade. Units SI.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..aero.strip import section_value
from .statespace import state_matrix, state_matrix_reference

#: |U_T| below this (m/s) is held there: the lag states' rate is λ ∝ |U_T|, and the z-form divides by λ.
TINY_SPEED = 1e-9


@njit(cache=True)
def _mirrored(shapes, kinds, a, U):
    """(shapes, a, |U|) of strips some of which see reversed flow: twist shapes and elastic axes mirrored there."""
    p, n = shapes.shape
    sh = shapes.copy()
    ae = np.empty(p)
    ue = np.empty(p)
    for e in range(p):
        s = 1.0 if U[e] >= 0.0 else -1.0
        ue[e] = max(abs(U[e]), TINY_SPEED)
        ae[e] = s * section_value(a, e)
        if s < 0.0:
            for i in range(n):
                if kinds[i] == 1:
                    sh[e, i] = -sh[e, i]
    return sh, ae, ue


@njit(cache=True)
def _to_z_form(D, n, nb, nbeta, nU, lag_b):
    """The state matrix of the lag states y → z = λ y (in place): D_z = T D T⁻¹, T = diag(I, I, Λ)."""
    G, L = nb.shape[0], lag_b.shape[0]
    for g in range(G):
        for l in range(L):
            c = 2 * n + g * L + l
            lam = lag_b[l] * nbeta[g] * nbeta[g] * nU[g] / nb[g]
            for i in range(n, 2 * n):
                D[i, c] /= lam
            for j in range(2 * n):
                D[c, j] *= lam
    return D


@njit(cache=True)
def periodic_matrix(mt_inv, K, pirho, shapes, kinds, d, b, a, U, beta, nshapes, nw, nb, na, nU, nbeta, lag_A, lag_b):
    r"""The state matrix (z-form, 2n + G·L square) at one azimuth: the arguments of
    :func:`~rotorflutter.solvers.statespace.state_matrix`, with ``U`` (p,) and ``nU`` (G,) the signed tangential
    speeds :math:`U_T` (m/s) of the strips and of the lag nodes, ``beta`` and ``nbeta`` their Prandtl–Glauert
    factors. See the module for the reversed-flow treatment."""
    sh, ae, ue = _mirrored(shapes, kinds, a, U)
    nsh, nae, nue = _mirrored(nshapes, kinds, na, nU)
    D = state_matrix(mt_inv, K, pirho, sh, kinds, d, b, ae, ue, beta, nsh, nw, nb, nae, nue, nbeta, lag_A, lag_b)
    return _to_z_form(D, shapes.shape[1], nb, nbeta, nue, lag_b)


def periodic_matrix_reference(mt_inv, K, pirho, shapes, kinds, d, b, a, U, beta, nshapes, nw, nb, na, nU, nbeta,
                              lag_A, lag_b):
    """NumPy twin of :func:`periodic_matrix`."""
    kinds = np.asarray(kinds)

    def mirror(sh, a_, u):
        s = np.where(np.asarray(u) >= 0.0, 1.0, -1.0)
        sh = np.where((kinds == 1)[None, :], sh * s[:, None], sh)
        return sh, s * np.broadcast_to(np.asarray(a_, float), s.shape), np.maximum(np.abs(u), TINY_SPEED)

    sh, ae, ue = mirror(np.asarray(shapes, float), a, U)
    nsh, nae, nue = mirror(np.asarray(nshapes, float), na, nU)
    D = state_matrix_reference(mt_inv, K, pirho, sh, kinds, d, b, ae, ue, beta, nsh, nw, nb, nae, nue, nbeta, lag_A,
                               lag_b)
    n = np.asarray(shapes).shape[1]
    lam = (np.asarray(lag_b)[None, :] * (np.asarray(nbeta) ** 2 * nue / np.asarray(nb))[:, None]).ravel()
    D[n:2 * n, 2 * n:] /= lam[None, :]
    D[2 * n:, :2 * n] *= lam[:, None]
    return D


@njit(cache=True)
def strip_speeds(U0, dU, sin_psi, left, right, frac, compressible, speed_of_sound, mach_cap):
    r"""Tangential speeds and Prandtl–Glauert factors of the strips and lag nodes at one azimuth.

    :math:`U_T = U_0 + \sin\psi\,\Delta U` per strip (U0 the speeds in hover, ΔU the forward speed's share, m/s);
    the nodes interpolate the strips (``left``, ``right``, ``frac`` of
    :func:`~rotorflutter.solvers.statespace.quadrature`). Returns (U (p,), β (p,), U_nodes (G,), β_nodes (G,)).
    """
    p = U0.shape[0]
    U = np.empty(p)
    beta = np.ones(p)
    for e in range(p):
        U[e] = U0[e] + sin_psi * dU[e]
        if compressible:
            m = min(abs(U[e]) / speed_of_sound, mach_cap)
            beta[e] = np.sqrt(1.0 - m * m)
    G = left.shape[0]
    nU = np.empty(G)
    nbeta = np.empty(G)
    for g in range(G):
        f = frac[g]
        nU[g] = (1.0 - f) * U[left[g]] + f * U[right[g]]
        nbeta[g] = (1.0 - f) * beta[left[g]] + f * beta[right[g]]
    return U, beta, nU, nbeta
