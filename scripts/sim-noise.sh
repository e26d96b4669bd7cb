#!/bin/bash
# Plans at two pose tolerances flown through GNSS error and wind (docs/results.md, "Positioning
# tolerance"): plaza-3d with three drones, GNSS σ 0.5 m (0.25 m vertically, heading 1°), a
# 5 m/s east wind with 1.5 m/s gusts, over noise seeds 1..SEEDS; per run the targets captured
# from the actual poses and the collisions.
#
#   cargo build --release -p argus-viewer
#   scripts/sim-noise.sh [ARGUS] [SEEDS]
set -euo pipefail
argus=${1:-target/release/argus}
seeds=${2:-20}
for tol in 0 1.5,3,0.75; do
  for seed in $(seq "$seeds"); do
    out=$("$argus" simulate datasets/plaza-3d.json --drones 3 --tolerance "$tol" \
      --gnss 0.5 --wind 5,0,1.5 --noise-seed "$seed" 2>&1 || true)
    captured=$(grep -o 'targets captured (checked from the actual poses): [0-9]* of [0-9]*' <<<"$out" | grep -o '[0-9]* of [0-9]*')
    collisions=$(grep -o 'collisions: [0-9]*' <<<"$out" | grep -o '[0-9]*$')
    cameras=$(grep -o '^slice: [0-9]* cameras' <<<"$out" | grep -o '[0-9]*')
    echo "tolerance $tol seed $seed: $cameras cameras, captured $captured, collisions $collisions"
  done
done
