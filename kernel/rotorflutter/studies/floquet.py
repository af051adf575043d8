r"""Floquet stability of the blade in forward flight: every root around the azimuth, not at the frozen ψ = 90°.

The snapshot sweeps (the thesis' and the corrected ones) freeze the blade at ψ = 90°, where each strip meets
Ωr + V. Around the azimuth the strip meets :math:`U_T = \Omega r + V\sin\psi`, so the state space of the blade
(:mod:`rotorflutter.solvers.periodic`) has periodic coefficients. Its monodromy matrix over one revolution
(:mod:`rotorflutter.solvers.floquet`) gives the characteristic exponents :math:`\eta = \ln\Lambda/T`:

* **σ = Re η** is the growth rate averaged over a revolution (1/s): σ > 0 is an instability of the periodic system.
* **The frequency** Im η is known modulo Ω. The periodic part :math:`p(t) = e^{-\eta t}x(t)` of each Floquet
  solution (sampled at every azimuth step) says which harmonic carries the motion: its Fourier coefficients
  :math:`c_m` (q-part) weighted by the energy :math:`\sum_i (K_{ii} + M_{ii}(\omega + m\Omega)^2)|c_{m,i}|^2`; the
  frequency is :math:`\operatorname{Im}\eta + m^*\Omega` for the harmonic :math:`m^*` carrying the most energy
  (the dominant-harmonic rule of Peters, Lieb & Ahaus, J. AHS 56, 2011). In hover the periodic part is constant
  and the rule returns the state space's own frequency. Where two harmonics carry nearly the same energy
  (second ≥ :data:`AMBIGUOUS` of the first) the one nearer in frequency to the same mode's root at the previous
  speed of a sweep is taken: continuity from hover.
* **The kind**: a real positive multiplier whose periodic part is carried by the zeroth harmonic is a real root
  (a divergence-type motion where σ > 0); every other root oscillates (a real negative multiplier at half a
  harmonic: the "½/rev" lock; a real positive one at a whole one).
* **The mode** is the one with the largest share of the motion's energy over the revolution: the snapshot's own
  measure (:meth:`~rotorflutter.solvers.model.AeroelasticModel.dominant`, kinetic and strain fractions of the
  uncoupled modes) on each mode's mean square amplitude :math:`\sum_m |c_{m,i}|^2`.

The roots are those of the state space's rational approximation of Theodorsen's function (largest error 9.3e-5 with
the default 7 lags, for every growing motion), not polished into the exact model's roots as the snapshot's are.
What the periodic model leaves out is listed in :mod:`rotorflutter.solvers.periodic`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..results import KNOT, _JSON, _clean
from ..solvers import floquet as fq
from .prepare import MACH_CAP, Prepared

#: Azimuth steps per revolution by default (at least 2 m_max + 4 for the model's highest mode's harmonic m_max).
DEFAULT_STEPS = 48
#: Two harmonics are "nearly equal" when the second carries at least this share of the first's energy.
AMBIGUOUS = 0.8
#: Largest damping ratio −σ/|η| of an oscillating root that is reported (the rest are heavily damped: lag roots).
REPORTED_DAMPING_RATIO = 0.8
#: A decaying root is reported only where one harmonic carries at least this share of its energy (a lag root's
#: periodic part spreads over many: its frequency means nothing). A growing root is always reported.
RESOLVED = 0.5
#: Speed tolerance of a first instability, m/s (bisection between sweep speeds).
CROSSING_TOL = 0.01 * KNOT
#: Schemes of the monodromy matrix: the fourth-order piecewise exponentials, their NumPy twin, Runge–Kutta.
SCHEMES = ("exponential", "reference", "rk4")


def _as_knots(speeds):
    """Forward speeds in knots: a pint quantity of any speed unit, or plain numbers taken as knots."""
    if hasattr(speeds, "to") and hasattr(speeds, "magnitude"):
        speeds = speeds.to("knot").magnitude
    v = np.atleast_1d(np.asarray(speeds, float))
    if v.ndim != 1 or v.size == 0 or not np.all(np.isfinite(v)) or np.any(v < 0):
        raise ValueError(f"speeds: expected forward speeds ≥ 0 kt, got {np.asarray(speeds).tolist()!r}")
    return np.sort(v)


class PeriodicBlade:
    """The blade of a prepared forward-flight analysis at one CG position as a periodic system.

    Parameters
    ----------
    prep : Prepared
        From :func:`~rotorflutter.studies.prepare.prepare` with ``condition='forward'`` and a rotor.
    cg_offset : float
        CG, semichords aft of the elastic axis.
    """

    def __init__(self, prep: Prepared, cg_offset: float):
        from .pk import blade_model

        if prep.condition != "forward":
            raise ValueError("a Floquet analysis is of forward flight (condition='forward')")
        if prep.blade.rotor_speed <= 0:
            raise ValueError(f"{prep.blade.source}: a Floquet analysis needs a rotor (rotor_speed > 0); "
                             "this is a fixed wing")
        self.prep, self.cg_offset = prep, float(cg_offset)
        self.model = blade_model(prep, cg_offset)
        self.space = self.model.space
        self.omega = float(prep.blade.rotor_speed)
        self.period = 2.0 * np.pi / self.omega
        self.U0 = np.ascontiguousarray(prep.local_speeds(np.array([0.0]))[0], float)
        self.compressible = bool(prep.physics.compressibility)
        self.speed_of_sound = float(prep.blade.speed_of_sound)

    @property
    def size(self) -> int:
        return self.space.size

    def share(self, speed: float) -> np.ndarray:
        """ΔU (p,), m/s: the forward speed's part of every strip's speed (U_T = U0 + ΔU sin ψ)."""
        return np.ascontiguousarray(self.prep.local_speeds(np.array([float(speed)]))[0] - self.U0)

    def _args(self, speed: float):
        m, s = self.model, self.space
        shapes, kinds, d, b, a, _, pirho = m.strip
        return (self.omega, self.U0, self.share(speed), s.left, s.right, s.frac, self.compressible,
                self.speed_of_sound, MACH_CAP, s.mt_inv, m.stiffness(speed), pirho, shapes, kinds, d, b, a,
                s.node_shapes, s.node_weights, s.node_b, s.node_a, s.lag_A, s.lag_b)

    def frozen_matrix(self, speed: float, psi: float) -> np.ndarray:
        """The state matrix (z-form) with the coefficients frozen at azimuth ψ (rad), at forward speed V (m/s)."""
        from ..solvers.periodic import periodic_matrix, periodic_matrix_reference, strip_speeds

        om, U0, dU, left, right, frac, comp, a_s, cap, *rest = self._args(speed)
        U, beta, nU, nbeta = strip_speeds(U0, dU, float(np.sin(psi)), left, right, frac, comp, a_s, cap)
        mt_inv, K, pirho, shapes, kinds, d, b, a, nsh, nw, nb, na, lA, lb = rest
        fn = periodic_matrix if self.model.fast else periodic_matrix_reference
        return fn(mt_inv, K, pirho, shapes, kinds, d, b, a, U, beta, nsh, nw, nb, na, nU, nbeta, lA, lb)

    def frozen_eigenvalues(self, speed: float, psi: float) -> np.ndarray:
        """Every eigenvalue (1/s) of the frozen-azimuth state matrix: the snapshot at ψ (ψ = π/2: the thesis')."""
        return np.linalg.eigvals(self.frozen_matrix(speed, psi))

    def steps_needed(self, speed: float, steps: int) -> int:
        """``steps``, raised to 2 m_max + 4 where the model's highest oscillation is m_max per rev (the harmonics of
        the periodic parts must be resolved)."""
        ev = self.frozen_eigenvalues(speed, 0.5 * np.pi)
        osc = ev[np.abs(ev.imag) > REPORTED_DAMPING_RATIO * np.abs(ev.real)]
        m_max = int(np.ceil(np.max(np.abs(osc.imag)) / self.omega)) if osc.size else 0
        return max(int(steps), 2 * m_max + 4)

    def monodromy(self, speed: float, steps: int = DEFAULT_STEPS, scheme: str = "exponential", keep: bool = False):
        """(Φ(T), Φ at every step's end or None) at forward speed V (m/s) by ``scheme`` (:data:`SCHEMES`)."""
        from scipy.linalg import matrix_balance

        if scheme not in SCHEMES:
            raise ValueError(f"scheme must be one of {SCHEMES}, got {scheme!r}")
        _, (scale, _) = matrix_balance(self.frozen_matrix(speed, 0.5 * np.pi), permute=False, separate=True)
        args = self._args(speed) + (np.ascontiguousarray(scale, float),)
        if scheme == "rk4":
            return fq.monodromy_rk4(int(steps), *args), None
        if scheme == "reference" or not self.model.fast:
            Phi, kept = fq.monodromy_reference(int(steps), keep, *args)
        else:
            Phi, kept = fq.monodromy(int(steps), keep, *args)
        return Phi, (kept if keep else None)

    def rk4_steps(self, speed: float, factor: float = 1.0) -> int:
        """Runge–Kutta steps per revolution for h |λ|max ≤ 1/``factor`` (well inside its stability limit 2.8)."""
        lam = max(np.max(np.abs(self.frozen_eigenvalues(speed, psi))) for psi in (0.5 * np.pi, 1.5 * np.pi))
        return int(np.ceil(self.period * lam * factor))

    def roots(self, speed: float, steps: int = DEFAULT_STEPS, scheme: str = "exponential", previous=None,
              exact_steps: bool = False) -> "FloquetRoots":
        """Every Floquet root at forward speed V (m/s), resolved (see the module); ``previous`` the roots at the
        sweep's previous speed (for the continuity of ambiguous harmonics); ``exact_steps``: ``steps`` as given
        (already :meth:`steps_needed`)."""
        steps = int(steps) if exact_steps else self.steps_needed(speed, steps)
        Phi, kept = self.monodromy(speed, steps, scheme, keep=True)
        return resolve(self, float(speed), Phi, kept, steps, scheme, previous)

    def max_growth(self, speed: float, steps: int = DEFAULT_STEPS, scheme: str = "exponential",
                   exact_steps: bool = False) -> float:
        """The largest σ (1/s) of every Floquet root at V (m/s): Φ(T)'s largest |Λ| as ln|Λ|/T."""
        Phi, _ = self.monodromy(speed, int(steps) if exact_steps else self.steps_needed(speed, steps), scheme)
        return float(np.log(np.max(np.abs(np.linalg.eigvals(Phi)))) / self.period)


@dataclass
class FloquetRoots(_JSON):
    """Every Floquet root at one forward speed."""

    speed_m_s: float
    exponents: np.ndarray  # η = σ + iω resolved, 1/s (ω ≥ 0), reported ones first by ω (see reported)
    multipliers: np.ndarray  # Λ
    kinds: list  # 'oscillatory' or 'real'
    harmonics: np.ndarray  # the dominant harmonic m*
    harmonic_share: np.ndarray  # its share of the energy
    modes: list  # the dominant mode's label
    reported: np.ndarray  # bool: σ ≥ 0, or an oscillating root with −σ/|η| < REPORTED_DAMPING_RATIO, harmonic resolved
    steps: int
    scheme: str

    @property
    def sigma(self) -> np.ndarray:
        return self.exponents.real

    @property
    def speed_kt(self) -> float:
        return self.speed_m_s / KNOT

    def least_stable(self) -> int:
        """Index of the root with the largest σ."""
        return int(np.argmax(self.exponents.real))

    def to_dict(self) -> dict:
        rows = [dict(sigma_1_s=float(e.real), frequency_rad_s=float(e.imag), kind=k, harmonic=int(h),
                     harmonic_share=float(s), mode=m)
                for e, k, h, s, m, r in zip(self.exponents, self.kinds, self.harmonics, self.harmonic_share, self.modes,
                                            self.reported) if r]
        return _clean(dict(speed_kt=self.speed_kt, steps=self.steps, scheme=self.scheme, roots=rows))


def resolve(pb: PeriodicBlade, speed: float, Phi, kept, steps, scheme, previous=None) -> FloquetRoots:
    """The Floquet roots of Φ(T) with their frequencies, kinds and modes (see the module)."""
    T, om, n = pb.period, pb.omega, pb.model.n
    lam, vecs = np.linalg.eig(Phi)
    t = np.arange(steps) * (T / steps)
    X = kept[:steps, :n, :] @ vecs  # (steps, n, S): the q-part of every Floquet solution at every step
    eta_p = np.log(lam.astype(complex)) / T
    P = X * np.exp(-eta_p[None, None, :] * t[:, None, None])
    C = np.fft.fft(P, axis=0) / steps  # harmonic m at index m mod steps
    ms = np.fft.fftfreq(steps, 1.0 / steps).astype(int)
    K = np.diag(pb.model.stiffness(speed))
    M = pb.model.weights
    w = eta_p.imag[None, :] + ms[:, None] * om  # (steps, S) frequency of each harmonic
    e_mode = (K[None, :, None] + M[None, :, None] * w[:, None, :] ** 2) * np.abs(C) ** 2  # (steps, n, S)
    e_harm = e_mode.sum(axis=1)
    prev = [] if previous is None else [(m, e.imag) for m, e, r in zip(previous.modes, previous.exponents,
                                                                        previous.reported) if r]
    out_eta, kinds, harms, shares, modes = [], [], [], [], []
    for r in range(len(lam)):
        order = np.argsort(e_harm[:, r])[::-1]
        total = float(e_harm[:, r].sum()) or 1.0
        pick = order[0]
        # the mode holding most of the motion's energy over the revolution, by the snapshot's own measure
        # (AeroelasticModel.dominant) on the modes' mean square amplitudes Σ_m |c_m,i|²
        mode = pb.model.dominant(np.sqrt(np.sum(np.abs(C[:, :, r]) ** 2, axis=0)), speed)
        if e_harm[order[1], r] >= AMBIGUOUS * e_harm[pick, r] and prev:
            same = [wp for mp, wp in prev if mp == mode] or [wp for _, wp in prev]
            cands = order[:2]
            pick = min(cands, key=lambda c: min(abs(abs(w[c, r]) - wp) for wp in same))
        freq = float(w[pick, r])
        real_pos = abs(lam[r].imag) == 0.0 and lam[r].real > 0.0
        kind = "real" if real_pos and ms[pick] == 0 else "oscillatory"
        out_eta.append(complex(eta_p[r].real, abs(freq) if kind == "oscillatory" else 0.0))
        kinds.append(kind)
        harms.append(int(ms[pick]))
        shares.append(float(e_harm[pick, r] / total))
        modes.append(mode)
    eta = np.array(out_eta)
    # a complex pair resolves to ±ω: keep one of each pair (the one with Im Λ ≥ 0), every real multiplier
    keep = np.array([lam[r].imag >= 0.0 for r in range(len(lam))])
    idx = np.flatnonzero(keep)
    idx = idx[np.lexsort((eta[idx].real, eta[idx].imag))]
    eta = eta[idx]
    ratio = -eta.real / np.maximum(np.abs(eta), 1e-300)
    kinds_k = [kinds[i] for i in idx]
    share = np.array(shares)[idx]
    reported = np.array([e.real >= 0.0 or (k == "oscillatory" and rt < REPORTED_DAMPING_RATIO and sh >= RESOLVED)
                         for k, rt, e, sh in zip(kinds_k, ratio, eta, share)], bool)
    return FloquetRoots(speed, eta, lam[idx], kinds_k, np.array(harms)[idx], share,
                        [modes[i] for i in idx], reported, int(steps), scheme)
