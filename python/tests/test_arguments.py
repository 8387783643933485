"""The arguments of sweep(), dispersion() and optimize() are checked as the CLI checks its options: what the CLI
refuses (a fractional or negative count, a str for a number, a bool for a swept value, no axis, a run that would take
longer than max_hours) is refused here too, naming the argument as the call wrote it (samples=2.7, vary["/a"]) and
what was expected, never coerced by int() or float() and never split into characters."""
import pytest

import dtes

SAMPLE = {"/tether/diameter_m": "normal:1e-4:5e-6"}
VARY = {"/tether/diameter_m": [1e-4, 2e-4]}


@pytest.fixture
def mission(baseline_path):
    return dtes.Mission.load(baseline_path)


@pytest.mark.parametrize("argument, value, expected", [
    ("samples", 2.7, "[2, 10000000]"), ("samples", "3", "[2, 10000000]"), ("samples", 0, "[2, 10000000]"),
    ("samples", True, "[2, 10000000]"), ("seed", 1.5, "[0, 9007199254740991]"), ("seed", -1, "[0, 9007199254740991]"),
    ("threads", "2", "[1, 1024]"), ("threads", 1.9, "[1, 1024]"), ("threads", 10000, "[1, 1024]"),
    ("threads", -1, "[1, 1024]"), ("max_hours", float("nan"), "[0, 1000000]"), ("max_hours", -1, "[0, 1000000]"),
    ("max_hours", "1", "[0, 1000000]"),
])
def test_dispersion_numbers_are_checked_not_coerced(mission, argument, value, expected):
    kwargs = {"samples": 2, argument: value}
    with pytest.raises(dtes.InputError) as e:
        dtes.dispersion(mission, SAMPLE, analyses=["debris"], **kwargs)
    assert str(e.value).startswith(f"{argument}={value!r}: expected") and expected in str(e.value)
    assert "--" not in str(e.value)  # no CLI option the Python user did not type


def test_sweep_threads_are_checked(mission):
    with pytest.raises(dtes.InputError, match=r"threads=10000: expected an integer in \[1, 1024\]"):
        dtes.sweep(mission, vary=VARY, analyses=["debris"], threads=10000)
    # 0 (every core) and a NumPy integer are fine
    import numpy as np

    assert len(dtes.sweep(mission, vary=VARY, analyses=["debris"], threads=np.int64(1))) == 2


@pytest.mark.parametrize("values, what", [([True, 2e-4], "True is not a number"), (["1e-4"], "'1e-4' is not a number"),
                                          ([None], "None is not a number")])
def test_vary_values_must_be_numbers(mission, values, what):
    with pytest.raises(dtes.InputError) as e:
        dtes.sweep(mission, vary={"/tether/diameter_m": values}, analyses=["debris"])
    assert f'vary["/tether/diameter_m"]: {what}' in str(e.value) and e.value.path == "/tether/diameter_m"


def test_a_sweep_needs_an_axis(mission):
    with pytest.raises(dtes.InputError, match="vary: give at least one axis"):
        dtes.sweep(mission, vary={}, analyses=["debris"])
    with pytest.raises(TypeError, match="vary: expected a dict"):
        dtes.sweep(mission, vary=[("/tether/diameter_m", [1e-4])], analyses=["debris"])


@pytest.mark.parametrize("argument", ["analyses", "columns"])
def test_a_bare_str_is_not_a_list_of_names(mission, argument):
    with pytest.raises(TypeError, match=f"{argument}: expected a list of names, got the str 'debris'"):
        dtes.sweep(mission, vary=VARY, **{argument: "debris"})
    with pytest.raises(TypeError, match=f"{argument}: expected a list of names, got the str 'debris'"):
        dtes.dispersion(mission, SAMPLE, 2, **{argument: "debris"})
    with pytest.raises(TypeError, match=f"{argument}: expected a list of names"):
        dtes.sweep(mission, vary=VARY, **{argument: [1]})


def test_a_pointer_holding_an_equals_sign_is_refused(baseline_path, mission):
    with pytest.raises(dtes.InputError) as e:
        dtes.Mission.load(baseline_path, set={"/name=x": "y"})
    assert str(e.value).startswith('set["/name=x"]: a JSON pointer with "="') and e.value.path == "/name=x"
    with pytest.raises(dtes.InputError, match=r'vary\["/tether/diameter_m=1"\]: a JSON pointer with "="'):
        dtes.sweep(mission, vary={"/tether/diameter_m=1": [1e-4]}, analyses=["debris"])
    with pytest.raises(dtes.InputError, match=r'sample\["/tether/diameter_m=1"\]: a JSON pointer with "="'):
        dtes.dispersion(mission, {"/tether/diameter_m=1": "normal:1e-4:5e-6"}, 2, analyses=["debris"])
    with pytest.raises(TypeError, match="set: expected a JSON pointer"):
        dtes.Mission.load(baseline_path, set={1: "y"})


