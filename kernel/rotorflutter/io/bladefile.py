"""Blade files: YAML with units, validated, converted to SI for the kernel.

A blade file is a YAML mapping; dimensional values are strings with units that pint
understands (``"322 in"``, ``"0.00164167 lbf*s**2/in**2"``, ``"258 rpm"``). Every
problem raises :class:`~rotorflutter.errors.BladeFileError` with a one-line message
naming the file, the key and what was expected.
"""
from __future__ import annotations

import difflib
import math
import warnings
from pathlib import Path

from ..atmosphere import isa_density, isa_speed_of_sound
from ..blade import ROOT_CONDITIONS, Blade, chord_percent_to_cg_offset, cg_offset_to_chord_percent, hover_inflow_ratio
from ..errors import BladeFileError, BladeFileWarning  # noqa: F401 - BladeFileError re-exported
from .quantities import _BadQuantity, parse_quantity
from .yamlfile import read_yaml
from ..errors import text_problem
from .yamlfile import key_error as _err, show as _show

from .properties import NUMBERS as _NUMBER_KEYS, PROPERTIES as _PROPERTIES, QUANTITIES as _QUANTITY_KEYS
from .properties import FILE_KEYS, REQUIRED  # noqa: F401 - REQUIRED re-exported

# key: (dimensionality, SI unit, example, sign: 'positive', 'non-negative' or 'any'), from rotorflutter.io.properties
_QUANTITIES = {k: (_PROPERTIES[k].dimensionality, _PROPERTIES[k].si, _PROPERTIES[k].example, _PROPERTIES[k].sign)
               for k in _QUANTITY_KEYS}
from ..blade_checks import HINGE_OFFSET_MAX, HINGE_OFFSET_WARN, MAX_FREQUENCY, PLAUSIBLE  # noqa: E402,F401
_NUMBERS = {k: _PROPERTIES[k].bounds for k in _NUMBER_KEYS}
_TEXT = {k for k in FILE_KEYS if _PROPERTIES[k].kind == "text"}
_INTEGERS = {k for k in FILE_KEYS if _PROPERTIES[k].kind == "integer"}
KNOWN = set(FILE_KEYS)
#: The units an angle (the collective pitch) may be given in.
_ANGLE_UNITS = ("radian", "degree", "milliradian", "arcminute", "arcsecond")


