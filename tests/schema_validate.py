#!/usr/bin/env python3
"""Checks that schemas/armature.schema.json agrees with armlint.

    python3 tests/schema_validate.py PROJECT_DIR [ARMLINT_BINARY]

With Debian's python3-jsonschema (Draft7Validator):
  - every file in samples/good/ must pass the schema;
  - every sample in samples/bad/ (one per rule, named after it) is in exactly one group below, and
    behaves as its group says: the structural ones must fail the schema, the others must pass it
    (or, for syntax rules, must not be JSON at all);
  - with ARMLINT_BINARY (ctest passes it): every rule of `armlint rules` is in a group, and on every
    sample and on the edge cases below the schema never rejects a file that armlint accepts without
    an error or a warning.
Prints a report; exits 1 on any mismatch.
"""

import json
import subprocess
import sys
import tempfile
from pathlib import Path

import jsonschema

# The schema rejects these rules' samples: it expresses the rule (type, required, enum, pattern,
# bounds, item counts, closed objects), or the closed grammar implies it.
STRUCTURAL = {
    "top-level-not-object": "the root is {\"type\": \"object\"}",
    "deep-nesting": "the grammar under joints and clips is closed and shallow: anything nested "
                    "that deep is an unknown key or a wrong kind",
    "unknown-key": "additionalProperties: false in the root, clips and variable clips",
    "missing-key": "required",
    "null-value": "no node allows null",
    "wrong-kind": "type",
    "pair-array-map": "maps must be objects (armlint: a warning)",
    "duplicate-pair-key": "maps must be objects, so the pair form never validates",
    "number-as-string": "numbers must be JSON numbers (armlint: a warning)",
    "invalid-number": "numbers must be JSON numbers",
    "invalid-element-index": "propertyNames pattern ^(0|[1-9][0-9]*)$",
    "colliding-element-index": "that pattern allows one spelling per index, so keys cannot collide",
    "unusual-element-index": "the same pattern (armlint: a warning)",
    "empty-weights": "minItems 1",
    "extra-weights": "maxItems 1 (armlint: a warning)",
    "non-finite-weight": "the weight bounds (2^-150, 1 + 2^-24], exactly the floats in (0, 1]",
    "weight-out-of-range": "the weight bounds (armlint: a warning)",
    "zero-weight": "exclusiveMinimum 2^-150, the largest double whose float is 0 (armlint: a "
                   "warning)",
    "missing-loop": "loop is required (armlint: a warning; Forge reads a missing loop as false)",
    "missing-type": "type is required (armlint: a warning; Forge never reads type)",
    "loop-as-string": "loop must be a boolean (armlint: a warning)",
    "unknown-variable": "enum of the 14 variables",
    "type-not-uniform": "enum [\"uniform\"]",
    "unknown-interpolation": "enum [\"nearest\", \"linear\"]",
    "empty-samples": "minItems 1",
    "non-finite-sample": "numbers must be JSON numbers within float range",
    "sample-out-of-range": "exclusive bounds at the float overflow, +-(2 - 2^-24) * 2^127",
    "invalid-event-time": "propertyNames pattern ^(0(\\.[0-9]+)?|1(\\.0+)?)$",
    "non-finite-event-time": "the same pattern",
    "event-time-out-of-range": "the same pattern only has times from 0 to 1 (armlint: a warning)",
    "unusual-event-time": "the same pattern only has plain decimals (armlint: a warning)",
    "event-not-string": "event texts must be strings (armlint: a warning)",
    "unknown-special-event": "pattern ^($|[^!]|!transition:) (armlint: a warning)",
}

# Not JSON: the editor's JSON parser reports these before any schema runs.
SYNTAX = {
    "not-json": "a syntax error",
    "comment": "JSON has no comments",
    "lenient-syntax": "single quotes, unquoted names, `=` and `;` are not JSON",
    "trailing-comma": "JSON has no trailing commas",
    "empty-document": "an empty file is not JSON",
    "comment-after-value": "JSON has no comments",
    "non-standard-literal": "NaN and Infinity are not JSON",
}

