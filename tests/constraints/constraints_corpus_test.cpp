// Every corpus mesh gets a constraint report, and what the report says does not depend on how
// the mesh is numbered or where it stands: relabelling vertices, hexes and corners, rotating,
// translating and mirroring leave every id-free value unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

#include "generators/perturb.h"
#include "generators/relabel.h"
#include "reference/constraints/constraints.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "reference/report/constraints_report.h"
#include "reference/topology/analysable.h"
#include "support/test_meshes.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

std::vector<std::filesystem::path> meshes_in(const std::filesystem::path& dir) { return testing::corpus_meshes(dir); }

// The id-free content of a report: counts and sorted per-entity tuples; sheet values rounded so
// that summation order (which renumbering changes) cannot reorder them.
struct Fingerprint {
  std::vector<std::uint64_t> counts;
  std::vector<std::tuple<std::uint32_t, std::size_t, std::uint32_t, std::size_t>> surfaces;
  std::vector<std::tuple<std::size_t, std::size_t, std::uint32_t, bool, bool>> curves;
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, bool>> vertices;
  std::vector<std::vector<long long>> sheets;
  bool operator==(const Fingerprint&) const = default;
};

long long rounded(double v) { return std::llround(v * 1e6); }

Fingerprint fingerprint(const ConstraintReport& r) {
  Fingerprint f;
  f.counts = {r.features.surface_count, r.features.curves.chains.size(), r.features.vertices.size(),
              r.surfaces_multi_sheet(), r.surfaces_satisfied(),          r.curves_satisfied(),
              r.vertices_satisfied(),   r.hex_doublets.size(),           r.face_doublets.size(),
              r.near_doublets.size()};
  for (const SurfaceCapture& s : r.surfaces) {
    f.surfaces.emplace_back(s.faces, s.sheets.size(), s.patches, s.transition_hexes.size());
  }
  for (std::size_t c = 0; c < r.curves.size(); ++c) {
    const CurveCapture& k = r.curves[c];
    f.curves.emplace_back(r.features.curves.edges[c].size(), k.chords.size(), k.uncaptured_edges, k.consecutive,
                          r.features.curves.chains[c].closed);
  }
  for (const VertexCapture& v : r.vertices) f.vertices.emplace_back(v.curves, v.centroids, v.sheet_triples, v.node);
  for (const SheetQuality& q : r.sheets) {
    std::vector<long long> row{q.hexes, q.slots, q.edges, q.regular_edges};
    for (const Stats* s : {&q.orthogonality, &q.curvature, &q.keystone, &q.density}) {
      row.push_back(static_cast<long long>(s->count));
      row.push_back(rounded(s->min) / 100);  // 1e-4 resolution
      row.push_back(rounded(s->max) / 100);
    }
    f.sheets.push_back(row);
  }
  std::sort(f.surfaces.begin(), f.surfaces.end());
  std::sort(f.curves.begin(), f.curves.end());
  std::sort(f.vertices.begin(), f.vertices.end());
  std::sort(f.sheets.begin(), f.sheets.end());
  return f;
}

// Rotation about the axis (1, 2, 2)/3 by 0.7 radians (Rodrigues), then a translation.
HexMesh moved(HexMesh m) {
  const double k[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3}, c = std::cos(0.7), s = std::sin(0.7);
  for (std::size_t i = 0; i < m.coords.size(); i += 3) {
    const double p[3] = {m.coords[i], m.coords[i + 1], m.coords[i + 2]};
    const double kp = k[0] * p[0] + k[1] * p[1] + k[2] * p[2];
    const double kxp[3] = {k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0]};
    const double t[3] = {10, -3, 7};
    for (int d = 0; d < 3; ++d) m.coords[i + d] = p[d] * c + kxp[d] * s + k[d] * kp * (1 - c) + t[d];
  }
  return m;
}

struct Result {
  bool analysed = false;
  Fingerprint print;
};

Result report_for(const HexMesh& mesh) {
  const Topology topo = Topology::build(mesh);
  try {
    require_analysable(mesh, topo);
  } catch (const InvalidMeshError&) {
    return {};
  }
  const FineDual dual = FineDual::build(topo);
  const ConstraintReport r = measure_constraints(mesh, topo, dual);
  const nlohmann::json j = constraints_to_json(topo, r);
  EXPECT_EQ(j["surfaces"], r.features.surface_count);
  EXPECT_EQ(j["sheets"].size(), dual.sheet_count());
  EXPECT_FALSE(j.dump().find("NaN") != std::string::npos);
  // Every surface is captured by at least one sheet; every vertex has a centroid.
  for (const SurfaceCapture& s : r.surfaces) EXPECT_GE(s.sheets.size(), 1u);
  for (const VertexCapture& v : r.vertices) EXPECT_GE(v.centroids, 1u);
  return {true, fingerprint(r)};
}

TEST(ConstraintsCorpus, ShippedMeshesReportAndAreInvariant) {
  const auto meshes = meshes_in(testing::shipped_corpus());
  ASSERT_GE(meshes.size(), 10u);
  std::size_t analysed = 0;
  for (const auto& path : meshes) {
    SCOPED_TRACE(path.string());
    const HexMesh mesh = read_mesh(path).mesh;
    const Result base = report_for(mesh);
    if (!base.analysed) continue;
    ++analysed;
    const Result relabelled = report_for(relabel(mesh, 7));
    const Result rigid = report_for(moved(mesh));
    const Result mirrored = report_for(mirror(mesh, 1));
    EXPECT_TRUE(relabelled.print == base.print) << "relabel";
    EXPECT_TRUE(rigid.print == base.print) << "rotation + translation";
    EXPECT_TRUE(mirrored.print == base.print) << "mirror";
  }
  // bunny_hex and fertility3_hex carry non-manifold edges (docs/definitions.md).
  EXPECT_EQ(analysed, meshes.size() - 2);
}

TEST(ConstraintsCorpus, SharedMeshesReport) {
  if (!testing::shared_corpus_present()) {
    GTEST_SKIP() << "shared corpus absent (" << testing::shared_corpus() << "): only the shipped corpus was checked";
  }
  std::size_t analysed = 0;
  for (const auto& path : meshes_in(testing::shared_corpus())) {
    SCOPED_TRACE(path.string());
    analysed += report_for(read_mesh(path).mesh).analysed;
  }
  EXPECT_GE(analysed, 55u);
}

}  // namespace
}  // namespace hexproof
