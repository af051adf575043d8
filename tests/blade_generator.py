"""Seeded generator of plausible rotor blades, for property tests and smoke builds of the book.

:func:`generate_blade` draws one blade from a wide family of helicopter main-rotor blades (light
two-bladers to heavy seven-bladers) deterministically from its seed, and :func:`write_blade` writes
it as a blade file the loader accepts (with its spanwise CSV table next to it when it has one).

The family, around the thesis' uniform UH-60A blade (R = 8.18 m, c = 0.527 m, Ω = 27.02 rad/s,
m = 11.32 kg/m, EI = 6.54e4 N·m², GJ = 7.08e4 N·m², I_α = 0.165 kg·m):

* radius R 4–10 m (log-uniform): light helicopters (R22: 3.8 m, R44: 5.0 m) to heavy ones
  (UH-60A: 8.2 m, CH-47: 9.1 m, CH-53E: 12 m is just beyond);
* aspect ratio R/c 12–20 (UH-60A 15.5; a solidity of 0.05–0.1 with 2–7 blades);
* tip speed ΩR 190–230 m/s (UH-60A 221 m/s; the usual 200–220 m/s band, a tip Mach number below 0.7);
* root: articulated (``hinged``, 3 in 4) with the flap hinge at 0–6 % of R (UH-60A 4.7 %; the Bell
  teetering/gimballed rotors have none), or hingeless (``cantilever``) clamped at 0–6 % of R;
* mass per length m ∝ c² (geometrically similar sections) × a log-uniform factor 0.5–2, kept to a Lock
  number γ = 3 ρ 2π c R / m of 4–14 (UH-60A 8.8);
* flap and torsional stiffness EI, GJ ∝ c⁴ (similar sections: E t c³) × log-uniform 0.5–2 each;
* pitch inertia I_α ∝ m c² × log-uniform 0.5–2 (a radius of gyration 0.16–0.32 c about the EA; the
  UH-60A's 0.23 c), with the radius of gyration about the CG at least 0.12 c (a realizable section);
* elastic axis at 20–30 % chord, the blade's own CG at 20–35 % chord;
* control-system spring (half of the blades): k_c = κ GJ/(R − e), κ log-uniform 2–50 (the pitch link and
  swashplate 2 to 50 times as stiff as the blade's own torsion; the book's illustrative UH-60A spring,
  a first torsion frequency of 4.3/rev, is κ = 5.8);
* a spanwise table (about 2 in 5): 4–7 stations from the hinge to the tip, each property a linear trend
  of at most ±15 % about its mean (heavier and stiffer inboard as a rule) times ±8 % noise, sometimes a
  chord taper of at most ±10 %; the file's uniform values are the table's spanwise means;
* altitude 0–3000 m (2 in 5), else sea level by ``altitude: 0`` or ``air_density``;
* SI (m, kg, N, rad/s or rpm) or imperial units (in, lbf, s as the thesis' listing: ``lbf*s**2/in**2``,
  ``lbf*in**2``, ``lbf*s**2``), about half each.

Each draw is accepted only if its natural frequencies (full model, :func:`rotorflutter.natural_frequencies`:
rigid flap, control spring, spanwise table) are plausible, else redrawn from the same generator (so still
deterministic in the seed): the first torsion frequency 3–9/rev (4–8/rev with a control spring), the
first elastic flap-bending frequency 2.3–3.5/rev (for a hinged blade its first mode after the rigid
flapping; for a hingeless blade its second flap mode, the first — the fundamental flapping — at
1.02–1.25/rev), for a table blade both for the table and its uniform idealisation.

Every value is written with 6 significant digits in the file's units; :attr:`GeneratedBlade.values` holds
the SI values those digits stand for, converted with this module's own exact unit factors (not pint's),
so a test of the loader against them is a test of the units too.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

# --- the reference blade (parameters/uh60a_si.yaml, SI) ----------------------------------------------------
UH60A = {
    "radius": 8.1788, "chord": 0.527304, "rotor_speed": 27.02, "mass_per_length": 11.3189162055,
    "flap_stiffness": 65391.3097998, "lag_stiffness": 2213376.12240, "torsional_stiffness": 70824.4142109,
    "pitch_inertia": 0.164612606108,
}

# --- ranges (see the module docstring for their justification) --------------------------------------------
RADIUS_M = (4.0, 10.0)
ASPECT_RATIO = (12.0, 20.0)
TIP_SPEED_M_S = (190.0, 230.0)
HINGE_OFFSET_RATIO = (0.0, 0.06)
FACTOR = (0.5, 2.0)  # log-uniform scatter about each scaling law
LOCK_NUMBER = (4.0, 14.0)
MIN_GYRATION_CG = 0.12  # radius of gyration about the CG, chords
ELASTIC_AXIS_PERCENT = (20.0, 30.0)
CG_PERCENT = (20.0, 35.0)
SPRING_RATIO = (2.0, 50.0)  # k_c / (GJ/L), log-uniform
ALTITUDE_M = (0.0, 3000.0)
TABLE_STATIONS = (4, 7)
#: Plausible natural frequencies, per rev.
TORSION_PER_REV = (3.0, 9.0)
TORSION_PER_REV_SPRING = (4.0, 8.0)
FLAP_PER_REV = (2.3, 3.5)
HINGELESS_FUNDAMENTAL_PER_REV = (1.02, 1.25)
#: Probabilities of the flags.
P_SI, P_SPRING, P_TABLE, P_HINGED = 0.5, 0.5, 0.45, 0.75
MAX_ATTEMPTS = 200

#: Three seeds whose blades differ, for smoke builds of the book (see :func:`interesting_seeds`):
#: 26 a heavy SI blade with a control spring and a spanwise table (R = 9.44 m, e/R = 5.5 %, Ω = 21.0 rad/s,
#: 1151 m), 1 a hingeless imperial blade without a spring, with a table (R = 5.32 m, Ω = 38.8 rad/s), 38 a light
#: SI blade with a spring and no hinge offset at a high rotor speed (R = 4.26 m, e = 0, Ω = 52.3 rad/s).
INTERESTING_SEEDS = (26, 1, 38)

# --- units: exact SI factors (independent of pint) ---------------------------------------------------------
_IN, _FT, _LBF = 0.0254, 0.3048, 4.4482216152605  # m, m, N (lbf = 0.45359237 kg × 9.80665 m/s²)
#: key -> (SI unit, SI factor) per unit system; the file writes "<number> <unit>".
UNITS = {
    True: {  # SI
        "radius": ("m", 1.0), "hinge_offset": ("m", 1.0), "chord": ("m", 1.0),
        "mass_per_length": ("kg/m", 1.0), "flap_stiffness": ("N*m**2", 1.0), "lag_stiffness": ("N*m**2", 1.0),
        "torsional_stiffness": ("N*m**2", 1.0), "pitch_inertia": ("kg*m**2/m", 1.0),
        "control_stiffness": ("N*m/rad", 1.0), "altitude": ("m", 1.0), "air_density": ("kg/m**3", 1.0),
        "lag_damper": ("N*m*s/rad", 1.0), "lag_spring": ("N*m/rad", 1.0), "collective_pitch": ("deg", math.pi / 180),
    },
    False: {  # imperial, as the thesis' listing
        "radius": ("in", _IN), "hinge_offset": ("in", _IN), "chord": ("in", _IN),
        "mass_per_length": ("lbf*s**2/in**2", _LBF / _IN**2), "flap_stiffness": ("lbf*in**2", _LBF * _IN**2),
        "lag_stiffness": ("lbf*in**2", _LBF * _IN**2), "torsional_stiffness": ("lbf*in**2", _LBF * _IN**2),
        "pitch_inertia": ("lbf*s**2*in/in", _LBF), "control_stiffness": ("lbf*in/rad", _LBF * _IN),
        "altitude": ("ft", _FT), "air_density": ("slug/ft**3", _LBF / _FT**4),
        "lag_damper": ("lbf*in*s/rad", _LBF * _IN), "lag_spring": ("lbf*in/rad", _LBF * _IN),
        "collective_pitch": ("deg", math.pi / 180),
    },
}
_ROTOR_SPEED_UNITS = {"rad/s": 1.0, "rpm": 2.0 * math.pi / 60.0}
#: The table's CSV columns, in order (chord last and only with a chord taper).
TABLE_COLUMNS = ("radius", "mass_per_length", "flap_stiffness", "pitch_inertia", "torsional_stiffness", "chord")
_TABLE_SOURCE = ("Generated by tests/blade_generator.py (mild taper and scatter about the uniform values); "
                 "not a real blade.")


@dataclass(frozen=True)
class GeneratedBlade:
    """One generated blade: its seed, flags, intended SI values and file text.

    Attributes
    ----------
    seed : int
    si, spring, table, hinged : bool
        SI units (else imperial); a ``control_stiffness``; a spanwise CSV table; ``root: hinged`` (else
        ``cantilever``).
    name : str
        The file's ``name``.
    values : dict
        The intended SI values of the :class:`rotorflutter.Blade` fields the file gives (radius, hinge_offset,
        chord, rotor_speed, mass_per_length, flap_stiffness, torsional_stiffness, pitch_inertia, elastic_axis,
        cg_offset, blade_count, and where given lag_stiffness, control_stiffness, air_density), root.
    altitude : float or None
        The file's altitude, m (None: it gives ``air_density``).
    table_values : dict or None
        The table in SI: ``radius`` (m), ``stations`` (x = (r − e)/(R − e)) and each property column, tuples.
    frequencies : dict
        Per rev, full model: ``torsion`` (first torsion-dominated), ``flap`` (first elastic flap bending,
        above the fundamental flapping), ``fundamental``; for a table blade also ``uniform_torsion``,
        ``uniform_flap``, ``uniform_fundamental`` (its uniform idealisation).
    attempts : int
        Draws made until one was plausible.
    yaml_text, csv_text : str
        The files' contents (``csv_text`` None without a table).
    stem : str
        File name without suffix (``generated_blade_<seed>``).
    """

    seed: int
    si: bool
    spring: bool
    table: bool
    hinged: bool
    name: str
    values: dict
    altitude: float | None
    table_values: dict | None
    frequencies: dict
    attempts: int
    yaml_text: str = field(repr=False)
    csv_text: str | None = field(repr=False)
    stem: str

    @property
    def flags(self) -> dict:
        return {"si": self.si, "spring": self.spring, "table": self.table, "hinged": self.hinged}

    @property
    def csv_name(self) -> str | None:
        return f"{self.stem}.csv" if self.table else None


def _number(x: float, digits: int = 6) -> str:
    """``x`` with ``digits`` significant digits, exponents written as the listing does (``2.27859e7``)."""
    s = f"{x:.{digits}g}"
    if "e" in s:
        mant, exp = s.split("e")
        s = f"{mant}e{int(exp)}"
    return s


def _log_uniform(rng, lo: float, hi: float) -> float:
    return float(math.exp(rng.uniform(math.log(lo), math.log(hi))))


def _frequencies(blade) -> dict:
    """First torsion, first elastic flap and fundamental flap frequencies per rev (full model, in vacuum)."""
    import rotorflutter as rf

    nf = rf.natural_frequencies(blade)
    om = blade.rotor_speed
    torsion_mode = {r["mode"]: r["generalized_mass_unit"] == "kg*m^2" for r in nf.rows}
    pairs = list(zip(nf.coupled_rad_s, nf.coupled_labels))
    torsion = min(float(w) for w, lab in pairs if torsion_mode[lab])
    bending = sorted(float(w) for w, lab in pairs if not torsion_mode[lab])
    if blade.root == "hinged":
        rigid = [float(w) for w, lab in pairs if lab == "f0"]
        fundamental = rigid[0] if rigid else bending[0]
        elastic = [w for w, lab in pairs if not torsion_mode[lab] and lab != "f0"]
        flap = min(float(w) for w in elastic)
    else:
        fundamental, flap = bending[0], bending[1]
    return {"torsion": torsion / om, "flap": flap / om, "fundamental": fundamental / om}


def _plausible(freq: dict, spring: bool, hinged: bool) -> bool:
    lo, hi = TORSION_PER_REV_SPRING if spring else TORSION_PER_REV
    ok = lo <= freq["torsion"] <= hi and FLAP_PER_REV[0] <= freq["flap"] <= FLAP_PER_REV[1]
    if not hinged:
        ok = ok and HINGELESS_FUNDAMENTAL_PER_REV[0] <= freq["fundamental"] <= HINGELESS_FUNDAMENTAL_PER_REV[1]
    return ok


class _Quantity:
    """A value written in the file's unit: its text and the SI value that text stands for."""

    def __init__(self, si_value: float, unit: str, factor: float, digits: int = 6):
        self.number = _number(si_value / factor, digits)
        self.unit = unit
        self.text = f"{self.number} {unit}"
        self.si = float(self.number) * factor


