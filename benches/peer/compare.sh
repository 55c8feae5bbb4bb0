#!/usr/bin/env bash
# Side-by-side peer benchmark (issue 3): runs Basilisk 2.12.1 (benches/peer/basilisk_attitude_hold.py)
# and our simulator (gnc run scenarios/bench_attitude_cmg.toml, MCAP logging on) back to back,
# N times, alternating, on this machine; prints each run's real-time factor and the ratio.
#
#   bash benches/peer/compare.sh [N]        # N pairs, default 5
#
# Environment: BSK_PYTHON (default /tmp/bskenv/bin/python, a venv with `bsk==2.12.1 numpy`),
# GNC_BIN (default target/release/gnc; built with `cargo build --release` if missing),
# GNC_SCENARIO (default scenarios/bench_attitude_cmg.toml; e.g. a copy with other log
# settings).
# RTF = 5800 s simulated / wall time of the simulation proper: Basilisk's
# `ExecuteSimulation()`; ours `gnc run`'s summary (the run loop, the MCAP log up to its
# fsync'ed footer; not process start-up or scenario parsing). Both also report CPU time:
# Basilisk the process CPU time over `ExecuteSimulation()`, ours the process CPU time of
# the whole `gnc run` (user + sys, both threads, start-up included; from /usr/bin/time).
set -euo pipefail
cd "$(dirname "$0")/../.."
N=${1:-5}
BSK_PYTHON=${BSK_PYTHON:-/tmp/bskenv/bin/python}
GNC_BIN=${GNC_BIN:-target/release/gnc}
SCENARIO=${GNC_SCENARIO:-scenarios/bench_attitude_cmg.toml}
if [[ ! -x $BSK_PYTHON ]]; then
    echo "no Basilisk venv at $BSK_PYTHON: python3 -m venv /tmp/bskenv && /tmp/bskenv/bin/pip install bsk==2.12.1 numpy" >&2
    exit 1
fi
[[ -x $GNC_BIN ]] || cargo build --release --bin gnc
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs); load at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "git: $(git rev-parse --short HEAD 2>/dev/null || echo '?')$(git diff --quiet 2>/dev/null || echo ' (+ local changes)'); scenario: $SCENARIO"
printf '%-4s %12s %10s   %12s %10s %10s   %8s\n' pair "bsk RTF" "bsk CPU s" "gnc RTF" "gnc wall s" "gnc CPU s" ratio
for i in $(seq "$N"); do
    bsk_line=$("$BSK_PYTHON" benches/peer/basilisk_attitude_hold.py --repeat 1 | grep '^run 1:')
    bsk_rtf=$(sed -E 's/.*RTF ([0-9.]+).*/\1/' <<<"$bsk_line")
    bsk_cpu=$(sed -E 's/.*\(CPU ([0-9.]+) s\).*/\1/' <<<"$bsk_line")
    /usr/bin/time -f '%U %S' -o "$OUT/time" "$GNC_BIN" run --quiet "$SCENARIO" --out "$OUT/run" >/dev/null
    read -r gnc_rtf gnc_wall < <(python3 -c "import json,sys; s=json.load(open(sys.argv[1])); print(s['real_time_factor'], s['wall_time_s'])" "$OUT/run/summary.json")
    gnc_cpu=$(awk '{printf "%.3f", $1 + $2}' "$OUT/time")
    ratio=$(python3 -c "print(f'{$gnc_rtf / $bsk_rtf:.1f}')")
    printf '%-4s %12.0f %10.3f   %12.0f %10.4f %10.3f   %7s×\n' "$i" "$bsk_rtf" "$bsk_cpu" "$gnc_rtf" "$gnc_wall" "$gnc_cpu" "$ratio"
    echo "$bsk_rtf $gnc_rtf" >>"$OUT/pairs"
done
python3 - "$OUT/pairs" <<'EOF'
import statistics, sys
pairs = [tuple(map(float, l.split())) for l in open(sys.argv[1])]
bsk = statistics.median(p[0] for p in pairs)
gnc = statistics.median(p[1] for p in pairs)
per_pair = statistics.median(p[1] / p[0] for p in pairs)
print(f"median over {len(pairs)} pair(s): Basilisk RTF {bsk:.0f}, gnc RTF {gnc:.0f}, "
      f"ratio of medians {gnc / bsk:.1f}×, median of per-pair ratios {per_pair:.1f}×")
EOF
