r"""The rigid flap–lag blade with root springs in hover: two degrees of freedom, constant coefficients.

The classic problem of Ormiston & Hodges (J. AHS 17(2), 1972): a rigid blade with flap and lag hinges at the rotor
centre, root springs that give the rotating flap and lag frequencies ν_β and ν_ζ (per rev) at zero pitch, Lock
number γ, solidity σ, lift slope a, profile drag c_d0, collective pitch θ₀ and a structural coupling parameter R
(0: all the flexibility in the hub, inboard of the pitch bearing; 1: all in the blade, whose principal axes turn
with the pitch). Quasi-steady strip theory, uniform momentum inflow, no twist, no pitch motion. The equations are
derived here (the paper's own text was not available to this project; what was searched is in the validation
chapter), in the azimuth ψ = Ωt, per-rev units, ζ positive when the blade lags (moves against the rotation).

**Kinetic energy.** A point at radius r of the blade at flap β and lag ζ has the speed
:math:`r^2[\dot\beta^2 + \cos^2\beta\,(\Omega - \dot\zeta)^2]`, so with :math:`I_b = \int m r^2 dr` the
centrifugal force stiffens the flap by Ω² (ν_β² = 1 + K_β/(I_bΩ²)) and does not stiffen a centre-hinged lag
(ν_ζ² = K_ζ/(I_bΩ²)); about the coning β₀ the Coriolis terms are −2β₀ζ′ (flap) and +2β₀β′ (lag), a skew pair that
does no work.

**Aerodynamics.** With :math:`u_T = x(1 - \zeta')`, :math:`u_P = \lambda + x\beta'` (x = r/R) the strip's lift
:math:`\tfrac12\rho c a (\Omega R)^2(\theta u_T^2 - u_P u_T)` and drag :math:`\tfrac12\rho c\,c_{d0}(\Omega R)^2 u_T^2`
give the flap moment :math:`\tfrac{\gamma}{2}\int_0^1 x(\theta u_T^2 - u_P u_T)\,dx` and the lag moment (the lift
tilted back by the inflow angle u_P/u_T, plus the drag) :math:`\tfrac{\gamma}{2}\int_0^1 x(\theta u_P u_T - u_P^2 +
\delta u_T^2)\,dx`, δ = c_d0/a. Linearised about the trim state:

.. math::
    \beta'' + \tfrac{\gamma}{8}\beta' + \Big[\tfrac{\gamma}{8}\big(2\theta_0 - \tfrac43\lambda\big) - 2\beta_0\Big]\zeta'
        + K_{\beta\beta}\beta + K_{\beta\zeta}\zeta = 0,

    \zeta'' + \tfrac{\gamma}{8}\big(2\delta + \tfrac43\theta_0\lambda\big)\zeta'
        + \Big[2\beta_0 - \tfrac{\gamma}{8}\big(\theta_0 - \tfrac83\lambda\big)\Big]\beta'
        + K_{\zeta\beta}\beta + K_{\zeta\zeta}\zeta = 0,

with the trim :math:`\lambda = \tfrac{\sigma a}{16}\big[\sqrt{1 + 64\theta_0/(3\sigma a)} - 1\big]` (blade element
and momentum theory), :math:`\mathbf K\,(\beta_0, \zeta_0) = \tfrac{\gamma}{8}\big(\theta_0 - \tfrac43\lambda,\;
\tfrac43\theta_0\lambda - 2\lambda^2 + \delta\big)`.

**Structural coupling** (series springs): the hub's compliance (1 − R) D⁻¹ and the blade's R TᵀD⁻¹T add, with
D = diag(ν_β² − 1, ν_ζ²) the springs at zero pitch and T the rotation of the blade's principal axes by θ₀
(flap and lag mix through sin θ₀, cos θ₀); :math:`\mathbf K = [(1-R)\mathbf D^{-1} + R\,\mathbf T^T\mathbf D^{-1}
\mathbf T]^{-1} + \operatorname{diag}(1, 0)`. At R = 0 nothing couples through the springs; at R = 1 the springs
turn with the pitch.

**Closed-form limits** (the tests check them): at θ₀ = 0 the two motions decouple, the flap root has σ = −γ/16 and
the lag root σ = −γδ/8 (damping ratio γ c_d0/(8 a ν_ζ); a lag damper c, over I_bΩ, adds c/2); in vacuum (γ = 0) every root lies on the imaginary axis
for any coning (the Coriolis pair is gyroscopic). Everything dimensionless, per rev.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class FlapLagBlade:
    """The parameters of the rigid flap–lag blade (see the module).

    Attributes
    ----------
    flap_frequency, lag_frequency : float
        ν_β (> 1 for a root spring, 1 for a centre hinge without one) and ν_ζ (> 0), per rev, at zero pitch.
    lock : float
        γ = ρ a c R⁴ / I_b.
    solidity : float
        σ = N c / (π R) (sets the inflow).
    lift_slope : float
        a, per rad.
    drag : float
        c_d0, the profile drag coefficient.
    coupling : float
        R, the blade's share of the flexibility, 0 … 1.
    lag_damper : float
        A lag damper's coefficient over I_b Ω (its moment −c ζ̇ about the lag hinge), ≥ 0: it adds to the lag
        equation's ζ′ term, so at θ₀ = 0 the lag root decays at γδ/8 + c/2 per rev.
    """

    flap_frequency: float = 1.15
    lag_frequency: float = 1.5
    lock: float = 5.0
    solidity: float = 0.1
    lift_slope: float = 2.0 * np.pi
    drag: float = 0.01
    coupling: float = 0.0
    lag_damper: float = 0.0

    def __post_init__(self):
        checks = (("flap_frequency", self.flap_frequency >= 1.0, "at least 1 per rev"),
                  ("lag_frequency", self.lag_frequency > 0.0, "above 0 per rev"),
                  ("lock", self.lock >= 0.0, "0 or more"), ("solidity", self.solidity > 0.0, "above 0"),
                  ("lift_slope", self.lift_slope > 0.0, "above 0 per rad"), ("drag", self.drag >= 0.0, "0 or more"),
                  ("coupling", 0.0 <= self.coupling <= 1.0, "from 0 to 1"),
                  ("lag_damper", self.lag_damper >= 0.0, "0 or more"))
        for name, ok, what in checks:
            value = getattr(self, name)
            if not (np.isfinite(value) and ok):
                raise ValueError(f"rigid flap–lag blade: {name} must be {what}, got {value!r}")
        if self.flap_frequency == 1.0 and self.coupling > 0.0:
            raise ValueError("rigid flap–lag blade: coupling R > 0 needs a flap spring (flap_frequency above 1 per "
                             "rev): a blade without one has no flap flexibility to share")


def inflow_ratio(theta0: float, solidity: float, lift_slope: float) -> float:
    """λ of uniform momentum inflow in hover for collective θ₀ (rad): blade element C_T = (σa/2)(θ₀/3 − λ/2)
    equal to momentum 2λ²; negative θ₀ gives the mirror (downward thrust) value."""
    s = np.sign(theta0)
    t = abs(theta0)
    return float(s * solidity * lift_slope / 16.0 * (np.sqrt(1.0 + 64.0 * t / (3.0 * solidity * lift_slope)) - 1.0))


def structural_stiffness(blade: FlapLagBlade, theta0: float) -> np.ndarray:
    """The springs' stiffness matrix in (β, ζ), per rev² (without the centrifugal flap stiffness): series hub and
    blade springs, the blade's turned by θ₀ (see the module)."""
    d = np.array([blade.flap_frequency ** 2 - 1.0, blade.lag_frequency ** 2])
    r = blade.coupling
    if r == 0.0:
        return np.diag(d)
    c, s = np.cos(theta0), np.sin(theta0)
    t = np.array([[c, s], [s, -c]])  # (flap, lag) → the blade's principal axes; t is its own inverse
    compliance = (1.0 - r) * np.diag(1.0 / d) + r * t.T @ np.diag(1.0 / d) @ t
    return np.linalg.inv(compliance)


