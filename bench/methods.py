#!/usr/bin/env python3
# Range error and RHS evaluations of dopri5 and dop853 at several tolerances on
# every shipped scenario, against dop853 at 1e-13 (docs/physics.md "Integrators"): the range, or for a
# shooter's scenario ending on its target plate the drop there relative to the distance. Not a test.
# Usage: python3 bench/methods.py build/traj   (from the source root)
import json, subprocess, glob, sys
traj = sys.argv[1]
cfgs = [("dopri5", 1e-10), ("dopri5", 1e-11), ("dop853", 1e-9), ("dop853", 1e-10), ("dop853", 1e-11)]
ref_cfg = ("dop853", 1e-13)
def run(path, m, tol):
    out = subprocess.run([traj, "summary", path, "--solver", "numeric", "--set", f"solver.method={m}",
                          "--set", f"solver.rtol={tol}", "--set", f"solver.atol={tol}"], capture_output=True, text=True)
    recs = [json.loads(l) for l in out.stdout.splitlines() if l.strip()]
    return recs
rows = []
worst = {c: 0.0 for c in cfgs}; evals = {c: 0 for c in cfgs}
for path in sorted(glob.glob("scenarios/*.json")):
    ref = run(path, *ref_cfg)
    res = {c: run(path, *c) for c in cfgs}
    for i, r in enumerate(ref):
        # The answer: the range at an impact; at a shooter's target plate, the drop (relative to the distance).
        if r.get("status") == "target" and r.get("target"):
            fig = lambda x: x["target"]["drop"]
            scale = abs(r["target"]["distance"])
        elif r.get("status") == "impact" and r.get("range"):
            fig = lambda x: x["range"]
            scale = abs(r["range"])
        else:
            continue
        line = [path.split("/")[-1] + (f"[{i}]" if len(ref) > 1 else "")]
        for c in cfgs:
            x = res[c][i]
            err = abs(fig(x) - fig(r)) / scale
            worst[c] = max(worst[c], err); evals[c] += x.get("rhs_evals", 0)
            line.append(f"{err:.1e}/{x.get('rhs_evals')}")
        rows.append(line)
for l in rows: print(" | ".join(l))
print("worst:", {f"{m} {t}": f"{worst[(m,t)]:.2e}" for m, t in cfgs})
print("total evals:", {f"{m} {t}": evals[(m,t)] for m, t in cfgs})
