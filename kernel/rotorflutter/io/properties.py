"""The one table of a blade's properties: every key of a blade file and every column of a spanwise table.

Each :class:`Property` gives the key's reader-facing name (with its symbol), its SI unit for display, its
dimensionality and SI unit in pint's syntax (the blade file's loader checks them; this module itself is
plain Python and imports neither pint nor numpy), an example, its sign, its plausible bounds, whether a
file must give it, what holds when it is absent, and what in the kernel uses it.  The tables of the other
modules are derived from it: the blade file's quantities and ranges (:mod:`rotorflutter.io.bladefile`), the
bounds of :mod:`rotorflutter.blade_checks`, the columns of a spanwise table
(:mod:`rotorflutter.io.bladefile_spanwise`, :mod:`rotorflutter.structure.nonuniform`), the names of
:mod:`rotorflutter.book.report.spanwise_findings` and the map inputs of :mod:`rotorflutter.studies.maps`.
:func:`reference_table` writes the reference of ``parameters/README.md`` from it.
"""
from __future__ import annotations

import textwrap
from dataclasses import dataclass

_STIFFNESS = "[mass]*[length]**3/[time]**2"


@dataclass(frozen=True)
class Property:
    """One key of a blade file (or column of its spanwise table).

    ``kind``: 'quantity' (a number with units), 'number' (plain, dimensionless), 'integer', 'text' or
    'table'.  ``unit``: the SI unit shown to readers (a number's meaning, e.g. 'semichords aft of
    mid-chord').  ``si`` and ``dimensionality``: pint's syntax.  ``bounds``: the plausible SI range of a
    quantity or the range of a number (None: no bound).  ``required``: 'required', 'optional' or the rule
    that makes it so ('one of altitude, air_density').  ``column``: as a column of a spanwise table,
    'required', 'optional' or '' (not a column); ``column_dimensionality`` when the column's unit differs
    from the key's ('semichord').  ``file_key``: False for a column that is no top-level key."""

    key: str
    name: str
    kind: str
    unit: str = ""
    si: str = ""
    dimensionality: str = ""
    example: str = ""
    sign: str = "any"
    bounds: tuple = (None, None)
    required: str = "optional"
    default: str = ""
    uses: str = ""
    column: str = ""
    column_dimensionality: str = ""
    file_key: bool = True

    @property
    def dimension(self) -> str:
        """The dimension in words for the reference: the dimensionality and the SI unit, or the kind."""
        if self.kind == "quantity":
            return f"{self.dimensionality} ({self.unit})"
        if self.kind == "number":
            return f"number ({self.unit})" if self.unit else "number"
        return self.kind