# armlint reports these, but no JSON Schema can (or this one does not): their samples must pass.
BEYOND_SCHEMA = {
    "invalid-utf8": "a schema sees decoded strings, not the bytes of the file",
    "duplicate-key": "a schema sees the parsed object, in which a duplicate key is already gone",
    "undeclared-joint": "a cross-reference: joint_clips keys must be keys of joints",
    "non-looping-events-hang": "depends on loop and on how many distinct float32 times the event "
                               "keys are; Forge hangs at run time",
    "duplicate-variable": "uniqueness of one key across the items of a list; Forge fails at clip "
                          "init (uniqueItems compares whole items)",
    "single-sample-linear": "depends on the enclosing clip's loop; Forge fails at evaluation",
    "angle-without-axis": "a rule about the combination of a joint's variables",
    "axis-without-angle": "a rule about the combination of a joint's variables",
    "duplicate-event-time": "two different keys that parse to the same float32",
    "event-never-fires": "depends on the enclosing clip's loop and on Forge's event polling",
}

# Infos: the file is fine, so the schema must accept it.
ACCEPTED = {
    "byte-order-mark": "allowed in UTF-8",
    "asm-file": "an animation state machine: the schema's if/then accepts it unchecked",
    "unused-joint": "a cross-reference, and not a problem",
    "empty-joint": "an empty joint is allowed",
    "empty-clip": "an empty clip is allowed",
}

# Cross-file rules: about the files around an armature, which one file's schema cannot see. They
# have no sample in samples/bad (tests/pack_test.cpp checks them on samples/pack).
PACK = {
    "missing-model": "whether another file exists",
    "element-index-past-end": "the element count of another file",
    "element-count-unknown": "the element count of another file",
    "parent-cycle": "a property of model files",
    "unreadable-model": "a property of model files",
    "uppercase-path": "the file's own path",
    "armature-outside-armatures": "the file's own folder",
    "model-clip-not-found": "whether other files exist and have the clip",
    "armature-without-clips": "a property of another file",
    "transition-event-target": "the events of another file",
}

# Animation state machines: the armature schema's if/then accepts them unchecked (there is no
# ASM schema yet), so their samples and examples must pass it.
ASM_RULES = {name: "an animation state machine, which the armature schema does not check" for name in (
    "unknown-start-state", "state-without-clip", "transition-from-unknown-state",
    "transition-to-unknown-state", "invalid-clip", "clip-without-at", "invalid-time-value",
    "missing-operator-argument", "extra-operator-argument", "undefined-clip",
    "parameter-from-code", "undefined-parameter", "reference-cycle", "unreachable-identity-name")}

GROUPS = {"structural": STRUCTURAL, "syntax": SYNTAX, "beyond schema": BEYOND_SCHEMA,
          "accepted": ACCEPTED, "pack": PACK, "asm": ASM_RULES}

BASE = """{"joints": {"lid": {"0": [1.0]}},
 "clips": {"open": {"loop": true,
   "joint_clips": {"lid": [
     {"variable": "offset_y", "type": "uniform", "interpolation": "linear", "samples": [0, 1]}]},
   "events": {"0.5": "opened"}}}}"""


def edit(old, new):
    assert old in BASE, old
    return BASE.replace(old, new, 1)


