r"""Flap frequencies of the rotating uniform beam by Rayleigh–Ritz (Galerkin).

The uniform Euler–Bernoulli beam of length L rotates at Ω about an axis a distance
r0 = e L inboard of its root (hinge or clamp); x = r/L ∈ [0, 1] is measured from the
root. Flap (out-of-plane) bending w(x, t) obeys

.. math:: EI\,w'''' - \bigl(T w'\bigr)' + m\,\ddot w = 0,\qquad
          T(x) = m\Omega^2L^2\bigl[\tfrac12(1 - x^2) + e(1 - x)\bigr],

with the root pinned (``hinged``) or clamped (``cantilever``) and the tip free.
Nondimensionalised with :math:`\omega_{ref} = \sqrt{EI/(mL^4)}`, the frequency is
:math:`\bar\omega = \omega/\omega_{ref}` and the rotation parameter
:math:`\lambda = \Omega/\omega_{ref}` (Wright et al. 1982 and Hodges & Rutkowski 1981
use this λ; some authors use its square).

Expanding :math:`w = \sum_j a_j \varphi_j(x)` in the non-rotating modes
:math:`\varphi_j` of the same root condition (:func:`rotorflutter.structure.modes.bending_shape`)
gives the symmetric generalised eigenproblem

.. math:: \bigl(K + \lambda^2 G\bigr)\,a = \bar\omega^2 M a,\qquad
          M_{ij} = \int_0^1\varphi_i\varphi_j\,dx,\quad
          K_{ij} = \int_0^1\varphi_i''\varphi_j''\,dx = (\beta_iL)^4 M_{ii}\,\delta_{ij},\quad
          G_{ij} = \int_0^1 \tau(x)\,\varphi_i'\varphi_j'\,dx,

with :math:`\tau = \tfrac12(1-x^2) + e(1-x)`. K is diagonal because the non-rotating
modes are eigenfunctions of the beam operator (orthogonality); M and G are integrated by
Gauss–Legendre quadrature. For the hinged root the rigid flapping mode
:math:`\varphi_0 = x` (βL = 0) is part of the basis; alone it gives
:math:`\bar\omega = \lambda\sqrt{1 + 3e/2}`. Without offset it is an exact mode
(:math:`\bar\omega = \lambda`); with e > 0 the term :math:`e\int_0^1\varphi_n\,dx` of G
couples it to the elastic modes and the first flap frequency of the elastic blade lies
slightly below :math:`\lambda\sqrt{1 + 3e/2}`.

Being a Ritz method, the eigenvalues converge from above as ``n_basis`` grows. With the
default 12 functions and λ ≤ 12 the first three modes agree with 30-function results to
1e-8 (hinged), 2e-5 (cantilever, e = 0) and 1e-4 (cantilever, e = 1); the clamped basis
converges more slowly because every clamped mode has φ⁗(0) = 0 while the rotating
solution has w⁗(0) = λ²τ(0)w''(0) ≠ 0. Large λ needs more functions (λ = 50: 40
functions for 1e-5). Checked in ``tests/test_validation.py``, also against an independent
Chebyshev-collocation solution of the differential equation.
"""
from __future__ import annotations

import numpy as np
from scipy.linalg import eigh
from scipy.optimize import brentq

from .shapes import _check_root, beam_roots, bending_shape, southwell_factor

#: Gauss–Legendre nodes and weights on [0, 1]; 600 points resolve shapes up to βL ≈ 100.
_GX, _GW = np.polynomial.legendre.leggauss(600)
_GX = 0.5 * (_GX + 1.0)
_GW = 0.5 * _GW


def _basis(root: str, n_basis: int, curvature: bool = False, x=None):
    """Shapes, slopes and (βL)⁴ of the Ritz basis at the Gauss points, or at ``x`` (and curvatures, if asked).

    Returns ``phi``, ``dphi`` of shape (n_points, n) and ``beta4`` of shape (n,), with ``curvature``
    also ``d2phi`` (n_points, n) after ``dphi``; for the hinged root the first column is the rigid
    flapping mode φ = x (βL = 0).
    """
    x = _GX if x is None else np.asarray(x, float)
    beta = beam_roots(root, n_basis)
    phi = [bending_shape(root, b, x) for b in beta]
    dphi = [bending_shape(root, b, x, derivative=1) for b in beta]
    d2phi = [bending_shape(root, b, x, derivative=2) for b in beta] if curvature else []
    beta4 = list(beta**4)
    if root == "hinged":
        phi.insert(0, x.copy())
        dphi.insert(0, np.ones_like(x))
        if curvature:
            d2phi.insert(0, np.zeros_like(x))
        beta4.insert(0, 0.0)
    if curvature:
        return np.column_stack(phi), np.column_stack(dphi), np.column_stack(d2phi), np.asarray(beta4)
    return np.column_stack(phi), np.column_stack(dphi), np.asarray(beta4)


