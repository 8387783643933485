"""Bad input raises dtes.InputError (a ValueError) carrying the JSON path and the source, as the CLI reports it."""
import json

import pytest

import dtes


def test_error_carries_json_path_and_source(baseline_path):
    with pytest.raises(dtes.InputError) as e:
        dtes.Mission.load(baseline_path, set={"/tether/diameter_m": -1})
    assert e.value.path == "/tether/diameter_m"
    # a value that an override wrote is blamed on the override, as the CLI blames --set, in the call's own words
    assert e.value.source == 'set["/tether/diameter_m"] = -1'
    assert "expected a tether strand's diameter in [1e-06, 0.1] m, got -1 m" in e.value.message
    assert str(e.value).startswith('set["/tether/diameter_m"] = -1: /tether/diameter_m: ')
    assert isinstance(e.value, ValueError)


def test_unit_slip_path_is_the_json_pointer_of_the_field(baseline_path):
    # 700 km written in metres (issue #25 item 2): .path is the field's pointer, never a sentence about another one
    doc = json.loads(baseline_path.read_text())
    doc["orbit"].pop("radius_m")
    doc["orbit"].pop("rate_rad_s", None)
    doc["orbit"]["altitude_km"] = 700000
    with pytest.raises(dtes.InputError) as e:
        dtes.Mission.from_dict(doc, source="my_dict", mission_dir=baseline_path.parent)
    assert e.value.path == "/orbit/altitude_km"
    assert e.value.message.endswith("got 700000 km: did you mean 700 km (700000 m)?")


def test_dict_errors_name_the_dict(baseline_path):
    doc = json.loads(baseline_path.read_text())
    doc["tether"]["diamter_m"] = 1e-4  # misspelt key: an error, never ignored
    with pytest.raises(dtes.InputError) as e:
        dtes.Mission.from_dict(doc, source="my_dict", mission_dir=baseline_path.parent)
    assert e.value.source == "my_dict"
    assert e.value.path.startswith("/tether")


def test_malformed_json_file_names_line_and_column(tmp_path):
    f = tmp_path / "bad.json"
    f.write_text('{\n  "schema": "dtes-mission/1",\n  "name": \n}\n')
    with pytest.raises(dtes.InputError) as e:
        dtes.Mission.load(f)
    assert e.value.source == str(f)
    assert e.value.path.split(":")[0] == "4"


def test_unknown_analysis_and_missing_section(baseline_path):
    m = dtes.Mission.load(baseline_path, set={"/lifetime": None})
    with pytest.raises(dtes.InputError, match="unknown analysis"):
        m.run("lifetimes")
    with pytest.raises(dtes.InputError, match="/lifetime"):
        m.run("lifetime")


def test_bad_override_pointer(baseline_path):
    with pytest.raises(dtes.InputError) as e:
        dtes.Mission.load(baseline_path, set={"/no_such_section/x": 1})
    assert str(e.value) == ('set["/no_such_section/x"]: the mission has no section /no_such_section (set fills in '
                            'objects inside a section; add the section to the mission file)')


# Each refusal of an argument names it as the Python call wrote it, never as the CLI option (--vary, --set, ...) the
# Python user did not type; the CLI's own messages (tests/cli) are unchanged.
@pytest.fixture
def mission(baseline_path):
    return dtes.Mission.load(baseline_path)


VARY = {"/tether/diameter_m": [1e-4, 2e-4]}
SAMPLE = {"/tether/diameter_m": "uniform:1e-4:2e-4"}


def _message(call):
    with pytest.raises(dtes.InputError) as e:
        call()
    text = str(e.value)
    assert "--" not in text, text
    return e.value


def test_columns_are_named_by_their_index(mission):
    e = _message(lambda: dtes.sweep(mission, vary=VARY, analyses=["debris"], columns=["debris.cuts_per_day",
                                                                                     "deployment.nosuch"]))
    assert str(e).startswith('columns[1] "deployment.nosuch": no such result column')
    e = _message(lambda: dtes.sweep(mission, vary=VARY, columns=["nosuch.x"]))
    assert str(e).startswith('columns[0] "nosuch.x": not a result column (it starts with an analysis name: ')


