#!/usr/bin/env bash
# ctest fixture: copies the bend90 case, meshes it with blockMesh, writes OpenFOAM's own cell
# centres and volumes (postProcess, the independent reference for foam2h5's geometry), and exports
# it with foam2h5 to OUT/field.h5.  Usage: make_bend90_case.sh FIXTURE_DIR OUT_DIR FOAM2H5
set -euo pipefail
fixture=$1 out=$2 foam2h5=$3
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
rm -rf "$out"
cp -r "$fixture" "$out"
cd "$out"
blockMesh > log.blockMesh 2>&1 || { tail -20 log.blockMesh; exit 1; }
postProcess -func writeCellCentres -time 0 > log.cellCentres 2>&1 || { tail -20 log.cellCentres; exit 1; }
postProcess -func writeCellVolumes -time 0 > log.cellVolumes 2>&1 || { tail -20 log.cellVolumes; exit 1; }
mkdir -p reference
mv 0/C reference/C
mv 0/V reference/V
rm -f 0/Cx 0/Cy 0/Cz
"$foam2h5" "$out" -o "$out/field.h5"
