#!/usr/bin/env python3
"""`traj schema` against the parser (ctest schema.validate).

  check_schema.py TRAJ SOURCE_DIR WORK_DIR

The schema is a valid draft 2020-12 schema; every scenario of scenarios/*.json
(each element of an array file) validates; documents the parser rejects for an
unknown key or a wrong type are rejected by the schema too (and by traj, exit 2),
including every "unknown key" case of tests/bad_inputs. Exits 77 (skip) without
Debian's python3-jsonschema.
"""
import copy
import glob
import json
import os
import subprocess
import sys

try:
    import jsonschema
except ImportError:
    print("python3-jsonschema is not installed: skipped")
    sys.exit(77)

traj, source, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL:", msg)


compact = subprocess.run([traj, "schema"], capture_output=True, text=True, check=True).stdout
schema = json.loads(compact)
out = os.path.join(work, "schema.json")
subprocess.run([traj, "schema", "--pretty", "-o", out], check=True)
with open(out) as f:
    pretty = f.read()
if json.loads(pretty) != schema or pretty.count("\n") < 100:
    fail("traj schema --pretty -o FILE is not the indented form of traj schema")
validator_class = jsonschema.Draft202012Validator
validator_class.check_schema(schema)
validator = validator_class(schema)

files = sorted(glob.glob(os.path.join(source, "scenarios", "*.json")))
count = 0
for path in files:
    with open(path) as f:
        doc = json.load(f)
    for i, scenario in enumerate(doc if isinstance(doc, list) else [doc]):
        count += 1
        for e in validator.iter_errors(scenario):
            fail(f"{os.path.basename(path)}[{i}] {e.json_path}: {e.message[:160]}")
if len(files) < 40:
    fail(f"only {len(files)} scenario files found")

# Mutations of a shipped scenario: the schema and traj both reject each.
with open(os.path.join(source, "scenarios", "rifle_308_wind_segments.json")) as f:
    base = json.load(f)
base = base[0] if isinstance(base, list) else base


def mutated(fn):
    d = copy.deepcopy(base)
    fn(d)
    return d


cases = {
    "unknown key launch.sped": (lambda d: d["launch"].update({"sped": 10}), "unknown key"),
    "unknown top-level key": (lambda d: d.update({"lanch": {}}), "unknown key"),
    "unknown key in wind.segments[0]": (lambda d: d["wind"]["segments"][0].update({"untill": 5}), "unknown key"),
    "wrong type launch.speed": (lambda d: d["launch"].update({"speed": True}), "expected a number"),
    "wrong type body": (lambda d: d.update({"body": [1, 2]}), "expected an object"),
    "units not a word": (lambda d: d.update({"units": "metric"}), "expected \"si\" or \"english\""),
    "drag.cd word": (lambda d: d["drag"].update({"cd": "smooth"}), "smooth_sphere"),
    "vector of 2": (lambda d: d["launch"].update({"velocity": [1, 2]}), "array of 3"),
}
for name, (fn, message) in cases.items():
    doc = mutated(fn)
    if validator.is_valid(doc):
        fail(f"the schema accepts: {name}")
    p = os.path.join(work, "case.json")
    with open(p, "w") as f:
        json.dump(doc, f)
    r = subprocess.run([traj, "summary", p], capture_output=True, text=True)
    if r.returncode != 2 or message not in r.stderr:
        fail(f"traj on {name}: exit {r.returncode}, {r.stderr.strip()} (expected exit 2 and {message!r})")

# The bad-input corpus: whatever traj rejects as an unknown key, the schema rejects.
unknown = 0
for expect in sorted(glob.glob(os.path.join(source, "tests", "bad_inputs", "*.expect"))):
    with open(expect) as f:
        text = f.read()
    if "unknown key" not in text or "args=" in text:
        continue
    try:
        with open(expect[: -len(".expect")] + ".json") as f:
            doc = json.load(f)
    except ValueError:
        continue
    if all(validator.is_valid(s) for s in (doc if isinstance(doc, list) else [doc])):
        fail(f"the schema accepts {os.path.basename(expect)[:-7]}.json, which traj rejects")
    unknown += 1

print(f"schema: {len(compact)} bytes; {count} scenarios of {len(files)} files valid; "
      f"{len(cases)} mutations and {unknown} unknown-key bad inputs rejected")
sys.exit(1 if failures else 0)
