#!/usr/bin/env bash
# Regenerates the pictures in docs/ (shown in README and docs/many-runs.md) from the shipped scenarios.
# usage: docs/make_figures.sh [TRAJ]   (default: build/traj; build it first)
set -euo pipefail
cd "$(dirname "$0")/.."
traj=${1:-build/traj}
# Like the book's Figure 6-10: a shot without drag and with linear drag (illustrative inputs).
"$traj" plot scenarios/fig6-10_cannon.json \
  --title "Figure 6-10: cannon trajectories with and without drag" -o docs/fig6-10.svg
# The book's Figure 6-11: vy of a linear-drag fall from rest tends to -m g / k = -107.25 ft/s.
"$traj" plot scenarios/fig6-11_terminal.json --x t --y vy \
  --title "Figure 6-11: terminal velocity (m = 100 slug, k = 30 slug/s, g = 32.174 ft/s^2)" -o docs/fig6-11.svg
# Top view: the same shots in a 10 ft/s crosswind (+z); only drag couples them to the air.
"$traj" plot scenarios/fig6-10_cannon.json --view top --set "wind.velocity=[0,0,10]" \
  --title "Top view: drift in a 10 ft/s crosswind" -o docs/drift-top.svg
# The book's Figure 6-13: the Magnus sample, the same throw with bottom spin, none and topspin (no drag).
"$traj" plot scenarios/magnus_sample.json \
  --title "Figure 6-13: Magnus effect, +600 rpm (bottom spin), 0, -600 rpm (topspin)" -o docs/fig6-13.svg
# A rocket's landing ellipse (docs/many-runs.md): 1000 landings in a 2-8 m/s wind, and the field.
samples=$(mktemp)
trap 'rm -f "$samples"' EXIT
"$traj" montecarlo scenarios/model_rocket_parachute.json --samples 1000 --seed 1 -j2 \
  --vary-uniform wind.speed=2,8 --vary-normal wind.from=180,15 --vary-normal rocket.thrust_scale=1,0.05 \
  --samples-out "$samples" > /dev/null
"$traj" plot --montecarlo "$samples" --hit "ground.circle=500 m" --hit "ground.polygon=0,-150;700,-150;700,150;0,150" \
  --title "A model rocket's landing ellipse: 1000 landings, wind 2-8 m/s from 180 +- 15 deg" -o docs/landing-ellipse.svg
echo "wrote docs/fig6-10.svg docs/fig6-11.svg docs/fig6-13.svg docs/drift-top.svg docs/landing-ellipse.svg"
