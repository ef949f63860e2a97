#!/bin/sh
# make demo: certify a bundled mesh and show the three kinds of answer.
HV=${1:-build/hovalid}
M=tests/data/disk-tri10-perturbed.msh
CSV=build/demo.csv
echo "\$ $HV --elements=$CSV $M"
"$HV" --elements="$CSV" "$M"
echo "(exit status $?: 1 means some element is invalid)"
echo
echo "Valid elements proved by the sufficient test (all control coefficients > 0):"
awk -F, 'NR > 1 && $3 == "valid" && $8 == 1' "$CSV" | head -3
echo "Valid elements that needed de Casteljau subdivision (column 8: sub-domains):"
awk -F, 'NR > 1 && $3 == "valid" && $8 > 1' "$CSV" | head -3
echo "Invalid elements, with the witness (reference point : physical point) where J <= 0:"
awk -F, 'NR > 1 && $3 == "invalid"' "$CSV" | head -3
echo
echo "Columns: $(head -1 "$CSV")"