@dataclass(frozen=True)
class Trim:
    """The hover trim state: inflow λ, coning β₀ and steady lag ζ₀ (rad)."""

    inflow: float
    coning: float
    lag: float


def stiffness(blade: FlapLagBlade, theta0: float) -> np.ndarray:
    """K in (β, ζ), per rev²: the springs and the centrifugal flap stiffness (a centre hinge's lag has none)."""
    return structural_stiffness(blade, theta0) + np.diag([1.0, 0.0])


def trim(blade: FlapLagBlade, theta0: float) -> Trim:
    """The trim state at collective θ₀ (rad): momentum inflow, and the steady flap and lag that balance the steady
    moments through the stiffness."""
    lam = inflow_ratio(theta0, blade.solidity, blade.lift_slope)
    g8, delta = blade.lock / 8.0, blade.drag / blade.lift_slope
    moments = g8 * np.array([theta0 - 4.0 * lam / 3.0, 4.0 * theta0 * lam / 3.0 - 2.0 * lam ** 2 + delta])
    beta0, zeta0 = np.linalg.solve(stiffness(blade, theta0), moments)
    return Trim(lam, float(beta0), float(zeta0))


def matrices(blade: FlapLagBlade, theta0: float, coning: float | None = None):
    """(C, K): the damping and stiffness matrices of the perturbation in (β, ζ) at collective θ₀ (rad), per rev and
    per rev². ``coning`` replaces the trim's β₀ in the Coriolis terms (e.g. to check them in vacuum)."""
    tr = trim(blade, theta0)
    b0 = tr.coning if coning is None else float(coning)
    lam, g8, delta = tr.inflow, blade.lock / 8.0, blade.drag / blade.lift_slope
    c = np.array([[g8, g8 * (2.0 * theta0 - 4.0 * lam / 3.0) - 2.0 * b0],
                  [2.0 * b0 - g8 * (theta0 - 8.0 * lam / 3.0),
                   g8 * (2.0 * delta + 4.0 * theta0 * lam / 3.0) + blade.lag_damper]])
    return c, stiffness(blade, theta0)