def _draw(rng, si: bool, spring: bool, table: bool, hinged: bool):
    """One draw of the blade's values: (quantities, numbers, table rows or None), before the frequency check."""
    units = UNITS[si]
    q = {}

    def put(key, value, digits=6):
        unit, factor = units[key]
        q[key] = _Quantity(value, unit, factor, digits)

    R = _log_uniform(rng, *RADIUS_M)
    aspect = rng.uniform(*ASPECT_RATIO)
    c = R / aspect
    e_ratio = 0.0 if (hinged and rng.random() < 0.1) else rng.uniform(*HINGE_OFFSET_RATIO)
    tip_speed = rng.uniform(*TIP_SPEED_M_S)
    s = c / UH60A["chord"]
    mu = UH60A["mass_per_length"] * s**2 * _log_uniform(rng, *FACTOR)
    EI = UH60A["flap_stiffness"] * s**4 * _log_uniform(rng, *FACTOR)
    GJ = UH60A["torsional_stiffness"] * s**4 * _log_uniform(rng, *FACTOR)
    gyration2 = UH60A["pitch_inertia"] / (UH60A["mass_per_length"] * UH60A["chord"] ** 2)  # (k/c)² = 0.0524
    Ia = mu * c**2 * gyration2 * _log_uniform(rng, *FACTOR)
    lag = EI * rng.uniform(15.0, 45.0) if rng.random() < 0.5 else None
    ea_percent = rng.uniform(*ELASTIC_AXIS_PERCENT)
    cg_percent = rng.uniform(*CG_PERCENT)
    cg_as_percent = rng.random() < 0.5
    kappa = _log_uniform(rng, *SPRING_RATIO) if spring else None
    atmosphere = rng.choice(["altitude", "sea level", "density"], p=[0.4, 0.3, 0.3])
    altitude = rng.uniform(*ALTITUDE_M) if atmosphere == "altitude" else 0.0
    speed_unit = "rad/s" if (not si or rng.random() < 0.5) else "rpm"
    if R < 5.5:
        count = int(rng.choice([2, 3, 4]))
    elif R < 8.0:
        count = int(rng.choice([3, 4, 5]))
    else:
        count = int(rng.choice([4, 5, 6, 7]))

    put("radius", R)
    put("hinge_offset", e_ratio * q["radius"].si)
    put("chord", c)
    factor = _ROTOR_SPEED_UNITS[speed_unit]
    q["rotor_speed"] = _Quantity(tip_speed / q["radius"].si, speed_unit, factor)
    put("mass_per_length", mu)
    put("flap_stiffness", EI)
    if lag is not None:
        put("lag_stiffness", lag)
    put("torsional_stiffness", GJ)
    put("pitch_inertia", Ia)
    rows = _table(rng, q, units) if table else None
    if spring:
        put("control_stiffness", kappa * q["torsional_stiffness"].si / (q["radius"].si - q["hinge_offset"].si), 5)
    if atmosphere == "density":
        put("air_density", 1.225)
    else:
        put("altitude", altitude, 5)
        if atmosphere == "sea level":
            q["altitude"].number, q["altitude"].text, q["altitude"].si = "0", f"0 {q['altitude'].unit}", 0.0
    numbers = {"elastic_axis": f"{ea_percent / 50.0 - 1.0:.4f}"}
    a = float(numbers["elastic_axis"])
    if cg_as_percent:
        numbers["cg_chord_percent"] = f"{cg_percent:.2f}"
        cg_offset = float(numbers["cg_chord_percent"]) / 50.0 - 1.0 - a
    else:
        numbers["cg_offset"] = f"{cg_percent / 50.0 - 1.0 - a:.5f}"
        cg_offset = float(numbers["cg_offset"])
    if cg_offset == 0.0:
        cg_offset = 0.0  # no negative zero
    return q, numbers, cg_offset, count, rows


