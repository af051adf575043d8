"""The validation table's rows: one comparison of a kernel value with a published or reference one, and the shipped
blade files the layers read (see :mod:`rotorflutter.book.validation`)."""
from __future__ import annotations

from ..io.bladefile import find_blade_file


def _shipped(name: str):
    return find_blade_file(f"parameters/{name}")


def _num(text) -> float:
    """Leading number of a yaml value such as ``"137.2 m/s (450 ft/s)"``."""
    return float(str(text).split()[0])


def _row(layer, case, kernel, published, source, tolerance, reason, *, absolute=False, expected="pass", unit=""):
    kernel, published = float(kernel), float(published)
    if absolute:
        error = abs(kernel - published)
    else:
        error = abs(kernel - published) / abs(published)
    passed = bool(error <= tolerance)
    return dict(layer=layer, case=case, kernel=kernel, published=published, unit=unit, source=source,
                error=error, error_kind="abs" if absolute else "rel", tolerance=float(tolerance),
                tolerance_reason=" ".join(str(reason).split()), passed=passed, expected=expected,
                ok=passed == (expected == "pass"))


def short(text: str, n: int = 90) -> str:
    """``text`` on one line, cut to ``n`` characters with an ellipsis."""
    text = " ".join(str(text).split())
    return text if len(text) <= n else text[: n - 1] + "…"
