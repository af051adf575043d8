r"""Floquet sweeps and CG studies of a blade in forward flight, against the ψ = 90° snapshot.

:func:`floquet` sweeps the forward speed at one CG position: every Floquet root at every speed
(:mod:`rotorflutter.studies.floquet`), and the first instability — the first root of any kind with σ > 0, the speed
found by bisection on the largest σ between sweep speeds. Beside it, the snapshot's first instability from the same
state space with the coefficients frozen at ψ = 90° (the thesis' advancing blade; real roots included), so that the
two answers differ only by the azimuth. :func:`floquet_cg_study` does this at many CG positions, here, in local
processes or on Dask (:class:`~rotorflutter.studies.distributed.Runner`).

Speeds are forward speeds in knots (or a pint quantity of any speed unit).
"""
from __future__ import annotations

import csv
import io
import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from ..blade import Blade, cg_offset_to_chord_percent
from ..results import FT, KNOT, _JSON, _clean, mode_set_of
from .distributed import CONNECT_TIMEOUT_S, Runner, check_chunk, spans
from .floquet import CROSSING_TOL, DEFAULT_STEPS, SCHEMES, PeriodicBlade, _as_knots
from .notes import CompressibilityLimitWarning, IllPosedModelWarning, UnrealizableSectionWarning
from .prepare import merged_options, prepare, resolve_cg

#: The default sweep: 61 forward speeds over the listing's range 1–901 ft/s.
DEFAULT_POINTS = 61


@dataclass
class FloquetInstability(_JSON):
    """The first instability of a sweep (Floquet or the frozen snapshot)."""

    kind: str  # 'flutter', 'divergence', 'unstable at the lowest speed', 'divergent from the lowest speed'
    forward_speed_kt: float
    decay_rate_1_s: float  # σ: 0 at a crossing, the root's own at the lowest speed
    frequency_rad_s: float  # 0 for a real root
    mode: str
    advance_ratio: float  # μ = V/(ΩR)
    method: str  # 'floquet' or 'snapshot'

    @property
    def real(self) -> bool:
        return self.kind in ("divergence", "divergent from the lowest speed")

    @property
    def from_lowest(self) -> bool:
        return self.kind in ("unstable at the lowest speed", "divergent from the lowest speed")

    def to_dict(self) -> dict:
        return _clean(dict(self.__dict__))