def _table(rng, q, units):
    """The spanwise table's rows (text cells, in the file's units) and its SI columns; the uniform values in
    ``q`` are replaced by the table's spanwise means (as written)."""
    n = int(rng.integers(TABLE_STATIONS[0], TABLE_STATIONS[1] + 1))
    x = np.linspace(0.0, 1.0, n)
    x[1:-1] += rng.uniform(-0.3, 0.3, n - 2) / (n - 1)
    with_chord = rng.random() < 0.5
    shape = {}
    for key in ("mass_per_length", "flap_stiffness", "torsional_stiffness"):
        slope = rng.uniform(-0.1, 0.3)  # heavier and stiffer inboard as a rule
        shape[key] = (1.0 + slope * (0.5 - x)) * (1.0 + rng.uniform(-0.08, 0.08, n))
    chord_shape = (1.0 + rng.uniform(-0.1, 0.1) * (0.5 - x)) if with_chord else np.ones(n)
    shape["pitch_inertia"] = shape["mass_per_length"] * chord_shape**2 * (1.0 + rng.uniform(-0.05, 0.05, n))
    if with_chord:
        shape["chord"] = chord_shape

    def mean(v):  # spanwise (trapezoidal) mean of a piecewise-linear column
        return float(np.sum(0.5 * (v[1:] + v[:-1]) * np.diff(x)))

    e, R = q["hinge_offset"], q["radius"]
    cells = {"radius": [e.number] + [_number(e.si / units["radius"][1] + xi * (R.si - e.si) / units["radius"][1])
                                     for xi in x[1:-1]] + [R.number]}
    si_cols = {}
    for key, g in shape.items():
        unit, factor = units[key]
        col = [_number(q[key].si * gi / factor) for gi in g]
        cells[key] = col
        si_cols[key] = np.array([float(v) * factor for v in col])
        # the file's uniform value: the table's mean as written
        q[key] = _Quantity(mean(si_cols[key]), unit, factor)
    names = [k for k in TABLE_COLUMNS if k in cells]
    r_si = np.array([float(v) * units["radius"][1] for v in cells["radius"]])
    r_si[0], r_si[-1] = e.si, R.si
    stations = (r_si - e.si) / (R.si - e.si)
    return {"names": names, "units": {k: units[k][0] for k in names},
            "rows": [[cells[k][i] for k in names] for i in range(n)],
            "si": {"radius": tuple(r_si), "stations": tuple(stations), **{k: tuple(v) for k, v in si_cols.items()}}}


