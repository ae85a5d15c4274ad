#!/usr/bin/env bash
# ctest fixture: copies the bend90 case, meshes it with blockMesh, writes OpenFOAM's own cell
# centres and volumes (postProcess, the independent reference for foam2h5's geometry), and exports
# it with foam2h5 to OUT/field.h5.  Usage: make_bend90_case.sh FIXTURE_DIR OUT_DIR FOAM2H5
# Up to date (field.h5 newer than the fixture, this script and foam2h5): nothing to do, so that
# test runs sharing a build tree do not pull the case from under each other. Otherwise it is
# built in a scratch directory and moved into place.
set -euo pipefail
fixture=$1 out=$2 foam2h5=$3
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
if [ -f "$out/field.h5" ] && [ -z "$(find "$fixture" "$0" "$foam2h5" -newer "$out/field.h5" -print -quit)" ]; then
  echo "bend90 case up to date: $out"
  exit 0
fi
tmp="$out.tmp.$$"
rm -rf "$tmp"
cp -r "$fixture" "$tmp"
cd "$tmp"
blockMesh > log.blockMesh 2>&1 || { tail -20 log.blockMesh; exit 1; }
postProcess -func writeCellCentres -time 0 > log.cellCentres 2>&1 || { tail -20 log.cellCentres; exit 1; }
postProcess -func writeCellVolumes -time 0 > log.cellVolumes 2>&1 || { tail -20 log.cellVolumes; exit 1; }
mkdir -p reference
mv 0/C reference/C
mv 0/V reference/V
rm -f 0/Cx 0/Cy 0/Cz
cd ..
rm -rf "$out"
mv "$tmp" "$out"
"$foam2h5" "$out" -o "$out/field.h5.part"
mv "$out/field.h5.part" "$out/field.h5"