_LIST = [
    Property("name", "name", "text", required="required", example="UH-60A uniform blade (thesis)",
             uses="titles of results, tables and figures"),
    Property("description", "description", "text", example="What the blade is and where its values come from.", default="none",
             uses="read, not used by the model (text for the reader of the file)"),
    Property("source", "source", "text", example="The thesis' MATLAB listing, Step 2", default="none",
             uses="read, not used by the model (text for the reader; results name the file itself as their source)"),
    Property("notes", "notes", "text", example="Anything else a reader of the file should know.", default="none", uses="read, not used by the model (text for the reader)"),
    Property("root", "root condition", "text", required="required", example="hinged",
             uses="the beam's root: 'hinged' (articulated, pinned-free bending) or 'cantilever' (hingeless)"),
    Property("radius", "radius R", "quantity", "m", "m", "[length]", "322 in", "positive", (1e-3, 1e3),
             "required", uses="the beam's length R - e, the tip speed, the strips' radii",
             column="required"),
    Property("hinge_offset", "hinge offset e", "quantity", "m", "m", "[length]", "15 in", "non-negative",
             (0.0, None), "required", uses="where the beam starts (less than the radius; a warning above 25 % of it)"),
    Property("chord", "chord c", "quantity", "m", "m", "[length]", "20.76 in", "positive", (1e-4, 1e2),
             "required", uses="the semichord b of the aerodynamics; the section geometry", column="optional"),
    Property("rotor_speed", "rotor speed Ω", "quantity", "rad/s", "rad/s", "1/[time]", "27.02 rad/s",
             "non-negative", (0.0, 1e4), "required",
             uses="the centrifugal stiffening, the local flow speeds and the per-rev frequencies (0: a fixed wing)"),
    Property("blade_count", "blade count", "integer", example="4", bounds=(1, 100), default="none",
             uses="Loewy's returning wake (with inflow_ratio or thrust_coefficient); without it Theodorsen's wake"),
    Property("mass_per_length", "mass per length m", "quantity", "kg/m", "kg/m", "[mass]/[length]",
             "0.00164167 lbf*s**2/in**2", "positive", (1e-6, 1e6), "required",
             uses="the mass matrices, the centrifugal force", column="required"),
    Property("flap_stiffness", "flap stiffness EI", "quantity", "N·m²", "N*m**2", _STIFFNESS,
             "2.27859e7 lbf*in**2", "positive", (1e-6, 1e14), "required", uses="flap bending (EIxx of the listing)",
             column="required"),
    Property("lag_stiffness", "lag stiffness EIyy", "quantity", "N·m²", "N*m**2", _STIFFNESS,
             "7.71261e8 lbf*in**2", "positive", (1e-6, 1e14), default="none",
             uses="lag bending in the flap–lag chapters: the lag modes in vacuum (rotorflutter.studies.lag_modes, "
                  "rotorflutter modes) and the elastic flap–lag–torsion blade in hover (rotorflutter.studies."
                  "elastic_flap_lag, rotorflutter flap-lag); not by the flutter model, which has flap bending and "
                  "torsion, no lag (the listing reads EIyy); refused as a column of a spanwise table"),
    Property("lag_damper", "lag damper c_ζ", "quantity", "N·m·s/rad", "N*m*s", "[mass]*[length]**2/[time]",
             "4000 N*m*s/rad", "non-negative", (0.0, 1e9), default="none (no damper)",
             uses="a hinged blade's lag damper (its moment −c_ζ ζ̇ about the lag hinge, at the flap hinge) in the "
                  "flap–lag chapters (rotorflutter.studies.rigid_flap_lag, elastic_flap_lag); needs root: hinged"),
    Property("lag_spring", "lag spring K_ζ", "quantity", "N·m/rad", "N*m", "[mass]*[length]**2/[time]**2",
             "0 N*m/rad", "non-negative", (0.0, 1e14), default="none (a free lag hinge)",
             uses="a hinged blade's lag spring about the lag hinge in the flap–lag chapters; needs root: hinged"),
    Property("torsional_stiffness", "torsional stiffness GJ", "quantity", "N·m²", "N*m**2", _STIFFNESS,
             "2.467909e7 lbf*in**2", "positive", (1e-6, 1e14), "required", uses="torsion", column="required"),
    Property("pitch_inertia", "pitch inertia I_α", "quantity", "kg·m", "kg*m", "[mass]*[length]",
             "0.037006386 lbf*s**2", "positive", (1e-12, 1e6), "required",
             uses="the torsional inertia about the elastic axis, per length", column="required"),
    Property("elastic_axis", "elastic-axis position a", "number", "semichords aft of mid-chord", example="-0.5",
             bounds=(-1.0, 1.0), required="required", uses="the aerodynamic moments about the elastic axis",
             column="optional", column_dimensionality="semichord"),
    Property("cg_offset", "CG offset x_α", "number", "semichords aft of the elastic axis", example="0.0",
             bounds=(-2.0, 2.0), default="0 (the CG on the elastic axis), unless cg_chord_percent is given",
             uses="the blade's own CG (the static moment S_α); studies may set the CG themselves",
             column="optional", column_dimensionality="semichord"),
    Property("cg_chord_percent", "CG position on the chord", "number", "% chord from the leading edge",
             example="25.0", bounds=(0.0, 100.0), required="optional; not with cg_offset",
             default="cg_offset's", uses="the blade's own CG, as cg_offset"),
    Property("altitude", "altitude", "quantity", "m", "m", "[length]", "0 ft", "any", (None, None),
             required="one of altitude, air_density", uses="the ISA air density and speed of sound"),
    Property("air_density", "air density ρ", "quantity", "kg/m³", "kg/m**3", "[mass]/[length]**3",
             "0.0023769 slug/ft**3", "positive", (0.0, 1e4), required="one of altitude, air_density",
             uses="the aerodynamic forces (with it the speed of sound is 340.294 m/s unless given)"),
    Property("control_stiffness", "control-system stiffness k_c", "quantity", "N·m/rad", "N*m", "[mass]*[length]**2/[time]**2",
             "2.0e5 N*m/rad", "positive", (1e-6, 1e14), default="none (the torsion root clamped, no rigid pitch function)",
             uses="the rigid pitch function F0 on the control spring (physics item 'control'), the divergence "
                  "study, the summary"),
    Property("root_cutout", "root cut-out", "quantity", "m", "m", "[length]", "40 in", "non-negative", (0.0, None),
             default="0 m (lift everywhere)", uses="no lift inboard of it (full model; less than the radius)"),
    Property("speed_of_sound", "speed of sound a∞", "quantity", "m/s", "m/s", "[length]/[time]", "340.3 m/s",
             "positive", (1.0, 1e5), default="the ISA value at the altitude, or 340.294 m/s",
             uses="the local Mach number (Prandtl-Glauert correction, the compressibility warnings)"),
    Property("inflow_ratio", "hover inflow ratio λ", "number", example="0.05", bounds=(1e-4, 0.5),
             required="optional; not with thrust_coefficient", default="none",
             uses="the wake spacing of Loewy's returning wake (with blade_count)"),
    Property("thrust_coefficient", "thrust coefficient C_T", "number", example="0.005", bounds=(1e-6, 0.05),
             required="optional; not with inflow_ratio", default="none",
             uses="the hover inflow ratio λ = √(C_T/2), as inflow_ratio"),
    Property("profile_drag", "profile drag coefficient c_d0", "number", example="0.01", bounds=(0.0, 0.1),
             default="0.01", uses="the in-plane drag (lag damping, steady lag) of the flap–lag chapters' models"),
    Property("collective_pitch", "collective pitch θ₀", "quantity", "rad", "rad", "[angle]", "8 deg", "any",
             (-0.35, 0.6), default="none (the flap–lag chapters sweep it)",
             uses="the hover operating point of the flap–lag chapters (trim: momentum inflow, coning, lag and "
                  "twist); the flutter model is about the undeflected blade and does not use it"),
    Property("spanwise", "spanwise table", "table", example="{csv: uh60a_spanwise.csv}", default="none (uniform)",
             uses="the full model's Ritz structure and strips integrate it (columns below); the listing's model "
                  "refuses it"),
    Property("radius_of_gyration", "radius of gyration k", "quantity", "m", "m", "[length]", "0.06 m", "positive",
             (1e-6, 1e2), uses="stands for pitch_inertia: I_α = m k²", column="optional", file_key=False),
]