def _gyration_ok(q, cg_offset: float, rows) -> bool:
    """The radius of gyration about the CG at least MIN_GYRATION_CG chords, uniform and in every section."""
    def ok(m, ia, c):
        rest = ia / m - (cg_offset * 0.5 * c) ** 2
        return rest > 0 and math.sqrt(rest) >= MIN_GYRATION_CG * c

    if not ok(q["mass_per_length"].si, q["pitch_inertia"].si, q["chord"].si):
        return False
    if rows is not None:
        t = rows["si"]
        chords = t.get("chord", (q["chord"].si,) * len(t["stations"]))
        return all(ok(m, ia, c) for m, ia, c in zip(t["mass_per_length"], t["pitch_inertia"], chords))
    return True


def _lock_number(q) -> float:
    rho = q["air_density"].si if "air_density" in q else 1.225
    return 3.0 * rho * 2.0 * math.pi * q["chord"].si * q["radius"].si**4 / (q["mass_per_length"].si * q["radius"].si**3)


_ORDER = ("radius", "hinge_offset", "chord", "rotor_speed", "mass_per_length", "flap_stiffness", "lag_stiffness",
          "torsional_stiffness", "pitch_inertia", "control_stiffness", "lag_damper", "lag_spring", "collective_pitch")
_COMMENTS = {"radius": "R", "hinge_offset": "flap hinge (root) offset e", "chord": "c", "rotor_speed": "Omega",
             "mass_per_length": "m", "flap_stiffness": "EI flap", "lag_stiffness": "EI lag (recorded only)",
             "torsional_stiffness": "GJ", "pitch_inertia": "I_alpha about the EA, per length",
             "control_stiffness": "torsional spring of the control system at the root",
             "lag_damper": "about the lag hinge (at the flap hinge)", "lag_spring": "about the lag hinge",
             "collective_pitch": "hover operating point of the flap-lag models"}


