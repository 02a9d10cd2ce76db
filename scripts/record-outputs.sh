#!/bin/sh
# Records what the artifact computes into DIR, so that a refactor can be checked byte for byte:
#   scripts/record-outputs.sh build before   # ... change the code, rebuild ...
#   scripts/record-outputs.sh build after && scripts/compare-outputs.py before after
# Every figure's datasets (the paper's at full resolution, the extras at their CI profile) and
# the JSON of the commands that print it. Wall-clock fields differ run to run; the comparison
# ignores them.
set -eu
BUILD=${1:?usage: record-outputs.sh BUILD_DIR OUT_DIR}
OUT=${2:?usage: record-outputs.sh BUILD_DIR OUT_DIR}
KW="$BUILD/bin/kneewalk"
mkdir -p "$OUT/data" "$OUT/cli"
for spec in paper/specs/*.toml; do
  "$KW" figure-data "$(basename "$spec" .toml)" -o "$OUT/data" -q >/dev/null
done
for spec in paper/extra/*.toml; do
  "$KW" figure-data "$(basename "$spec" .toml)" --ci -o "$OUT/data" -q >/dev/null
done
"$KW" fixed-point --json -o "$OUT/cli/fixed-point.json"
"$KW" fixed-point --json --sensitivities -o "$OUT/cli/fixed-point-sensitivities.json"
"$KW" fixed-point --json --dfc-gain 2 --am 1.5 --scuffing ignored -o "$OUT/cli/fixed-point-dfc.json"
"$KW" simulate --steps 4 -o "$OUT/cli/simulate.csv" >/dev/null
"$KW" sweep --param Am --from 1.1 --to 1.3 --step 0.05 -o "$OUT/cli/sweep.csv" -q >/dev/null
"$KW" basin a --res 11 -o "$OUT/cli/basin.csv" -q >/dev/null
"$KW" optimize --starts 1 --fix Tset --json -q -o "$OUT/cli/optimize.json"
"$KW" gsn --json -o "$OUT/cli/gsn.json"
"$KW" mfpt --sigma 0.01 --walks 20 --cap 200 -o "$OUT/cli/mfpt.csv" -q >/dev/null
