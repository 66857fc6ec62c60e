#!/usr/bin/env bash
# Publishes the report of a full reproduce as docs/results.md, with the figures it embeds
# copied under docs/results/ and its links rewritten to them:
#   cargo run --release -p needlesteer -- reproduce --out target/results
#   tools/publish-results.sh target/results
# Run it when results change, and commit docs/results.md and docs/results/.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: tools/publish-results.sh REPRODUCE_OUT_DIR}
report="$out/REPORT.md"
if [ ! -f "$report" ]; then
    echo "error: $report not found: run \`needlesteer reproduce --out $out\` first" >&2
    exit 2
fi
if ! sed -n 1,12p "$report" | grep -q '^- mode: full'; then
    echo "error: $report is not a full reproduce (its stamp has no \"mode: full\")" >&2
    exit 2
fi
rm -rf docs/results
mkdir -p docs/results
grep -oE '\]\([^)]+\.png\)' "$report" | sed 's/^](\(.*\))$/\1/' | sort -u | while read -r png; do
    mkdir -p "docs/results/$(dirname "$png")"
    cp "$out/$png" "docs/results/$png"
done
sed -E 's#\]\(([^)]+\.png)\)#](results/\1)#g' "$report" > docs/results.md
echo "wrote docs/results.md and $(find docs/results -name '*.png' | wc -l) figures under docs/results/" >&2
