# Sourced by the sweep shell tests: a sweep's CSV table without its last column, `seconds`,
# the one column that differs between runs of the same sweep.
# usage: without_seconds TABLE.csv
without_seconds() { cut -d, -f1-$(($(head -1 "$1" | tr ',' '\n' | wc -l) - 1)) "$1"; }
