"""``rotorflutter flap-lag``: the elastic flap–lag–torsion blade in hover from the command line (text and strict
JSON), and its one-line errors."""
import json
import subprocess
import sys

import pytest

from rotorflutter.studies import elastic_flap_lag as el
from rotorflutter.studies import flap_lag_torsion as flt


def run(*args):
    return subprocess.run([sys.executable, "-m", "rotorflutter", "flap-lag", *map(str, args)], capture_output=True,
                          text=True, timeout=300)


def test_the_table_names_the_roots_and_the_first_instability():
    p = run("parameters/uh60a.yaml", "--functions", "3+3+2", "--theta-max", "12")
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert lines[0].startswith("UH-60A uniform blade (thesis): elastic flap-lag-torsion blade in hover")
    labels = [ln.split()[0] for ln in lines[3:] if ln.startswith("  ")]
    assert labels[:2] == ["l0", "f0"] and "F1" in labels
    assert lines[-1].startswith("first instability up to 12.0 deg (any root, real ones too): with lag")


def test_the_json_is_the_kernels(tmp_path):
    p = run("parameters/uh60a.yaml", "--functions", "3+3+2", "--collective", "6", "--json")
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    import rotorflutter as rf
    import numpy as np

    eb = flt.from_blade(rf.load_blade("parameters/uh60a.yaml"))
    r = el.roots(eb, np.radians(6.0), (3, 3, 2))
    upper = sorted(s.imag for s in r.roots if s.imag >= -1e-12)
    assert [x["frequency_per_rev"] for x in d["roots"]] == pytest.approx(upper, rel=1e-12)
    assert d["roots"][0]["label"] == "l0" and d["collective_deg"] == pytest.approx(6.0)
    assert set(d["first_instability"]) == {"theta_max_deg", "with_lag", "without_lag"} and d["forward_flight"] is None
    assert "NaN" not in p.stdout and "Infinity" not in p.stdout


@pytest.mark.parametrize("args, message", [
    (("parameters/goland_wing.yaml",), "lag_stiffness is not given"),
    (("parameters/uh60a.yaml", "--functions", "3+3"), "--functions: expected NF+NL+NT"),
    (("parameters/uh60a.yaml", "--functions", "0+3+1"), "--functions: expected NF+NL+NT"),
    (("parameters/uh60a.yaml", "--collective", "50"), "--collective: expected -20 to 34 deg"),
    (("parameters/uh60a.yaml", "--theta-max", "nan"), "--theta-max: expected 0.5 to 34 deg"),
    (("parameters/uh60a.yaml", "--advance-ratio", "0.9", "--functions", "2+2+1"), "--advance-ratio: expected 0 to 0.5"),
    (("no_such_blade.yaml",), "no_such_blade.yaml")])
def test_bad_input_gets_one_line(args, message):
    p = run(*args)
    assert p.returncode == 2 and p.stdout == ""
    assert p.stderr.startswith("error: ") and message in p.stderr and p.stderr.count("\n") == 1


def test_forward_flight_is_the_floquet_kernels():
    import numpy as np
    import rotorflutter as rf
    from rotorflutter.studies import elastic_flap_lag_forward as ef

    p = run("parameters/uh60a.yaml", "--functions", "3+3+2", "--advance-ratio", "0.2", "--json")
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)["forward_flight"]
    eb = flt.from_blade(rf.load_blade("parameters/uh60a.yaml"))
    want = ef.exponents(eb, np.radians(8.0), 0.2, (3, 3, 2)).real.max()
    assert d["advance_ratio"] == 0.2 and d["largest_real_with_lag_per_rev"] == pytest.approx(want, rel=1e-10)
    text = run("parameters/uh60a.yaml", "--functions", "2+2+1", "--advance-ratio", "0.2").stdout
    assert text.splitlines()[-1].startswith("forward flight at mu 0.2, collective 8.00 deg (Floquet): largest real part")