def _quantity(path, key, raw):
    dim, si, example, sign = _QUANTITIES[key]
    expected = f"expected a quantity, one number and a unit like '{example}'"
    if isinstance(raw, bool) or raw is None or isinstance(raw, (list, dict)):
        raise _err(path, key, f"expected a quantity with units (e.g. '{example}'), got {_show.repr(raw)}")
    if isinstance(raw, (int, float)):
        raise _err(path, key, f"expected a quantity with units (e.g. '{example}'), got the bare number {raw!r}")
    if not isinstance(raw, str):
        raise _err(path, key, f"{expected}, got {_show.repr(raw)}")
    text = raw.strip()
    try:
        q = parse_quantity(text)
    except _BadQuantity as why:
        raise _err(path, key, f"{expected}, got {_show.repr(text)}: {why}") from None
    mag = float(q.magnitude)
    if not math.isfinite(mag):
        raise _err(path, key, f"expected a finite value (e.g. '{example}'), got {_show.repr(text)}")
    try:
        dimensionless, right = q.dimensionless, (dim == "[angle]" or q.check(dim))
        radians = key != "rotor_speed" or "radian" in str(q.to_root_units().units)
    except Exception as exc:  # offset units (degC) and the like
        raise _err(path, key, f"expected units of {dim} (e.g. '{example}'), got {text!r}: "
                              f"{exc.__class__.__name__}") from None
    if dim == "[angle]":  # pint counts angles as dimensionless: ask for an angle's unit (rad, deg)
        if not dimensionless or str(q.units) not in _ANGLE_UNITS:
            raise _err(path, key, f"expected an angle with its unit (e.g. '{example}' or '0.14 rad'), got {text!r}")
        dimensionless, right = False, True
    if dimensionless and dim != "1/[time]":
        raise _err(path, key, f"expected units of {dim} (e.g. '{example}'), got {text!r} with no units")
    if not right:
        raise _err(path, key, f"expected units of {dim} (e.g. '{example}'), got {text!r} ({q.dimensionality})")
    if not radians:
        raise _err(path, key, f"expected an angular speed (e.g. '27.02 rad/s' or '258 rpm'), got {text!r}: "
                              f"Hz and 1/s do not say whether they count radians or revolutions")
    try:
        value = float(q.to(si).magnitude)
    except Exception:  # overflow in the conversion
        value = math.inf
    if not math.isfinite(value):
        raise _err(path, key, f"expected a finite value (e.g. '{example}'), got {text!r} (overflows in {si})")
    if sign == "positive" and value <= 0:
        raise _err(path, key, f"expected a positive value, got {text!r}")
    if sign == "non-negative" and value < 0:
        raise _err(path, key, f"expected a value >= 0, got {text!r}")
    lo, hi = PLAUSIBLE[key]
    if (lo is not None and value < lo) or (hi is not None and value > hi):
        span = f"{lo:g} to {hi:g} {si}" if hi is not None else f"at least {lo:g} {si}"
        if key == "air_density":
            span = f"above 0 and at most {hi:g} {si}"
        raise _err(path, key, f"{text!r} = {value:.4g} {si} is outside the plausible range ({span}); check the "
                              f"number and its units")
    return value


def _number(path, key, raw):
    lo, hi = _NUMBERS[key]
    if isinstance(raw, bool) or not isinstance(raw, (int, float)):
        raise _err(path, key, f"expected a plain number between {lo:g} and {hi:g}, got {_show.repr(raw)}")
    try:
        v = float(raw)
    except OverflowError:  # a YAML integer beyond any float
        v = math.inf
    if not math.isfinite(v) or not (lo <= v <= hi):
        raise _err(path, key, f"expected a finite number between {lo:g} and {hi:g}, got {_show.repr(raw)}")
    return v


def _cg(path, data, a):
    """The blade's own CG offset (semichords aft of the EA), on the chord (0-100 % from the leading edge)."""
    if "cg_chord_percent" in data:
        pc = _number(path, "cg_chord_percent", data["cg_chord_percent"])  # 0..100 by its range
        return chord_percent_to_cg_offset(pc, a)
    if "cg_offset" not in data:
        return 0.0
    x = _number(path, "cg_offset", data["cg_offset"])
    lo, hi = -1.0 - a, 1.0 - a  # leading and trailing edge
    if not (lo - 1e-12 <= x <= hi + 1e-12):
        raise _err(path, "cg_offset", f"expected a CG on the chord, {lo:g} to {hi:g} semichords aft of the elastic axis "
                                      f"(elastic_axis {a:g}), got {x:g} ({cg_offset_to_chord_percent(x, a):.1f}% chord)")
    return x