def _mapping(name, root, q, numbers, count, csv_name, rows):
    """The blade file as a mapping of YAML values (the table inline when ``csv_name`` is None)."""
    data = {"name": name, "root": root}
    for key in _ORDER:
        if key in q:
            data[key] = q[key].text
        if key == "rotor_speed":
            data["blade_count"] = count
    for key, text in numbers.items():
        data[key] = float(text)
    for key in ("altitude", "air_density"):
        if key in q:
            data[key] = q[key].text
    if rows is not None:
        if csv_name is None:
            data["spanwise"] = {"columns": dict(rows["units"]), "rows": rows["rows"]}
        else:
            data["spanwise"] = {"csv": csv_name, "source": _TABLE_SOURCE}
    return data


def _yaml_text(seed, name, description, root, q, numbers, count, csv_name):
    lines = [f"# Generated blade {seed}: tests/blade_generator.py (generate_blade({seed})); a plausible blade, not a",
             "# real one. Regenerate rather than edit.",
             f"name: {name}", "description: >-", f"  {description}", f"root: {root}"]
    for key in _ORDER:
        if key in q:
            lines.append(f"{key}: {q[key].text}".ljust(48) + f"# {_COMMENTS[key]}")
        if key == "rotor_speed":
            lines.append(f"blade_count: {count}")
    lines.append(f"elastic_axis: {numbers['elastic_axis']}".ljust(48) + "# semichords aft of mid-chord")
    if "profile_drag" in numbers:
        lines.append(f"profile_drag: {numbers['profile_drag']}".ljust(48) + "# c_d0 of the flap-lag models")
    if "cg_chord_percent" in numbers:
        lines.append(f"cg_chord_percent: {numbers['cg_chord_percent']}".ljust(48) + "# the blade's own CG, % chord")
    else:
        lines.append(f"cg_offset: {numbers['cg_offset']}".ljust(48) + "# the blade's own CG, semichords aft of the EA")
    for key in ("altitude", "air_density"):
        if key in q:
            lines.append(f"{key}: {q[key].text}")
    if csv_name is not None:
        lines += ["spanwise:", f"  csv: {csv_name}", f"  source: {_TABLE_SOURCE}"]
    return "\n".join(lines) + "\n"


