"""dtes.optimize runs `dtes optimize`'s engine: the same problem file (or a dict), the same answer and CSV cells."""
import json

import numpy as np
import pytest

import dtes


def knots_problem(baseline_path, **solver):
    return {
        "schema": "dtes-optimize/1",
        "mission": str(baseline_path),
        "set": ["/survivability/monte_carlo/trials=0", "/survivability/large_particle_cuts_per_day=0"],
        "analyses": ["survivability"],
        "variables": [{"pointer": "/tether/knots", "kind": "integer", "min": 1000, "max": 300000}],
        "objectives": [{"maximize": "survivability.accumulating.mission_survival"}],
        "solver": solver or {"algorithm": "LN_SBPLX", "max_evaluations": 200, "xtol_rel": 1e-7, "ftol_rel": 1e-12},
    }


def test_optimize_finds_the_model_optimum(baseline_path):
    r = dtes.optimize(knots_problem(baseline_path))
    # The model's own optimum (issue #26): 63 045 knots, 28.28 % (closed form sqrt(qTL/l_k) = 63 246), within 1 %.
    assert r["best"]["design"]["/tether/knots"] == pytest.approx(63045, rel=0.01)
    assert r["best"]["objectives"]["survivability.accumulating.mission_survival"] == pytest.approx(0.2828, rel=0.01)
    assert len(r["evaluations"]) == r["evaluations"][-1]["point"] + 1
    first = r["evaluations"][0]
    assert first["point"] == 0 and first["/tether/knots"] == 40000  # the mission's own design, first
    assert "survivability.tether_mass_kg" in first and first["optimize.feasible"] == 1


def test_optimize_front_as_arrays_and_the_file_form(baseline_path, tmp_path):
    p = knots_problem(baseline_path, algorithm="nsga2", population=8, generations=4, seed=2)
    p["objectives"].insert(0, {"minimize": "survivability.inputs.knots"})
    f = tmp_path / "front.json"
    f.write_text(json.dumps(p))
    r = dtes.optimize(f, out=tmp_path / "out")
    knots = r["front"]["design"]["/tether/knots"]
    survival = r["front"]["objectives"]["survivability.accumulating.mission_survival"]
    assert len(knots) == len(r["pareto"]) >= 1
    # Non-dominated, ordered by the first objective: fewer knots, lower survival (the rising branch n <= n*).
    assert np.all(np.diff(knots) > 0) and np.all(np.diff(survival) > 0)
    assert (tmp_path / "out" / "best.json").exists() and (tmp_path / "out" / "evaluations.csv").exists()
    # The same seed gives the same answer.
    assert dtes.optimize(p)["pareto"] == r["pareto"]


def test_optimize_bad_input_names_the_path(baseline_path):
    p = knots_problem(baseline_path, algorithm="LN_FOO", max_evaluations=10)
    with pytest.raises(dtes.InputError) as e:
        dtes.optimize(p)
    assert e.value.path == "/solver/algorithm"


def test_optimize_dict_is_checked_as_a_mission_dict_is(baseline_path):
    # pybind11_json's own converter recursed without end here (a segfault) and wrote NaN as null, bytes as base64.
    p = {"schema": "dtes-optimize/1"}
    p["x"] = p
    with pytest.raises(dtes.InputError, match="nested deeper than 64") as e:
        dtes.optimize(p)
    assert e.value.path.startswith("/x/x/")
    deep = {}
    for _ in range(200000):
        deep = {"a": deep}
    with pytest.raises(dtes.InputError, match="nested deeper"):
        dtes.optimize(deep)
    for value, what in [(float("nan"), "expected a finite number"), (float("inf"), "expected a finite number"),
                        (b"abc", "got bytes"), (object(), "got object")]:
        p = knots_problem(baseline_path)
        p["variables"][0]["min"] = value
        with pytest.raises(dtes.InputError, match=what) as e:
            dtes.optimize(p)
        assert e.value.path == "/variables/0/min" and e.value.source == "<dict>.json"


def test_optimize_file_is_read_as_the_cli_reads_it(cli, baseline_path, tmp_path):
    import subprocess

    good = json.dumps(knots_problem(baseline_path))
    cases = {
        "dup.json": good[:-1] + ', "schema": "dtes-optimize/1"}',  # a duplicate key
        "broken.json": good[:40] + "\n  ,,",                       # a syntax error: FILE:LINE:COLUMN
        "nan.json": good.replace('"max": 300000', '"max": NaN'),   # not JSON
    }
    for name, text in cases.items():
        f = tmp_path / name
        f.write_text(text)
        out = subprocess.run([cli, "optimize", str(f), "--quiet", "--out", str(tmp_path / "o")], capture_output=True,
                             text=True)
        assert out.returncode != 0
        with pytest.raises(dtes.InputError) as e:
            dtes.optimize(f)
        assert out.stderr.strip() == f"dtes: error: {e.value}", name  # the CLI's message, word for word
        assert e.value.source == str(f)
    assert ":2:" in str(pytest.raises(dtes.InputError, dtes.optimize, tmp_path / "broken.json").value)