#: Every property, by key, in the order of a blade file.
PROPERTIES: dict[str, Property] = {p.key: p for p in _LIST}
#: The top-level keys of a blade file.
FILE_KEYS = tuple(k for k, p in PROPERTIES.items() if p.file_key)
#: Keys a blade file must give.
REQUIRED = tuple(k for k in FILE_KEYS if PROPERTIES[k].required == "required")
#: Keys that are quantities with units, and those that are plain numbers with a range.
QUANTITIES = tuple(k for k in FILE_KEYS if PROPERTIES[k].kind == "quantity")
NUMBERS = tuple(k for k in FILE_KEYS if PROPERTIES[k].kind == "number")
#: The columns a spanwise table must give (in the order of its messages and of the Ritz integrals), and those it
#: may give.
TABLE_COLUMNS = ("radius", "mass_per_length", "flap_stiffness", "pitch_inertia", "torsional_stiffness")
TABLE_OPTIONAL = tuple(k for k, p in PROPERTIES.items() if p.column == "optional")
assert set(TABLE_COLUMNS) == {k for k, p in PROPERTIES.items() if p.column == "required"}


def name(key: str) -> str:
    """The reader-facing name of ``key`` (with its symbol)."""
    return PROPERTIES[key].name


def unit(key: str) -> str:
    """The SI unit of ``key`` as shown to readers."""
    return PROPERTIES[key].unit