def ritz_matrices(root: str, offset_ratio: float = 0.0, n_basis: int = 12):
    r"""Mass, bending-stiffness and centrifugal-stiffness matrices of the Ritz basis.

    Parameters
    ----------
    root : {'hinged', 'cantilever'}
        Root condition (tip free).
    offset_ratio : float
        Hub (hinge) offset e = r0/L, dimensionless, ≥ 0.
    n_basis : int
        Number of elastic non-rotating modes in the basis (the hinged root adds the
        rigid flapping mode, so its basis has ``n_basis + 1`` functions).

    Returns
    -------
    M, K, G : ndarray, shape (n, n)
        Dimensionless: M = ∫φiφj dx, K = diag((βL)⁴ M_ii), G = ∫τ φi'φj' dx with
        τ(x) = ½(1 − x²) + e(1 − x), so that (K + λ²G) a = ω̄² M a.
    """
    _check_root(root)
    if n_basis < 1:
        raise ValueError(f"n_basis must be >= 1, got {n_basis}")
    if not np.isfinite(offset_ratio) or offset_ratio < 0:
        raise ValueError(f"offset_ratio must be finite and >= 0, got {offset_ratio}")
    phi, dphi, beta4 = _basis(root, int(n_basis))
    tau = 0.5 * (1.0 - _GX**2) + offset_ratio * (1.0 - _GX)
    M = (phi * _GW[:, None]).T @ phi
    G = (dphi * (_GW * tau)[:, None]).T @ dphi
    K = np.diag(beta4 * np.diag(M))
    return M, K, G


def rotating_bending_eigen(root: str, rotation_parameter: float, offset_ratio: float = 0.0, n_basis: int = 12):
    r"""All Ritz eigenvalues and eigenvectors of the rotating beam.

    Parameters
    ----------
    root : {'hinged', 'cantilever'}
        Root condition.
    rotation_parameter : float
        λ = Ω/√(EI/(mL⁴)), dimensionless.
    offset_ratio : float
        Hub offset e = r0/L.
    n_basis : int
        Elastic basis functions (see :func:`ritz_matrices`).

    Returns
    -------
    frequency : ndarray, shape (n,)
        ω̄ = ω/√(EI/(mL⁴)) in ascending order (for the hinged root the first is the
        rigid-flapping mode).
    vectors : ndarray, shape (n, n)
        Ritz coefficients (columns), M-normalised.
    """
    lam = float(rotation_parameter)
    if not np.isfinite(lam) or lam < 0:
        raise ValueError(f"rotation_parameter must be finite and >= 0, got {rotation_parameter}")
    M, K, G = ritz_matrices(root, offset_ratio, n_basis)
    w2, vec = eigh(K + lam**2 * G, M)
    return np.sqrt(np.clip(w2, 0.0, None)), vec


def rotating_bending_frequencies(root: str, n_modes: int, rotation_parameter: float, offset_ratio: float = 0.0,
                                 n_basis: int = 12, *, include_rigid: bool = False) -> np.ndarray:
    r"""First ``n_modes`` elastic flap frequencies of the rotating uniform beam.

    Parameters
    ----------
    root : {'hinged', 'cantilever'}
        Root condition (tip free).
    n_modes : int
        Number of elastic modes returned (must not exceed ``n_basis``; accuracy of the
        highest few is lower, keep ``n_modes`` ≤ ``n_basis`` − 4 for 1e-5).
    rotation_parameter : float
        λ = Ω/√(EI/(mL⁴)), dimensionless (Ω in rad/s, EI in N·m², m in kg/m, L in m).
    offset_ratio : float
        Hub offset e = r0/L (distance from the rotation axis to the root over the beam
        length).
    n_basis : int
        Non-rotating elastic modes in the Ritz basis (default 12).
    include_rigid : bool
        Hinged root only: prepend the (coupled) flapping mode's frequency: exactly λ for
        e = 0, slightly below the rigid-blade λ√(1 + 3e/2) for e > 0.

    Returns
    -------
    ndarray
        ω̄ = ω/√(EI/(mL⁴)), ascending. At λ = 0 the elastic values are (βL)² to
        rounding. Multiply by √(EI/(mL⁴)) for rad/s, divide by λ for per-rev.
    """
    n_modes = int(n_modes)
    if n_modes < 1 or n_modes > n_basis:
        raise ValueError(f"need 1 <= n_modes <= n_basis ({n_basis}), got {n_modes}")
    freq, _ = rotating_bending_eigen(root, rotation_parameter, offset_ratio, n_basis)
    if root == "hinged":
        rigid, elastic = freq[:1], freq[1:]
        return np.concatenate([rigid, elastic[:n_modes]]) if include_rigid else elastic[:n_modes]
    if include_rigid:
        raise ValueError("include_rigid applies to the hinged root only")
    return freq[:n_modes]