def test_a_sweep_beyond_max_hours_is_refused_as_the_cli_refuses_it(cli, baseline_path, mission):
    import subprocess

    vary = "/tether/diameter_m=1e-4:2e-4:100000"
    out = subprocess.run([cli, "sweep", str(baseline_path), "--vary", vary, "--analyses", "lifetime", "--quiet"],
                         capture_output=True, text=True)
    assert out.returncode != 0 and "--max-hours" in out.stderr
    with pytest.raises(dtes.InputError) as e:
        dtes.sweep(mission, vary={"/tether/diameter_m": "1e-4:2e-4:100000"}, analyses=["lifetime"])
    # The same refusal, its advice in Python's words: the argument max_hours, no --max-hours or --shard.
    assert str(e.value).startswith("sweep: 100000 points, the first took")
    assert str(e.value).endswith("; lift it with max_hours=H (0: no limit), or run fewer points")
    assert "--" not in str(e.value)
    assert "sweep: 100000 points, the first took" in out.stderr
    assert len(dtes.sweep(mission, vary={"/tether/diameter_m": "1e-4:2e-4:2"}, analyses=["debris"], max_hours=0)) == 2


def test_a_field_both_set_and_swept_or_dispersed_is_refused(mission):
    # The axis (or the draw) replaced the set value at every point without a word, where the CLI refuses --set with
    # --vary or --sample on one field (an adversarial pass).
    with pytest.raises(dtes.InputError) as e:
        dtes.sweep(mission, VARY, analyses=["debris"], set={"/tether/diameter_m": 3e-4})
    assert str(e.value).startswith('set["/tether/diameter_m"]: the field is also in vary["/tether/diameter_m"], which '
                                   'would replace the set value at every point')
    assert e.value.path == "/tether/diameter_m" and "--" not in str(e.value)
    with pytest.raises(dtes.InputError, match=r'also in sample\["/tether/diameter_m"\]'):
        dtes.dispersion(mission, SAMPLE, samples=2, analyses=["debris"], set={"/tether/diameter_m": 3e-4})
    # another field is set as before
    rows = dtes.sweep(mission, VARY, analyses=["debris"], set={"/tether/knots": 5000})
    assert [r["/tether/diameter_m"] for r in rows] == [1e-4, 2e-4]


def test_an_analysis_named_twice_is_refused_as_the_cli_refuses_it(cli, baseline_path, mission):
    # The CLI refuses '--analyses debris,debris' ('--analyses: analysis "debris" is named twice in ...'); Python ran
    # it (an adversarial pass). Refused here in the call's own words, before anything runs.
    import subprocess

    out = subprocess.run([cli, "sweep", str(baseline_path), "--vary", "/tether/knots=[1000,2000]", "--analyses",
                          "debris,debris", "--quiet"], capture_output=True, text=True)
    assert out.returncode == 2 and 'analysis "debris" is named twice' in out.stderr
    with pytest.raises(dtes.InputError) as e:
        dtes.sweep(mission, VARY, analyses=["debris", "survivability", "debris"])
    assert str(e.value) == ("analyses=['debris', 'survivability', 'debris']: analysis \"debris\" is named twice (each "
                            "analysis once)")
    assert isinstance(e.value, ValueError) and e.value.message == 'analysis "debris" is named twice (each analysis once)'
    with pytest.raises(dtes.InputError, match=r"^analyses=\['debris', 'debris'\]: analysis \"debris\" is named twice"):
        dtes.dispersion(mission, SAMPLE, 2, analyses=["debris", "debris"])
    with pytest.raises(dtes.InputError) as e:
        mission.run("debris", "debris")
    assert str(e.value) == "run('debris', 'debris'): analysis \"debris\" is named twice (each analysis once)"
    with pytest.raises(dtes.InputError, match=r"^results\('debris', 'debris'\): analysis \"debris\" is named twice"):
        mission.results("debris", "debris")
    assert {"debris", "survivability"} <= set(mission.run("debris", "survivability"))  # two names, each once


def test_as_array_and_as_table_together_are_refused(mission):
    # Both asked for silently gave a Table (an adversarial pass): one form or the other, said before anything runs.
    expected = ("as_array=True and as_table=True: the rows come as one of them (as_array: a NumPy structured array; "
                "as_table: a Table): give one")
    with pytest.raises(dtes.InputError) as e:
        dtes.sweep(mission, VARY, analyses=["debris"], as_array=True, as_table=True)
    assert str(e.value) == expected and isinstance(e.value, ValueError)
    with pytest.raises(dtes.InputError) as e:
        dtes.dispersion(mission, SAMPLE, 2, analyses=["debris"], as_array=True, as_table=True)
    assert str(e.value) == expected
    assert isinstance(dtes.sweep(mission, VARY, analyses=["debris"], as_table=True), dtes.Table)
    assert dtes.sweep(mission, VARY, analyses=["debris"], as_array=True).dtype.names[0] == "point"
