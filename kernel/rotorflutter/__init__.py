"""rotorflutter — quasi-3D rotor-blade flutter in forward flight.

A uniform blade (or fixed wing) from a YAML blade file with units; Rayleigh bending and
torsion modes corrected for rotation; Theodorsen strip theory with a spanwise reduced
frequency; a compiled k-method (V-g) eigen sweep; flutter points, CG studies and the
over-speed comparison — in the thesis listing's fidelity or corrected.
"""
import os as _os

if "NUMBA_CACHE_DIR" not in _os.environ:  # numba reads it at import: a writable build folder
    _top = _os.path.dirname(_os.path.dirname(_os.path.dirname(_os.path.abspath(__file__))))
    if _os.path.exists(_os.path.join(_top, "pyproject.toml")):  # a source checkout: its build/ folder
        _cache = _os.path.join(_top, "build", "numba_cache")
    else:
        _cache = _os.path.join(_os.path.expanduser("~"), ".cache", "rotorflutter", "numba")
    try:
        _os.makedirs(_cache, exist_ok=True)
        if _os.access(_cache, _os.W_OK):
            _os.environ["NUMBA_CACHE_DIR"] = _cache
    except OSError:
        pass

from .analysis import Defects, Physics, parse_modes  # noqa: E402
from .blade import Blade  # noqa: E402
from .bladefile import find_blade_file, load_blade, parse_blade  # noqa: E402
from .errors import BladeFileError, UnrealizableSectionError  # noqa: E402
from .structure.modes import beam_roots, build_modes, southwell_coefficients  # noqa: E402
from .results import CGStudyResult, FlutterPoint, OverspeedComparison, SweepResult, TypicalSectionFlutter  # noqa: E402
from .studies import (  # noqa: E402
    CORRECTED_MODES, CompressibilityLimitWarning, ConvergenceResult, IllPosedModelWarning, UnrealizableSectionWarning, cg_study, convergence_study,
    MODEL_STEPS, cg_boundary, control_stiffness_for, fan_diagram, model_ladder, step_boundaries, lowest_torsion_frequency, natural_frequencies, overspeed_comparison,
    reduced_frequencies, root_energy_balance, sweep,
)
from .aero.theodorsen import theodorsen  # noqa: E402
from .typical_section import typical_section_flutter  # noqa: E402

__version__ = "0.1.0"
__all__ = [
    "CORRECTED_MODES", "Blade", "BladeFileError", "CGStudyResult", "ConvergenceResult", "Defects", "IllPosedModelWarning",
    "CompressibilityLimitWarning", "Physics", "FlutterPoint", "OverspeedComparison", "SweepResult",
    "TypicalSectionFlutter", "UnrealizableSectionError", "UnrealizableSectionWarning", "beam_roots", "build_modes",
    "MODEL_STEPS", "cg_boundary", "cg_study", "control_stiffness_for", "model_ladder", "step_boundaries", "convergence_study", "fan_diagram", "lowest_torsion_frequency",
    "root_energy_balance", "find_blade_file", "load_blade", "natural_frequencies", "overspeed_comparison", "parse_blade", "parse_modes", "reduced_frequencies", "southwell_coefficients",
    "sweep", "theodorsen", "typical_section_flutter",
]
