#!/bin/sh
# A hex mesher made of Debian's Gmsh, for `hexproof fuzz --input surface`:
#   tools/gmsh_hex_mesher.sh IN.stl OUT.mesh
# Gmsh closes the triangle surface into a volume, meshes it with tets and splits every tet into
# four hexes (Mesh.SubdivisionAlgorithm = 2, all-hex), then writes a Medit file.
set -eu
in=$1
out=$2
geo=$(mktemp /tmp/gmsh-hex-XXXXXX.geo)
trap 'rm -f "$geo"' EXIT
cat > "$geo" <<GEO
Merge "$in";
Surface Loop(1) = Surface{:};
Volume(1) = {1};
Physical Volume(1) = {1};
Mesh.SubdivisionAlgorithm = 2;
GEO
exec gmsh -3 -nopopup -format mesh -o "$out" "$geo"
