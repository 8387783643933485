"""Hostile and random inputs to the Python entry points (issue #28): every one is refused with dtes.InputError (or a
TypeError from the binding's argument conversion), never a crash, a hang or a silent conversion. Bounded: a fixed
seed and a few hundred cases, a second or two."""
import json
import random

import pytest

import dtes


def _baseline(baseline_path):
    return json.loads(baseline_path.read_text())


def test_self_referential_and_deep_documents_are_refused(baseline_path):
    doc = _baseline(baseline_path)
    doc["x"] = doc  # a dict that contains itself
    with pytest.raises(dtes.InputError, match="nested deeper than 64"):
        dtes.Mission.from_dict(doc, mission_dir=baseline_path.parent)
    loop = []
    loop.append(loop)
    deep_list = []
    for _ in range(100000):
        deep_list = [deep_list]
    deep_dict = {}
    for _ in range(1000000):
        deep_dict = {"a": deep_dict}
    for value in (loop, deep_list, deep_dict):
        d = _baseline(baseline_path)
        d["x"] = value
        with pytest.raises(dtes.InputError) as e:
            dtes.Mission.from_dict(d, mission_dir=baseline_path.parent)
        assert e.value.path.startswith("/x/")
    # the same limit for --set values
    with pytest.raises(dtes.InputError, match="nested deeper"):
        dtes.Mission.load(baseline_path, set={"/x": loop})


def test_bytes_and_other_types_are_refused_not_converted(baseline_path):
    for bad in (b"kevlar49", bytearray(b"x"), object(), {1, 2}, float("nan"), float("inf"), 2**64):
        d = _baseline(baseline_path)
        d["tether"]["material"] = bad
        with pytest.raises(dtes.InputError) as e:
            dtes.Mission.from_dict(d, mission_dir=baseline_path.parent)
        assert e.value.path == "/tether/material", bad
    d = _baseline(baseline_path)
    d["tether"][1] = 2  # a key that is not a string
    with pytest.raises(dtes.InputError, match="not a str"):
        dtes.Mission.from_dict(d, mission_dir=baseline_path.parent)
    with pytest.raises(dtes.InputError, match="bytes"):
        dtes.Mission.load(baseline_path, set={"/tether/material": b"kevlar49"})


def test_seed_and_empty_axis_follow_the_cli(baseline_path):
    m = dtes.Mission.load(baseline_path)
    with pytest.raises(dtes.InputError, match="no values"):
        dtes.sweep(m, vary={"/tether/diameter_m": []}, analyses=["debris"])
    with pytest.raises(dtes.InputError, match="2\\^53 - 1"):
        dtes.dispersion(m, sample={"/tether/diameter_m": "uniform:1e-4:2e-4"}, samples=2, seed=2**63,
                        analyses=["debris"])
    rows, _ = dtes.dispersion(m, sample={"/tether/diameter_m": "uniform:1e-4:2e-4"}, samples=2, seed=2**53 - 1,
                              analyses=["debris"])
    assert len(rows) == 2


def test_one_sample_is_refused_as_the_cli_refuses_it(baseline_path):
    # One sample has no spread: an sd of 0 and zero-width intervals would be a claim, not a statistic.
    m = dtes.Mission.load(baseline_path)
    for n in (0, 1):
        with pytest.raises(dtes.InputError, match=r"samples=%d: expected an integer in \[2, 10000000\] \(one sample "
                                                  r"has no spread" % n):
            dtes.dispersion(m, sample={"/tether/diameter_m": "uniform:1e-4:2e-4"}, samples=n, analyses=["debris"])


def _random_value(rng, depth):
    kinds = ["int", "float", "str", "bool", "none", "bytes", "list", "dict", "huge", "nan"]
    k = rng.choice(kinds if depth < 6 else kinds[:6])
    if k == "int":
        return rng.randint(-10**6, 10**6)
    if k == "float":
        return rng.uniform(-1e9, 1e9)
    if k == "str":
        return "".join(chr(rng.randint(0, 0x2FF)) for _ in range(rng.randint(0, 8)))
    if k == "bool":
        return rng.random() < 0.5
    if k == "none":
        return None
    if k == "bytes":
        return bytes(rng.randint(0, 255) for _ in range(3))
    if k == "huge":
        return 10**30
    if k == "nan":
        return float("nan")
    if k == "list":
        return [_random_value(rng, depth + 1) for _ in range(rng.randint(0, 3))]
    return {"".join(rng.choice("ab/~\0") for _ in range(3)): _random_value(rng, depth + 1) for _ in range(3)}