ASM = '"clips": {"open": "mymod:block/chest@open"}, "states": ["open"]'
# (what, document, whether the schema accepts it, whether armlint reports no error or warning).
# The two agree except where the schema is laxer: it may accept what armlint reports.
EDGE_CASES = [
    ("the base document", BASE, True),
    ("weight 1 + 2^-24, which Forge rounds to 1.0f", edit("[1.0]", "[1.0000000596046448]"), True),
    ("the next double above it", edit("[1.0]", "[1.000000059604645]"), False),
    ("weight 2^-150, which Forge rounds to 0.0f", edit("[1.0]", "[7.006492321624085e-46]"), False),
    ("weight 1.5e-45, the smallest float", edit("[1.0]", "[1.5e-45]"), True),
    ("weight -0", edit("[1.0]", "[-0]"), False),
    ("weight -1e-50", edit("[1.0]", "[-1e-50]"), False),
    ("sample FLT_MAX", edit("[0, 1]", "[0, 3.4028234663852886e38]"), True),
    ("sample at the float overflow", edit("[0, 1]", "[0, 3.4028235677973366e38]"), False),
    ("sample at minus the float overflow", edit("[0, 1]", "[-3.4028235677973366e38, 0]"), False),
    ("sample 1e400", edit("[0, 1]", "[0, 1e400]"), False),
    ("a single linear sample in a looping clip", edit("[0, 1]", "[0]"), True),
    ("event time 0", edit('"0.5"', '"0"'), True),
    ("event time 1", edit('"0.5"', '"1"'), True),
    ("event time -0, an unusual way to write 0", edit('"0.5"', '"-0"'), False),
    ("event time 1.00000001, an unusual way to write 1.0f", edit('"0.5"', '"1.00000001"'),
     False),
    ("event time 0.99999999999", edit('"0.5"', '"0.99999999999"'), True),
    ("event time 1.5", edit('"0.5"', '"1.5"'), False),
    ("event time -0.5", edit('"0.5"', '"-0.5"'), False),
    ("event time 0.50", edit('"0.5"', '"0.50"'), True),
    ("event time 1e-1", edit('"0.5"', '"1e-1"'), False),
    ("event time +0.5", edit('"0.5"', '"+0.5"'), False),
    ("event time ' 0.5'", edit('"0.5"', '" 0.5"'), False),
    ("event time 2", edit('"0.5"', '"2"'), False),
    ("event text ''", edit('"opened"', '""'), True),
    ("event text !transition:closed", edit('"opened"', '"!transition:closed"'), True),
    ("event text !Transition:closed", edit('"opened"', '"!Transition:closed"'), False),
    ("event text ' !x'", edit('"opened"', '" !x"'), True),
    ("events as pairs", edit('{"0.5": "opened"}', '[["0.5", "opened"]]'), False),
    ("element index 10", edit('"0": [1.0]', '"10": [1.0]'), True),
    ("element index 00", edit('"0": [1.0]', '"00": [1.0]'), False),
    ("element index +1", edit('"0": [1.0]', '"+1": [1.0]'), False),
    ("element index -1", edit('"0": [1.0]', '"-1": [1.0]'), False),
    ("$schema URL", edit("{", '{"$schema": "https://armlint.dev/schemas/armature.schema.json",'),
     True),
    ("$schema 5", edit("{", '{"$schema": 5,'), True),
    ("$schema null", edit("{", '{"$schema": null,'), True),
    ("$schema object", edit("{", '{"$schema": {"a": [1]},'), True),
    ("a comment key _comment at the root", edit("{", '{"_comment": "lid",'), True),
    ("a comment key _note in a clip", edit('"loop": true', '"_note": "x", "loop": true'), True),
    ("unknown root key comment", edit("{", '{"comment": "lid",'), False),
    ("an ASM key next to joints", edit("{", '{"states": [],'), False),
    ("loop false", edit('"loop": true', '"loop": false'), True),
    ("loop \"true\"", edit('"loop": true', '"loop": "true"'), False),
    ("loop null", edit('"loop": true', '"loop": null'), False),
    ("no loop", edit('"loop": true,', ""), False),
    ("type 1", edit('"type": "uniform"', '"type": 1'), False),
    ("variable Offset_Y", edit('"offset_y"', '"Offset_Y"'), False),
    ("a clip with an empty variable clip list",
     edit('"clips": {', '"clips": {"rest": {"loop": false, "joint_clips": {"lid": []}, "events": {}},'),
     True),
] + [("an ASM with " + key, "{" + ASM.replace('"states"', '"' + key + '"') + "}", True, False)
     # The schema leaves ASMs alone; armlint checks them as ASMs (these lack required keys).
     for key in ("parameters", "states", "transitions", "start_state")]
