#!/bin/sh
# Output writing at scale through the CLI (run it holding the shared build lock):
#   bench/outputs/run_outputs.sh BUILD_DIR N REPS FORMAT...
# For each FORMAT list (e.g. "json,ply" = the default, "all"): graphs/dome.json at N x N
# points, `run --out` REPS times; prints per run the node seconds (compute), the writing
# seconds, bytes and the resident memory before / peak while writing (from --stats), and
# the wall time and peak RSS of the whole process (/usr/bin/time). Then, once, the same
# pipeline with its points read from a CSV file (bench/outputs/csv_dome.json).
set -eu
build=$1 n=$2 reps=$3
shift 3
root=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
report() {  # stats.json time.txt label
  python3 - "$1" "$2" "$3" <<'PY'
import json, re, sys
text = open(sys.argv[1]).read()
stats = json.loads(text[text.index("{"):])
wall = peak = "?"
for line in open(sys.argv[2]):
    if "Elapsed (wall clock)" in line:
        m, s = line.rsplit(" ", 1)[1].split(":")[-2:]
        wall = f"{60 * float(m) + float(s):.2f}"
    if "Maximum resident set size" in line:
        peak = f"{int(line.split()[-1]) / 1e6:.2f}"
nodes = {k: v["seconds"] for k, v in stats["nodes"].items()}
f = stats.get("files", {})
print(f"{sys.argv[3]}: compute {sum(nodes.values()):.2f} s ("
      + ", ".join(f"{k} {v:.2f}" for k, v in nodes.items())
      + f"); files {f.get('seconds', 0):.2f} s, {f.get('count', 0)} files, {f.get('bytes', 0) / 1e6:.0f} MB,"
      + f" RSS {f.get('resident_bytes_before', 0) / 1e9:.2f} GB -> peak {f.get('peak_resident_bytes', 0) / 1e9:.2f} GB;"
      + f" wall {wall} s, peak RSS {peak} GB")
PY
}
for formats in "$@"; do
  for r in $(seq 1 "$reps"); do
    rm -rf "$tmp/out"
    /usr/bin/time -v -o "$tmp/time.txt" "$build/vaultgraph" run "$root/graphs/dome.json" \
      --set pts.nx="$n" --set pts.ny="$n" --out "$tmp/out" --format "$formats" --stats \
      2> "$tmp/stats.json"
    report "$tmp/stats.json" "$tmp/time.txt" "dome $n^2 --format $formats run $r"
  done
done
python3 "$root/bench/outputs/make_points_csv.py" "$n" "$tmp/points.csv"
for r in $(seq 1 "$reps"); do
  rm -rf "$tmp/out"
  /usr/bin/time -v -o "$tmp/time.txt" "$build/vaultgraph" run "$root/bench/outputs/csv_dome.json" \
    --set pts.file="$tmp/points.csv" --out "$tmp/out" --stats 2> "$tmp/stats.json"
  report "$tmp/stats.json" "$tmp/time.txt" "csv $n^2 default formats run $r"
done
