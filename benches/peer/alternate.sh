#!/usr/bin/env bash
# Alternates several `gnc run` command lines, ROUNDS times each (A B C, A B C, …), and prints
# the minimum, first quartile and median of the wall time each reported in summary.json:
# on this noisy VM only runs taken in the same minutes compare.
#
#   bash benches/peer/alternate.sh ROUNDS LABEL1 "CMD1" LABEL2 "CMD2" ...
#   e.g. bash benches/peer/alternate.sh 15 log "target/release/gnc run --quiet scenarios/bench_attitude_cmg.toml" \
#        no_log "target/release/gnc run --quiet /tmp/no_log.toml"
#
# Each CMD gets `--out DIR` appended.
set -euo pipefail
R=${1:?usage: alternate.sh ROUNDS LABEL CMD [LABEL CMD ...]}
shift
declare -a L C
while [[ $# -gt 1 ]]; do L+=("$1"); C+=("$2"); shift 2; done
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
for _ in $(seq "$R"); do
    for i in "${!L[@]}"; do
        eval "${C[$i]} --out $OUT/run >/dev/null"
        python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['wall_time_s'])" "$OUT/run/summary.json" >>"$OUT/t$i"
    done
done
for i in "${!L[@]}"; do
    sort -n "$OUT/t$i" | awk -v l="${L[$i]}" '{a[NR] = $1} END {printf "%-12s min %.1f  q1 %.1f  median %.1f ms (%d runs)\n", l, a[1] * 1000, a[int((NR + 3) / 4)] * 1000, a[int((NR + 1) / 2)] * 1000, NR}'
done
