"""Blade files: YAML with units, validated, converted to SI for the kernel.

A blade file is a YAML mapping; dimensional values are strings with units that pint
understands (``"322 in"``, ``"0.00164167 lbf*s**2/in**2"``, ``"258 rpm"``). Every
problem raises :class:`~rotorflutter.errors.BladeFileError` with a one-line message
naming the file, the key and what was expected.
"""
from __future__ import annotations

import difflib
import math
from pathlib import Path

import yaml

from .atmosphere import isa_density, isa_speed_of_sound
from .blade import ROOT_CONDITIONS, Blade, chord_percent_to_cg_offset, hover_inflow_ratio
from .errors import BladeFileError
from .units import ureg

# key: (dimensionality, SI unit, example, positive?)
_QUANTITIES = {
    "radius": ("[length]", "m", "322 in", True),
    "hinge_offset": ("[length]", "m", "15 in", False),
    "chord": ("[length]", "m", "20.76 in", True),
    "rotor_speed": ("1/[time]", "rad/s", "27.02 rad/s", False),
    "mass_per_length": ("[mass]/[length]", "kg/m", "0.00164167 lbf*s**2/in**2", True),
    "flap_stiffness": ("[mass]*[length]**3/[time]**2", "N*m**2", "2.27859e7 lbf*in**2", True),
    "lag_stiffness": ("[mass]*[length]**3/[time]**2", "N*m**2", "7.71261e8 lbf*in**2", True),
    "torsional_stiffness": ("[mass]*[length]**3/[time]**2", "N*m**2", "2.467909e7 lbf*in**2", True),
    "pitch_inertia": ("[mass]*[length]", "kg*m", "0.037006386 lbf*s**2", True),
    "altitude": ("[length]", "m", "0 ft", False),
    "air_density": ("[mass]/[length]**3", "kg/m**3", "0.0023769 slug/ft**3", True),
    "control_stiffness": ("[mass]*[length]**2/[time]**2", "N*m", "2.0e5 N*m/rad", True),
    "root_cutout": ("[length]", "m", "40 in", False),
    "speed_of_sound": ("[length]/[time]", "m/s", "340.3 m/s", True),
}
_NUMBERS = {"elastic_axis": (-1.0, 1.0), "cg_offset": (-2.0, 2.0), "cg_chord_percent": (-50.0, 150.0),
            "inflow_ratio": (1e-4, 0.5), "thrust_coefficient": (1e-6, 0.05)}
_TEXT = {"name", "description", "root", "notes", "source"}
_INTEGERS = {"blade_count"}
REQUIRED = ("name", "root", "radius", "hinge_offset", "chord", "rotor_speed", "mass_per_length",
            "flap_stiffness", "torsional_stiffness", "pitch_inertia", "elastic_axis")
KNOWN = set(_QUANTITIES) | set(_NUMBERS) | _TEXT | _INTEGERS


def _err(path, key, msg) -> BladeFileError:
    where = f"{path}: '{key}'" if key else f"{path}"
    return BladeFileError(f"{where}: {msg}".replace("\n", " "))


def _quantity(path, key, raw):
    dim, si, example, positive = _QUANTITIES[key]
    if isinstance(raw, bool) or raw is None or isinstance(raw, (list, dict)):
        raise _err(path, key, f"expected a quantity with units (e.g. '{example}'), got {raw!r}")
    if isinstance(raw, (int, float)):
        raise _err(path, key, f"expected a quantity with units (e.g. '{example}'), got the bare number {raw!r}")
    text = str(raw).strip()
    try:
        q = ureg.Quantity(text)
    except Exception:
        raise _err(path, key, f"expected a quantity with units (e.g. '{example}'), got {text!r}") from None
    if not isinstance(q, ureg.Quantity) or not hasattr(q, "magnitude"):
        raise _err(path, key, f"expected a quantity with units (e.g. '{example}'), got {text!r}")
    mag = q.magnitude
    if not isinstance(mag, (int, float)):
        raise _err(path, key, f"expected one number with units (e.g. '{example}'), got {text!r}")
    if not math.isfinite(mag):
        raise _err(path, key, f"expected a finite value (e.g. '{example}'), got {text!r}")
    if q.dimensionless and dim != "1/[time]":
        raise _err(path, key, f"expected units of {dim} (e.g. '{example}'), got {text!r} with no units")
    if not q.check(dim):
        raise _err(path, key, f"expected units of {dim} (e.g. '{example}'), got {text!r} ({q.dimensionality})")
    if key == "rotor_speed" and "radian" not in str(q.to_root_units().units):
        raise _err(path, key, f"expected an angular speed (e.g. '27.02 rad/s' or '258 rpm'), got {text!r}: "
                              f"Hz and 1/s do not say whether they count radians or revolutions")
    value = float(q.to(si).magnitude)
    if positive and value <= 0:
        raise _err(path, key, f"expected a positive value, got {text!r}")
    if not positive and value < 0:
        raise _err(path, key, f"expected a value >= 0, got {text!r}")
    return value


