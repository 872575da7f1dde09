#include "properties/mesh_shrink.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <string>

#include "reference/mesh/errors.h"
#include "reference/topology/analysable.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

using namespace hexproof::validators;

namespace hexproof::properties {
namespace {

bool connected_through_faces(const Topology& topo) {
  const std::size_t n = topo.hex_count();
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  const auto root = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::size_t groups = n;
  for (std::uint32_t f = 0; f < topo.face_count(); ++f) {
    const auto hf = topo.face_halffaces(FaceId(f));
    for (std::size_t i = 1; i < hf.size(); ++i) {
      const std::uint32_t a = root(hf[0].hex().value), b = root(hf[i].hex().value);
      if (a != b) {
        parent[a] = b;
        --groups;
      }
    }
  }
  return groups == 1;
}

std::set<std::string> failed_checks(const HexMesh& mesh, const Topology& topo) {
  std::set<std::string> out;
  for (const CheckResult& c : validate(mesh, topo).checks)
    if (c.failed()) out.insert(c.name);
  return out;
}

bool analysable(const HexMesh& mesh, const Topology& topo) {
  try {
    require_analysable(mesh, topo);
    return true;
  } catch (const InvalidMeshError&) {
    return false;
  }
}

// What the original mesh already had wrong, computed once.
struct Baseline {
  std::set<std::string> failed;
  bool analysable = true;
  explicit Baseline(const HexMesh& original) {
    const Topology topo = Topology::build(original);
    failed = failed_checks(original, topo);
    analysable = hexproof::properties::analysable(original, topo);
  }
};

bool fair(const HexMesh& mesh, const Baseline& before) {
  if (mesh.hex_count() == 0) return false;
  const Topology topo = Topology::build(mesh);
  if (!connected_through_faces(topo)) return false;
  for (const std::string& c : failed_checks(mesh, topo))
    if (!before.failed.count(c)) return false;
  return analysable(mesh, topo) || !before.analysable;
}

}  // namespace

HexMesh sub_mesh(const HexMesh& mesh, const std::vector<std::uint8_t>& keep) {
  constexpr std::uint32_t kUnused = 0xFFFFFFFFu;
  std::vector<std::uint32_t> new_id(mesh.vertex_count(), kUnused);
  for (std::size_t h = 0; h < mesh.hex_count(); ++h)
    if (keep[h])
      for (std::uint32_t v : mesh.hex(HexId(static_cast<std::uint32_t>(h)))) new_id[v] = 0;
  HexMesh out;
  for (std::size_t v = 0; v < new_id.size(); ++v) {
    if (new_id[v] == kUnused) continue;
    new_id[v] = static_cast<std::uint32_t>(out.vertex_count());
    out.add_vertex(mesh.coords[3 * v], mesh.coords[3 * v + 1], mesh.coords[3 * v + 2]);
  }
  for (std::size_t h = 0; h < mesh.hex_count(); ++h) {
    if (!keep[h]) continue;
    for (std::uint32_t v : mesh.hex(HexId(static_cast<std::uint32_t>(h)))) out.hex_vertices.push_back(new_id[v]);
  }
  return out;
}

bool fair_sub_mesh(const HexMesh& mesh, const HexMesh& original) { return fair(mesh, Baseline(original)); }

HexShrinkResult shrink_hexes(const HexMesh& mesh, const std::function<bool(const HexMesh&)>& still_fails,
                             std::size_t max_runs) {
  HexShrinkResult r;
  r.mesh = mesh;
  const Baseline before(mesh);
  std::size_t chunk = mesh.hex_count() / 2;
  while (chunk >= 1 && r.runs < max_runs) {
    bool progressed = false;
    for (std::size_t start = 0; start < r.mesh.hex_count() && r.runs < max_runs;) {
      std::vector<std::uint8_t> keep(r.mesh.hex_count(), 1);
      for (std::size_t h = start; h < std::min(start + chunk, keep.size()); ++h) keep[h] = 0;
      HexMesh candidate = sub_mesh(r.mesh, keep);
      if (fair(candidate, before)) {
        ++r.runs;
        if (still_fails(candidate)) {
          r.dropped += r.mesh.hex_count() - candidate.hex_count();
          r.mesh = std::move(candidate);
          progressed = true;
          continue;  // the next chunk now starts at `start`
        }
      }
      start += chunk;
    }
    if (!progressed) chunk /= 2;
    chunk = std::min(chunk, std::max<std::size_t>(1, r.mesh.hex_count() / 2));
  }
  return r;
}

}  // namespace hexproof::properties