def test_optimize_dict_report_is_named_report(baseline_path, tmp_path):
    p = knots_problem(baseline_path, algorithm="LN_SBPLX", max_evaluations=3)
    r = dtes.optimize(p, out=tmp_path / "out")
    names = sorted(f.name for f in (tmp_path / "out").iterdir())
    assert "report.html" in names and "report.md" in names
    assert not any(n.startswith("<dict>") for n in names)
    # optimization.json is still the summary (not overwritten by a report of that stem)
    assert json.loads((tmp_path / "out" / "optimization.json").read_text())["stop_reason"] == r["stop_reason"]
    dtes.optimize(p, out=tmp_path / "out")  # the directory is recognised as this report's: replaced


def test_optimize_max_hours_refuses_a_budget_too_long(baseline_path):
    # As `dtes optimize --max-hours`: 10^5 designs timed on the first one against 3.6 ms; a bad value is refused.
    problem = knots_problem(baseline_path, algorithm="LN_SBPLX", max_evaluations=100000)
    with pytest.raises(dtes.InputError, match="optimize: a budget of 100000 designs, the first 1 took") as e:
        dtes.optimize(problem, max_hours=1e-6, threads=1)
    # its advice names the argument, not the CLI's --max-hours
    assert "; lift it with max_hours=H (0: no limit), or lower the budget (/solver/max_evaluations" in str(e.value)
    assert "--" not in str(e.value)
    with pytest.raises(dtes.InputError, match="max_hours"):
        dtes.optimize(problem, max_hours=float("nan"))


def test_a_bad_set_entry_of_the_problem_is_blamed_on_its_json_path(baseline_path):
    # The problem's own /set/0, without a "--set" the Python user never typed (the CLI's message quotes it so).
    problem = knots_problem(baseline_path)
    problem["set"] = ["/nosuch/x=1"]
    with pytest.raises(dtes.InputError) as e:
        dtes.optimize(problem)
    assert e.value.path == "/set/0" and e.value.source == "<dict>.json"
    assert e.value.message == ("the mission has no section /nosuch (set fills in objects inside a section; add the "
                               "section to the mission file)")


def test_optimize_refuses_none_an_empty_out_and_a_report_over_its_own_outputs(baseline_path, tmp_path):
    # None was read as a file "<dict>.json" ("cannot open"); out="" wrote nothing and said nothing; a file named
    # optimization.json had the report's figure data written over the summary (an adversarial pass).
    with pytest.raises(TypeError, match="problem: expected an optimization file's path or its content as a dict, "
                                        "got NoneType"):
        dtes.optimize(None)
    problem = knots_problem(baseline_path, algorithm="LN_SBPLX", max_evaluations=3)
    with pytest.raises(dtes.InputError, match="out='': the name is empty") as e:
        dtes.optimize(problem, out="")
    assert "--" not in str(e.value)
    f = tmp_path / "optimization.json"
    f.write_text(json.dumps(problem))
    with pytest.raises(dtes.InputError, match="the report is named after this file") as e:
        dtes.optimize(f, out=tmp_path / "o")
    assert e.value.source == str(f)
    assert not (tmp_path / "o").exists()
    assert dtes.optimize(f)["stop_reason"]  # without out= there is no report to clash


def test_optimize_refuses_an_out_directory_that_is_not_a_report_before_any_design_runs(baseline_path, tmp_path):
    # Refused only when the output was written, after every design ran; now before the first (whose result name,
    # which no design gives, would be the error otherwise).
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "notes.txt").write_text("mine\n")
    problem = knots_problem(baseline_path, algorithm="LN_SBPLX", max_evaluations=3)
    problem["objectives"] = [{"maximize": "survivability.nosuch"}]
    with pytest.raises(dtes.InputError) as e:
        dtes.optimize(problem, out=tmp_path / "out")
    assert str(e.value).startswith(f"{tmp_path / 'out'}: exists and holds notes.txt, and no report (no .md file)")
    assert (tmp_path / "out" / "notes.txt").read_text() == "mine\n"


def test_optimize_refuses_an_out_directory_holding_one_of_its_inputs(baseline_path, tmp_path):
    # `dtes optimize FILE --out DIR` refuses a DIR holding an input (an earlier run's best.json as the mission)
    # before any design runs; Python had no such check (the process's list of files read, never cleared, is not one
    # call's) and replaced the directory: with no feasible design, best.json was gone. Now refused from this call's
    # own inputs, and only those.
    out = tmp_path / "out"
    dtes.optimize(knots_problem(baseline_path, algorithm="LN_SBPLX", max_evaluations=3), out=out)
    best = out / "best.json"
    before = best.read_bytes()
    second = knots_problem(best, algorithm="LN_SBPLX", max_evaluations=3)
    second["set"] = []
    second["constraints"] = [{"result": "survivability.accumulating.mission_survival", "at_least": 2}]  # never met
    with pytest.raises(dtes.InputError) as e:
        dtes.optimize(second, out=out)
    assert str(e.value) == (f"{out} (out): holds the input {best} (an input the run read); the report replaces its "
                            f"whole directory (name another directory)")
    assert best.read_bytes() == before and (out / "report.md").exists()
    # A file an earlier call read (the process's list keeps it) is no input of this one: the directory is replaced.
    dtes.Mission.load(best)
    assert dtes.optimize(knots_problem(baseline_path, algorithm="LN_SBPLX", max_evaluations=3), out=out)["best"]
