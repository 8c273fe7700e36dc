#!/usr/bin/env python3
"""The golden test: every shipped scenario through `traj summary` (JSON and
CSV), `traj run` and, where the scenario is a shooter's, `traj table`,
compared byte for byte with the outputs recorded in tests/golden/expected/.

    check_golden.py TRAJ SOURCE_DIR            compare (exit 1 on a difference)
    check_golden.py TRAJ SOURCE_DIR --record   write the expected files anew

A recorded output changes only on purpose: the commit that changes it
records the outputs again and names the change in tests/golden/README.md,
so the diff of expected/ is the review of what moved.
"""
import os
import subprocess
import sys

# (file suffix, command after `traj`, applies to a scenario?)
# The table runs on the scenarios with a sight (the shooters'): every 100 yd to 1000 yd.
def commands(path, text):
    out = [
        ("summary.jsonl", ["summary", path]),
        ("summary.csv", ["summary", path, "--format", "csv"]),
        ("run.csv", ["run", path]),
    ]
    if '"sight_height"' in text or '"zero"' in text:
        out.append(("table.csv", ["table", path, "--every", "100 yd", "--to", "1000 yd"]))
    return out


def first_difference(a, b):
    la, lb = a.splitlines(), b.splitlines()
    for i, (x, y) in enumerate(zip(la, lb)):
        if x != y:
            return f"line {i + 1}:\n  expected: {x[:300]}\n  got:      {y[:300]}"
    return f"{len(la)} lines expected, {len(lb)} got"


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    traj, src = sys.argv[1], sys.argv[2]
    record = "--record" in sys.argv[3:]
    scen_dir = os.path.join(src, "scenarios")
    exp_dir = os.path.join(src, "tests", "golden", "expected")
    os.makedirs(exp_dir, exist_ok=True)
    failures, checked = [], 0
    for name in sorted(os.listdir(scen_dir)):
        if not name.endswith(".json"):
            continue
        stem = name[:-5]
        path = os.path.join("scenarios", name)
        with open(os.path.join(scen_dir, name), encoding="utf-8") as f:
            text = f.read()
        for suffix, args in commands(path, text):
            # From the source tree, so that relative paths in the outputs (none expected) and
            # in the scenarios (data files) resolve as a user's would.
            r = subprocess.run([traj] + args, cwd=src, capture_output=True, text=True, timeout=120)
            got = f"exit {r.returncode}\n{r.stdout}"
            if r.stderr:
                got += "--- stderr\n" + r.stderr
            exp_file = os.path.join(exp_dir, f"{stem}.{suffix}")
            if record:
                with open(exp_file, "w", encoding="utf-8") as f:
                    f.write(got)
                continue
            checked += 1
            try:
                with open(exp_file, encoding="utf-8") as f:
                    expected = f.read()
            except FileNotFoundError:
                failures.append(f"{stem}.{suffix}: no recording (run with --record)")
                continue
            if got != expected:
                failures.append(f"{stem}.{suffix}: differs at {first_difference(expected, got)}")
    if record:
        print(f"recorded the outputs in {exp_dir}")
        return 0
    for f in failures:
        print(f, file=sys.stderr)
    print(f"{checked - len(failures)} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