def test_random_hostile_documents_raise_input_errors_only(baseline_path):
    """300 baseline missions, each with one field replaced by a random value: a mission or an InputError."""
    rng = random.Random(28)
    base = _baseline(baseline_path)
    fields = [("tether", "diameter_m"), ("tether", "material"), ("orbit", "radius_m"), ("deployment", "law"),
              ("bodies", "main"), ("debris", "flux"), ("lifetime", "atmosphere"), (None, "schema"), (None, "name")]
    accepted = 0
    for _ in range(300):
        d = json.loads(json.dumps(base))
        section, key = rng.choice(fields)
        (d if section is None else d[section])[key] = _random_value(rng, 0)
        try:
            dtes.Mission.from_dict(d, mission_dir=baseline_path.parent)
            accepted += 1
        except dtes.InputError as e:
            assert e.message, "an error says what is wrong"
    assert accepted < 300  # most random values are wrong, and every wrong one was an InputError


def test_numpy_values_are_their_python_values(baseline_path):
    np = pytest.importorskip("numpy")
    d = _baseline(baseline_path)
    d["tether"]["diameter_m"] = np.array(2e-4)            # 0-d: a scalar
    d["debris"]["lethal_ratio"] = np.float32(0.5)
    m = dtes.Mission.from_dict(d, mission_dir=baseline_path.parent)
    assert m.document["tether"]["diameter_m"] == 2e-4 and m.document["debris"]["lethal_ratio"] == 0.5
    # np.bool_ is a bool (refused where an integer is due, as True is), not the integer 1
    for value in (True, np.True_):
        with pytest.raises(dtes.InputError) as e:
            dtes.Mission.load(baseline_path, set={"/tether/strands": value})
        assert e.value.path == "/tether/strands"
    # an array is a list: refused where a number is due, accepted where a list is
    with pytest.raises(dtes.InputError) as e:
        dtes.Mission.load(baseline_path, set={"/tether/diameter_m": np.array([1e-4, 2e-4])})
    assert e.value.path == "/tether/diameter_m"
    converted = json.loads(dtes._dtes._json_text({"a": np.arange(3), "b": np.array([[True]]), "c": np.int64(7)}, "v"))
    assert converted == {"a": [0, 1, 2], "b": [[True]], "c": 7}
    with pytest.raises(dtes.InputError, match="expected a finite number") as e:
        dtes._dtes._json_text({"a": np.array([1.0, np.nan])}, "v")
    assert e.value.path == "/a/1"


def test_invalid_utf8_is_an_input_error_with_the_cli_message(cli, baseline_path, tmp_path):
    import subprocess

    f = tmp_path / "bad.json"
    f.write_bytes(baseline_path.read_bytes().replace(b'"name": "', b'"name": "\xff\xfe', 1))
    out = subprocess.run([cli, "validate", str(f)], capture_output=True)
    assert out.returncode != 0
    with pytest.raises(dtes.InputError) as e:
        dtes.Mission.load(f)
    # the CLI's bytes, with U+FFFD for each byte that is not UTF-8
    assert out.stderr.decode("utf-8", "replace").strip().endswith(str(e.value))
    assert e.value.source == str(f)


def test_a_file_name_that_is_not_utf8(baseline_path, tmp_path):
    import os

    name = os.fsdecode(b"mission-\xff.json")  # surrogateescape, as os.listdir gives it
    f = tmp_path / name
    f.write_bytes(baseline_path.read_bytes())
    m = dtes.Mission.load(f)
    assert m.source == str(f) and os.fsencode(m.source) == os.fsencode(str(f))
    assert "mission-" in repr(m) and m.with_set({"/name": "x"}).source == m.source
    d = _baseline(baseline_path)
    d["tether"]["diameter_m"] = -1
    (tmp_path / name).write_text(json.dumps(d))
    with pytest.raises(dtes.InputError) as e:
        dtes.Mission.load(f)
    assert e.value.source == str(f) and e.value.path == "/tether/diameter_m"