def _flap_lag_data(seed, q, numbers, hinged, si):
    """The flap–lag models' keys, drawn from their own generator (``default_rng([seed, 31])``) so that the blades
    of earlier seeds stay as they were: c_d0 0.008–0.012 and a collective pitch of 4–12° (each half the time); a
    hinged blade with a lag stiffness has, half the time, a lag damper of 0.02–0.2 I_b Ω and, a third of the
    time (always, with no hinge offset), a lag spring of 0.02–0.2 I_b Ω² (I_b = m L³/3 over the hinge-to-tip span
    L)."""
    rng = np.random.default_rng([seed, 31])
    units = UNITS[si]
    draws = rng.random(4)
    if draws[0] < 0.5:
        numbers["profile_drag"] = f"{rng.uniform(0.008, 0.012):.4f}"
    if draws[1] < 0.5:
        unit, factor = units["collective_pitch"]
        q["collective_pitch"] = _Quantity(math.radians(rng.uniform(4.0, 12.0)), unit, factor, 4)
    if not hinged or "lag_stiffness" not in q:
        return
    span = q["radius"].si - q["hinge_offset"].si
    omega = q["rotor_speed"].si
    inertia = q["mass_per_length"].si * span ** 3 / 3.0
    if draws[2] < 0.5:
        unit, factor = units["lag_damper"]
        q["lag_damper"] = _Quantity(rng.uniform(0.02, 0.2) * inertia * omega, unit, factor, 5)
    if draws[3] < 1.0 / 3.0 or q["hinge_offset"].si == 0.0:  # a lag hinge at the centre needs its spring
        unit, factor = units["lag_spring"]
        q["lag_spring"] = _Quantity(rng.uniform(0.02, 0.2) * inertia * omega ** 2, unit, factor, 5)


def _csv_text(rows) -> str:
    head = ",".join(f"{k} [{rows['units'][k]}]" for k in rows["names"])
    return "\n".join([head] + [",".join(r) for r in rows["rows"]]) + "\n"