def rotating_lag_frequencies(root: str, n_modes: int, rotation_parameter: float, offset_ratio: float = 0.0,
                             n_basis: int = 12, *, include_rigid: bool = False) -> np.ndarray:
    r"""First ``n_modes`` elastic lag (in-plane) frequencies of the rotating uniform beam.

    In the plane of rotation the centrifugal force both tensions the beam (the flap's :math:`(Tw')'` term) and pulls
    each element outward along its own radius, which for an in-plane displacement v has the component
    :math:`-m\Omega^2 v`: :math:`EI_\zeta v^{(4)} - (Tv')' - m\Omega^2 v + m\ddot v = 0`. With the flap problem's
    Ritz basis that is :math:`(\mathbf K + \lambda^2\mathbf G - \lambda^2\mathbf M)\mathbf a = \bar\omega^2\mathbf M
    \mathbf a`, so every lag frequency is the flap one of the same stiffness less the rotation,
    :math:`\bar\omega_\zeta^2 = \bar\omega_\beta^2 - \lambda^2`: no "1/rev" stiffening of a centre-hinged rigid lag
    mode (zero for e = 0), only the hinge offset's for a hinged one, :math:`\bar\omega^2 = \tfrac32 e\lambda^2`
    (:math:`\nu_\zeta^2 = 3r_0/(2L)`).

    Parameters
    ----------
    root, n_modes, offset_ratio, n_basis, include_rigid
        As for :func:`rotating_bending_frequencies`.
    rotation_parameter : float
        λ = Ω/√(EI_ζ/(mL⁴)) with the lag (in-plane) stiffness EI_ζ.

    Returns
    -------
    ndarray
        ω̄ = ω/√(EI_ζ/(mL⁴)), ascending (the hinged rigid lag mode first if ``include_rigid``).
    """
    flap = rotating_bending_frequencies(root, n_modes, rotation_parameter, offset_ratio, n_basis,
                                        include_rigid=include_rigid)
    return np.sqrt(np.clip(flap ** 2 - float(rotation_parameter) ** 2, 0.0, None))


def rigid_flap_frequency(rotation_parameter: float, offset_ratio: float = 0.0) -> float:
    r"""Rigid flapping frequency of the hinged uniform blade, λ√(1 + 3e/2) (dimensionless)."""
    return float(rotation_parameter) * np.sqrt(1.0 + 1.5 * offset_ratio)


def southwell_first_order(root: str, n_modes: int, rotation_parameter: float, offset_ratio: float = 0.0) -> np.ndarray:
    r"""Southwell's first-order estimate ω̄² = (βL)⁴ + (K0 + K1 e) λ² of the elastic modes.

    K0, K1 are the Rayleigh quotients of the centrifugal stiffness with the non-rotating
    shape (:func:`rotorflutter.structure.modes.southwell_coefficients`), the coefficients
    ``build_modes(..., rotating='southwell')`` uses. Each mode is treated alone with its
    non-rotating shape; for the first elastic mode this is a Rayleigh upper bound (hinged:
    at e = 0) that drifts above the Ritz value as λ grows. Higher modes have no such bound.

    Parameters
    ----------
    root : {'hinged', 'cantilever'}
    n_modes : int
    rotation_parameter : float
        λ = Ω/√(EI/(mL⁴)).
    offset_ratio : float
        e = r0/L.

    Returns
    -------
    ndarray
        ω̄ = ω/√(EI/(mL⁴)).
    """
    beta = beam_roots(root, int(n_modes))
    k = np.array([southwell_factor(root, b, offset_ratio) for b in beta])
    return np.sqrt(beta**4 + k * float(rotation_parameter) ** 2)


def stiffness_for_frequencies(flap_frequency: float, lag_frequency: float, offset: float = 0.0) -> tuple[float, float]:
    """(EI₁, EI₂)/(m L⁴ Ω²) of the uniform cantilever whose first rotating flap and lag frequencies at zero pitch
    are ``flap_frequency`` and ``lag_frequency`` (per rev): the lag frequency is the flap one of EI₂ less the
    rotation, ν_ζ² = ν(EI₂)² − 1."""
    def stiffness(nu):
        if nu <= np.sqrt(1.0 + 1.5 * offset) * 1.0000001:
            raise ValueError(f"a cantilever's first flap frequency exceeds √(1 + 3e/2) = "
                             f"{np.sqrt(1 + 1.5 * offset):.4f}/rev; {nu:.4f}/rev asked")

        def miss(log_k):  # the first rotating frequency per rev of EI/(mL⁴Ω²) = exp(log_k), less ν
            lam = np.exp(-0.5 * log_k)
            return rotating_bending_frequencies("cantilever", 1, lam, offset)[0] / lam - nu
        return float(np.exp(brentq(miss, -14.0, 10.0, xtol=1e-14)))
    return stiffness(flap_frequency), stiffness(np.sqrt(lag_frequency ** 2 + 1.0))
