#!/bin/bash
# The price of robustness (docs/results.md, "Positioning tolerance"): per scenario, the drones a
# plan needs at each pose tolerance δ × γ, and the fraction of targets its cameras cover when
# each is moved uniformly within the same δ and turned within the same γ (argus perturb: 1000
# trials, mean and worst), beside the same for the plan made without a tolerance. Prints a
# Markdown table.
#
#   cargo build --release -p argus-viewer
#   scripts/tolerance-table.sh [ARGUS] > table.md
set -euo pipefail
argus=${1:-target/release/argus}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# "mean % | worst % | trials with every target" of a plan under the error of $s, $d, $g.
figures() {
  local r
  r=$("$argus" perturb "$s" "$1" --error "$d,$g" --trials 1000)
  sed -E 's/.*trials: ([0-9.]+) % of [0-9]+ targets covered on average, ([0-9.]+) % in the worst trial; every target in ([0-9]+) trials.*/\1 % | \2 % | \3/' <<<"$r"
}
"$argus" generate --targets 140 --seed 7 -o "$dir/random-140.json" 2>/dev/null
echo "| scenario | δ (m) | γ (°) | drones | covered under that error: mean | worst | trials with every target | the δ = 0 plan: mean | worst | trials with every target |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for s in datasets/paper-small.json datasets/paper-large.json datasets/courtyard.json "$dir/random-140.json" datasets/plaza-3d.json; do
  name=$(basename "$s" .json)
  nominal="$dir/$name-nominal.plan.json"
  "$argus" plan "$s" -o "$nominal" 2>/dev/null
  for d in 0 0.1 0.5 1.5 3; do
    for g in 0 3; do
      plan="$dir/$name-$d-$g.plan.json"
      "$argus" plan "$s" --tolerance "$d,$g" -o "$plan" 2>/dev/null
      drones=$(grep -c '"id": "c' "$plan" || true)
      echo "| $name | $d | $g | $drones | $(figures "$plan") | $(figures "$nominal") |"
    done
  done
done
