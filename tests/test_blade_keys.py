"""The blade-file reference (parameters/README.md) and template (parameters/template.yaml): generated from the one
property table, rotorflutter.io.properties, by tools/blade_keys.py, so they cannot drift from what the loader reads."""
from __future__ import annotations

import re
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

import rotorflutter as rf
from rotorflutter.io import properties
from rotorflutter.io.bladefile import KNOWN, REQUIRED

REPO = Path(__file__).resolve().parents[1]
README = REPO / "parameters" / "README.md"
TEMPLATE = REPO / "parameters" / "template.yaml"


def test_readme_is_the_generated_reference():
    assert README.read_text(encoding="utf-8") == properties.reference_table(), \
        "parameters/README.md is stale: run python tools/blade_keys.py"


def test_template_is_generated_and_loads_without_warnings():
    assert TEMPLATE.read_text(encoding="utf-8") == properties.template_yaml(), \
        "parameters/template.yaml is stale: run python tools/blade_keys.py"
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        blade = rf.load_blade(TEMPLATE)
    assert blade.name and blade.lag_stiffness is None and blade.spanwise is None


def test_template_names_every_key_and_sets_the_required_ones():
    text = TEMPLATE.read_text(encoding="utf-8")
    set_keys = set(re.findall(r"^(\w+):", text, re.M))
    all_keys = set(re.findall(r"^(?:# )?(\w+): ", text, re.M))
    assert set(properties.FILE_KEYS) <= all_keys  # each as a key line, set or commented out
    assert set(REQUIRED) | {"altitude"} == set_keys  # the optional ones commented out
    for key in properties.PROPERTIES:  # the spanwise columns too
        assert re.search(rf"\b{key}\b", text), key


def test_the_table_is_what_the_loader_knows():
    assert set(properties.FILE_KEYS) == KNOWN and tuple(REQUIRED) == properties.REQUIRED
    for key in properties.FILE_KEYS:
        assert f"| `{key}` |" in README.read_text(encoding="utf-8"), key


def test_lag_stiffness_is_documented_as_not_in_the_flutter_model_and_loads_quietly(tmp_path):
    """The flutter model has no lag degree of freedom: the key gives the lag modes in vacuum and the hover elastic
    flap–lag–torsion blade of the flap–lag chapters (the listing reads EIyy), and a file giving it loads without a
    warning."""
    row = next(ln for ln in README.read_text(encoding="utf-8").splitlines() if ln.startswith("| `lag_stiffness` |"))
    assert "lag modes in vacuum" in row and "elastic_flap_lag" in row and "not by the flutter model" in row
    blade_file = tmp_path / "lag.yaml"
    blade_file.write_text(TEMPLATE.read_text(encoding="utf-8").replace("# lag_stiffness:", "lag_stiffness:"))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        blade = rf.load_blade(blade_file)
    assert blade.lag_stiffness > 0


def test_the_tool_finds_the_files_up_to_date():
    proc = subprocess.run([sys.executable, str(REPO / "tools" / "blade_keys.py"), "--check"], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr


@pytest.mark.parametrize("key, value, what", [
    ("lag_damper", '"4000 N*m*s/rad"', 4000.0), ("lag_spring", '"2.5e4 N*m/rad"', 2.5e4),
    ("collective_pitch", '"8 deg"', 8 * 3.141592653589793 / 180), ("profile_drag", "0.012", 0.012)])
def test_the_flap_lag_keys_load_in_si(tmp_path, key, value, what):
    blade_file = tmp_path / "b.yaml"
    blade_file.write_text(TEMPLATE.read_text(encoding="utf-8") + f"{key}: {value}\n")
    assert getattr(rf.load_blade(blade_file), key) == pytest.approx(what, rel=1e-12)


@pytest.mark.parametrize("text, message", [
    ("collective_pitch: \"8 percent\"", "expected an angle with its unit"),
    ("collective_pitch: \"40 deg\"", "outside the plausible range"),
    ("profile_drag: 0.5", "between 0 and 0.1"),
    ("lag_damper: \"-1 N*m*s/rad\"", "expected a value >= 0")])
def test_bad_flap_lag_keys_get_one_line_errors(tmp_path, text, message):
    blade_file = tmp_path / "b.yaml"
    blade_file.write_text(TEMPLATE.read_text(encoding="utf-8") + text + "\n")
    with pytest.raises(rf.BladeFileError, match=message) as err:
        rf.load_blade(blade_file)
    assert "\n" not in str(err.value) and "b.yaml" in str(err.value)


def test_a_lag_damper_needs_a_lag_hinge(tmp_path):
    blade_file = tmp_path / "b.yaml"
    text = TEMPLATE.read_text(encoding="utf-8").replace("root: hinged", "root: cantilever")
    blade_file.write_text(text + 'lag_damper: "10 N*m*s/rad"\n')
    with pytest.raises(rf.BladeFileError, match="'lag_damper': .*needs root: hinged"):
        rf.load_blade(blade_file)
