"""Bounds of a blade's values (SI), checked wherever a :class:`~rotorflutter.blade.Blade` is made.

The blade file's loader checks each value as the file gives it (with its units, in its own words); the same
bounds hold for a blade built in Python, changed with ``Blade.with_`` or by a map or a parameter study, so
no path into the kernel takes a blade the file loader would refuse (a negative chord, a zero stiffness, a
density of −1, ``True`` for a number). Plain floats in SI units; no pint.
"""
from __future__ import annotations

import math
import numbers

from .errors import BladeFileError, is_boolean, short_repr as _short
from .io.properties import PROPERTIES, QUANTITIES

#: Physically plausible SI ranges (inclusive; None: no bound), from :mod:`rotorflutter.io.properties`. Wide: from a
#: wind-tunnel model to the largest wind-turbine blade, near vacuum to water; they keep every derived quantity
#: finite. The altitude's: the ISA model's range (atmosphere.ISA_MIN_ALTITUDE to ISA_MAX_ALTITUDE), checked by
#: it; the hinge offset and the root cut-out are checked against the radius.
PLAUSIBLE = {k: PROPERTIES[k].bounds for k in QUANTITIES}
#: SI units of the bounded fields, for messages.
SI_UNITS = {k: PROPERTIES[k].unit for k in QUANTITIES if k != "altitude"}
#: Dimensionless fields of a :class:`~rotorflutter.blade.Blade` and their ranges.
NUMBER_RANGES = {k: PROPERTIES[k].bounds for k in ("elastic_axis", "cg_offset", "inflow_ratio", "profile_drag")}
#: Fields that may be None.
OPTIONAL = ("lag_stiffness", "control_stiffness", "inflow_ratio", "blade_count", "lag_damper", "lag_spring",
            "collective_pitch")
#: Largest plausible natural frequency of a blade, rad/s (about 160 kHz); beyond it the eigen solvers lose accuracy.
MAX_FREQUENCY = 1e6
#: Hinge offset as a fraction of the radius: an error from (rotors have 2-7 %, hingeless equivalents up to
#: about 15 %), and a warning from (the warning is the file loader's).
HINGE_OFFSET_MAX = 0.5
HINGE_OFFSET_WARN = 0.25
#: Most blades of a rotor.
MAX_BLADE_COUNT = 100
ROOT_CONDITIONS = ("hinged", "cantilever")


def _err(source, key, msg) -> BladeFileError:
    return BladeFileError(f"{source}: '{key}': {msg}".replace("\n", " "))


def real_number(v) -> bool:
    """A real number that is not a boolean (``True`` is not 1 m)."""
    return isinstance(v, numbers.Real) and not is_boolean(v)


def check_blade(b) -> None:
    """Every bound of the module on the blade ``b``; raises the first violated as one line.

    Raises
    ------
    BladeFileError
        ``<source>: '<field>': <value> <unit> is outside ...`` (the source is the blade file, or ``<memory>``).
    """
    src = b.source
    for key in ("name", "root"):
        if not isinstance(getattr(b, key), str) or not getattr(b, key).strip():
            raise _err(src, key, f"expected text, got {_short(getattr(b, key))}")
    if b.root not in ROOT_CONDITIONS:
        raise _err(src, "root", f"expected one of {', '.join(ROOT_CONDITIONS)}, got {_short(b.root)}")
    for key, (lo, hi) in {**{k: v for k, v in PLAUSIBLE.items() if k != "altitude"}, **NUMBER_RANGES}.items():
        v = getattr(b, key)
        if v is None and key in OPTIONAL:
            continue
        unit = SI_UNITS.get(key, "")
        if not real_number(v):
            raise _err(src, key, f"expected a number{f' in {unit}' if unit else ''}, got {_short(v)}")
        x = float(v)
        positive = key in ("air_density",)
        if not math.isfinite(x) or (lo is not None and (x <= lo if positive else x < lo)) or (hi is not None and x > hi):
            span = (f"{lo:g} to {hi:g}" if hi is not None else f"at least {lo:g}") + (f" {unit}" if unit else "")
            if positive:
                span = f"above {lo:g} and at most {hi:g} {unit}"
            raise _err(src, key, f"{x:.4g}{f' {unit}' if unit else ''} is outside the plausible range ({span})")
    if b.hinge_offset >= HINGE_OFFSET_MAX * b.radius:
        raise _err(src, "hinge_offset", f"{b.hinge_offset:.4g} m is {b.hinge_offset / b.radius:.3g} R; expected well "
                                        f"below the radius (at most {HINGE_OFFSET_MAX:.0%} of it)")
    if b.root_cutout >= b.radius:
        raise _err(src, "root_cutout", f"{b.root_cutout:.4g} m: expected less than the radius ({b.radius:.4g} m)")
    if b.blade_count is not None and (not isinstance(b.blade_count, int) or isinstance(b.blade_count, bool)
                                      or not 1 <= b.blade_count <= MAX_BLADE_COUNT):
        raise _err(src, "blade_count", f"expected a whole number of blades, 1 to {MAX_BLADE_COUNT}, got "
                                       f"{_short(b.blade_count)}")
    for key in ("lag_damper", "lag_spring"):
        if getattr(b, key) is not None and b.root != "hinged":
            raise _err(src, key, "a lag damper or spring sits on a lag hinge: it needs root: hinged")
    if b.root == "hinged" and b.rotor_speed == 0:
        raise _err(src, "rotor_speed", "a hinged blade needs a rotor speed above 0: without rotation its flap about "
                                       "the hinge has no stiffness (a fixed wing is 'root: cantilever')")
    check_derived(b)


def check_derived(b) -> None:
    """Every quantity the kernel derives from the blade up front must be finite and positive, and its first
    frequencies below :data:`MAX_FREQUENCY`."""
    L = b.radius  # every value is within its bounds here: no division by zero, no overflow of a power
    derived = {
        "semichord": ("chord", b.semichord),
        "first flap frequency sqrt(EI/(m R^4))": ("flap_stiffness", _sqrt(b.flap_stiffness / (b.mass_per_length * L**4))),
        "first torsion frequency sqrt(GJ/I_alpha)/R": ("torsional_stiffness", _sqrt(b.torsional_stiffness / b.pitch_inertia) / L),
        "mass ratio m/(pi rho b^2)": ("air_density", b.mass_per_length / (math.pi * b.air_density * b.semichord**2)),
        "radius of gyration^2 I_alpha/(m b^2)": ("pitch_inertia", b.pitch_inertia / (b.mass_per_length * b.semichord**2)),
        "tip speed Omega R": ("rotor_speed", b.rotor_speed * L if b.rotor_speed else 1.0),
    }
    for what, (key, v) in derived.items():
        if not (math.isfinite(v) and v > 0):
            raise _err(b.source, key, f"the derived {what} is {float(v):.4g}, not a finite positive number; check the "
                                      "values and units")
    for what in ("first flap frequency sqrt(EI/(m R^4))", "first torsion frequency sqrt(GJ/I_alpha)/R"):
        key, v = derived[what]
        if v > MAX_FREQUENCY:
            raise _err(b.source, key, f"the derived {what} is {v:.3g} rad/s, beyond any blade ({MAX_FREQUENCY:g} "
                                      "rad/s); check the values and units")


def _sqrt(x: float) -> float:
    return math.sqrt(x) if math.isfinite(x) and x >= 0 else math.nan
