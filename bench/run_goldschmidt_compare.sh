#!/bin/bash
# Peer benchmark: OpenFOAM's DPMFoam on its own "Goldschmidt" tutorial (24,750 parcels of 2.5 mm,
# 5400 cells, collisions resolved) against demFoam on the same bed (tutorials/coupled/
# fluidisedBed: same grains, mesh, air, Young's modulus and fluid step 2e-5 s), both for SIM
# simulated seconds from the same start, in the same run. Prints wall seconds per simulated
# second and the ratio.
#
# The same time steps: DPMFoam sub-cycles its collisions adaptively (PairSpringSliderDashpot::
# nSubCycles: the Hertz collision time at the fastest grain's speed over collisionResolutionSteps
# = 12), and its log says how many sub-cycles each fluid step took ("N move-collide
# subCycles"). demFoam's DEM then takes the largest N of that log per fluid step (STEPS=
# overrides it, e.g. STEPS=12 for twelve DEM steps per fluid step whatever DPMFoam took). The
# fluid's linear solvers and tolerances are DPMFoam's too (GAMG for p, 1e-6; U 1e-5), where the
# tutorial solves tighter. demFoam caches grad(U) and grad(p) and takes the tutorial's
# uncorrected laplacians; DPMFoam runs as shipped (no cache, "corrected" on the same orthogonal
# mesh: run with both settings, it took the same time, docs/PERFORMANCE.md).
#
#   bench/run_goldschmidt_compare.sh [SIM=0.005]      (DEMFOAM=build/coupling/demFoam)
#
# A/B mode, two builds of demFoam on the same bed: DEMFOAM_B=<other demFoam> runs the demFoam
# part REPEAT times (default 3) for each, alternating DEMFOAM, DEMFOAM_B, ..., prints the
# fastest of each and whether their coupling.dat are the same to the bit. With STEPS given,
# SKIP_DPM=1 leaves DPMFoam out.
set -eo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sim=${1:-0.005}
demfoam=${DEMFOAM:-$root/build/coupling/demFoam}
src=/usr/share/doc/openfoam-examples/examples/lagrangian/DPMFoam/Goldschmidt
[ -d "$src" ] || { echo "needs Debian's openfoam-examples ($src)"; exit 1; }
[ -x "$demfoam" ] || { echo "no demFoam at $demfoam"; exit 1; }
export WM_PROJECT_DIR=/usr/share/openfoam
work=$(mktemp -d /tmp/goldschmidt.XXXX)

# DPMFoam, its tutorial as shipped but for the end time
cp -r "$src" "$work/dpm"
cd "$work/dpm"
gunzip -f constant/kinematicCloudPositions.gz
sed -i "s/^endTime .*/endTime         $sim;/; s/^writeInterval .*/writeInterval   $sim;/" system/controlDict
if [ "${SKIP_DPM:-0}" = 1 ]; then
    [ -n "${STEPS:-}" ] || { echo "SKIP_DPM=1 needs STEPS (DEM steps per fluid step)"; exit 1; }
    : > log.DPMFoam
    dpm=0
else
    blockMesh > log.blockMesh 2>&1
    t0=$(date +%s.%N)
    DPMFoam > log.DPMFoam 2>&1
    t1=$(date +%s.%N)
    dpm=$(echo "($t1 - $t0) / $sim" | bc -l)
fi

# demFoam, the same bed and steps
cp -r "$root/tutorials/coupled/fluidisedBed" "$work/dem"
cd "$work/dem"
rm -rf postProcessing particles restart constant/polyMesh 0.* [1-9]*
bash makeGrains.sh constant/grains.txt > /dev/null
sed -i "s/^endTime .*/endTime         $sim;/; s/^writeInterval .*/writeInterval   $sim;/; s/^deltaT .*/deltaT          2e-5;/" system/controlDict
subCycles=$(awk '/move-collide subCycles/ {if ($1 > m) m = $1} END {print m}' "$work/dpm/log.DPMFoam")
steps=${STEPS:-$subCycles}
demDt=$(python3 -c "print(2e-5 / $steps)")
sed -i "s/^  stepsPerCollision: 15/  timeStep: $demDt   # $steps DEM steps per fluid step of 2e-5 s/" dem.yaml
cat > system/fvSolution <<'EOF_SOLUTION'
FoamFile { version 2.0; format ascii; class dictionary; location "system"; object fvSolution; }
// the linear solvers and tolerances of DPMFoam's Goldschmidt tutorial
solvers
{
    p      { solver GAMG; smoother GaussSeidel; tolerance 1e-06; relTol 0.01; }
    pFinal { solver GAMG; smoother GaussSeidel; tolerance 1e-06; relTol 0; }
    U      { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-05; relTol 0.1; }
    UFinal { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-05; relTol 0; }
}
cache { grad(U); grad(p); }
PIMPLE { nOuterCorrectors 1; nCorrectors 2; momentumPredictor yes; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
EOF_SOLUTION
sed -i "s/particles: {interval: [0-9.e-]*}/particles: {interval: 1}/" dem.yaml
# DPMFoam's parcels carry no orientation; neither do the spheres here
printf '\nintegration: {sphereOrientation: false}\n' >> dem.yaml
blockMesh > log.blockMesh 2>&1
if [ -n "${DEMFOAM_B:-}" ]; then
    for ((r = 1; r <= ${REPEAT:-3}; ++r)); do
        for exe in "$demfoam" "$DEMFOAM_B"; do
            tag=$([ "$exe" = "$demfoam" ] && echo A || echo B)
            rm -rf "$work/dem.$tag.$r" && cp -r "$work/dem" "$work/dem.$tag.$r" && cd "$work/dem.$tag.$r"
            t0=$(date +%s.%N)
            "$exe" > log.demFoam 2>&1
            t1=$(date +%s.%N)
            echo "$tag $r $(echo "($t1 - $t0) / $sim" | bc -l)" | tee -a "$work/ab.txt"
        done
    done
    same=$(cmp -s "$work"/dem.A.1/postProcessing/coupling/0/coupling.dat \
               "$work"/dem.B.1/postProcessing/coupling/0/coupling.dat && echo yes || echo no)
    awk -v same="$same" '{if (!($1 in b) || $3 < b[$1]) b[$1] = $3}
        END {printf "  A %s: %.0f s/s, B %s: %.0f s/s, B/A %.4f (fastest of each); coupling.dat identical: %s\n",
             A, b["A"], B, b["B"], b["B"] / b["A"], same}' A="$demfoam" B="$DEMFOAM_B" "$work/ab.txt"
    exit 0
fi
t0=$(date +%s.%N)
"$demfoam" > log.demFoam 2>&1
t1=$(date +%s.%N)
dem=$(echo "($t1 - $t0) / $sim" | bc -l)

printf "Goldschmidt bed, %s s simulated (%s)\n" "$sim" "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
printf "  DPMFoam  %10.0f s per simulated second (collision sub-cycles per fluid step: %s)\n" "$dpm" \
    "$(awk '/move-collide subCycles/ {n[$1]++} END {for (k in n) printf "%s x%d ", k, n[k]}' "$work/dpm/log.DPMFoam")"
printf "  demFoam DEM step %s s (%s per fluid step)\n" "$demDt" "$steps"
printf "  demFoam  %10.0f s per simulated second (%s)\n" "$dem" "$(grep -m1 '^Particles' log.demFoam | xargs)"
printf "  ratio    %10.1f x\n" "$(echo "$dpm / $dem" | bc -l)"
echo "  runs in $work"
