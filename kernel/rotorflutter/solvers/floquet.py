r"""Floquet's monodromy matrix of a periodic state space: one revolution of the blade, integrated.

A linear system :math:`\dot x = \mathbf A(t)x` with :math:`\mathbf A(t + T) = \mathbf A(t)` (here the blade in forward
flight, :math:`T = 2\pi/\Omega`, :mod:`rotorflutter.solvers.periodic`) has solutions :math:`x(t) = \mathbf\Phi(t)x(0)`;
the monodromy matrix :math:`\mathbf\Phi(T)` carries a state once round the azimuth. By Floquet's theorem every
solution is a sum of :math:`e^{\eta t}\,p(t)` with :math:`p` periodic and :math:`\eta = \ln\Lambda/T` for the
eigenvalues Λ of Φ(T) (the characteristic multipliers): σ = Re η is the decay rate of the motion averaged over a
revolution, the frequency Im η is known only modulo Ω until the periodic part says which harmonic carries the
motion (:mod:`rotorflutter.studies.floquet`).

Two independent integrations of Φ(T) over N azimuth steps of :math:`h = T/N`:

* :func:`monodromy` — **piecewise exponentials** (Friedmann, Hammond & Woo, IJNME 11, 1977; Friedmann, Comput. Math.
  Appl. 12A, 1986), here in the fourth-order commutator-free form of Blanes & Moan (Appl. Numer. Math. 56, 2006):
  per step, with :math:`\mathbf A_{1,2} = \mathbf A(t + c_{1,2}h)` at the two Gauss points
  :math:`c_{1,2} = \tfrac12 \mp \tfrac{\sqrt3}6`,

  .. math:: \mathbf\Phi \leftarrow e^{h(\alpha_2\mathbf A_1 + \alpha_1\mathbf A_2)}\,
            e^{h(\alpha_1\mathbf A_1 + \alpha_2\mathbf A_2)}\,\mathbf\Phi,\qquad
            \alpha_{1,2} = \tfrac14 \pm \tfrac{\sqrt3}6 .

  Exact for constant coefficients at any N (the two exponentials multiply to :math:`e^{h\mathbf A}`), so frozen
  coefficients reproduce the snapshot's eigenvalues to rounding; the error in the periodic case falls as N⁻⁴.
  Each exponential is a (6, 6) Padé approximant with scaling and squaring (error below 1e-16 of the norm).
* :func:`monodromy_rk4` — the classical explicit Runge–Kutta method on :math:`\dot{\mathbf\Phi} = \mathbf A\mathbf\Phi`
  (stable only for :math:`h\,|\lambda| \lesssim 2.8`: the caller picks N from the largest eigenvalue).

The matrices are balanced by a fixed diagonal similarity (``scale``, e.g. from :func:`scipy.linalg.matrix_balance`)
so that the exponentials' norms reflect the physics, not the units; the result is returned unbalanced.
Compiled (``cache=True``); :func:`monodromy_reference` is the NumPy/SciPy twin.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .periodic import periodic_matrix, periodic_matrix_reference, strip_speeds

_SQ3_6 = np.sqrt(3.0) / 6.0
#: Gauss points of a step and the weights of the fourth-order commutator-free scheme (Blanes & Moan 2006).
GAUSS = (0.5 - _SQ3_6, 0.5 + _SQ3_6)
ALPHA = (0.25 + _SQ3_6, 0.25 - _SQ3_6)
#: (6, 6) Padé coefficients of the exponential.
_PADE6 = (1.0, 0.5, 5.0 / 44.0, 1.0 / 66.0, 1.0 / 792.0, 1.0 / 15840.0, 1.0 / 665280.0)


@njit(cache=True)
def expm(A):
    """The matrix exponential of a real square matrix: (6, 6) Padé with scaling to ‖A‖₁ ≤ 1/2 and squaring."""
    n = A.shape[0]
    norm = 0.0
    for j in range(n):
        s = 0.0
        for i in range(n):
            s += abs(A[i, j])
        norm = max(norm, s)
    sq = 0
    if norm > 0.5:
        sq = int(np.ceil(np.log2(norm / 0.5)))
    X = A / (2.0 ** sq)
    c = _PADE6
    eye = np.eye(n)
    X2 = X @ X
    X4 = X2 @ X2
    X6 = X4 @ X2
    U = X @ (c[1] * eye + c[3] * X2 + c[5] * X4)
    V = c[0] * eye + c[2] * X2 + c[4] * X4 + c[6] * X6
    E = np.ascontiguousarray(np.linalg.solve(V - U, V + U))
    for _ in range(sq):
        E = E @ E
    return E


@njit(cache=True)
def _blade_matrix(t, omega, U0, dU, left, right, frac, compressible, speed_of_sound, mach_cap, mt_inv, K, pirho, shapes,
                  kinds, d, b, a, nshapes, nw, nb, na, lag_A, lag_b, scale):
    """The balanced state matrix at time t (s): azimuth ψ = Ωt."""
    U, beta, nU, nbeta = strip_speeds(U0, dU, np.sin(omega * t), left, right, frac, compressible, speed_of_sound,
                                      mach_cap)
    D = periodic_matrix(mt_inv, K, pirho, shapes, kinds, d, b, a, U, beta, nshapes, nw, nb, na, nU, nbeta, lag_A,
                        lag_b)
    S = D.shape[0]
    for i in range(S):
        for j in range(S):
            D[i, j] *= scale[j] / scale[i]
    return D


@njit(cache=True, nogil=True)
def monodromy(steps, keep, omega, U0, dU, left, right, frac, compressible, speed_of_sound, mach_cap, mt_inv, K, pirho,
              shapes, kinds, d, b, a, nshapes, nw, nb, na, lag_A, lag_b, scale):
    r"""Φ(T) of the blade over one revolution by the fourth-order piecewise exponentials (see the module).

    Parameters
    ----------
    steps : int
        Azimuth steps N per revolution.
    keep : bool
        Also return Φ at every step's end (N + 1, S, S), Φ(0) = I first (else an empty (0, S, S) array).
    omega : float
        Rotor speed Ω, rad/s (T = 2π/Ω).
    U0, dU : ndarray, (p,)
        Strip speeds in hover and the forward speed's share: :math:`U_T = U_0 + \Delta U\sin\psi`, m/s.
    left, right, frac : ndarray, (G,)
        The lag nodes' interpolation in the strips.
    compressible : bool
        Prandtl–Glauert factors from the instantaneous Mach number |U_T|/a (``speed_of_sound`` m/s, held at
        ``mach_cap``).
    mt_inv, K, pirho, shapes, kinds, d, b, a, nshapes, nw, nb, na, lag_A, lag_b :
        As for :func:`~rotorflutter.solvers.statespace.state_matrix`.
    scale : ndarray, (S,)
        The balancing similarity's diagonal.
    """
    T = 2.0 * np.pi / omega
    h = T / steps
    S = scale.shape[0]
    Phi = np.eye(S)
    out = np.empty((steps + 1 if keep else 0, S, S))
    if keep:
        out[0] = Phi
    for k in range(steps):
        t0 = k * h
        A1 = _blade_matrix(t0 + GAUSS[0] * h, omega, U0, dU, left, right, frac, compressible, speed_of_sound, mach_cap,
                           mt_inv, K, pirho, shapes, kinds, d, b, a, nshapes, nw, nb, na, lag_A, lag_b, scale)
        A2 = _blade_matrix(t0 + GAUSS[1] * h, omega, U0, dU, left, right, frac, compressible, speed_of_sound, mach_cap,
                           mt_inv, K, pirho, shapes, kinds, d, b, a, nshapes, nw, nb, na, lag_A, lag_b, scale)
        first = expm(np.ascontiguousarray(h * (ALPHA[0] * A1 + ALPHA[1] * A2)))
        second = expm(np.ascontiguousarray(h * (ALPHA[1] * A1 + ALPHA[0] * A2)))
        Phi = np.ascontiguousarray(second @ np.ascontiguousarray(first @ Phi))
        if keep:
            out[k + 1] = Phi
    return _unbalanced(Phi, scale), _unbalanced_all(out, scale)


@njit(cache=True)
def _unbalanced(P, scale):
    S = scale.shape[0]
    Q = P.copy()
    for i in range(S):
        for j in range(S):
            Q[i, j] *= scale[i] / scale[j]
    return Q


@njit(cache=True)
def _unbalanced_all(P, scale):
    out = np.empty_like(P)
    for k in range(P.shape[0]):
        out[k] = _unbalanced(P[k], scale)
    return out


@njit(cache=True, nogil=True)
def monodromy_rk4(steps, omega, U0, dU, left, right, frac, compressible, speed_of_sound, mach_cap, mt_inv, K, pirho,
                  shapes, kinds, d, b, a, nshapes, nw, nb, na, lag_A, lag_b, scale):
    """Φ(T) by the classical Runge–Kutta method on dΦ/dt = A(t)Φ over ``steps`` steps (arguments as for
    :func:`monodromy`): the independent second integration."""
    T = 2.0 * np.pi / omega
    h = T / steps
    S = scale.shape[0]
    Phi = np.eye(S)
    args = (U0, dU, left, right, frac, compressible, speed_of_sound, mach_cap, mt_inv, K, pirho, shapes, kinds, d, b, a,
            nshapes, nw, nb, na, lag_A, lag_b, scale)
    A_next = _blade_matrix(0.0, omega, *args)
    for k in range(steps):
        t0 = k * h
        A0 = A_next
        Am = _blade_matrix(t0 + 0.5 * h, omega, *args)
        A_next = _blade_matrix(t0 + h, omega, *args)
        k1 = A0 @ Phi
        k2 = Am @ (Phi + 0.5 * h * k1)
        k3 = Am @ (Phi + 0.5 * h * k2)
        k4 = A_next @ (Phi + h * k3)
        Phi = Phi + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return _unbalanced(Phi, scale)


def step_product(A1, A2, h, exp=None):
    """One fourth-order commutator-free step (see the module): the matrix taking a state from t to t + h, given A at
    the step's two Gauss points (NumPy; ``exp`` the matrix exponential, SciPy's by default)."""
    if exp is None:
        from scipy.linalg import expm as exp
    return exp(h * (ALPHA[1] * A1 + ALPHA[0] * A2)) @ exp(h * (ALPHA[0] * A1 + ALPHA[1] * A2))


def monodromy_reference(steps, keep, omega, U0, dU, left, right, frac, compressible, speed_of_sound, mach_cap, mt_inv, K,
                        pirho, shapes, kinds, d, b, a, nshapes, nw, nb, na, lag_A, lag_b, scale):
    """NumPy/SciPy twin of :func:`monodromy` (scipy.linalg.expm, the reference state matrix)."""
    T = 2.0 * np.pi / omega
    h = T / steps
    left, right, frac = np.asarray(left), np.asarray(right), np.asarray(frac)
    balance = np.asarray(scale)[None, :] / np.asarray(scale)[:, None]

    def matrix(t):
        U = U0 + np.sin(omega * t) * dU
        beta = (np.sqrt(1.0 - np.minimum(np.abs(U) / speed_of_sound, mach_cap) ** 2) if compressible
                else np.ones_like(U))
        nU = (1.0 - frac) * U[left] + frac * U[right]
        nbeta = (1.0 - frac) * beta[left] + frac * beta[right]
        return periodic_matrix_reference(mt_inv, K, pirho, shapes, kinds, d, b, a, U, beta, nshapes, nw, nb, na, nU,
                                         nbeta, lag_A, lag_b) * balance

    S = len(scale)
    Phi = np.eye(S)
    out = [Phi] if keep else []
    for k in range(steps):
        A1, A2 = matrix((k + GAUSS[0]) * h), matrix((k + GAUSS[1]) * h)
        Phi = step_product(A1, A2, h) @ Phi
        if keep:
            out.append(Phi)
    un = np.asarray(scale)[:, None] / np.asarray(scale)[None, :]
    kept = np.array([P * un for P in out]) if keep else np.empty((0, S, S))
    return Phi * un, kept
