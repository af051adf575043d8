"""How long the researcher's commands take: measured, not estimated.

The times of the README's "Build time" section, measured on the reference machine (2 cores, 24 GiB, quiet, from a
fresh clone), kept here once so that the page "Rerun this book for your blade" prints them and a test
(``tests/test_rerun_page.py``) checks that the README states the same values. Re-measure them with the commands
themselves (``/usr/bin/time make book`` from a fresh clone) and change both when the build changes.
"""
from __future__ import annotations

from typing import NamedTuple

#: When and where the times were measured.
MEASURED_ON = "2026-12-24"
MACHINE = "2 cores, 24 GiB, quiet, from a fresh clone"


class Runtime(NamedTuple):
    """One measured command: what was run, the seconds it took, and under which conditions."""

    command: str
    seconds: float
    when: str


#: Every measured command, in the order a new user runs them.
RUNTIMES = (
    Runtime("make venv", 45.0, "the first time: the venv from requirements-lock.txt (pip's cache warm)"),
    Runtime("make book", 337.0, "the first build of the default blade, numba's cache empty"),
    Runtime("make book", 11.0, "again, nothing changed: every chapter re-used"),
    Runtime("make chapter NAME=…", 21.0, "after editing one chapter: that chapter and Sphinx"),
    Runtime("make book BLADE=…", 337.0, "another blade's whole book (numba warm, its facts not cached)"),
    Runtime("make pdf", 28.0, "the built site printed to a PDF (Chromium)"),
    Runtime("make check", 211.0, "the fast tier of the tests, two processes"),
    Runtime("make test", 1203.0, "the whole test suite (CI=true .ci/run from a fresh clone)"),
)


def duration_text(seconds: float) -> str:
    """``32 s``, ``3.5 min``: below 100 s in seconds, minutes to one decimal above."""
    return f"{seconds:.0f} s" if seconds < 100 else f"{seconds / 60:.1f} min"


def runtime_table() -> str:
    """The measured runtimes as a markdown table."""
    rows = ["| command | time | when |", "|---|---|---|"]
    rows += [f"| `{r.command}` | {duration_text(r.seconds)} | {r.when} |" for r in RUNTIMES]
    return "\n".join(rows)