EDGE_CASES = [case if len(case) == 4 else case + (case[2],) for case in EDGE_CASES]


class NotJson(ValueError):
    pass


def reject_constant(name):
    raise NotJson(name + " is not JSON")


def parse(data):
    """Parses like an editor would: strict JSON, BOM skipped, invalid bytes as U+FFFD (as Gson)."""
    try:
        return json.loads(data.decode("utf-8-sig", errors="replace"),
                          parse_constant=reject_constant)
    except ValueError as e:  # JSONDecodeError and NotJson
        raise NotJson(str(e).splitlines()[0][:80]) from None


def schema_errors(validator, data):
    return [e.message[:100] for e in validator.iter_errors(parse(data))]


def armlint_severities(binary, documents):
    """The severities armlint reports for each document, in one run over files in a temporary
    folder (outside the project and outside any pack: no configuration, no pack rules)."""
    with tempfile.TemporaryDirectory() as cwd:
        names = []
        for i, data in enumerate(documents):
            names.append(f"doc{i:04d}.json")
            Path(cwd, names[-1]).write_bytes(data)
        run = subprocess.run([binary, "check", "--format", "json", "--severity", "info", *names],
                             cwd=cwd, capture_output=True, check=False)
    report = json.loads(run.stdout)
    by_name = {f["path"]: {d["severity"] for d in f.get("diagnostics", [])}
               for f in report["files"]}
    return [by_name.get(name, set()) for name in names]


class Report:
    def __init__(self):
        self.failures = 0

    def line(self, ok, text):
        print(("  ok    " if ok else "  FAIL  ") + text)
        self.failures += 0 if ok else 1


def check_good(root, validator, report):
    print("samples/good: every file must pass the schema")
    for path in sorted((root / "samples" / "good").glob("*.json")):
        try:
            errors = schema_errors(validator, path.read_bytes())
        except NotJson as e:
            errors = ["not JSON: " + str(e)]
        report.line(not errors, f"{path.name}" + (f": {errors[0]}" if errors else ""))


def check_bad(root, validator, report):
    print("samples/bad: each sample behaves as its rule's group says")
    samples = {p.stem: p for p in (root / "samples" / "bad").glob("*.json")}
    grouped = {name: group for group, rules in GROUPS.items() for name in rules}
    for name in sorted(set(samples) | set(grouped)):
        group = grouped.get(name)
        if group == "pack":
            continue
        if group is None or name not in samples:
            report.line(False, f"{name}: " + ("in no group of this script" if group is None
                                              else "has no sample in samples/bad"))
            continue
        try:
            errors = schema_errors(validator, samples[name].read_bytes())
        except NotJson as e:
            report.line(group == "syntax", f"{name} [{group}]: not JSON ({e})")
            continue
        if group == "structural":
            report.line(bool(errors), f"{name} [{group}]: " + (errors[0] if errors else
                                                               "the schema accepts it"))
        else:
            report.line(not errors, f"{name} [{group}]: " + (errors[0] if errors else
                                                             "the schema accepts it"))


def rule_severities(binary):
    """name -> severity, from `armlint rules` (code, name, severity, summary per line)."""
    out = subprocess.run([binary, "rules"], capture_output=True, check=True, text=True).stdout
    return {parts[1]: parts[2] for parts in (line.split(None, 3) for line in out.splitlines())}