def parse_blade(data, path: str = "<blade>") -> Blade:
    """Validate a blade mapping (as loaded from YAML) and convert it to SI."""
    if not isinstance(data, dict):
        raise _err(path, None, f"expected a YAML mapping of blade properties, got {type(data).__name__}")
    for key in data:
        if not isinstance(key, str) or key not in KNOWN:
            close = difflib.get_close_matches(str(key), sorted(KNOWN), n=1)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            raise _err(path, key, f"unknown key{hint}; known keys: {', '.join(sorted(KNOWN))}")
    for key in REQUIRED:
        if key not in data:
            raise _err(path, key, "missing required key")
    if "cg_offset" in data and "cg_chord_percent" in data:
        raise _err(path, "cg_chord_percent", "give either cg_offset (semichords aft of the EA) or cg_chord_percent, not both")
    if ("altitude" in data) == ("air_density" in data):
        raise _err(path, "altitude", "give exactly one of 'altitude' (ISA density) or 'air_density'")
    for key in ("name", "root"):
        if not isinstance(data[key], str) or not data[key].strip():
            raise _err(path, key, f"expected text, got {_show.repr(data[key])}")
    for key, multiline in (("name", False), ("root", False), ("description", True)):
        if key in data:
            if not isinstance(data[key], str):
                raise _err(path, key, f"expected text, got {_show.repr(data[key])}")
            problem = text_problem(data[key], multiline)
            if problem:
                raise _err(path, key, f"expected printable text, got {problem}")
    root = data["root"].strip()
    if root not in ROOT_CONDITIONS:
        raise _err(path, "root", f"expected one of {', '.join(ROOT_CONDITIONS)}, got {_show.repr(root)}")
    q = {k: _quantity(path, k, data[k]) for k in _QUANTITIES if k in data}
    a = _number(path, "elastic_axis", data["elastic_axis"])
    cg = _cg(path, data, a)
    if q["hinge_offset"] >= q["radius"]:
        raise _err(path, "hinge_offset", f"expected less than the radius ({data['radius']}), got {data['hinge_offset']!r}")
    ratio = q["hinge_offset"] / q["radius"]
    if ratio > HINGE_OFFSET_MAX:
        raise _err(path, "hinge_offset", f"expected well below the radius (at most {HINGE_OFFSET_MAX:.0%} of it; rotors have "
                                         f"2-7 %, hingeless equivalents up to about 15 %), got {data['hinge_offset']!r} = "
                                         f"{ratio:.7g} R")
    if ratio > HINGE_OFFSET_WARN:
        warnings.warn(f"{path}: 'hinge_offset': {data['hinge_offset']!r} is {ratio:.0%} of the radius; rotors have 2-7 %, "
                      f"hingeless equivalents up to about 15 % (the per-rev frequencies grow with e/(R-e))",
                      BladeFileWarning, stacklevel=2)
    if "altitude" in data:
        try:
            rho = isa_density(q["altitude"])
            sound = isa_speed_of_sound(q["altitude"])
        except ValueError as exc:
            raise _err(path, "altitude", str(exc)) from None
    else:
        rho, sound = q["air_density"], 340.294
    if "speed_of_sound" in data:
        sound = q["speed_of_sound"]
    if "inflow_ratio" in data and "thrust_coefficient" in data:
        raise _err(path, "thrust_coefficient", "give either inflow_ratio or thrust_coefficient, not both")
    inflow = None
    if "inflow_ratio" in data:
        inflow = _number(path, "inflow_ratio", data["inflow_ratio"])
    elif "thrust_coefficient" in data:
        inflow = hover_inflow_ratio(_number(path, "thrust_coefficient", data["thrust_coefficient"]))
    if q.get("root_cutout", 0.0) >= q["radius"]:
        raise _err(path, "root_cutout", f"expected less than the radius ({data['radius']}), got {data['root_cutout']!r}")
    for key in ("lag_damper", "lag_spring"):
        if key in data and root != "hinged":
            raise _err(path, key, "a lag damper or spring sits on a lag hinge: it needs root: hinged (a "
                                  "cantilevered blade bends in lag from its clamp)")
    drag = _number(path, "profile_drag", data["profile_drag"]) if "profile_drag" in data else 0.01
    count = data.get("blade_count")
    if count is not None and (isinstance(count, bool) or not isinstance(count, int) or count < 1):
        raise _err(path, "blade_count", f"expected a positive integer, got {_show.repr(count)}")
    if count is not None and count > 100:
        raise _err(path, "blade_count", f"expected a plausible number of blades (1 to 100), got {count}")
    blade = Blade(
        name=data["name"].strip(), root=root, radius=q["radius"], hinge_offset=q["hinge_offset"], chord=q["chord"],
        rotor_speed=q["rotor_speed"], mass_per_length=q["mass_per_length"], flap_stiffness=q["flap_stiffness"],
        torsional_stiffness=q["torsional_stiffness"], pitch_inertia=q["pitch_inertia"], elastic_axis=a,
        cg_offset=cg, air_density=rho, lag_stiffness=q.get("lag_stiffness"), blade_count=count,
        control_stiffness=q.get("control_stiffness"), root_cutout=q.get("root_cutout", 0.0), speed_of_sound=sound,
        inflow_ratio=inflow, lag_damper=q.get("lag_damper"), lag_spring=q.get("lag_spring"), profile_drag=drag,
        collective_pitch=q.get("collective_pitch"), source=str(path),
    )
    if "spanwise" in data:
        from .bladefile_spanwise import parse_spanwise

        table = parse_spanwise(path, data["spanwise"], radius=q["radius"], hinge_offset=q["hinge_offset"],
                               chord=q["chord"], base=Path(str(path)).parent)
        blade = blade.with_(spanwise=table)
    return blade


