#!/bin/bash
# Writes the start positions of DPMFoam's Goldschmidt tutorial (openfoam-examples) as a DEMFoam
# particle file, x y z diameter (2.5 mm): makeGrains.sh OUT.txt
set -eo pipefail
src=/usr/share/doc/openfoam-examples/examples/lagrangian/DPMFoam/Goldschmidt/constant/kinematicCloudPositions.gz
[ -f "$src" ] || { echo "makeGrains.sh: $src missing (apt-get install openfoam-examples)"; exit 1; }
zcat "$src" | awk 'BEGIN {print "# DPMFoam Goldschmidt start positions: x y z diameter"}
    /^\(.*\)$/ { gsub(/[()]/, ""); if (NF == 3) print $1, $2, $3, 0.0025 }' > "$1.tmp"
mv "$1.tmp" "$1"
echo "makeGrains.sh: $(grep -vc '^#' "$1") grains -> $1"