@dataclass
class FloquetSweep(_JSON):
    """A Floquet sweep at one CG position (see the module)."""

    blade: str
    cg_chord_percent: float
    model: str
    modes: str
    elements: int
    steps: int
    speeds_kt: np.ndarray
    roots: list  # FloquetRoots per speed
    first: FloquetInstability | None
    snapshot: FloquetInstability | None
    snapshot_sigma: np.ndarray  # the frozen ψ = 90° state space's largest σ per speed, 1/s
    rotor_speed_rad_s: float
    tip_speed_m_s: float
    notes: list = field(default_factory=list)

    growth: np.ndarray = None  # the largest Floquet σ per speed, 1/s (NaN past a first-only sweep's first instability)

    @property
    def max_sigma(self) -> np.ndarray:
        """The largest Floquet σ at every speed, 1/s (NaN where a first-only sweep stopped)."""
        return self.growth

    def to_dict(self) -> dict:
        return _clean(dict(blade=self.blade, cg_chord_percent=self.cg_chord_percent, model=self.model,
                           modes=self.modes, elements=self.elements, steps=self.steps,
                           first_instability=None if self.first is None else self.first.to_dict(),
                           snapshot_first_instability=None if self.snapshot is None else self.snapshot.to_dict(),
                           speeds_kt=list(self.speeds_kt), largest_sigma_1_s=list(self.growth),
                           snapshot_largest_sigma_1_s=list(self.snapshot_sigma),
                           speeds=[r.to_dict() for r in self.roots], notes=list(self.notes)))

    def rows(self) -> list[dict]:
        """One row per reported root per speed (the CSV's rows)."""
        out = []
        for r in self.roots:
            for e, k, h, s, m, rep in zip(r.exponents, r.kinds, r.harmonics, r.harmonic_share, r.modes, r.reported):
                if rep:
                    out.append(dict(forward_speed_kt=r.speed_kt, advance_ratio=r.speed_m_s / self.tip_speed_m_s,
                                    sigma_1_s=float(e.real), frequency_rad_s=float(e.imag),
                                    frequency_per_rev=float(e.imag) / self.rotor_speed_rad_s, kind=k, mode=m,
                                    harmonic=int(h), harmonic_share=float(s)))
        return out

    def to_csv(self) -> str:
        buf = io.StringIO()
        rows = self.rows()
        w = csv.DictWriter(buf, fieldnames=list(rows[0]) if rows else ["forward_speed_kt"], lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
        return buf.getvalue()


def _instability(kind, speed, root, mode, tip, method) -> FloquetInstability:
    return FloquetInstability(kind, float(speed) / KNOT, float(root.real) if "lowest" in kind else 0.0,
                              float(abs(root.imag)), mode, float(speed) / tip, method)


def crossing(growth, speeds, known=None):
    """(index, speed m/s, σ per speed) of a sweep's first instability: the first speed with σ > 0 and the crossing
    bisected before it (index 0: unstable from the lowest speed, the speed that lowest one); (None, None, σ) where
    no σ > 0. ``growth(v)`` is the largest σ (1/s) at v (m/s); ``known`` its values at every speed where already
    computed (else computed speed by speed up to the first positive one, NaN after it)."""
    sig = np.full(len(speeds), np.nan) if known is None else np.asarray(known, float)
    for i, v in enumerate(speeds):
        if known is None:
            sig[i] = growth(float(v))
        if sig[i] > 0.0:
            if i == 0:
                return 0, float(v), sig
            return i, float(brentq(growth, float(speeds[i - 1]), float(v), xtol=CROSSING_TOL)), sig
    return None, None, sig


def _kind(real: bool, lowest: bool) -> str:
    if lowest:
        return "divergent from the lowest speed" if real else "unstable at the lowest speed"
    return "divergence" if real else "flutter"


def snapshot_first(pb: PeriodicBlade, speeds) -> tuple[FloquetInstability | None, np.ndarray]:
    """The frozen ψ = 90° state space's first instability (largest eigenvalue σ > 0, bisected) and its largest σ per
    speed (speeds in m/s)."""
    tip = pb.omega * pb.prep.blade.radius

    def top(v):
        ev = pb.frozen_eigenvalues(v, 0.5 * np.pi)
        return ev[np.argmax(ev.real)]

    i, v, sig = crossing(lambda x: top(x).real, speeds, known=[top(x).real for x in speeds])
    if i is None:
        return None, sig
    at = v if i == 0 else min(v + CROSSING_TOL, float(speeds[i]))  # just past the crossing: the growing root
    p = top(at)
    kind = _kind(abs(p.imag) < 1e-9 * abs(p), i == 0)
    return _instability(kind, v, p, _frozen_mode(pb, at), tip, "snapshot"), sig


def _frozen_mode(pb, speed) -> str:
    """The dominant mode (by energy) of the frozen snapshot's least stable root."""
    ev, vec = np.linalg.eig(pb.frozen_matrix(speed, 0.5 * np.pi))
    j = int(np.argmax(ev.real))
    return pb.model.dominant(vec[:pb.model.n, j], speed)


def floquet_first(pb: PeriodicBlade, speeds, steps: int, scheme: str, roots: list | None = None):
    """(the first Floquet instability, the largest σ per speed) of a sweep (speeds m/s): from ``roots`` at every
    speed where given, else from the largest σ alone speed by speed up to it; the crossing bisected on the largest
    σ, every root resolved there."""
    tip = pb.omega * pb.prep.blade.radius
    known = None if roots is None else [r.sigma.max() for r in roots]
    i, v, sig = crossing(lambda x: pb.max_growth(x, steps, scheme, exact_steps=True), speeds, known)
    if i is None:
        return None, sig
    if i == 0:
        r = roots[0] if roots else pb.roots(v, steps, scheme, exact_steps=True)
    else:
        r = pb.roots(min(v + CROSSING_TOL, float(speeds[i])), steps, scheme,
                     previous=roots[i - 1] if roots else None, exact_steps=True)
    j = r.least_stable()
    return _instability(_kind(r.kinds[j] == "real", i == 0), v, r.exponents[j], r.modes[j], tip, "floquet"), sig


def _speeds_m_s(speeds, options) -> np.ndarray:
    if speeds is not None:
        return _as_knots(speeds) * KNOT
    lo, hi = options["speed_range_ft_s"]
    pts = options["points"] or DEFAULT_POINTS
    return np.linspace(float(lo), float(hi), int(pts)) * FT


def _prepared(blade, options):
    opts = merged_options({**options, "method": "p"})
    if opts["condition"] != "forward":
        raise ValueError("a Floquet analysis is of forward flight (condition='forward')")
    with warnings.catch_warnings():
        for cat in (UnrealizableSectionWarning, IllPosedModelWarning, CompressibilityLimitWarning):
            warnings.simplefilter("ignore", cat)
        return opts, prepare(blade, **opts)


def sweep_at(prep, cg_offset: float, speeds_m_s, steps: int = DEFAULT_STEPS, scheme: str = "exponential",
             snapshot: bool = True, first_only: bool = False) -> FloquetSweep:
    """A Floquet sweep of a prepared analysis at one CG position (speeds in m/s). ``first_only``: the first
    instability alone — the largest σ speed by speed up to it, the roots resolved only there (no ``roots``)."""
    if scheme not in SCHEMES:
        raise ValueError(f"scheme must be one of {SCHEMES}, got {scheme!r}")
    pb = PeriodicBlade(prep, cg_offset)
    steps = pb.steps_needed(float(np.max(speeds_m_s)), steps)  # one step count for the whole sweep
    roots, prev = [], None
    if not first_only:
        for v in speeds_m_s:
            prev = pb.roots(float(v), steps, scheme, previous=prev, exact_steps=True)
            roots.append(prev)
    first, growth = floquet_first(pb, speeds_m_s, steps, scheme, roots if not first_only else None)
    snap, snap_sig = snapshot_first(pb, speeds_m_s) if snapshot else (None, np.full(len(speeds_m_s), np.nan))
    bl = prep.blade
    mode_set = mode_set_of(prep.modes.labels)
    return FloquetSweep(bl.name, float(cg_offset_to_chord_percent(cg_offset, bl.elastic_axis)),
                        "full" if prep.ritz is not None else "listing", mode_set, int(len(prep.element_radius)),
                        int(steps), speeds_m_s / KNOT, roots, first, snap, snap_sig,
                        float(bl.rotor_speed), float(bl.rotor_speed * bl.radius), growth=growth)


def floquet(blade: Blade, *, cg_offset=None, cg_chord_percent=None, speeds=None, steps: int = DEFAULT_STEPS,
            scheme: str = "exponential", first_only: bool = False, **options) -> FloquetSweep:
    """Floquet sweep of one blade in forward flight at one CG position.

    Parameters
    ----------
    blade : Blade
    cg_offset, cg_chord_percent : float, optional
        The CG (semichords aft of the elastic axis, or % chord); default the blade's own.
    speeds : array_like or pint.Quantity, optional
        Forward speeds, kt (or a quantity of any speed unit). Default: ``points`` (61) speeds over
        ``speed_range_ft_s`` (the listing's 1–901 ft/s).
    steps : int
        Azimuth steps per revolution (raised where the model's highest mode needs more, see
        :meth:`~rotorflutter.studies.floquet.PeriodicBlade.steps_needed`).
    scheme : {'exponential', 'reference', 'rk4'}
        The monodromy integration (see :mod:`rotorflutter.solvers.floquet`).
    first_only : bool
        The first instability alone: the largest σ speed by speed until it, every root resolved only there
        (``roots`` empty; much cheaper where the blade is unstable early).
    **options
        Sweep options as for :func:`rotorflutter.sweep` (``model``, ``modes``, ``elements``, ``physics``, …);
        the condition is forward flight.

    Returns
    -------
    FloquetSweep
    """
    opts, prep = _prepared(blade, options)
    cgs = resolve_cg(blade, cg_offset, cg_chord_percent)
    if len(cgs) != 1:
        raise ValueError("floquet takes one CG position; use floquet_cg_study for several")
    return sweep_at(prep, float(cgs[0]), _speeds_m_s(speeds, opts), steps, scheme, first_only=first_only)


def _chunk(blade, cgs, speeds_m_s, steps, scheme, first_only, options):
    opts, prep = _prepared(blade, options)
    return [sweep_at(prep, float(x), speeds_m_s, steps, scheme, first_only=first_only) for x in cgs]


def floquet_cg_study(blade: Blade, *, cg_offset=None, cg_chord_percent=None, speeds=None, steps: int = DEFAULT_STEPS,
                     scheme: str = "exponential", first_only: bool = False, workers: int = 1, client=None,
                     scheduler: str | None = None,
                     chunk_cgs: int | None = None, progress: bool = False,
                     connect_timeout_s: float = CONNECT_TIMEOUT_S, **options) -> list[FloquetSweep]:
    """Floquet sweeps at many CG positions (arguments of :func:`floquet`), here (``workers=1``), in local processes
    (``workers > 1``) or on Dask (``client`` or ``scheduler``), ``chunk_cgs`` CGs per chunk; ``first_only`` as for
    :func:`floquet`. The result is the same wherever it ran."""
    opts = merged_options({**options, "method": "p"})
    cgs = resolve_cg(blade, cg_offset, cg_chord_percent)
    v = _speeds_m_s(speeds, opts)
    size = check_chunk("chunk_cgs", chunk_cgs)
    with Runner(workers=workers, client=client, scheduler=scheduler, connect_timeout_s=connect_timeout_s) as runner:
        parts = spans(len(cgs), size or runner.chunk_size(len(cgs)))
        chunks = [(blade, cgs[a:b], v, steps, scheme, first_only, dict(options)) for a, b in parts]
        out, _ = runner.map(_chunk, chunks, sizes=[b - a for a, b in parts], progress=progress,
                            desc="Floquet CG study", unit="CG")
    return [s for chunk in out for s in chunk]


def first_speed(pb: PeriodicBlade, speeds_m_s, steps: int, scheme: str = "exponential") -> float | None:
    """The first Floquet instability's speed alone (m/s; −1 where unstable from the lowest speed, None where none),
    from the largest σ at each speed (no root resolution)."""
    i, v, _ = crossing(lambda x: pb.max_growth(x, steps, scheme, exact_steps=True), speeds_m_s)
    return None if i is None else (-1.0 if i == 0 else v)


def larger_mode_set(modes: str) -> str:
    """One more mode of each family: '4+4' → '5+5' (the convergence check's next set)."""
    return "+".join(str(int(x) + 1) for x in str(modes).split("+"))


def _same(a, b, rel=0.02) -> bool:
    if a is None or b is None:
        return a is None and b is None
    if a < 0 or b < 0:
        return a < 0 and b < 0
    return abs(a - b) <= max(rel * max(a, b), 0.5 * KNOT)


def floquet_checks(blade: Blade, sweep: FloquetSweep, *, larger_modes: str, speed_limit_kt: float | None = None,
                   **options) -> dict:
    """The checks behind a Floquet first instability (the scientific standard's): the same first-instability speed
    (within 2% or 0.5 kt) with twice the azimuth steps, with the larger mode set ``larger_modes`` and with twice the
    strip elements, and the second, independent integration (Runge–Kutta) finding σ < 0 just below it and σ > 0 just
    above it (or the same sign at the sweep's ends where there is no crossing). ``speed_limit_kt``: only the sweep's
    speeds up to it count (the model's Mach range: a first instability beyond it is "none" there). ``options``
    those the sweep was run with."""
    opts, prep = _prepared(blade, options)
    cg = float(resolve_cg(blade, None, sweep.cg_chord_percent)[0])
    limit = np.inf if speed_limit_kt is None else float(speed_limit_kt)
    v = sweep.speeds_kt[sweep.speeds_kt <= limit] * KNOT
    if v.size == 0:  # the limit below every sweep speed: the lowest speed alone
        v = sweep.speeds_kt[:1] * KNOT
    pb = PeriodicBlade(prep, cg)
    f = sweep.first
    base = None if f is None else (-1.0 if f.from_lowest else f.forward_speed_kt * KNOT)
    if base is not None and base > float(v[-1]):
        base = None  # beyond the speeds that count
    doubled = first_speed(pb, v, 2 * sweep.steps)
    _, prep2 = _prepared(blade, {**options, "modes": larger_modes})
    pb2 = PeriodicBlade(prep2, cg)
    larger = first_speed(pb2, v, pb2.steps_needed(float(v[-1]), sweep.steps))
    _, prep3 = _prepared(blade, {**options, "elements": 2 * sweep.elements})
    pb3 = PeriodicBlade(prep3, cg)
    finer = first_speed(pb3, v, pb3.steps_needed(float(v[-1]), sweep.steps))

    def rk4(speed):
        P, _ = pb.monodromy(speed, pb.rk4_steps(speed, 1.5), "rk4")
        return float(np.log(np.max(np.abs(np.linalg.eigvals(P)))) / pb.period)

    if base is None:
        second = rk4(float(v[-1])) <= 0.0
    elif base < 0:
        second = rk4(float(v[0])) > 0.0
    else:
        d = max(0.01 * base, 0.5 * KNOT)
        second = rk4(max(base - d, float(v[0]))) < 0.0 < rk4(base + d)
    return {"steps_agree": _same(base, doubled), "modes_agree": _same(base, larger),
            "elements_agree": _same(base, finer), "second_method_agree": second}
