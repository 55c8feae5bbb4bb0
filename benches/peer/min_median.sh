#!/usr/bin/env bash
# Minimum and median wall time of N runs of the peer benchmark with one `gnc` binary, as
# reported in `summary.json` (the run loop plus the MCAP log up to its fsync'ed footer).
# Alternate two binaries with it to compare them in the same minutes on this noisy VM:
#
#   bash benches/peer/min_median.sh BIN [N] [--no-log]
#
# --no-log runs a copy of scenarios/bench_attitude_cmg.toml with `log_topics = []`;
# GNC_SCENARIO overrides the scenario file.
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${1:?usage: min_median.sh BIN [N] [--no-log]}
N=${2:-11}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
SCENARIO=${GNC_SCENARIO:-scenarios/bench_attitude_cmg.toml}
if [[ ${3:-} == --no-log ]]; then
    sed 's/^log_topics = .*/log_topics = []/' "$SCENARIO" >"$OUT/no_log.toml"
    SCENARIO=$OUT/no_log.toml
fi
for _ in $(seq "$N"); do
    "$BIN" run --quiet "$SCENARIO" --out "$OUT/run" >/dev/null
    python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['wall_time_s'])" "$OUT/run/summary.json"
done | sort -n | awk '{a[NR] = $1} END {printf "min %.1f ms  median %.1f ms  (%d runs)\n", a[1] * 1000, a[int((NR + 1) / 2)] * 1000, NR}'
