// ParaView files of the structure (`hexproof analyze --out DIR`):
//   base_complex.vtu   the hexes, with cell arrays `component` and `singular_edge_count`
//   singularities.vtu  one polyline per singular curve, with `valence`, `curve`, `boundary`
//   matrix.svg, main_matrix.svg  the matrix view of all sheets and of the main sheets
#pragma once

#include <filesystem>

#include "reference/base_complex/base_complex.h"
#include "reference/sheets/sheet_decomposition.h"
#include "reference/singularity/singularity_graph.h"
#include "reference/topology/topology.h"

namespace hexproof {

void write_structure_files(const HexMesh& mesh, const Topology& topo, const SingularityGraph& sing,
                           const BaseComplex& bc, const std::filesystem::path& dir);
void write_matrix_files(const SheetDecomposition& sheets, const std::filesystem::path& dir);

}  // namespace hexproof
