r"""Elastic flap–lag–torsion of a rotating uniform blade in hover, about its trim state (the problem of Hodges &
Ormiston, NASA TN D-8192, 1976, whose text was not available to this project: the equations are derived here);
:mod:`rotorflutter.studies.elastic_flap_lag_forward` takes the same strips into forward flight.

The uniform beam of length L rotates at Ω about an axis e L inboard of its root (cantilevered, or hinged with root
springs); s = r/L − e ∈ [0, 1] runs from the root, lengths are in L, time in 1/Ω (per rev), forces per length in
m L Ω². Flap w (up), lag v (positive when the blade lags, against the rotation) and elastic twist φ (nose up) are
expanded in Ritz functions: the non-rotating bending modes of the root condition (a hinged root adds the rigid mode
s; with root springs the rigid mode and clamped–free modes) for w and v, the clamped–free torsion modes sin((n − ½)πs) for φ.

**Structure** (energies over m L³ Ω²). The principal bending stiffnesses EI₁ (flatwise) and EI₂ (edgewise), over
m L⁴ Ω², turn with the local pitch Θ(s) = θ₀ + φ₀(s): with the curvature κ = (w″, v″) the flatwise and edgewise
curvatures are w″ cos Θ + v″ sin Θ and w″ sin Θ − v″ cos Θ, so the bending energy is ½ κᵀ K(Θ) κ with
:math:`K_{ww} = EI_1\cos^2\Theta + EI_2\sin^2\Theta`, :math:`K_{vv} = EI_1\sin^2\Theta + EI_2\cos^2\Theta`,
:math:`K_{wv} = (EI_1 - EI_2)\sin\Theta\cos\Theta` (the elastic flap–lag coupling through the pitch; a cantilever
is all outboard of the pitch bearing, Ormiston & Hodges' R = 1; hub springs, which do not turn, give R < 1 —
:func:`rotorflutter.studies.flap_lag_torsion.hub_and_blade`). Expanded to second order in the perturbation,
K(Θ + φ) adds the bending–torsion coupling :math:`\varphi\,\kappa_0^T K'(\Theta)\,\delta\kappa` and the torsion
stiffness :math:`\tfrac12\varphi^2\kappa_0^T K''\kappa_0` (κ₀ the trim curvature): these are the (EI₂ − EI₁) terms
of the moderate-deflection theory, the only bending–torsion terms kept. The centrifugal tension
τ = ½(1 − s²) + e(1 − s) stiffens flap and lag alike; lag loses −m Ω² v (the in-plane component of the centrifugal
pull), so a centre-hinged rigid lag mode has no centrifugal stiffness. Torsion has GJ, the polar inertia m k_m² and
the propeller moment ½ k_m² sin²Θ (thin section: the flatwise radius of gyration is neglected), so its first
rotating frequency at zero pitch is :math:`\nu_\phi^2 = 1 + GJ(\pi/2)^2/(m k_m^2 L^2\Omega^2)`. A hinged root adds
series hub and blade root springs in (β, ζ) as in :mod:`rotorflutter.studies.rigid_flap_lag` (R there) and an
optional lag damper, acting on the hinge rotations w′(0), v′(0) (the rigid functions' and the elastic ones' root
slopes together).

**Coriolis.** Flap shortens the blade's radial reach by u = −∫₀ˢ w′ δw′: about the trim slope w₀′ an element moves
radially at u̇ = −∫₀ˢ w₀′ẇ′, and the in-plane Coriolis force 2 u̇ (a blade element moving inward leads) enters the
lag equation; the lag velocity's radial Coriolis force −2 v̇ works through the same foreshortening in the flap
equation. With :math:`P_{ji} = \int_0^1 \psi_j(s) \int_0^s w_0'\varphi_i'\,d\bar s\,ds` the pair is
:math:`\pm 2P` — skew, so it does no work. (For the rigid blade w₀′ = β₀ this is the ∓2β₀ pair.)

**Aerodynamics.** Quasi-steady strips as the rigid model's, per length over m L Ω²: with γ = ρ a c L⁴/(m L³/3),
radius x = e + s, :math:`u_T = x - \dot v`, :math:`u_P = \lambda' + \dot w` (λ′ = λ(1 + e), the inflow in ΩL),
:math:`F_w = \tfrac{\gamma}{6}(\Theta u_T^2 - u_Pu_T)` and :math:`F_v = \tfrac{\gamma}{6}(\Theta u_Pu_T - u_P^2 +
\delta u_T^2)`, δ = c_d0/a; the twist φ enters the lift angle Θ + φ. Aerodynamic centre, elastic axis and centre of
mass coincide at the quarter chord, so the circulatory lift has no moment about the axis; its pitch-rate part is kept
(the three-quarter-chord point moves at (c/2)φ̇, so u_P loses (c̄/2)φ̇, c̄ = c/L), and so is Theodorsen's
non-circulatory pitch damping about the quarter chord, −(π/8)ρc³U φ̇, which over m L² Ω² is
:math:`-\tfrac{\pi\gamma\bar c^2}{24a}\,x\,\dot\phi`. Apparent-mass inertia and the wake (C(k) = 1) are left
out.

**Trim.** The steady flap, lag and twist balance the steady loads: uniform momentum inflow from the blade-element
thrust (with the twist), the bending deflections from the loads at Θ(s) (linear, through K(Θ)), the twist from the
propeller moment and the steady bending–torsion moment ½ κ₀ᵀK′κ₀, iterated to a fixed point
(:mod:`rotorflutter.studies.elastic_flap_lag_trim`, which refuses a trim beyond moderate deflections).

The perturbation about the trim is M q″ + C q′ + K q = 0 in the Ritz coordinates; its roots s (per rev) are the
blade's. :func:`roots` gives each its flap, lag and torsion shares of energy (the mean of the kinetic and strain
energy fractions, as the flutter model's labels).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from ..structure.ritz_bases import bending_basis, torsion_basis, turned_stiffness
from ..structure.rotating import stiffness_for_frequencies  # noqa: F401  (the blade's EI from its frequencies)
from .elastic_flap_lag_trim import (TRIM_SLOPE_LIMIT, TRIM_TWIST_LIMIT, ElasticTrim, TrimLimitError,  # noqa: F401
                                    _GW, _GX, check_trim, hover_trim)
from .rigid_flap_lag import FlapLagBlade, structural_stiffness

_IX, _IW = np.polynomial.legendre.leggauss(40)  # inner rule of the Coriolis integral on [s, 1]
_IX, _IW = 0.5 * (_IX + 1.0), 0.5 * _IW

PARTS = ("flap", "lag", "torsion")


@dataclass(frozen=True)
class ElasticBlade:
    """The parameters of the elastic blade (see the module), all dimensionless.

    Attributes
    ----------
    flap_stiffness, lag_stiffness : float
        EI₁/(m L⁴ Ω²) and EI₂/(m L⁴ Ω²), the flatwise and edgewise stiffnesses (:func:`stiffness_for_frequencies`
        gives them from the rotating frequencies).
    torsion_frequency : float or None
        ν_φ, the first rotating torsion frequency at zero pitch, per rev (> 1); None: no torsion degree of freedom.
    torsion_inertia : float
        k_m/L, the polar radius of gyration of the section over the beam length.
    chord : float
        c/L (the pitch-rate lift and damping; with σ it fixes the blade count N = σπ(1 + e)/c̄).
    lock, solidity, lift_slope, drag : float
        γ over the beam length, σ, a (per rad), c_d0.
    root : {'cantilever', 'hinged'}
        A hinged root has the rigid modes and the root springs ``root_springs`` (ν_β² − 1, ν_ζ² in the rigid
        model's units, per rev² over I_b Ω²), shared between hub and blade by ``coupling`` R.
    offset : float
        e = r₀/L.
    lag_damper : float
        A hinged root's lag damper over I_b Ω.
    """

    flap_stiffness: float
    lag_stiffness: float
    torsion_frequency: float | None = None
    torsion_inertia: float = 0.025
    chord: float = np.pi / 40.0
    lock: float = 5.0
    solidity: float = 0.1
    lift_slope: float = 2.0 * np.pi
    drag: float = 0.01
    root: str = "cantilever"
    offset: float = 0.0
    root_springs: tuple[float, float] = (0.0, 0.0)
    coupling: float = 0.0
    lag_damper: float = 0.0

    def __post_init__(self):
        checks = (("flap_stiffness", self.flap_stiffness >= 0.0, "0 or more"),
                  ("lag_stiffness", self.lag_stiffness >= 0.0, "0 or more"),
                  ("torsion_frequency", self.torsion_frequency is None or self.torsion_frequency > 1.0,
                   "above 1 per rev (the propeller moment alone gives 1), or None"),
                  ("torsion_inertia", self.torsion_inertia > 0.0, "above 0"),
                  ("chord", self.chord > 0.0, "above 0"),
                  ("lock", self.lock >= 0.0, "0 or more"), ("solidity", self.solidity > 0.0, "above 0"),
                  ("lift_slope", self.lift_slope > 0.0, "above 0"), ("drag", self.drag >= 0.0, "0 or more"),
                  ("root", self.root in ("cantilever", "hinged"), "'cantilever' or 'hinged'"),
                  ("offset", self.offset >= 0.0, "0 or more"),
                  ("coupling", 0.0 <= self.coupling <= 1.0, "from 0 to 1"),
                  ("lag_damper", self.lag_damper >= 0.0, "0 or more"))
        for name, ok, what in checks:
            value = getattr(self, name)
            if not ok or (isinstance(value, float) and not np.isfinite(value)):
                raise ValueError(f"elastic flap–lag blade: {name} must be {what}, got {value!r}")
        if self.root == "cantilever" and (any(self.root_springs) or self.lag_damper):
            raise ValueError("elastic flap–lag blade: root springs and a lag damper need a hinged root")
        if self.root == "hinged" and self.offset == 0.0 and self.root_springs[1] <= 0.0:
            raise ValueError("elastic flap–lag blade: a blade hinged in lag at the rotor centre (no hinge offset) "
                             "needs a lag spring: without one its rigid lag mode has no stiffness and the drag no "
                             "balance")

    @property
    def torsion_stiffness(self) -> float:
        """GJ/(m L⁴ Ω²) from ν_φ: (ν_φ² − 1) k_m²/(L² (π/2)²); 0 without torsion."""
        if self.torsion_frequency is None:
            return 0.0
        return (self.torsion_frequency ** 2 - 1.0) * self.torsion_inertia ** 2 / (0.5 * np.pi) ** 2


def rigid_equivalent(rigid: FlapLagBlade) -> ElasticBlade:
    """The elastic model of a rigid flap–lag blade: a centre-hinged root, the rigid model's springs and damper, no
    torsion (with one flap and one lag function, :func:`roots` then gives the rigid model's roots)."""
    return ElasticBlade(flap_stiffness=1.0, lag_stiffness=1.0, torsion_frequency=None, lock=rigid.lock,
                        solidity=rigid.solidity, lift_slope=rigid.lift_slope, drag=rigid.drag, root="hinged",
                        root_springs=(rigid.flap_frequency ** 2 - 1.0, rigid.lag_frequency ** 2),
                        coupling=rigid.coupling, lag_damper=rigid.lag_damper)


@functools.lru_cache(maxsize=64)
def _functions(basis: str, nw: int, nv: int, nt: int):
    """The Ritz functions at the Gauss points (flap, lag, torsion), the bending functions' root slopes and the lag
    functions' tails ∫ₛ¹ ψ_j of the Coriolis integral: the same for every collective, so computed once per set.
    Read-only: the arrays are shared."""
    phi, psi, chi = bending_basis(basis, nw, _GX), bending_basis(basis, nv, _GX), torsion_basis(nt, _GX)
    zero = np.zeros(1)
    slopes = (bending_basis(basis, nw, zero)[1][0], bending_basis(basis, nv, zero)[1][0])
    tails = np.empty((_GX.size, nv))
    for i, s in enumerate(_GX):
        tails[i] = (1.0 - s) * (_IW @ bending_basis(basis, nv, s + (1.0 - s) * _IX)[0])
    for a in (*phi, *psi, *chi, *slopes, tails):
        a.setflags(write=False)
    return phi, psi, chi, slopes, tails


class _Model:
    """The Ritz matrices at one collective: built once, used for the trim and the perturbation."""

    def __init__(self, blade: ElasticBlade, theta0: float, modes: tuple[int, int, int]):
        nw, nv, nt = modes
        if blade.torsion_frequency is None:
            nt = 0
        if nw < 1 or nv < 0 or nt < 0:
            raise ValueError(f"elastic flap–lag blade: need at least one flap function (and none or more lag and "
                             f"torsion functions), got {modes}")
        self.blade, self.theta0, self.sizes = blade, float(theta0), (nw, nv, nt)
        # a hinge with springs: the rigid mode and clamped–free functions (a stiff spring's root moment is free)
        self.basis = "sprung" if blade.root == "hinged" and any(blade.root_springs) else blade.root
        self.phi, self.psi, self.chi, self.root_slopes, self.lag_tails = _functions(self.basis, nw, nv, nt)
        self.x = blade.offset + _GX
        self.tau = 0.5 * (1.0 - _GX ** 2) + blade.offset * (1.0 - _GX)

    def integral(self, a, b, weight=1.0):
        return (a * (_GW * weight)[:, None]).T @ b

    def springs(self, theta0):
        b = self.blade
        if b.root != "hinged" or not any(b.root_springs):
            return np.zeros((2, 2))
        kb, kz = b.root_springs
        if b.coupling == 0.0:
            return np.diag([kb, kz]) / 3.0  # per rev² over I_b Ω², I_b = 1/3
        rigid = FlapLagBlade(flap_frequency=np.sqrt(kb + 1.0), lag_frequency=np.sqrt(kz), coupling=b.coupling)
        return structural_stiffness(rigid, theta0) / 3.0

    def bending_stiffness(self, theta_x, spring_pitch=None):
        """The flap–lag stiffness (nw + nv square) at the pitch Θ(s); the root springs turned by ``spring_pitch``
        (default the collective)."""
        k, _, _ = turned_stiffness(self.blade.flap_stiffness, self.blade.lag_stiffness, theta_x)
        (_, dp, cp), (ps, dq, cq) = self.phi, self.psi
        kww = self.integral(cp, cp, k[:, 0, 0]) + self.integral(dp, dp, self.tau)
        kvv = self.integral(cq, cq, k[:, 1, 1]) + self.integral(dq, dq, self.tau) - self.integral(ps, ps)
        kwv = self.integral(cp, cq, k[:, 0, 1])
        if self.blade.root == "hinged":  # the springs act on the hinge rotations w′(0), v′(0) of every function
            s = self.springs(self.theta0 if spring_pitch is None else spring_pitch)
            sw, sv = self.root_slopes
            kww += s[0, 0] * np.outer(sw, sw)
            kvv += s[1, 1] * np.outer(sv, sv)
            kwv += s[0, 1] * np.outer(sw, sv)
        return np.block([[kww, kwv], [kwv.T, kvv]])

    def trim(self, iterations: int = 100, tolerance: float = 1e-13) -> ElasticTrim:
        """The hover trim (:func:`rotorflutter.studies.elastic_flap_lag_trim.hover_trim`)."""
        return hover_trim(self, iterations, tolerance)

    def check_trim(self, q, twist):
        """:class:`TrimLimitError` where the trim's slopes or twist pass the limits of the linear model."""
        check_trim(self, q, twist)

    def matrices(self, tr: ElasticTrim, mu: float = 0.0, psi: float = 0.0):
        """(M, C, K) of the perturbation about the trim ``tr``, in hover, or at azimuth ψ and advance ratio μ (the
        strips of :mod:`rotorflutter.studies.elastic_flap_lag_forward`, with the trim's cyclic pitch)."""
        b, (nw, nv, nt) = self.blade, self.sizes
        g6, delta = b.lock / 6.0, b.drag / b.lift_slope
        (pp, dp, cp), (ps, dq, cq), (ch, dch) = self.phi, self.psi, self.chi
        cyclic = tr.theta_1c * np.cos(psi) + tr.theta_1s * np.sin(psi)
        theta_x = self.theta0 + ch @ tr.twist + cyclic
        lp, x = tr.inflow * (1.0 + b.offset), self.x
        mu_l, cps, sps = mu * (1.0 + b.offset), np.cos(psi), np.sin(psi)
        w0s = dp @ tr.flap  # the trim slope w₀′
        ut, up = x + mu_l * sps, lp + mu_l * w0s * cps  # the trim's u_T, u_P at the strips
        n = nw + nv + nt
        w, v, t = slice(0, nw), slice(nw, nw + nv), slice(nw + nv, n)
        m = np.zeros((n, n))
        m[w, w], m[v, v] = self.integral(pp, pp), self.integral(ps, ps)
        m[t, t] = b.torsion_inertia ** 2 * self.integral(ch, ch)
        k = np.zeros((n, n))
        k[:nw + nv, :nw + nv] = self.bending_stiffness(theta_x, self.theta0 + cyclic)
        c = np.zeros((n, n))
        # Coriolis: P_ji = ∫ ψ_j(s) ∫₀ˢ w₀′ φ_i′ = ∫ w₀′(s) φ_i′(s) ∫ₛ¹ ψ_j  (by parts)
        p = self.integral(self.lag_tails, dp, w0s)  # (nv, nw)
        c[v, w] += 2.0 * p
        c[w, v] -= 2.0 * p.T
        # aerodynamics (quasi-steady strips): δu_T = −v̇ − μ cosψ v′, δu_P = ẇ + μ cosψ w′ + μ w₀′ sinψ v′
        fa, fb = 2 * theta_x * ut - up, -ut  # ∂F_w/∂u_T, ∂F_w/∂u_P (over γ/6)
        ga, gb = theta_x * up + 2 * delta * ut, theta_x * ut - 2 * up  # ∂F_v/∂u_T, ∂F_v/∂u_P
        c[w, w] -= self.integral(pp, pp, g6 * fb)
        c[w, v] += self.integral(pp, ps, g6 * fa)
        c[v, v] += self.integral(ps, ps, g6 * ga)
        c[v, w] -= self.integral(ps, pp, g6 * gb)
        if mu_l:
            k[w, w] -= self.integral(pp, dp, g6 * fb * mu_l * cps)
            k[w, v] += self.integral(pp, dq, g6 * mu_l * (fa * cps - fb * w0s * sps))
            k[v, w] -= self.integral(ps, dp, g6 * gb * mu_l * cps)
            k[v, v] += self.integral(ps, dq, g6 * mu_l * (ga * cps - gb * w0s * sps))
        if b.root == "hinged" and nv:  # the damper's moment −c v̇′(0) about the lag hinge
            sv = self.root_slopes[1]
            c[v, v] += b.lag_damper / 3.0 * np.outer(sv, sv)
        if nt:
            kappa = np.column_stack([cp @ tr.flap, cq @ tr.lag])
            _, d, dd = turned_stiffness(b.flap_stiffness, b.lag_stiffness, theta_x)
            dk = np.einsum("nij,nj->ni", d, kappa)  # K′κ₀: the bending–torsion coupling per unit twist
            k[w, t] = self.integral(cp, ch, dk[:, 0])
            k[v, t] = self.integral(cq, ch, dk[:, 1])
            k[t, w], k[t, v] = k[w, t].T, k[v, t].T
            k[t, t] = (b.torsion_stiffness * self.integral(dch, dch)
                       + self.integral(ch, ch, b.torsion_inertia ** 2 * np.cos(2 * theta_x)
                                       + 0.5 * np.einsum("ni,nij,nj->n", kappa, dd, kappa)))
            k[w, t] -= self.integral(pp, ch, g6 * ut ** 2)  # the twist's lift, in flap and (tilted) in lag
            k[v, t] -= self.integral(ps, ch, g6 * up * ut)
            half = 0.5 * b.chord  # the pitch rate's lift (u_P loses (c̄/2)φ̇) and its damping moment
            c[w, t] += self.integral(pp, ch, g6 * half * fb)
            c[v, t] += self.integral(ps, ch, g6 * half * gb)
            c[t, t] += self.integral(ch, ch, np.pi * b.lock * b.chord ** 2 / (24.0 * b.lift_slope) * ut)
        return m, c, k


@dataclass(frozen=True)
class ElasticRoots:
    """The roots s (per rev) at one collective, sorted by frequency, with each root's energy shares in flap, lag and
    torsion (rows of ``shares``, columns as :data:`PARTS`): the mean of its kinetic and strain energy fractions, the
    measure the flutter model's labels use (:meth:`rotorflutter.solvers.model.AeroelasticModel.dominant`)."""

    theta0: float
    roots: np.ndarray
    shares: np.ndarray
    trim: ElasticTrim

    def part(self, i: int) -> str:
        """'flap', 'lag' or 'torsion': the part holding the largest share of root i's energy."""
        return PARTS[int(np.argmax(self.shares[i]))]

    def dominant(self, part: str) -> complex:
        """The lowest-frequency root (non-negative frequency) whose energy is mostly ``part``."""
        for i, r in enumerate(self.roots):
            if r.imag >= -1e-12 and self.part(i) == part:
                return complex(r)
        raise ValueError(f"no root is mostly {part}")

    @property
    def growth(self) -> float:
        """The largest real part, per rev (> 0: unstable)."""
        return float(self.roots.real.max())


def state_matrix(blade: ElasticBlade, theta0: float, modes=(3, 3, 2)):
    """(A, trim, sizes, (M, C, K)): the first-order state matrix of x = (q, q′) at collective θ₀ (rad), the trim it
    is linearised about, the numbers of flap, lag and torsion functions, and the second-order matrices."""
    model = _Model(blade, theta0, tuple(modes))
    tr = model.trim()
    m, c, k = model.matrices(tr)
    n = m.shape[0]
    a = np.zeros((2 * n, 2 * n))
    a[:n, n:] = np.eye(n)
    a[n:, :n] = -np.linalg.solve(m, k)
    a[n:, n:] = -np.linalg.solve(m, c)
    return a, tr, model.sizes, (m, c, k)


def roots(blade: ElasticBlade, theta0: float, modes=(3, 3, 2)) -> ElasticRoots:
    """The roots per rev at collective θ₀ (rad) with ``modes`` = (flap, lag, torsion) Ritz functions, each with the
    flap, lag and torsion shares of its energy (see :class:`ElasticRoots`)."""
    a, tr, (nw, nv, nt), (m, _, k) = state_matrix(blade, theta0, modes)
    n = nw + nv + nt
    w, vec = np.linalg.eig(a)
    x = vec[:n]
    kinetic, strain = [], []
    for part in (slice(0, nw), slice(nw, nw + nv), slice(nw + nv, n)):
        xp = x[part]
        kinetic.append(np.abs(w) ** 2 * np.real(np.einsum("in,ij,jn->n", xp.conj(), m[part, part], xp)))
        ks = 0.5 * (k[part, part] + k[part, part].T)  # the structure's block (the lift's coupling is off it)
        strain.append(np.abs(np.real(np.einsum("in,ij,jn->n", xp.conj(), ks, xp))))
    kinetic, strain = np.array(kinetic).T, np.array(strain).T
    share = 0.5 * (kinetic / np.maximum(kinetic.sum(axis=1, keepdims=True), 1e-300)
                   + strain / np.maximum(strain.sum(axis=1, keepdims=True), 1e-300))
    order = np.lexsort((w.real, w.imag))
    return ElasticRoots(float(theta0), w[order], share[order], tr)


def lag_damping_ratio(blade: ElasticBlade, theta0: float, modes=(3, 3, 2)) -> float:
    """The damping ratio −Re s/|s| of the lowest lag-dominated root at collective θ₀ (rad)."""
    s = roots(blade, theta0, modes).dominant("lag")
    return float(-s.real / abs(s))
