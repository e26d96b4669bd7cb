#!/usr/bin/env bash
# Every output a refactor must keep byte for byte, written by one `argus` binary.
#
#   scripts/outputs.sh BIN DIR
#
# For every dataset: the plan, the plan routed for 2 drones, and `argus verify`; simulations
# (stdout, routed plan, MCAP) of four datasets, one with GNSS error, wind and a failure, and
# the walkers; `argus perturb`; two generated scenarios. Compare two binaries with
#
#   scripts/outputs.sh OLD /tmp/old && scripts/outputs.sh NEW /tmp/new
#   diff -r /tmp/old /tmp/new | grep '^[<>]' | grep -v 'ms$\|real time\|mcap: wrote'
#
# (the lines left out are wall-clock times and the output paths).
set -u
BIN=$(realpath "$1")
OUT=$2
mkdir -p "$OUT"
OUT=$(realpath "$OUT")
cd "$(dirname "$0")/.."
for f in datasets/*.json; do
  d=$(basename "$f" .json)
  "$BIN" plan "$f" -o "$OUT/$d.plan.json" > "$OUT/$d.plan.stdout" 2>&1
  "$BIN" plan "$f" --drones 2 -o "$OUT/$d.routed.json" > "$OUT/$d.routed.stdout" 2>&1
  "$BIN" verify "$f" "$OUT/$d.plan.json" > "$OUT/$d.verify.stdout" 2>&1
done
for d in paper-small courtyard plaza-3d testbed-4; do
  "$BIN" simulate "datasets/$d.json" --drones 2 -o "$OUT/$d.sim.json" --mcap "$OUT/$d.sim.mcap" \
    > "$OUT/$d.sim.stdout" 2>&1
done
"$BIN" simulate datasets/plaza-3d.json --drones 3 --gnss 0.5 --wind 3,1,1 --fail-drone d2@40 \
  > "$OUT/plaza-noise.sim.stdout" 2>&1
"$BIN" simulate datasets/plaza-walk.json --duration 60 --mcap "$OUT/walk.mcap" > "$OUT/walk.sim.stdout" 2>&1
"$BIN" perturb datasets/paper-large.json "$OUT/paper-large.plan.json" --error 0.5,2 --trials 200 \
  > "$OUT/perturb.stdout" 2>&1
"$BIN" generate --targets 50 --seed 4 > "$OUT/gen.json" 2>&1
"$BIN" generate --plaza --seed 3 --walk 1 > "$OUT/gen-plaza.json" 2>&1
