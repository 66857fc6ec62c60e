#!/usr/bin/env bash
# Instructions per controller iteration, counted by callgrind (exact and repeatable).
#
#   (callgrind total of `steer --targets F --json` − total of the `helix` baseline)
#   ÷ Σ over targets of (iterations + 1)
#
# The baseline run pays the process start-up, argument parsing and output the steer run
# also pays, so the difference is the controller and the rigid plant. Usage:
#   bench/instructions.sh [TARGETS.csv] [extra steer flags…]   (after `cargo build --release`)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=target/release/needlesteer
targets=${1:-bench/region-r-12.csv}
shift || true
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
count() { # total instructions of one run, from callgrind's summary line
    valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.out" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
    grep -E '^summary:|^totals:' "$tmp/cg.out" | head -1 | awk '{print $2}'
}
base=$(count "$bin" helix --twist 1 --distance 1 --json)
total=$(count "$bin" steer --targets "$targets" --json "$@")
python3 - "$tmp/stdout" "$base" "$total" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
base, total = int(sys.argv[2]), int(sys.argv[3])
iters = sum(r["iterations"] + 1 for r in rows)
mean = sum(r["final_error_pct_r"] for r in rows) / len(rows)
print(json.dumps({"targets": len(rows), "iterations_plus_one": iters,
                  "instructions_total": total, "instructions_baseline": base,
                  "instructions_per_iteration": round((total - base) / iters),
                  "mean_error_pct_r": mean,
                  "terminations": sorted({r["termination"] for r in rows})}))
PY
