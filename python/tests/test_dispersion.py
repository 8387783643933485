"""dtes.dispersion runs the CLI's dispersion sweep: the same rows and the same summary as `dtes sweep --sample`; the
summary's quantiles are those of a plain recount (NumPy's default quantile, Hyndman-Fan type 7)."""
import csv
import io
import json
import subprocess

import numpy as np
import pytest

import dtes

SAMPLE = {"/tether/diameter_m": "normal:1e-4:5e-6", "/debris/flux_scale": "lognormal:1:2"}
SET = {"/survivability/monte_carlo/trials": 0}


def test_dispersion_equals_cli(cli, baseline_path, tmp_path):
    args = [cli, "sweep", str(baseline_path), "--analyses", "debris,survivability", "--quiet",
            "--set", "/survivability/monte_carlo/trials=0", "--samples", "40", "--seed", "3", "--design", "lhs",
            "--out", str(tmp_path / "d.csv")]
    for ptr, dist in SAMPLE.items():
        args += ["--sample", f"{ptr}={dist}"]
    subprocess.run(args, check=True)
    text = (tmp_path / "d.csv").read_text()
    expected = list(csv.DictReader(io.StringIO("".join(l for l in text.splitlines(True) if not l.startswith("#")))))
    m = dtes.Mission.load(baseline_path)
    rows, summary = dtes.dispersion(m, SAMPLE, 40, seed=3, design="lhs", analyses=["debris", "survivability"], set=SET)
    assert len(rows) == 40 == len(expected)
    for got, want in zip(rows, expected):
        assert got == {k: (int(v) if k in ("point", "sample") else float(v)) for k, v in want.items()}
    cli_summary = json.loads((tmp_path / "d.summary.json").read_text())
    # the CLI's carries the sweep's fingerprint; everything else is the same
    assert cli_summary.pop("fingerprint") and summary.pop("fingerprint") == ""
    assert summary == cli_summary


def test_summary_quantiles_are_a_plain_recount(baseline_path):
    m = dtes.Mission.load(baseline_path, set=SET)
    a, summary = dtes.dispersion(m, SAMPLE, 200, seed=5, analyses=["debris", "survivability"], as_array=True)
    columns = summary["groups"][0]["columns"]
    for name in ["debris.cuts_per_day", "survivability.per_period.mission_survival", "/debris/flux_scale"]:
        for p, key in [(0.05, "q05"), (0.5, "q50"), (0.95, "q95")]:
            assert columns[name][key]["value"] == pytest.approx(np.quantile(a[name], p), rel=1e-12)
        assert columns[name]["mean"] == pytest.approx(a[name].mean(), rel=1e-12)
        assert columns[name]["sd"] == pytest.approx(a[name].std(ddof=1), rel=1e-12)
    # The cut rate is proportional to the flux scale: Spearman near 1 (the diameter's 5 % spread adds a little).
    assert summary["groups"][0]["sensitivity"]["debris.cuts_per_day"]["/debris/flux_scale"] > 0.95
    flags = a["success.survival"]
    s = summary["groups"][0]["success"]["success.survival"]
    assert s["successes"] == int(flags.sum()) and s["n"] == len(flags)


def test_dispersion_bad_input(baseline_path):
    m = dtes.Mission.load(baseline_path)
    with pytest.raises(dtes.InputError, match=r'sample\["/tether/diameter_m"\] = "gamma:1:2": unknown distribution'):
        dtes.dispersion(m, {"/tether/diameter_m": "gamma:1:2"}, 10)
    with pytest.raises(dtes.InputError, match="/success/margin"):
        dtes.dispersion(m, SAMPLE, 10, success={"margin": 2}, analyses=["debris"])


def test_dispersion_over_a_grid_equals_the_cli_summary(cli, baseline_path, tmp_path):
    # The summary names the grid's axes ("vary") and each group's grid point ("grid"), and a swept field is not one
    # of a group's dispersed columns: as the CLI's FILE.summary.json, from the same --vary strings.
    sample = {"/tether/diameter_m": "normal:1e-4:5e-6"}
    subprocess.run([cli, "sweep", str(baseline_path), "--sample", "/tether/diameter_m=normal:1e-4:5e-6",
                    "--samples", "20", "--vary", "/debris/lethal_ratio=[0.3,0.5]", "--vary",
                    "/tether/knots=1000:41000:2", "--analyses", "debris", "--quiet", "--out", str(tmp_path / "g.csv")],
                   check=True)
    cli_summary = json.loads((tmp_path / "g.summary.json").read_text())
    m = dtes.Mission.load(baseline_path)
    rows, summary = dtes.dispersion(m, sample=sample, samples=20, analyses=["debris"],
                                    vary={"/debris/lethal_ratio": [0.3, 0.5], "/tether/knots": "1000:41000:2"})
    assert summary["vary"] == ["/debris/lethal_ratio=[0.3,0.5]", "/tether/knots=1000:41000:2"]
    assert summary["groups"][0]["grid"] == {"/debris/lethal_ratio": 0.3, "/tether/knots": 1000}
    assert "/debris/lethal_ratio" not in summary["groups"][0]["columns"]
    assert cli_summary.pop("fingerprint") and summary.pop("fingerprint") == ""
    assert summary == cli_summary
    assert len(rows) == 80
