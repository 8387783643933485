"""dtes.sweep runs the CLI's sweep engine: the same grid, the same cells as `dtes sweep` writes."""
import csv
import io
import subprocess

import numpy as np
import pytest

import dtes

VARY = {"/tether/diameter_m": [1e-4, 2e-4, 3e-4], "/tether/knots": "1000:41000:3"}


def test_sweep_equals_cli_csv(cli, baseline_path):
    out = subprocess.run([cli, "sweep", str(baseline_path), "--vary", "/tether/diameter_m=[1e-4,2e-4,3e-4]",
                          "--vary", "/tether/knots=1000:41000:3", "--analyses", "debris,survivability",
                          "--set", "/survivability/monte_carlo/trials=0", "--quiet"],
                         check=True, capture_output=True, text=True).stdout
    # the CSV opens with its "# dtes-sweep/1 fingerprint=..." and "# vary ..." lines, then the header
    expected = list(csv.DictReader(io.StringIO("".join(l for l in out.splitlines(True) if not l.startswith("#")))))
    m = dtes.Mission.load(baseline_path)
    rows = dtes.sweep(m, VARY, analyses=["debris", "survivability"], set={"/survivability/monte_carlo/trials": 0})
    assert len(rows) == 9 == len(expected)
    for got, want in zip(rows, expected):
        assert list(got) == list(want)
        assert got == {k: (int(v) if k == "point" else float(v)) for k, v in want.items()}


def test_sweep_physics_and_array(baseline_path):
    m = dtes.Mission.load(baseline_path, set={"/survivability/monte_carlo/trials": 0})
    a = dtes.sweep(m, VARY, analyses=["debris"], as_array=True)
    assert a.dtype.names[:3] == ("point", "/tether/diameter_m", "/tether/knots")
    assert list(a["point"]) == list(range(9))
    # first axis slowest: diameters 1e-4 x3, 2e-4 x3, ...
    assert list(a["/tether/diameter_m"]) == [1e-4] * 3 + [2e-4] * 3 + [3e-4] * 3
    q = a["debris.cuts_per_day"]
    # Paper Table 2: 20 cuts/day at 0.1 mm (validation.*PaperTable2*); thicker strands are cut less often
    assert q[0] == pytest.approx(20, rel=1e-3)
    assert q[0] > q[3] > q[6]


def test_sweep_bad_point_is_input_error(baseline_path):
    m = dtes.Mission.load(baseline_path)
    with pytest.raises(dtes.InputError, match="/tether/diameter_m"):
        dtes.sweep(m, {"/tether/diameter_m": [1e-4, -1]}, analyses=["debris"])


def test_columns_keep_only_the_named_results_and_the_old_name_says_the_new(baseline_path):
    # issue #25 item 6: the per-period model's results are survivability.per_period.*; the old paper.* is no alias
    m = dtes.Mission.load(baseline_path, set={"/survivability/monte_carlo/trials": 0})
    col = "survivability.per_period.mission_survival"
    full = dtes.sweep(m, VARY, analyses=["debris", "survivability"], as_table=True)
    kept = dtes.sweep(m, VARY, as_table=True, columns=[col])
    assert kept.columns == ["point", "/tether/diameter_m", "/tether/knots", col]
    np.testing.assert_array_equal(kept[col], full[col])
    with pytest.raises(KeyError, match="did you mean 'survivability.per_period.mission_survival'"):
        full["survivability.paper.mission_survival"]
    with pytest.raises(dtes.InputError, match="did you mean survivability.per_period.mission_survival"):
        dtes.sweep(m, VARY, columns=["survivability.paper.mission_survival"])