def test_vary_entries_are_named_by_their_key(mission):
    e = _message(lambda: dtes.sweep(mission, vary={"/tether/nosuch": [1e-4, 2e-4]}))
    assert str(e).startswith('vary["/tether/nosuch"]: /tether/nosuch: sweep point 0 (/tether/nosuch=0.0001): unknown '
                             'key')
    assert e.source == 'vary["/tether/nosuch"]' and e.path == "/tether/nosuch"
    assert str(_message(lambda: dtes.sweep(mission, vary={"/tether/diameter_m": "1:2"}))) == \
        'vary["/tether/diameter_m"] = "1:2": expected FROM:TO:N'
    assert str(_message(lambda: dtes.sweep(mission, vary={"/tether/diameter_m": "1:2:1"}))) == \
        'vary["/tether/diameter_m"] = "1:2:1": N = 1 gives FROM alone (TO would be dropped): write [FROM], or N ≥ 2'
    assert str(_message(lambda: dtes.sweep(mission, vary={"/tether/diameter_m": [1e-4, 1e-4]}))) == \
        'vary["/tether/diameter_m"]: 0.0001 is listed twice (each value is one point of the axis)'
    assert str(_message(lambda: dtes.sweep(mission, vary={"tether": [1, 2]}))) == \
        'vary["tether"]: expected a JSON pointer as the key ("/section/field", e.g. "/tether/diameter_m")'
    # A field of a section the mission does not have: the axis's, not a "--set"'s
    assert str(_message(lambda: dtes.sweep(mission, vary={"/nosuch/x": [1, 2]}))) == \
        ('vary["/nosuch/x"]: sweep point 0: the mission has no section /nosuch (set fills in objects inside a section; '
         'add the section to the mission file)')


def test_sample_entries_are_named_by_their_key_and_value(mission):
    assert str(_message(lambda: dtes.dispersion(mission, sample={"/tether/diameter_m": "uniform:1"}, samples=10))) \
        == 'sample["/tether/diameter_m"] = "uniform:1": expected uniform:A:B'
    e = _message(lambda: dtes.dispersion(mission, sample={"/tether/diameter_m": "uniform:0.1:1"}, samples=10))
    assert str(e).startswith('sample["/tether/diameter_m"] = "uniform:0.1:1": /tether/diameter_m: sweep point 0 (')
    assert str(_message(lambda: dtes.dispersion(mission, sample=SAMPLE, vary={"/tether/diameter_m": [1e-4, 2e-4]},
                                                samples=10))) == \
        'sample["/tether/diameter_m"]: also a vary axis (a field is swept or dispersed, not both)'
    assert str(_message(lambda: dtes.dispersion(mission, sample={}, samples=10))) == \
        'sample: no input to draw: give {json_pointer: "DIST"}'
    assert str(_message(lambda: dtes.dispersion(mission, sample=SAMPLE, samples=10, design="sobol"))) == \
        'design "sobol": expected "mc" (plain Monte Carlo) or "lhs" (Latin hypercube)'
    assert str(_message(lambda: dtes.dispersion(mission, sample=SAMPLE, samples=10, seed=-1))) == \
        "seed=-1: expected an integer in [0, 9007199254740991] (2^53 - 1)"
    assert str(_message(lambda: dtes.dispersion(mission, sample=SAMPLE, samples=1))).startswith(
        "samples=1: expected an integer in [2, 10000000]")


def test_a_dispersion_beyond_half_the_memory_is_refused_in_python_words(mission):
    # The call holds its rows until it returns (about 4.5 KB a point): 10⁷ samples, 45 GB, are refused before any
    # work on a machine with less than 90 GB, with advice a Python caller can take (no --shard, no dtes merge).
    import os
    if os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE") > 80e9:
        pytest.skip("this machine holds 10^7 samples' rows in half its memory")
    e = str(_message(lambda: dtes.dispersion(mission, sample=SAMPLE, samples=10_000_000)))
    assert e.startswith("the call holds its 10000000 points in memory until it returns them: about 45.0 GB"), e
    assert e.endswith("split it over several calls (part of an axis's values, or fewer samples, in each)"), e
    assert "--" not in e and "merge" not in e


def test_set_entries_are_named_by_their_key_and_value(baseline_path, mission):
    e = _message(lambda: dtes.Mission.load(baseline_path, set={"/tether/diameter_m": -1}))
    assert str(e).startswith('set["/tether/diameter_m"] = -1: /tether/diameter_m: expected a tether strand')
    # with_set (a dict's mission) blames the set too, not the mission file the value never was in
    e = _message(lambda: mission.with_set({"/tether/diameter_m": -1}))
    assert e.source == 'set["/tether/diameter_m"] = -1' and e.path == "/tether/diameter_m"
    assert str(_message(lambda: dtes.Mission.load(baseline_path, set={"tether": 1}))) == \
        'set["tether"] = 1: expected a JSON pointer as the key ("/section/field", e.g. "/tether/diameter_m")'
    assert str(_message(lambda: dtes.Mission.load(baseline_path, set={"/tether/nosuch": None}))) == \
        'set["/tether/nosuch"] = None: the mission has no field /tether/nosuch to remove'
    assert str(_message(lambda: dtes.Mission.load(baseline_path, set={"/tether/diameter_m/0": 1}))) == \
        'set["/tether/diameter_m/0"]: /tether/diameter_m is 0.0001 in the mission, not an object or array'
    e = _message(lambda: dtes.sweep(mission, vary=VARY, set={"/tether/knots": "many"}, analyses=["debris"]))
    assert str(e).startswith('set["/tether/knots"] = "many": /tether/knots: ')