def state_matrix(blade: FlapLagBlade, theta0: float, coning: float | None = None) -> np.ndarray:
    """The 4 × 4 state matrix of x = (β, ζ, β′, ζ′)."""
    c, k = matrices(blade, theta0, coning)
    a = np.zeros((4, 4))
    a[:2, 2:] = np.eye(2)
    a[2:, :2] = -k
    a[2:, 2:] = -c
    return a


@dataclass(frozen=True)
class FlapLagRoots:
    """The four roots s (per rev; motion e^{sψ}) at one collective, each with its lag share.

    ``roots`` are sorted by frequency (imaginary part), ``lag_share`` is the fraction of each root's modal
    displacement |ζ|² / (|β|² + |ζ|²)."""

    theta0: float
    roots: np.ndarray
    lag_share: np.ndarray

    @property
    def lag_root(self) -> complex:
        """The root of the lag mode: the one with the largest lag share and a non-negative frequency."""
        keep = self.roots.imag >= -1e-12
        i = np.flatnonzero(keep)[np.argmax(self.lag_share[keep])]
        return complex(self.roots[i])

    @property
    def flap_root(self) -> complex:
        """The root of the flap mode: the one with the smallest lag share and a non-negative frequency."""
        keep = self.roots.imag >= -1e-12
        i = np.flatnonzero(keep)[np.argmin(self.lag_share[keep])]
        return complex(self.roots[i])

    @property
    def growth(self) -> float:
        """The largest real part of the four roots, per rev (> 0: unstable)."""
        return float(self.roots.real.max())


def roots(blade: FlapLagBlade, theta0: float, coning: float | None = None) -> FlapLagRoots:
    """The four roots per rev at collective θ₀ (rad) and the lag share of each (see :class:`FlapLagRoots`)."""
    w, v = np.linalg.eig(state_matrix(blade, theta0, coning))
    disp = np.abs(v[:2]) ** 2
    share = disp[1] / np.maximum(disp.sum(axis=0), 1e-300)
    order = np.lexsort((w.real, w.imag))
    return FlapLagRoots(float(theta0), w[order], share[order])


def lag_damping_ratio(blade: FlapLagBlade, theta0: float) -> float:
    """The lag mode's damping ratio −Re s/|s| at collective θ₀ (rad) (positive: damped)."""
    s = roots(blade, theta0).lag_root
    return float(-s.real / abs(s))


def critical_collective(blade: FlapLagBlade, theta_max: float = 0.5, points: int = 101,
                        tolerance: float = 1e-5) -> float | None:
    """The lowest collective (rad, from 0 to ``theta_max``) at which a root first has a positive real part,
    bracketed on ``points`` collectives and bisected to ``tolerance``; None if the blade is stable throughout."""
    grid = np.linspace(0.0, theta_max, points)
    growth = np.array([roots(blade, t).growth for t in grid])
    hit = np.flatnonzero(growth > 0.0)
    if hit.size == 0:
        return None
    if hit[0] == 0:
        return 0.0
    lo, hi = grid[hit[0] - 1], grid[hit[0]]
    while hi - lo > tolerance:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if roots(blade, mid).growth > 0.0 else (mid, hi)
    return float(0.5 * (lo + hi))


def stability_boundary(blade: FlapLagBlade, lag_frequencies, theta_max: float = 0.5, points: int = 101):
    """The critical collective (rad, None where stable up to ``theta_max``) for each lag frequency ν_ζ (per rev),
    the other parameters as in ``blade``: the boundary in (ν_ζ, θ₀) of Ormiston and Hodges' figures."""
    from dataclasses import replace

    return [critical_collective(replace(blade, lag_frequency=float(nz)), theta_max, points) for nz in lag_frequencies]