def reference_table() -> str:
    """The reference of every blade-file key (and spanwise column), as Markdown: ``parameters/README.md``."""
    def cell(text) -> str:
        return str(text).replace("|", "\\|") or "–"

    def bounds(p: Property) -> str:
        lo, hi = p.bounds
        if lo is None and hi is None:
            return ""
        return f"{'' if lo is None else f'{lo:g}'} … {'' if hi is None else f'{hi:g}'}".strip()

    out = ["# Blade files: every key", "",
           "<!-- Generated by tools/blade_keys.py from rotorflutter.io.properties; edit that table, not this file. -->",
           "",
           "A blade file is a YAML mapping (see `uh60a.yaml`, and `template.yaml` for every key with comments). "
           "Quantities are strings with units that pint understands (`\"322 in\"`, `\"258 rpm\"`); the loader "
           "converts them to SI, checks their dimension, sign and plausible range (SI), and refuses unknown keys. "
           "Numbers are plain YAML numbers.",
           "",
           "| key | name | dimension (SI unit) | example | range (SI) | required | default when absent | used by |",
           "|---|---|---|---|---|---|---|---|"]
    for k in FILE_KEYS:
        p = PROPERTIES[k]
        default = "–" if p.required == "required" else p.default
        out.append(f"| `{k}` | {cell(p.name)} | {cell(p.dimension)} | {cell(p.example)} | {cell(bounds(p))} | "
                   f"{cell(p.required)} | {cell(default)} | {cell(p.uses)} |")
    out += ["", "## Columns of a spanwise table", "",
            "`spanwise:` gives inline `columns:` (name: unit) and `rows:`, or `csv:` a CSV file whose header names "
            "each column with its unit in brackets (`radius [in]`). `pitch_inertia` or `radius_of_gyration`: "
            "exactly one. Absent optional columns: the file's uniform value holds.",
            "",
            "| column | name | dimension of its unit | required | used by |", "|---|---|---|---|---|"]
    for k, p in PROPERTIES.items():
        if not p.column:
            continue
        dim = p.column_dimensionality or p.dimensionality
        if dim == "semichord":
            dim = "semichord (the section's own), or a length"
        req = "one of pitch_inertia, radius_of_gyration" if k in ("pitch_inertia", "radius_of_gyration") else p.column
        out.append(f"| `{k}` | {cell(p.name)} | {cell(dim)} | {cell(req)} | {cell(p.uses)} |")
    return "\n".join(out) + "\n"


def template_yaml() -> str:
    """A blade file with every key, commented: ``parameters/template.yaml``.  The required keys are set (to the
    thesis' UH-60A values, the table's examples); the optional ones are commented out."""
    out = ["# A blade file with every key (generated by tools/blade_keys.py from rotorflutter.io.properties; README.md",
           "# beside it is the reference).  The required keys are set, to the thesis' UH-60A values; every optional",
           "# key is commented out: remove its '# ' to use it.  Quantities are a number and a unit pint understands",
           "# (\"322 in\", \"258 rpm\"); the loader converts them to SI and checks them.", ""]
    set_once: set[str] = set()
    for k in FILE_KEYS:
        p = PROPERTIES[k]
        what = p.dimension if p.kind in ("quantity", "number") else p.kind
        rule = p.required if p.required != "optional" else f"optional, default {p.default}"
        text = f"{p.name}: {what}; {rule}. {p.uses[0].upper()}{p.uses[1:]}."
        if k == "spanwise":
            text += (f" Columns: {', '.join(TABLE_COLUMNS)} (radius_of_gyration may stand for pitch_inertia), "
                     f"optionally {', '.join(TABLE_OPTIONAL)}. Inline: spanwise: {{columns: {{radius: in, ...}}, "
                     "rows: [[...], ...]}.")
        out += textwrap.wrap(text, 110, initial_indent="# ", subsequent_indent="#   ", break_on_hyphens=False)
        group = p.required if p.required.startswith("one of") else None
        active = p.required == "required" or (group is not None and group not in set_once)
        if group is not None and active:
            set_once.add(group)
        line = f"{k}: {p.example}"
        out.append(line if active else f"# {line}")
        out.append("")
    return "\n".join(out).rstrip("\n") + "\n"
