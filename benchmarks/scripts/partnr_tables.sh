#!/usr/bin/env bash
# Regenerates every table of docs/results.md: runs each PARTNR configuration into
# benchmarks/results/partnr/NAME/ (episodes.csv, table.md, success.png, stamp.txt), the
# decision-error sweeps, the hardware trials into benchmarks/results/trials/NAME/, then pastes
# the tables into docs/results.md (benchmarks/scripts/partnr_update_results.py).
#   WORKERS=2 bash benchmarks/scripts/partnr_tables.sh
# WORKERS (default 2) sets --workers; PYTHON the interpreter that has fleet installed (make install:
# .venv/bin/python). Everything runs under nice -n 19 (the machine is shared).
set -euo pipefail
cd "$(dirname "$0")/../.."
ALL=fleet,fleet-milp,fleet-auction,fleet-milp-uniform,fleet-base,decentralized,centralized
ROUGH=benchmarks/data/scenarios/partnr_rough.yaml
W=${WORKERS:-2}
PYTHON=${PYTHON:-python}
fleet() { nice -n 19 "$PYTHON" -m fleet "$@"; }
cpu() { awk -v hz="$(getconf CLK_TCK)" '{ printf "%.0f", ($16 + $17) / hz }' "/proc/$$/stat"; }  # CPU s of finished children
timed() {  # NAME COMMAND...: runs it, appends its wall and CPU time and the load before it to runtime.txt
  local name=$1; shift
  local t0=$SECONDS c0 load; c0=$(cpu); load=$(cut -d' ' -f1-3 /proc/loadavg)
  echo "== $name (load $load)"
  "$@" | tail -n 3
  echo "$name: $((SECONDS - t0)) s wall, $(( $(cpu) - c0 )) s CPU, workers $W, load before $load" | tee -a benchmarks/results/partnr/runtime.txt
}
run() { local out=$1; shift; timed "$out" fleet bench partnr "$@" --workers "$W" --out "benchmarks/results/partnr/$out"; }
mkdir -p benchmarks/results/partnr benchmarks/results/trials
: > benchmarks/results/partnr/runtime.txt
T0=$SECONDS  # CPU seconds are those of the finished children: on a shared machine wall time grows with the load, CPU time does not
run final         --episodes benchmarks/data/partnr_final/episodes.jsonl --methods $ALL
run final-rough   --episodes benchmarks/data/partnr_final/episodes.jsonl --methods $ALL --scenario $ROUGH
run final2        --episodes benchmarks/data/partnr_final2/episodes.jsonl --methods $ALL
run final2-rough  --episodes benchmarks/data/partnr_final2/episodes.jsonl --methods $ALL --scenario $ROUGH
run fresh3        --episodes benchmarks/data/partnr_fresh3/episodes.jsonl --methods $ALL
run fresh3-rough  --episodes benchmarks/data/partnr_fresh3/episodes.jsonl --methods $ALL --scenario $ROUGH
run gen300        --n 300 --agents 2 --methods $ALL
run gen300-rough  --n 300 --agents 2 --methods $ALL --scenario $ROUGH
run gen300-3ag    --n 300 --agents 3 --methods $ALL
run gen300-noise  --n 300 --agents 2 --methods $ALL --noise drop_edge=0.1,wrong_capability=0.1,duration_sigma=0.3
run dev           --episodes benchmarks/data/partnr_dev/episodes.jsonl --methods $ALL
run dev-rough     --episodes benchmarks/data/partnr_dev/episodes.jsonl --methods $ALL --scenario $ROUGH
run fresh         --episodes benchmarks/data/partnr_fresh/episodes.jsonl --methods $ALL
run fresh2        --episodes benchmarks/data/partnr_fresh2/episodes.jsonl --methods $ALL
# the LLM decision-error sweep (ε in 0.05, 0.1, 0.2 run here, ε = 0 is the plain run; emulated errors, not a measured LLM)
sweep() { local out=$1; shift; timed "$out" nice -n 19 "$PYTHON" benchmarks/scripts/partnr_sweep.py "$@" --eps 0,0.05,0.1,0.2 --workers "$W" --out "benchmarks/results/partnr/$out"; }
sweep sweep-gen300 --n 300 --agents 2 --plain benchmarks/results/partnr/gen300/episodes.csv
sweep sweep-dev    --episodes benchmarks/data/partnr_dev/episodes.jsonl --plain benchmarks/results/partnr/dev/episodes.csv
# the paper's hardware trials, timing noise only and with drawn disturbances
timed trials          fleet bench trials --seeds 50 --workers "$W" --out benchmarks/results/trials/nominal
timed trials-disturbed fleet bench trials --seeds 50 --disturbed --workers "$W" --out benchmarks/results/trials/disturbed
echo "total: $((SECONDS - T0)) s wall, $(cpu) s CPU, workers $W" | tee -a benchmarks/results/partnr/runtime.txt
nice -n 19 "$PYTHON" benchmarks/scripts/partnr_update_results.py