def generate_blade(seed: int) -> GeneratedBlade:
    """A plausible blade drawn from ``numpy.random.default_rng(seed)``, deterministic in the seed.

    The flags (units, spring, table, root) are drawn first; the values are redrawn (from the same generator)
    until their natural frequencies are plausible (see the module docstring).
    """
    import rotorflutter as rf
    from rotorflutter.atmosphere import isa_density

    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    seed = int(seed)
    rng = np.random.default_rng(seed)
    si = bool(rng.random() < P_SI)
    spring = bool(rng.random() < P_SPRING)
    table = bool(rng.random() < P_TABLE)
    hinged = bool(rng.random() < P_HINGED)
    root = "hinged" if hinged else "cantilever"
    tags = ["SI" if si else "imperial"] + (["spring"] if spring else []) + (["table"] if table else []) + \
        ([] if hinged else ["hingeless"])
    name = f"Generated blade {seed} ({', '.join(tags)})"
    for attempt in range(1, MAX_ATTEMPTS + 1):
        q, numbers, cg_offset, count, rows = _draw(rng, si, spring, table, hinged)
        if not (LOCK_NUMBER[0] <= _lock_number(q) <= LOCK_NUMBER[1]) or not _gyration_ok(q, cg_offset, rows):
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            blade = rf.parse_blade(_mapping(name, root, q, numbers, count, None, rows), f"<generated blade {seed}>")
            freq = _frequencies(blade)
            if not _plausible(freq, spring, hinged):
                continue
            if table:
                uniform = _frequencies(rf.uniform_idealisation(blade))
                if not _plausible(uniform, spring, hinged):
                    continue
                freq.update({f"uniform_{k}": v for k, v in uniform.items()})
        break
    else:
        raise RuntimeError(f"no plausible blade in {MAX_ATTEMPTS} draws for seed {seed}")
    _flap_lag_data(seed, q, numbers, hinged, si)
    values = {key: q[key].si for key in _ORDER if key in q}
    values.update(elastic_axis=float(numbers["elastic_axis"]), cg_offset=cg_offset, blade_count=count, root=root)
    if "profile_drag" in numbers:
        values["profile_drag"] = float(numbers["profile_drag"])
    altitude = q["altitude"].si if "altitude" in q else None
    values["air_density"] = q["air_density"].si if "air_density" in q else float(isa_density(altitude))
    stem = f"generated_blade_{seed}"
    csv_name = f"{stem}.csv" if table else None
    e_ratio = values["hinge_offset"] / values["radius"]
    aspect = values["radius"] / values["chord"]
    description = (f"Seeded plausible blade: R = {values['radius']:.3g} m, R/c = {aspect:.3g}, "
                   f"e/R = {e_ratio:.3g}, tip speed {values['rotor_speed'] * values['radius']:.4g} m/s; first torsion "
                   f"{freq['torsion']:.3g}/rev, first elastic flap {freq['flap']:.3g}/rev (full model, in vacuum).")
    return GeneratedBlade(
        seed=seed, si=si, spring=spring, table=table, hinged=hinged, name=name, values=values, altitude=altitude,
        table_values=None if rows is None else rows["si"], frequencies=freq, attempts=attempt,
        yaml_text=_yaml_text(seed, name, description, root, q, numbers, count, csv_name),
        csv_text=None if rows is None else _csv_text(rows), stem=stem)


def write_blade(gen: GeneratedBlade, folder: Path) -> Path:
    """Write the blade file ``<folder>/generated_blade_<seed>.yaml`` (and its CSV table beside it); its path."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{gen.stem}.yaml"
    path.write_bytes(gen.yaml_text.encode("utf-8"))
    if gen.csv_text is not None:
        (folder / gen.csv_name).write_bytes(gen.csv_text.encode("utf-8"))
    return path


def interesting_seeds() -> tuple:
    """Three seeds whose blades differ, for smoke builds of the book (:data:`INTERESTING_SEEDS`):

    * 26: SI units, a control spring and a spanwise table; heavy (R = 9.44 m, 4 blades, e/R = 5.5 %,
      Ω = 21.0 rad/s, at 1151 m); first torsion 5.43/rev, first elastic flap 2.81/rev;
    * 1: imperial units, no spring, a spanwise table, hingeless (``root: cantilever``; R = 5.32 m, e/R = 5.0 %,
      Ω = 38.8 rad/s); first torsion 6.18/rev, first elastic flap 2.67/rev (fundamental flapping 1.08/rev);
    * 38: SI units, a spring, no table; light, no hinge offset, high rotor speed (R = 4.26 m, 2 blades, e = 0,
      Ω = 52.3 rad/s = 500 rpm); first torsion 4.13/rev, first elastic flap 2.44/rev.
    """
    return INTERESTING_SEEDS
