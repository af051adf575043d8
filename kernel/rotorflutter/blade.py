"""The blade (or wing) as the kernel sees it: plain floats in SI units.

The spanwise table a blade file may give (:class:`SpanwiseTable`) is here too. Units enter and leave only at the
edges (:mod:`rotorflutter.io.bladefile` reads YAML with units through pint); everything here is in metres,
kilograms, seconds, radians.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from .blade_checks import ROOT_CONDITIONS  # noqa: E402,F401 - re-exported
from .io.properties import PROPERTIES as _PROPS, TABLE_COLUMNS


@dataclass(frozen=True)
class Blade:
    """A uniform blade (or fixed wing when ``rotor_speed`` is 0).

    Parameters
    ----------
    name : str
        Human-readable name.
    root : {'hinged', 'cantilever'}
        Root condition in flap: ``hinged`` (articulated rotor, pinned-free bending) or
        ``cantilever`` (hingeless rotor, or a fixed wing).
    radius : float
        Rotor radius R (or wing semispan), m.
    hinge_offset : float
        Flap-hinge offset (root offset) e, m, 0 ≤ e < R.
    chord : float
        Chord c, m (semichord b = c/2).
    rotor_speed : float
        Rotor speed Ω, rad/s (0 for a fixed wing).
    mass_per_length : float
        Mass per unit length m, kg/m.
    flap_stiffness : float
        Flapwise bending stiffness EI, N·m².
    torsional_stiffness : float
        Torsional stiffness GJ, N·m².
    pitch_inertia : float
        Polar mass moment of inertia per unit length about the elastic axis, Iα, kg·m,
        for the blade's own CG position ``cg_offset``.
    elastic_axis : float
        Elastic-axis position a, semichords aft of mid-chord (−0.5 = quarter chord).
    cg_offset : float
        The blade's own CG position xα, semichords aft of the elastic axis.
    air_density : float
        Air density ρ, kg/m³.
    lag_stiffness : float, optional
        Lagwise bending stiffness, N·m² (recorded, not used by the flap–torsion model).
    control_stiffness : float, optional
        Torsional stiffness of the control system (pitch link, swashplate) at the blade
        root, N·m/rad; with it the full model's torsion root is elastically restrained.
    root_cutout : float
        Radius inboard of which the blade has no lift (the root fittings), m; used with
        the hinge-to-tip span.
    speed_of_sound : float
        Speed of sound at the blade's altitude, m/s (ISA; sea level when the file gives a
        density instead of an altitude), for the Mach numbers of the compressibility
        correction.
    inflow_ratio : float, optional
        Mean induced inflow ratio λ = v_i/(ΩR) of the rotor in hover, for Loewy's returning
        wake (from the file's ``inflow_ratio`` or ``thrust_coefficient``, λ = √(C_T/2)).
    lag_damper, lag_spring : float, optional
        A hinged blade's lag damper (N·m·s/rad) and lag spring (N·m/rad) about its lag hinge (at the flap hinge),
        for the flap–lag models (:mod:`rotorflutter.studies.rigid_flap_lag`, :mod:`~rotorflutter.studies.elastic_flap_lag`).
    profile_drag : float
        Profile drag coefficient c_d0 of the flap–lag models' in-plane forces (0.01 unless the file gives it).
    collective_pitch : float, optional
        Collective pitch θ₀, rad: the flap–lag models' hover operating point (not used by the flutter model).
    blade_count : int, optional
        Number of blades (recorded).
    source : str
        The file the blade was read from (used in error messages).
    spanwise : SpanwiseTable, optional
        The blade file's spanwise property table (:mod:`rotorflutter.io.bladefile_spanwise`) over the
        hinge-to-tip beam: the full model's Ritz structure integrates its m, EI, GJ and I_α
        (:func:`rotorflutter.structure.assembly.assemble_table`); the listing's model refuses it.
    """

    name: str
    root: str
    radius: float
    hinge_offset: float
    chord: float
    rotor_speed: float
    mass_per_length: float
    flap_stiffness: float
    torsional_stiffness: float
    pitch_inertia: float
    elastic_axis: float
    cg_offset: float
    air_density: float
    lag_stiffness: float | None = None
    blade_count: int | None = None
    control_stiffness: float | None = None
    root_cutout: float = 0.0
    speed_of_sound: float = 340.294
    inflow_ratio: float | None = None
    lag_damper: float | None = None
    lag_spring: float | None = None
    profile_drag: float = 0.01
    collective_pitch: float | None = None
    source: str = field(default="<memory>", compare=False)
    spanwise: object = field(default=None, compare=False, repr=False)

    def __post_init__(self):
        from .blade_checks import check_blade

        check_blade(self)  # the blade file's bounds, for a blade made in Python or by with_ too

    @property
    def semichord(self) -> float:
        """Semichord b = c/2, m."""
        return 0.5 * self.chord

    def parallel_axis(self, cg_offset: float) -> float:
        r"""The parallel-axis term :math:`m (x_\alpha b)^2`, kg·m, for a CG ``cg_offset`` semichords aft of the EA."""
        return self.mass_per_length * (cg_offset * self.semichord) ** 2

    @property
    def pitch_inertia_cg(self) -> float:
        r"""Pitch inertia about the CG, :math:`I_{\alpha,cg} = I_{\alpha,ea} - m (x_\alpha b)^2`, kg·m."""
        return self.pitch_inertia - self.parallel_axis(self.cg_offset)

    def cg_chord_percent(self, cg_offset: float | None = None) -> float:
        """CG position in % chord from the leading edge for a CG offset in semichords."""
        x = self.cg_offset if cg_offset is None else cg_offset
        return cg_offset_to_chord_percent(x, self.elastic_axis)

    def with_(self, **changes) -> "Blade":
        """A copy with some fields changed (SI values), checked as the blade file's values are
        (:mod:`rotorflutter.blade_checks`: a ``BladeFileError`` naming the field)."""
        return replace(self, **changes)


def uniform_idealisation(blade: Blade) -> Blade:
    """The blade as a uniform beam: its file's uniform values, without its spanwise table (if it has one).

    The listing's model (and any analysis of the uniform beam) takes these; a blade without a table is
    returned as it is.
    """
    return blade if getattr(blade, "spanwise", None) is None else blade.with_(spanwise=None)


def cg_offset_to_chord_percent(cg_offset: float, elastic_axis: float) -> float:
    """% chord from the leading edge of a point ``cg_offset`` semichords aft of the EA."""
    return 50.0 * (1.0 + elastic_axis + cg_offset)


def chord_percent_to_cg_offset(chord_percent: float, elastic_axis: float) -> float:
    """Semichords aft of the EA of a point at ``chord_percent`` % chord."""
    return chord_percent / 50.0 - 1.0 - elastic_axis


def hover_inflow_ratio(thrust_coefficient: float) -> float:
    """Inflow ratio λ = v_i/(ΩR) = √(C_T/2) of a hovering rotor by momentum theory (uniform inflow).

    Parameters
    ----------
    thrust_coefficient : float
        C_T = T / (ρ π R² (ΩR)²), dimensionless.
    """
    if not thrust_coefficient > 0:
        raise ValueError(f"thrust coefficient must be positive, got {thrust_coefficient}")
    return (thrust_coefficient / 2.0) ** 0.5


#: The spanwise properties a table may give, with their units (from :mod:`rotorflutter.io.properties`).
PROPERTIES = {k: _PROPS[k].unit for k in TABLE_COLUMNS if k != "radius"}
#: The optional section geometry a table may give (None: the blade's uniform value), with its units and
#: the range each must lie in (a chord: any positive length).
SECTION = {"chord": (_PROPS["chord"].unit, 0.0, np.inf),
           **{k: (_PROPS[k].unit, *_PROPS[k].bounds) for k in ("elastic_axis", "cg_offset")}}


@dataclass(frozen=True)
class SpanwiseTable:
    """Beam properties at stations along the span, interpolated linearly between them.

    Parameters
    ----------
    stations : array_like
        x = s/L of each row, from 0 (root) to 1 (tip), strictly increasing, first 0 and last 1.
    mass_per_length, flap_stiffness, pitch_inertia, torsional_stiffness : array_like
        m (kg/m), EI (N·m²), I_α about the elastic axis (kg·m) and GJ (N·m²) at the stations, positive.
    chord, elastic_axis, cg_offset : array_like, optional
        The section geometry at the stations: chord c (m, positive), elastic-axis position a
        (semichords aft of mid-chord, −1…1) and the CG x_α (semichords aft of the elastic axis,
        −2…2), each in the local semichord c/2. None: the blade's uniform value.
    source : str, optional
        Where the values come from, as the blade file states it.
    """

    stations: np.ndarray
    mass_per_length: np.ndarray
    flap_stiffness: np.ndarray
    pitch_inertia: np.ndarray
    torsional_stiffness: np.ndarray
    chord: np.ndarray | None = None
    elastic_axis: np.ndarray | None = None
    cg_offset: np.ndarray | None = None
    source: str | None = field(default=None, compare=False)  # where the values come from (the file's words)

    def __post_init__(self):
        x = np.asarray(self.stations, float)
        if x.ndim != 1 or x.size < 2 or not np.isfinite(x).all():
            raise ValueError("stations must be at least two finite values")
        if x[0] != 0.0 or x[-1] != 1.0 or not (np.diff(x) > 0).all():
            raise ValueError("stations must increase strictly from 0 (the root) to 1 (the tip)")
        object.__setattr__(self, "stations", x)
        for name in PROPERTIES:
            v = np.asarray(getattr(self, name), float)
            if v.shape != x.shape:
                raise ValueError(f"{name} must have one value per station ({x.size}), got shape {v.shape}")
            bad = np.flatnonzero(~np.isfinite(v) | (v <= 0))
            if bad.size:
                raise ValueError(f"{name} must be finite and positive at every station; row {bad[0] + 1} "
                                 f"(x = {x[bad[0]]:g}) has {v[bad[0]]!r} {PROPERTIES[name]}")
            object.__setattr__(self, name, v)
        for name, (unit, lo, hi) in SECTION.items():
            if getattr(self, name) is None:
                continue
            v = np.asarray(getattr(self, name), float)
            if v.shape != x.shape:
                raise ValueError(f"{name} must have one value per station ({x.size}), got shape {v.shape}")
            inside = (v > lo) & (v < hi) if name == "chord" else (v >= lo) & (v <= hi)
            bad = np.flatnonzero(~(np.isfinite(v) & inside))
            if bad.size:
                want = "finite and positive" if name == "chord" else f"within {lo:g}…{hi:g}"
                raise ValueError(f"{name} must be {want} at every station; row {bad[0] + 1} "
                                 f"(x = {x[bad[0]]:g}) has {v[bad[0]]!r} {unit}")
            object.__setattr__(self, name, v)

    @property
    def has_sections(self) -> bool:
        """Whether the table gives any section geometry (chord, elastic axis or CG) of its own."""
        return any(getattr(self, name) is not None for name in SECTION)

    def section(self, name: str, x, default: float) -> np.ndarray:
        """Section geometry ``name`` of :data:`SECTION` at x ∈ [0, 1]; ``default`` everywhere if the table has none."""
        if getattr(self, name) is None:
            return np.full(np.shape(x), float(default))
        return self.at(name, x)

    @classmethod
    def uniform(cls, mass_per_length: float, flap_stiffness: float, pitch_inertia: float,
                torsional_stiffness: float) -> "SpanwiseTable":
        """The table of a uniform beam (two stations)."""
        return cls(np.array([0.0, 1.0]), *(np.full(2, float(v)) for v in
                                           (mass_per_length, flap_stiffness, pitch_inertia, torsional_stiffness)))

    def at(self, name: str, x) -> np.ndarray:
        """Property ``name`` (SI) at x ∈ [0, 1], linearly interpolated."""
        return np.interp(np.asarray(x, float), self.stations, getattr(self, name))
