#!/bin/bash
# Compare two builds of the planning benchmark, alternated so that the VM's drifting speed
# falls on both alike (docs/results.md, "Planning speed").
#
#   cargo bench -p argus-core --bench plan --no-run      # prints the bench binary's path
#   cp target/release/deps/plan-<hash> /tmp/bench-new     # likewise for the build to compare
#   scripts/bench-ab.sh /tmp/bench-old /tmp/bench-new [ROUNDS] [FILTER]
#
# ROUNDS (default 3) alternations; FILTER a criterion name filter (default: the 140 random
# targets). RAYON_NUM_THREADS=1 in the environment measures one thread, which is less noisy.
set -euo pipefail
a=$1 b=$2 rounds=${3:-3} filter=${4:-'random 140 targets$'}
for _ in $(seq "$rounds"); do
  for x in "$a" "$b"; do
    out=$("$x" --bench "$filter" --warm-up-time 2 --measurement-time 5 --noplot 2>/dev/null)
    printf '%-20s %s\n' "$(basename "$x")" "$(grep -m1 'time:' <<<"$out" | sed 's/.*time: *//')"
  done
done
