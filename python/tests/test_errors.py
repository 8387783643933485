"""Bad input raises dtes.InputError (a ValueError) carrying the JSON path and the source, as the CLI reports it."""
import json

import pytest

import dtes


def test_error_carries_json_path_and_source(baseline_path):
    with pytest.raises(dtes.InputError) as e:
        dtes.Mission.load(baseline_path, set={"/tether/diameter_m": -1})
    assert e.value.path == "/tether/diameter_m"
    # a value that an override wrote is blamed on the override, as the CLI blames --set
    assert e.value.source == "--set /tether/diameter_m=-1"
    assert "expected a tether strand's diameter in [1e-06, 0.1] m, got -1 m" in e.value.message
    assert str(e.value).startswith("--set /tether/diameter_m=-1: /tether/diameter_m: ")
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
    assert "/no_such_section" in str(e.value)  # the --set names the pointer, as the CLI's message does
