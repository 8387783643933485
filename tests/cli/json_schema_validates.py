#!/usr/bin/env python3
"""Every shipped mission, trade-study and optimization file (and every describe input) validates against the committed
JSON Schema of its kind (schema/dtes-*.schema.json, draft 2020-12: what an editor checks), and the schema refuses the
mistakes the parsers refuse: a misspelt key, a missing required field, a value out of bounds, an unknown kind.
Run by ctest (schema.json_schema_validates); needs python3-jsonschema (scripts/install-deps)."""
import copy
import glob
import json
import os
import sys

import jsonschema

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
KINDS = {"dtes-mission/1": "mission", "dtes-sweep/1": "sweep", "dtes-optimize/1": "optimize"}


def validator(kind):
    with open(os.path.join(ROOT, "schema", f"dtes-{kind}.schema.json"), encoding="utf-8") as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def main():
    validators = {k: validator(k) for k in KINDS.values()}
    failures, checked = [], 0
    files = sorted(glob.glob(os.path.join(ROOT, d, "*.json")) for d in ("mission_configs", "examples", "schema/describe"))
    for path in [p for group in files for p in group]:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
        errors = list(validators[KINDS[doc["schema"]]].iter_errors(doc))
        checked += 1
        failures += [f"{os.path.relpath(path, ROOT)}: /{'/'.join(map(str, e.path))}: {e.message}" for e in errors]
    if checked < 25:
        failures.append(f"only {checked} files found")
    with open(os.path.join(ROOT, "mission_configs", "dtes_baseline.json"), encoding="utf-8") as f:
        baseline = json.load(f)
    mission = validators["mission"]

    def refused(what, change):
        doc = copy.deepcopy(baseline)
        change(doc)
        if mission.is_valid(doc):
            failures.append(f"the mission schema accepts {what}")

    refused("a misspelt key", lambda d: d["tether"].update({"diametr_m": 1e-4}))
    refused("a missing /orbit", lambda d: d.pop("orbit"))
    refused("a missing /bodies/sub/mass_kg", lambda d: d["bodies"]["sub"].pop("mass_kg"))
    refused("a diameter out of bounds", lambda d: d["tether"].update({"diameter_m": 0.5}))
    refused("an unknown atmosphere kind", lambda d: d["lifetime"]["atmosphere"].update({"kind": "jacchia"}))
    refused("a Kessler source without its year", lambda d: d["debris"]["flux"].__setitem__(
        0, {"kind": "kessler", "f107_sfu": 150}))
    # A MASTER source (its keys come from the describe inputs that read the shipped synthetic sample): valid as
    # users write it, and a misspelt key refused as the parser refuses it.
    master = {"kind": "master", "file": "run.dia", "geometry": "cross_section", "quantity": "differential",
              "sources": ["EXPL", "MET"], "meteoroid_sources": ["MET"], "uncertainty": True,
              "sigma_file": "run.dia.sigm", "label": "MASTER-8 run"}
    with_master = copy.deepcopy(baseline)
    with_master["debris"]["flux"] = [master]
    with_master["debris"]["environment"] = {"basis": "master_sigma", "percentile": 95}
    for e in mission.iter_errors(with_master):
        failures.append(f"a MASTER mission: /{'/'.join(map(str, e.path))}: {e.message}")
    refused("a misspelt MASTER key", lambda d: d["debris"].update(
        {"flux": [dict(master, sigma_fle="run.dia.sigm")]}))
    for f in failures:
        print(f, file=sys.stderr)
    print(f"{checked} files validated against schema/dtes-*.schema.json; {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
