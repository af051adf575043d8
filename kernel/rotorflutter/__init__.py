"""rotorflutter — quasi-3D rotor-blade flutter in forward flight.

A uniform blade (or fixed wing) from a YAML blade file with units; Rayleigh bending and
torsion modes corrected for rotation; Theodorsen strip theory with a spanwise reduced
frequency; a compiled k-method (V-g) eigen sweep; flutter points, CG studies and the
over-speed comparison — in the thesis listing's fidelity or corrected.

Importing the package is cheap: the public names are loaded on first use (so
``rotorflutter --help`` compiles nothing). The compiled kernels are cached by numba in the
first writable folder of: ``$NUMBA_CACHE_DIR`` if set; the checkout's ``build/numba_cache``
(a source checkout); ``$XDG_CACHE_HOME/rotorflutter/numba`` (default ``~/.cache``), seeded
from a read-only checkout's warm ``build/numba_cache``. Where none is writable the kernels
are compiled in memory, and a cache file that cannot be loaded (corrupt, truncated) is
discarded and recompiled; each says so in one line on stderr.
"""
__version__ = "0.1.0"

from . import numba_cache as _numba_cache

#: Where the compiled kernels are cached: (folder or None, how it was chosen); see :mod:`.numba_cache`.
CACHE_CHOICE = _numba_cache.install()

# The public API, loaded on first use (PEP 562).
_LAZY = {
    ".analysis": ("Defects", "Physics", "parse_modes"),
    ".blade": ("Blade", "uniform_idealisation"),
    ".io.bladefile": ("find_blade_file", "load_blade", "parse_blade"),
    ".errors": ("BladeFileError", "BladeFileWarning", "UnrealizableSectionError"),
    ".structure.modes": ("beam_roots", "build_modes", "southwell_coefficients"),
    ".results": ("CGStudyResult", "FlutterPoint", "OverspeedComparison", "SweepResult", "TypicalSectionFlutter"),
    ".studies": (
        "CORRECTED_MODES", "CompressibilityLimitWarning", "ConvergenceResult", "IllPosedModelWarning",
        "UnrealizableSectionWarning", "cg_study", "convergence_study", "MODEL_STEPS", "cg_boundary",
        "control_stiffness_for", "fan_diagram", "model_ladder", "step_boundaries", "lowest_torsion_frequency",
        "natural_frequencies", "spanwise_averages", "spanwise_frequencies", "uniform_table", "overspeed_comparison", "reduced_frequencies", "root_energy_balance", "sweep",
        "flutter_map", "FlutterMap", "MAP_INPUTS", "parameter_study", "ParameterStudy", "tolerance_samples",
        "first_instabilities",
        "ClusterError",
    ),
    ".book.build_facts": ("book_facts", "BuildFacts", "compute_facts"),
    ".studies.floquet_sweep": ("floquet", "floquet_cg_study", "FloquetSweep", "FloquetInstability"),
    ".aero.theodorsen": ("theodorsen",),
    ".studies.typical_section": ("typical_section_flutter",),
}
_WHERE = {name: mod for mod, names in _LAZY.items() for name in names}
#: Subpackages and modules by their public name (rf.report, rf.plotting: the book's; rf.units: the io layer's).
_SUBMODULES = {name: "." + name for name in ("aero", "analysis", "atmosphere", "blade", "book", "cli", "errors", "io",
                                             "limits", "listing", "methods", "results", "solvers", "structure",
                                             "studies")}
_SUBMODULES.update({"bladefile": ".io.bladefile", "units": ".io.units", "plotting": ".book.plotting",
                    "report": ".book.report", "typical_section": ".studies.typical_section",
                    "rigid_flap": ".studies.rigid_flap", "rigid_flap_lag": ".studies.rigid_flap_lag",
                    "elastic_flap_lag": ".studies.elastic_flap_lag"})

__all__ = sorted(_WHERE)


def __getattr__(name):
    import importlib

    if name in _WHERE:
        value = getattr(importlib.import_module(_WHERE[name], __name__), name)
        globals()[name] = value
        return value
    if name in _SUBMODULES:
        return importlib.import_module(_SUBMODULES[name], __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_WHERE) | set(_SUBMODULES))
