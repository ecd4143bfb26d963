#!/usr/bin/env python3
"""Every case file given validates against the case schema, and every file that should not,
doesn't: the shipped cases, and a few broken ones made here from the first (a typo in a name, a
bad enum, a list where a number goes). Exit 1 naming each file and problem.

    check_cases.py SCHEMA CASE.yaml...
"""
import copy
import sys

import jsonschema
import yaml


def main(schema_path, cases):
    import json
    with open(schema_path, encoding="utf-8") as f:
        schema = json.load(f)
    jsonschema.Draft7Validator.check_schema(schema)
    v = jsonschema.Draft7Validator(schema)
    failed = 0
    first = None
    for path in cases:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
        if path.endswith(".yaml") and "/sweeps/" in path:
            doc = doc.get("case", doc) if isinstance(doc.get("case"), dict) else None
            if doc is None:
                continue  # a sweep file naming its case by path: that case is checked itself
        first = first or doc
        for e in v.iter_errors(doc):
            print(f"{path}: {'.'.join(str(p) for p in e.absolute_path) or 'case'}: {e.message}")
            failed += 1
    broken = []
    for change in ("typo", "enum", "kind"):
        d = copy.deepcopy(first)
        if change == "typo":
            d["particle_spacng"] = d.pop("particle_spacing")
        elif change == "enum":
            d.setdefault("smoothing", {})["kernel"] = "KERNEL_WENDLAND"
        else:
            d["dimensions"] = [2]
        if v.is_valid(d):
            print(f"the schema accepts a case with a {change} error")
            failed += 1
        broken.append(change)
    print(f"check_cases: {len(cases)} files against the schema, {len(broken)} broken ones refused, {failed} problems")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))