def hinged_lag_frequency(blade) -> float:
    """The lag frequency (per rev) of a blade file's uniform blade hinged in lag at its flap hinge, with no lag spring
    or damper: the centrifugal force on the offset hinge alone, ν_ζ² = e S/I = 3e/(2(R − e)) for a uniform blade
    (S, I its first and second mass moments about the hinge) — the "no 1/rev stiffening" of lag, only the offset's."""
    span = blade.radius - blade.hinge_offset
    if span <= 0:
        raise ValueError(f"{blade.source}: the hinge offset must lie inside the radius")
    from ..structure.rotating import rigid_flap_frequency

    return float(np.sqrt(rigid_flap_frequency(1.0, blade.hinge_offset / span) ** 2 - 1.0))  # flap's, less the 1/rev


def blade_lag_frequency(blade) -> float:
    """The lag frequency (per rev) a blade file gives its rigid flap–lag blade: a hinged blade's from its hinge
    offset and ``lag_spring`` (ν_ζ² = 3e/(2(R − e)) + K_ζ/(I_bΩ²), I_b = m(R − e)³/3); a hingeless one's first
    elastic lag mode (from ``lag_stiffness``, :mod:`rotorflutter.studies.lag_modes`). A one-line error where a
    hingeless file gives no lag stiffness, or a centre-hinged one no lag spring."""
    if blade.root == "hinged":
        span = blade.radius - blade.hinge_offset
        spring = (blade.lag_spring or 0.0) / (blade.mass_per_length * span ** 3 / 3.0 * blade.rotor_speed ** 2)
        nu2 = hinged_lag_frequency(blade) ** 2 + spring
        if nu2 <= 0.0:
            raise ValueError(f"{blade.source}: a lag hinge at the rotor centre needs a lag_spring: without one the "
                             "rigid lag has no stiffness")
        return float(np.sqrt(nu2))
    from .lag_modes import lag_frequencies

    return float(lag_frequencies(blade, n_elastic=1)["elastic"][0])


#: Blades of a rotor whose file gives no count (the UH-60A's four), for its solidity.
DEFAULT_BLADES = 4


def from_blade(blade, lag_frequency: float, drag: float | None = None, coupling: float = 0.0,
               lift_slope: float = 2.0 * np.pi, lag_damper: float | None = None) -> FlapLagBlade:
    """The rigid flap–lag blade of a blade file's uniform blade: γ = ρ a c L⁴ / I_b over the hinge-to-tip span
    L = R − e (I_b = m L³/3); ν_β² = 1 + 3e/(2L) for a hinged blade (the hinge offset's centrifugal stiffness,
    taken as an equivalent root spring), or for a hingeless (cantilevered) one its first rotating flap frequency
    (the equivalent rigid blade of a hingeless rotor); σ = N c/(πR) (N = :data:`DEFAULT_BLADES` where the file gives
    no count); c_d0 the file's ``profile_drag`` unless ``drag`` is given; a hinged blade's ``lag_damper`` over
    I_b Ω unless ``lag_damper`` (over I_b Ω) is given. The lag frequency (per rev) and R are the caller's (the
    chapter sweeps them)."""
    span = blade.radius - blade.hinge_offset
    if blade.rotor_speed <= 0 or span <= 0:
        raise ValueError(f"{blade.source}: the rigid flap–lag blade needs a rotor (rotor_speed above 0) and a span "
                         "from the hinge to the tip")
    inertia = blade.mass_per_length * span ** 3 / 3.0
    lock = blade.air_density * lift_slope * blade.chord * span ** 4 / inertia
    n = blade.blade_count or DEFAULT_BLADES
    from ..structure.rotating import rigid_flap_frequency, rotating_bending_frequencies

    if blade.root == "hinged":
        nu_beta = float(rigid_flap_frequency(1.0, blade.hinge_offset / span))  # λ√(1 + 3e/2) per rev
    else:

        lam = blade.rotor_speed / np.sqrt(blade.flap_stiffness / (blade.mass_per_length * span ** 4))
        nu_beta = float(rotating_bending_frequencies("cantilever", 1, lam, blade.hinge_offset / span)[0] / lam)
    return FlapLagBlade(flap_frequency=nu_beta,
                        lag_frequency=float(lag_frequency), lock=float(lock),
                        solidity=float(n * blade.chord / (np.pi * blade.radius)), lift_slope=float(lift_slope),
                        drag=float(blade.profile_drag if drag is None else drag), coupling=float(coupling),
                        lag_damper=float(lag_damper) if lag_damper is not None else
                        float((blade.lag_damper or 0.0) / (inertia * blade.rotor_speed)) if blade.root == "hinged"
                        else 0.0)