def _number(path, key, raw):
    lo, hi = _NUMBERS[key]
    if isinstance(raw, bool) or not isinstance(raw, (int, float)):
        raise _err(path, key, f"expected a plain number between {lo:g} and {hi:g}, got {raw!r}")
    v = float(raw)
    if not math.isfinite(v) or not (lo <= v <= hi):
        raise _err(path, key, f"expected a finite number between {lo:g} and {hi:g}, got {raw!r}")
    return v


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
            raise _err(path, key, f"expected text, got {data[key]!r}")
    root = data["root"].strip()
    if root not in ROOT_CONDITIONS:
        raise _err(path, "root", f"expected one of {', '.join(ROOT_CONDITIONS)}, got {root!r}")
    q = {k: _quantity(path, k, data[k]) for k in _QUANTITIES if k in data}
    a = _number(path, "elastic_axis", data["elastic_axis"])
    if "cg_chord_percent" in data:
        cg = chord_percent_to_cg_offset(_number(path, "cg_chord_percent", data["cg_chord_percent"]), a)
    elif "cg_offset" in data:
        cg = _number(path, "cg_offset", data["cg_offset"])
    else:
        cg = 0.0
    if q["hinge_offset"] >= q["radius"]:
        raise _err(path, "hinge_offset", f"expected less than the radius ({data['radius']}), got {data['hinge_offset']!r}")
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
    count = data.get("blade_count")
    if count is not None and (isinstance(count, bool) or not isinstance(count, int) or count < 1):
        raise _err(path, "blade_count", f"expected a positive integer, got {count!r}")
    return Blade(
        name=data["name"].strip(), root=root, radius=q["radius"], hinge_offset=q["hinge_offset"], chord=q["chord"],
        rotor_speed=q["rotor_speed"], mass_per_length=q["mass_per_length"], flap_stiffness=q["flap_stiffness"],
        torsional_stiffness=q["torsional_stiffness"], pitch_inertia=q["pitch_inertia"], elastic_axis=a,
        cg_offset=cg, air_density=rho, lag_stiffness=q.get("lag_stiffness"), blade_count=count,
        control_stiffness=q.get("control_stiffness"), root_cutout=q.get("root_cutout", 0.0), speed_of_sound=sound,
        inflow_ratio=inflow, source=str(path),
    )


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
    checkout = Path(__file__).resolve().parents[2]  # kernel/rotorflutter/bladefile.py -> the checkout
    if (checkout / "kernel" / "rotorflutter").is_dir() and (checkout / p).is_file():
        return checkout / p
    return p


def load_blade(path) -> Blade:
    """Load and validate a blade file.

    Parameters
    ----------
    path : str or Path
        YAML blade file (see ``parameters/uh60a.yaml``).

    Returns
    -------
    Blade
        The blade in SI units.

    Raises
    ------
    BladeFileError
        One line naming the file, the key and what was expected.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise BladeFileError(f"{path}: file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise BladeFileError(f"{path}: cannot read the file ({exc.__class__.__name__}: {exc})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise BladeFileError(f"{path}: not valid YAML{where}: {problem}") from None
    return parse_blade(data, str(path))