def find_blade_file(path) -> Path:
    """The blade file ``path`` names: as given if it exists, else (a relative path) inside the project
    checkout this kernel was installed from — so a chapter notebook downloaded from the book, whose
    parameters name ``parameters/uh60a.yaml``, runs from any folder.

    Parameters
    ----------
    path : str or Path
        A blade file's path, absolute or relative to the working directory or the checkout.

    Returns
    -------
    Path
        The path to read; ``path`` itself when neither exists (:func:`load_blade` then reports it).
    """
    p = Path(path)
    if p.exists() or p.is_absolute():
        return p
    checkout = Path(__file__).resolve().parents[3]  # kernel/rotorflutter/io/bladefile.py -> the checkout
    if (checkout / "kernel" / "rotorflutter").is_dir() and (checkout / p).is_file():
        return checkout / p
    return p


def load_blade(path) -> Blade:
    """Load and validate a blade file.

    Parameters
    ----------
    path : str or Path
        YAML blade file (see ``parameters/uh60a.yaml``), at most :data:`rotorflutter.limits.MAX_BLADE_FILE_BYTES` bytes.

    Returns
    -------
    Blade
        The blade in SI units.

    Raises
    ------
    BladeFileError
        One line naming the file, the key and what was expected.

    Examples
    --------
    The thesis' blade, shipped with the kernel (inch–pound units in the file, SI in the :class:`Blade`):

    >>> import rotorflutter as rf
    >>> blade = rf.load_blade(rf.find_blade_file("parameters/uh60a.yaml"))
    >>> blade.name, blade.root, round(blade.radius, 3), round(blade.rotor_speed, 2)
    ('UH-60A uniform blade (thesis)', 'hinged', 8.179, 27.02)
    >>> round(blade.cg_chord_percent(blade.cg_offset), 1)  # its own CG, % chord
    25.0
    """
    return parse_blade(read_yaml(path), str(path))


#: Length units that mark a blade file as written in imperial (US customary) units.
IMPERIAL_LENGTHS = {"in", "inch", "inches", "ft", "foot", "feet", "yd", "mi"}


def unit_system(path) -> str:
    """'imperial' when the blade file gives its radius in inches or feet, else 'SI': the system the book quotes
    beside SI for this file's values (a file read elsewhere already; a missing one is 'SI')."""
    try:
        data = read_yaml(path)
    except Exception:  # noqa: BLE001 (load_blade reports a bad file; here only the presentation is chosen)
        return "SI"
    raw = data.get("radius") if isinstance(data, dict) else None
    if isinstance(raw, str):
        unit = raw.strip().split(None, 1)[1] if len(raw.split()) > 1 else ""
        if unit.strip().lower().rstrip(".") in IMPERIAL_LENGTHS:
            return "imperial"
    return "SI"
