#!/usr/bin/env python3
# The RMS error of the Monte Carlo mean over 10 seeds for --sampler random, lhs and sobol at
# 500 and 512 samples, on the golf and rocket cases of docs/many-runs.md "Sampling designs",
# against a 100 000-sample hypercube's mean (and, printed beside it, a 2^17-point Sobol' mean).
# Not a test: about a minute and a half on two cores.
# Usage: python3 bench/samplers.py build/traj [golf] [rocket]   (from the source root)
import json, math, subprocess, sys
traj = sys.argv[1]
cases = {
 'golf': (['scenarios/golf_dop853.json', '--vary-normal', 'launch.speed=70,1.5', '--vary-normal', 'launch.angle=12,0.5'], ['range','apex']),
 'rocket': (['scenarios/model_rocket_parachute.json', '--vary-uniform', 'wind.speed=2,8', '--vary-normal', 'rocket.thrust_scale=1,0.05'], ['range','apex']),
}
def run(args, sampler, n, seed):
    out = subprocess.run([traj, 'montecarlo', *args, '--samples', str(n), '--seed', str(seed), '--sampler', sampler, '-j2', '--precision', '10'], capture_output=True, text=True, check=True).stdout
    return json.loads(out)
which = sys.argv[2:] or list(cases)
for name in which:
    args, figs = cases[name]
    ref = run(args, 'lhs', 100000, 12345)
    ref2 = run(args, 'sobol', 131072, 12345)
    print(name, 'ref lhs', [ref[f]['mean'] for f in figs], 'ref sobol 2^17', [ref2[f]['mean'] for f in figs], flush=True)
    for n in (500, 512):
        err = {s: {f: 0.0 for f in figs} for s in ('random', 'lhs', 'sobol')}
        for seed in range(1, 11):
            for s in err:
                r = run(args, s, n, seed)
                for f in figs: err[s][f] += (r[f]['mean'] - ref[f]['mean'])**2
        for f in figs:
            rms = {s: math.sqrt(err[s][f]/10) for s in err}
            print(name, n, f, ' '.join(f'{s} {rms[s]:.4g}' for s in rms), f"random/sobol {rms['random']/rms['sobol']:.3g} lhs/sobol {rms['lhs']/rms['sobol']:.3g}", flush=True)
