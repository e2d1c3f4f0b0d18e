#!/usr/bin/env bash
# The GNU parallel route for sweeps, for real: N local shards run by `parallel`, merged with
# `vaultgraph merge`, equal (but for the seconds column) to the same sweep in one process.
# usage: sweep_parallel_test.sh VAULTGRAPH GRAPH WORKDIR
set -euo pipefail
source "$(dirname "$0")/sweep_table.sh"
vg=$1 graph=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
args=(--vary 'ld.thickness=[0.05, 0.1]' --vary pts.seed=1:4:4 --vary 'w.phi=["(x^2+y^2)/2","(x^2+2*y^2)/2"]'
      --metric rise=hs.network:rise --metric fmax=fd.densities:max --metric hidden=rt.triangulation:hidden)
"$vg" sweep "$graph" "${args[@]}" --out "$work/one.csv" 2>/dev/null
N=3
parallel --will-cite -q --halt now,fail=1 "$vg" sweep "$graph" "${args[@]}" --shard {}/$N --out "$work/shard{}.csv" ::: $(seq 1 $N) 2>/dev/null
"$vg" merge "$work"/shard*.csv --out "$work/merged.csv" 2>/dev/null
if ! diff <(without_seconds "$work/one.csv") <(without_seconds "$work/merged.csv"); then
  echo "merged shards differ from one process"; exit 1
fi
rows=$(($(wc -l < "$work/one.csv") - 1))
[ "$rows" -eq 16 ] || { echo "expected 16 rows, found $rows"; exit 1; }
for k in 1 2 3; do [ -s "$work/shard$k.csv" ] || { echo "shard $k empty"; exit 1; }; done
echo "1 passed, 0 failed"
rm -rf "$work"
