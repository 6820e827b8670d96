#!/usr/bin/env python3
"""SARIF output for samples/ validates against the official SARIF 2.1.0 schema (draft-04).

Usage: sarif_validate.py ARMLINT_BINARY PROJECT_DIR SCHEMA_PATH
The schema is committed in tests/data/ (from the OASIS repository oasis-tcs/sarif-spec).
"""
import glob
import json
import subprocess
import sys

import jsonschema


def main():
    binary, project, schema_path = sys.argv[1:4]
    with open(schema_path, encoding="utf-8") as f:
        schema = json.load(f)
    files = sorted(glob.glob("samples/good/*.json", root_dir=project) +
                   glob.glob("samples/bad/*.json", root_dir=project))
    run = subprocess.run([binary, "check", "--format", "sarif", *files], cwd=project,
                         capture_output=True, text=True)
    if run.returncode != 1:
        print(f"expected exit status 1, got {run.returncode}: {run.stderr}")
        return 1
    sarif = json.loads(run.stdout)
    errors = sorted(jsonschema.Draft4Validator(schema).iter_errors(sarif), key=str)
    for e in errors[:20]:
        print(f"{'/'.join(map(str, e.absolute_path))}: {e.message}")
    results = sarif["runs"][0]["results"]
    rules = sarif["runs"][0]["tool"]["driver"]["rules"]
    problems = []
    if not results:
        problems.append("no results")
    for r in results:
        if rules[r["ruleIndex"]]["id"] != r["ruleId"]:
            problems.append(f"ruleIndex of {r['ruleId']} points at {rules[r['ruleIndex']]['id']}")
        uri = r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"]
        if not uri.startswith("samples/"):
            problems.append(f"uri {uri} is not relative")
    for p in problems[:20]:
        print(p)
    print(f"{len(results)} results, {len(rules)} rules, {len(errors)} schema errors")
    return 1 if errors or problems else 0


if __name__ == "__main__":
    sys.exit(main())