def check_agreement(root, validator, binary, report):
    print("agreement: the schema never rejects what armlint accepts without error or warning")
    documents = [(f"samples/{p.parent.name}/{p.name}", p.read_bytes(), None, None)
                 for p in sorted((root / "samples").glob("*/*.json"))]
    documents += [(what, text.encode(), accepts, clean) for what, text, accepts, clean in EDGE_CASES]
    severities = armlint_severities(binary, [data for _, data, _, _ in documents])
    for (what, data, accepts, clean), found in zip(documents, severities):
        try:
            rejected = bool(schema_errors(validator, data))
        except NotJson:
            continue  # the syntax group, checked above
        flagged = bool(found & {"error", "warning"})
        text = (f"{what}: schema {'rejects' if rejected else 'accepts'}, armlint reports "
                f"{'an error or warning' if flagged else 'no error or warning'}")
        if accepts is not None and (rejected == accepts or flagged == clean):
            report.line(False, text + " (the case expects otherwise)")
            continue
        report.line(flagged or not rejected, text)


def check_rules(binary, report):
    severities = rule_severities(binary)
    grouped = {name for rules in GROUPS.values() for name in rules}
    print("every rule of `armlint rules` is in exactly one group")
    counts = sum(len(rules) for rules in GROUPS.values())
    report.line(set(severities) == grouped and counts == len(grouped),
                f"{len(severities)} rules, {counts} grouped")
    stricter = sorted(n for n in STRUCTURAL if severities.get(n) == "warning")
    print("where the schema is stricter than armlint (armlint warns, the schema rejects):")
    for name in stricter:
        print(f"        {name}: {STRUCTURAL[name]}")
    print("what a schema cannot express (armlint reports it; the schema accepts the file):")
    for name, why in BEYOND_SCHEMA.items():
        print(f"        {name} ({severities.get(name, '?')}): {why}")


def check_examples(validator, binary, report):
    print("rule examples: bad ones behave as their rule's group says, good ones pass")
    rules = json.loads(subprocess.run([binary, "rules", "--format", "json"], capture_output=True,
                                      check=True, text=True).stdout)
    grouped = {name: group for group, names in GROUPS.items() for name in names}
    rules = [r for r in rules if grouped.get(r["name"]) != "pack"]  # several files each
    severities = armlint_severities(binary, [r["good_document"].encode() for r in rules])
    for rule, found in zip(rules, severities):
        name, group = rule["name"], grouped.get(rule["name"])
        good = rule["good_document"].encode()
        try:
            flagged = bool(found & {"error", "warning"})
            errors = schema_errors(validator, good)
            report.line(flagged or not errors, f"{name} good example: " +
                        (errors[0] if errors else "the schema accepts it"))
        except NotJson as e:
            report.line(False, f"{name} good example: not JSON ({e})")
        if name == "deep-nesting":
            continue  # the example only sketches the thousand levels
        try:
            errors = schema_errors(validator, rule["bad_document"].encode())
        except NotJson as e:
            report.line(group == "syntax", f"{name} bad example [{group}]: not JSON ({e})")
            continue
        expected = group == "structural"
        report.line(bool(errors) == expected, f"{name} bad example [{group}]: " +
                    (errors[0] if errors else "the schema accepts it"))


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__)
        return 2
    sys.setrecursionlimit(20000)  # the deep-nesting sample is 1200 arrays deep
    root = Path(argv[1])
    schema = json.loads((root / "schemas" / "armature.schema.json").read_text())
    jsonschema.Draft7Validator.check_schema(schema)
    validator = jsonschema.Draft7Validator(schema)
    report = Report()
    check_good(root, validator, report)
    check_bad(root, validator, report)
    if len(argv) == 3:
        binary = str(Path(argv[2]).resolve())  # the agreement runs happen in a temporary cwd
        check_rules(binary, report)
        check_agreement(root, validator, binary, report)
        check_examples(validator, binary, report)
    else:
        print("(no armlint binary given: the agreement checks were skipped)")
    print(f"{report.failures} mismatch(es)" if report.failures else "schema agrees with armlint")
    return 1 if report.failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