def test_limits_are_named_by_the_argument(mission):
    assert str(_message(lambda: dtes.sweep(mission, vary=VARY, max_hours=-1))) == \
        "max_hours=-1: expected a number of hours in [0, 1000000] (0: no limit)"
    assert str(_message(lambda: dtes.sweep(mission, vary=VARY, threads=2000))) == \
        "threads=2000: expected an integer in [1, 1024]"
    assert str(_message(lambda: dtes.sweep(mission, vary={}))).startswith("vary: give at least one axis")
    e = _message(lambda: dtes.sweep(mission, vary={"/tether/knots": "1:10000:10000",
                                                   "/tether/diameter_m": "1e-4:2e-4:10000"}, analyses=["debris"]))
    assert str(e) == ("vary: the grid has 100000000 points, more than 10000000: split it over several calls (part of "
                      "an axis's values in each) or give a coarser grid")


def test_wrong_argument_types_are_said_in_python_words(baseline_path):
    # A list given to run()/results() as one argument, a number as a name, or a path where a Mission is due failed with
    # pybind11's "incompatible function arguments" and a C++ signature, or an AttributeError on "._core".
    m = dtes.Mission.load(baseline_path)
    with pytest.raises(TypeError) as e:
        m.results(["debris"])
    assert str(e.value) == ("results: expected analysis names as separate arguments (results('debris', "
                            "'survivability')), got the list ['debris'] (write results(*['debris']))")
    with pytest.raises(TypeError, match=r"^run: expected analysis names \(str\), got None$"):
        m.run(None)
    for call in (lambda: dtes.sweep(str(baseline_path), {"/tether/knots": [1000]}, analyses=["debris"]),
                 lambda: dtes.dispersion(None, {"/tether/diameter_m": "normal:1e-4:5e-6"}, samples=2)):
        with pytest.raises(TypeError, match=r"^mission: expected a dtes.Mission \(Mission.load\(path\) or "
                                            r"Mission.from_dict\(d\)\), got (str|NoneType)$"):
            call()
    assert m.run("debris")["debris"]["cuts_per_day"] > 0  # names as arguments, as before


def test_from_dict_takes_none_as_no_source_given(baseline_path):
    # source=None failed with pybind11's "incompatible function arguments" and the C++ signature; None is "not
    # given" for every argument with a default (set=None, out=None, analyses=None), so it names the dict "<dict>".
    doc = json.loads(baseline_path.read_text())
    m = dtes.Mission.from_dict(doc, source=None, mission_dir=baseline_path.parent)
    assert m.source == "<dict>" == dtes.Mission.from_dict(doc, mission_dir=baseline_path.parent).source
    doc["tether"]["diameter_m"] = -1
    with pytest.raises(dtes.InputError) as e:
        dtes.Mission.from_dict(doc, source=None, mission_dir=baseline_path.parent)
    assert e.value.source == "<dict>" and str(e.value).startswith("<dict>: /tether/diameter_m: ")
    with pytest.raises(TypeError) as t:
        dtes.Mission.from_dict(doc, source=5)
    assert str(t.value) == "source: expected a name for the dict in errors (str), or None, got int"


def test_a_section_a_set_removed_is_blamed_on_that_set_when_the_analysis_runs(baseline_path):
    # The file has /lifetime; set= removed it, so the run's "missing" is that set's, as the CLI blames --set
    m = dtes.Mission.load(baseline_path, set={"/lifetime": None})
    with pytest.raises(dtes.InputError) as e:
        m.run("lifetime")
    assert e.value.path == "/lifetime"
    assert e.value.source == 'set["/lifetime"] = None'
    assert str(e.value) == 'set["/lifetime"] = None: /lifetime: missing (this analysis needs that section)'
    # A mission that lacks the section of itself is blamed itself
    doc = m.document
    with pytest.raises(dtes.InputError) as e:
        dtes.Mission.from_dict(doc, source="no_lifetime", mission_dir=baseline_path.parent).run("lifetime")
    assert str(e.value) == "no_lifetime: /lifetime: missing (this analysis needs that section)"
