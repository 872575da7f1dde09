#include "properties/mesh_recipe.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "generators/dice.h"
#include "generators/extrude.h"
#include "generators/grid.h"
#include "generators/octree.h"
#include "generators/perturb.h"
#include "generators/pillow.h"
#include "generators/relabel.h"
#include "generators/revolve.h"
#include "generators/surfaces.h"
#include "generators/tetgen_tetsplit.h"
#include "reference/dual/fine_dual.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

using namespace hexproof::validators;

using namespace hexproof::generators;

namespace hexproof::properties {

std::vector<std::uint8_t> hex_ball(const Topology& topo, std::uint32_t start, std::uint32_t radius) {
  std::vector<std::uint8_t> in(topo.hex_count(), 0);
  std::vector<std::uint32_t> frontier = {start}, next;
  in[start] = 1;
  for (std::uint32_t step = 0; step < radius; ++step) {
    next.clear();
    for (std::uint32_t h : frontier) {
      for (int f = 0; f < 6; ++f) {
        for (HalfFace hf : topo.face_halffaces(topo.hex_face(HexId(h), f))) {
          if (!in[hf.hex().value]) {
            in[hf.hex().value] = 1;
            next.push_back(hf.hex().value);
          }
        }
      }
    }
    frontier.swap(next);
  }
  return in;
}

namespace {

constexpr int kFaceSteps[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

const char* shape_name(TetShape s) {
  switch (s) {
    case TetShape::kSphere:
      return "sphere";
    case TetShape::kEllipsoid:
      return "ellipsoid";
    case TetShape::kTorus:
      return "torus";
    case TetShape::kBoxHole:
      return "box-hole";
  }
  return "?";
}

// " x,y,z; x,y,z" (empty for no voxel).
std::string voxel_list(const std::vector<Voxel>& voxels) {
  std::string s;
  for (const Voxel& v : voxels) {
    s += " ";
    s += std::to_string(v[0]);
    s += ",";
    s += std::to_string(v[1]);
    s += ",";
    s += std::to_string(v[2]);
    s += ";";
  }
  if (!s.empty()) s.pop_back();
  return s;
}

bool mesh_valid(const HexMesh& m) {
  const Topology topo = Topology::build(m);
  if (!topo.is_manifold()) return false;
  return validate(m, topo).valid();
}

TriangleSurface surface_of(const MeshRecipe& r) {
  const int level = static_cast<int>(std::min<std::uint32_t>(r.level, 1));
  switch (r.shape) {
    case TetShape::kSphere:
      return sphere_surface(level);
    case TetShape::kEllipsoid:
      return ellipsoid_surface(1.6, 1.0, 0.7, level);
    case TetShape::kTorus:
      return torus_surface(2.0, 0.75, 8 + 4 * level, 4 + 2 * level);
    case TetShape::kBoxHole:
      return box_hole_surface();
  }
  throw std::invalid_argument("unknown tet-split shape");
}

HexMesh build_base(const MeshRecipe& r) {
  switch (r.base) {
    case BaseKind::kGrid:
      return make_grid(r.size[0], r.size[1], r.size[2]);
    case BaseKind::kPolycube:
      return make_polycube(r.voxels, r.subdivisions);
    case BaseKind::kTetsplit: {
      TetgenOptions o;
      o.max_radius_edge = r.quality ? 1.414 : 0.0;
      return tetsplit(surface_of(r), o);
    }
    case BaseKind::kRevolve:
      return revolve_square(r.size[0], r.size[1], r.size[2]);
    case BaseKind::kFan:
      return extrude(polygon_fan(r.size[0]), r.size[1]);
    case BaseKind::kOctree: {
      OctreeBox box;
      box.cells = {r.size[0], r.size[1], r.size[2]};
      const auto refined = [&](const std::array<double, 3>& lo, const std::array<double, 3>&, std::uint32_t) {
        const Voxel cell{static_cast<std::int32_t>(lo[0]), static_cast<std::int32_t>(lo[1]),
                         static_cast<std::int32_t>(lo[2])};
        return std::find(r.voxels.begin(), r.voxels.end(), cell) != r.voxels.end();
      };
      return octree_mesh(box, 1, refined).mesh;
    }
  }
  throw std::invalid_argument("unknown base kind");
}

// Hexes within `radius` face steps of `start`.
std::vector<std::uint8_t> face_ball(const HexMesh& m, std::uint32_t start, std::uint32_t radius) {
  return hex_ball(Topology::build(m), start, radius);
}

HexMesh apply(const HexMesh& m, const MeshOp& op) {
  const auto nh = static_cast<std::uint64_t>(m.hex_count());
  switch (op.kind) {
    case OpKind::kPillowAll:
      return pad(m);
    case OpKind::kPillowSubset: {
      const auto shrink = face_ball(m, static_cast<std::uint32_t>(op.seed % nh), op.k);
      PillowOptions o;
      o.boundary_quads = true;
      return pillow(m, shrink, o);
    }
    case OpKind::kDice: {
      const Topology topo = Topology::build(m);
      const FineDual dual = FineDual::build(topo);
      std::vector<std::uint8_t> flags(dual.sheet_count(), 0);
      flags[dual.sheet_of_slot(HexId(static_cast<std::uint32_t>(op.seed % nh)), static_cast<int>(op.seed / nh % 3))] =
          1;
      return dice(m, std::max<std::uint32_t>(op.k, 2), flags);
    }
    case OpKind::kRelabel:
      return relabel(m, op.seed);
    case OpKind::kPerturb:
      return perturb(m, 0.2, op.seed);
    case OpKind::kMirror:
      return mirror(m, static_cast<int>(op.k % 3));
  }
  return m;
}

std::uint64_t op_weight(const MeshOp& op) { return 1000 + op.k + (op.seed != 0 ? 1 : 0); }

std::uint32_t scaled(SplitMix64& rng, std::uint32_t lo, std::uint32_t hi, double scale) {
  const auto top = lo + static_cast<std::uint32_t>(std::lround(scale * (hi - lo)));
  return lo + static_cast<std::uint32_t>(rng.below(top - lo + 1));
}

}  // namespace

bool MeshRecipe::operator==(const MeshRecipe& o) const {
  return base == o.base && std::equal(size, size + 3, o.size) && voxels == o.voxels && subdivisions == o.subdivisions &&
         shape == o.shape && level == o.level && quality == o.quality && ops == o.ops;
}

std::string describe(const MeshRecipe& r) {
  std::string s;
  const auto n = [](std::uint64_t x) { return std::to_string(x); };
  const auto dims = [&] { return n(r.size[0]) + "x" + n(r.size[1]) + "x" + n(r.size[2]); };  // "2x1x3"
  switch (r.base) {
    case BaseKind::kGrid:
      s = "grid ";
      s += dims();
      break;
    case BaseKind::kPolycube:
      s = "polycube subdiv ";
      s += n(r.subdivisions);
      s += " voxels";
      s += voxel_list(r.voxels);
      break;
    case BaseKind::kTetsplit:
      s = "tetsplit ";
      s += shape_name(r.shape);
      s += " level ";
      s += n(r.level);
      s += r.quality ? " quality 1.414" : " no quality";
      break;
    case BaseKind::kRevolve:
      s = "revolve m ";
      s += n(r.size[0]);
      s += " steps ";
      s += n(r.size[1]);
      s += " quarter-turns ";
      s += n(r.size[2]);
      break;
    case BaseKind::kFan:
      s = "fan k ";
      s += n(r.size[0]);
      s += " layers ";
      s += n(r.size[1]);
      break;
    case BaseKind::kOctree:
      s = "octree ";
      s += dims();
      s += " refined";
      s += voxel_list(r.voxels);
      break;
  }
  for (const MeshOp& op : r.ops) {
    s += " | ";
    switch (op.kind) {
      case OpKind::kPillowAll:
        s += "pillow all";
        break;
      case OpKind::kPillowSubset:
        s += "pillow ball(seed ";
        s += n(op.seed);
        s += ", radius ";
        s += n(op.k);
        s += ")";
        break;
      case OpKind::kDice:
        s += "dice sheet(seed ";
        s += n(op.seed);
        s += ") x";
        s += n(std::max<std::uint32_t>(op.k, 2));
        break;
      case OpKind::kRelabel:
        s += "relabel ";
        s += n(op.seed);
        break;
      case OpKind::kPerturb:
        s += "perturb 0.2 seed ";
        s += n(op.seed);
        break;
      case OpKind::kMirror:
        s += "mirror ";
        s += "xyz"[op.k % 3];
        break;
    }
  }
  return s;
}

HexMesh build_mesh(const MeshRecipe& r) {
  HexMesh m = build_base(r);
  for (const MeshOp& op : r.ops) {
    // Operations only ever see valid meshes, and a result that is not valid (a pillow of a
    // pinched ball, say) is dropped: every recipe builds a valid mesh.
    HexMesh next = apply(m, op);
    if (next.hex_count() > 0 && mesh_valid(next)) m = std::move(next);
  }
  return m;
}

bool polycube_is_manifold(const std::vector<Voxel>& voxels) {
  if (voxels.empty()) return false;
  for (std::size_t i = 0; i < voxels.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (voxels[i] == voxels[j]) return false;
    }
  }
  return mesh_valid(make_polycube(voxels, 1));
}

MeshRecipe random_recipe(SplitMix64& rng, const RecipeLimits& limits) {
  const double s = std::clamp(limits.scale, 0.0, 1.0);
  MeshRecipe r;
  const std::uint32_t kinds = limits.allow_tetsplit ? 6 : 5;
  static constexpr BaseKind order[6] = {BaseKind::kGrid, BaseKind::kPolycube, BaseKind::kRevolve,
                                        BaseKind::kFan,  BaseKind::kOctree,   BaseKind::kTetsplit};
  r.base = limits.only ? *limits.only : order[rng.below(kinds)];
  switch (r.base) {
    case BaseKind::kGrid:
      for (auto& x : r.size) x = scaled(rng, 1, 4, s);
      break;
    case BaseKind::kPolycube: {
      const std::uint32_t target = scaled(rng, 1, 8, s);
      r.voxels = {{0, 0, 0}};
      for (int attempt = 0; attempt < 64 && r.voxels.size() < target; ++attempt) {
        const Voxel& from = r.voxels[rng.below(r.voxels.size())];
        const int* d = kFaceSteps[rng.below(6)];
        const Voxel next = {from[0] + d[0], from[1] + d[1], from[2] + d[2]};
        if (std::find(r.voxels.begin(), r.voxels.end(), next) != r.voxels.end()) continue;
        r.voxels.push_back(next);
        if (!polycube_is_manifold(r.voxels)) r.voxels.pop_back();
      }
      r.subdivisions = scaled(rng, 1, 2, s);
      break;
    }
    case BaseKind::kTetsplit:
      r.shape = static_cast<TetShape>(rng.below(4));
      r.level = scaled(rng, 0, 1, s);
      r.quality = s > 0.5 && rng.below(2) == 1;
      break;
    case BaseKind::kRevolve:
      r.size[0] = scaled(rng, 1, 3, s);
      r.size[1] = scaled(rng, 3, 8, s);
      r.size[2] = static_cast<std::uint32_t>(rng.below(4));
      break;
    case BaseKind::kFan:
      r.size[0] = scaled(rng, 3, 8, s);
      r.size[1] = scaled(rng, 1, 3, s);
      r.size[2] = 1;
      break;
    case BaseKind::kOctree: {
      for (auto& x : r.size) x = scaled(rng, 1, 3, s);
      const std::uint32_t target = scaled(rng, 1, 3, s);
      for (std::uint32_t i = 0; i < target; ++i) {
        const Voxel c{static_cast<std::int32_t>(rng.below(r.size[0])), static_cast<std::int32_t>(rng.below(r.size[1])),
                      static_cast<std::int32_t>(rng.below(r.size[2]))};
        if (std::find(r.voxels.begin(), r.voxels.end(), c) == r.voxels.end()) r.voxels.push_back(c);
      }
      break;
    }
  }
  const std::uint32_t ops = scaled(rng, 0, limits.max_ops, s);
  for (std::uint32_t i = 0; i < ops; ++i) {
    MeshOp op;
    op.kind = static_cast<OpKind>(rng.below(6));
    op.seed = rng.below(1000);
    switch (op.kind) {
      case OpKind::kPillowSubset:
        op.k = static_cast<std::uint32_t>(rng.below(3));
        break;
      case OpKind::kDice:
        op.k = 2 + static_cast<std::uint32_t>(rng.below(2));
        break;
      case OpKind::kMirror:
        op.k = static_cast<std::uint32_t>(rng.below(3));
        break;
      default:
        break;
    }
    // Dicing a tet-split or stacking several dice makes big meshes: at most one dice, by 2 there.
    if (op.kind == OpKind::kDice && (r.base == BaseKind::kTetsplit || s < 0.5)) op.k = 2;
    r.ops.push_back(op);
  }
  return r;
}

namespace {

// Base kinds from simplest to most complex; a recipe may shrink to the smallest base of a
// simpler kind (each kind's sizes weigh less than 100).
int kind_rank(BaseKind k) {
  switch (k) {
    case BaseKind::kGrid:
      return 0;
    case BaseKind::kPolycube:
      return 1;
    case BaseKind::kFan:
      return 2;
    case BaseKind::kRevolve:
      return 3;
    case BaseKind::kOctree:
      return 4;
    case BaseKind::kTetsplit:
      return 5;
  }
  return 6;
}

MeshRecipe smallest_base(BaseKind k) {
  MeshRecipe r;
  r.base = k;
  switch (k) {
    case BaseKind::kPolycube:
      r.voxels = {{0, 0, 0}};
      break;
    case BaseKind::kFan:
      r.size[0] = 3;
      break;
    case BaseKind::kRevolve:
      r.size[1] = 3;
      r.size[2] = 0;
      break;
    case BaseKind::kOctree:
      r.voxels = {{0, 0, 0}};
      break;
    default:
      break;
  }
  return r;
}

std::vector<MeshRecipe> featured_bases() {
  std::vector<MeshRecipe> out(4);
  out[0].size[0] = out[0].size[1] = out[0].size[2] = 2;
  out[1].base = out[2].base = BaseKind::kPolycube;
  out[1].voxels = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  out[2].voxels = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}};
  out[3].base = BaseKind::kRevolve;
  out[3].size[1] = 3;
  out[3].size[2] = 1;
  return out;
}

}  // namespace

std::uint64_t weight(const MeshRecipe& r) {
  std::uint64_t w = 100 * static_cast<std::uint64_t>(kind_rank(r.base));
  for (const MeshOp& op : r.ops) w += op_weight(op);
  switch (r.base) {
    case BaseKind::kGrid:
    case BaseKind::kRevolve:
    case BaseKind::kFan:
      w += r.size[0] + r.size[1] + r.size[2];
      break;
    case BaseKind::kPolycube:
      w += 8 * r.voxels.size() + r.subdivisions;
      break;
    case BaseKind::kOctree:
      w += r.size[0] + r.size[1] + r.size[2] + 8 * r.voxels.size();
      break;
    case BaseKind::kTetsplit:
      w += static_cast<std::uint64_t>(r.shape) + r.level + (r.quality ? 1 : 0);
      break;
  }
  return w;
}

namespace {

// Each step below proposes candidates through `push`, which keeps those lighter than the recipe.
using Push = std::function<void(MeshRecipe)>;

void fewer_operations(const MeshRecipe& r, const Push& push) {
  // All of them, then each one alone.
  if (!r.ops.empty()) {
    MeshRecipe c = r;
    c.ops.clear();
    push(c);
  }
  for (std::size_t i = 0; i < r.ops.size() && r.ops.size() > 1; ++i) {
    MeshRecipe c = r;
    c.ops.erase(c.ops.begin() + static_cast<std::ptrdiff_t>(i));
    push(c);
  }
}

void simpler_kinds(const MeshRecipe& r, const Push& push) {
  // The smallest base of each simpler kind, with the same operations.
  for (BaseKind k : {BaseKind::kGrid, BaseKind::kPolycube, BaseKind::kFan, BaseKind::kRevolve, BaseKind::kOctree}) {
    if (kind_rank(k) >= kind_rank(r.base)) continue;
    MeshRecipe c = smallest_base(k);
    c.ops = r.ops;
    push(c);
  }
  // Small hand-picked bases that carry the common features, with the same operations: a
  // 2 x 2 x 2 grid (an interior vertex), the L of 3 voxels (a concave edge), the plus of 5
  // (main-sheet ties), the 3-step ring with a quarter turn (a self-crossing sheet).
  for (MeshRecipe c : featured_bases()) {
    if (kind_rank(c.base) > kind_rank(r.base)) continue;
    c.ops = r.ops;
    push(c);
  }
}

void smaller_grid(const MeshRecipe& r, const Push& push) {
  for (int a = 0; a < 3; ++a) {
    if (r.size[a] > 1) {
      MeshRecipe c = r;
      c.size[a] = 1;
      push(c);
      if (r.size[a] > 2) {
        c.size[a] = r.size[a] - 1;
        push(c);
      }
    }
  }
}

void smaller_polycube(const MeshRecipe& r, const Push& push) {
  if (r.subdivisions > 1) {
    MeshRecipe c = r;
    c.subdivisions = 1;
    push(c);
  }
  // Drop voxels: the later half at once, then each one alone.
  if (r.voxels.size() > 2) {
    MeshRecipe c = r;
    c.voxels.resize((r.voxels.size() + 1) / 2);
    if (polycube_is_manifold(c.voxels)) push(c);
  }
  for (std::size_t i = r.voxels.size(); i-- > 0 && r.voxels.size() > 1;) {
    MeshRecipe c = r;
    c.voxels.erase(c.voxels.begin() + static_cast<std::ptrdiff_t>(i));
    if (polycube_is_manifold(c.voxels)) push(c);
  }
}

void simpler_tetsplit(const MeshRecipe& r, const Push& push) {
  if (r.quality) {
    MeshRecipe c = r;
    c.quality = false;
    push(c);
  }
  if (r.level > 0) {
    MeshRecipe c = r;
    c.level = 0;
    push(c);
  }
  for (int s = 0; s < static_cast<int>(r.shape); ++s) {
    MeshRecipe c = r;
    c.shape = static_cast<TetShape>(s);
    push(c);
  }
}

void smaller_revolve(const MeshRecipe& r, const Push& push) {
  if (r.size[0] > 1) {
    MeshRecipe c = r;
    c.size[0] = 1;
    push(c);
  }
  if (r.size[1] > 3) {
    MeshRecipe c = r;
    c.size[1] = 3;
    push(c);
    c.size[1] = r.size[1] - 1;
    push(c);
  }
  if (r.size[2] > 0) {
    MeshRecipe c = r;
    c.size[2] = r.size[2] - 1;
    push(c);
  }
}

void smaller_octree(const MeshRecipe& r, const Push& push) {
  // Fewer refined cells (at least one), then a smaller grid that still holds them.
  for (std::size_t i = r.voxels.size(); i-- > 0 && r.voxels.size() > 1;) {
    MeshRecipe c = r;
    c.voxels.erase(c.voxels.begin() + static_cast<std::ptrdiff_t>(i));
    push(c);
  }
  for (int a = 0; a < 3; ++a) {
    std::int32_t used = 0;
    for (const Voxel& v : r.voxels) used = std::max(used, v[a] + 1);
    if (r.size[a] > static_cast<std::uint32_t>(used)) {
      MeshRecipe c = r;
      c.size[a] = static_cast<std::uint32_t>(used);
      push(c);
    }
  }
}

void smaller_fan(const MeshRecipe& r, const Push& push) {
  if (r.size[1] > 1) {
    MeshRecipe c = r;
    c.size[1] = 1;
    push(c);
  }
  if (r.size[0] > 3) {
    MeshRecipe c = r;
    c.size[0] = 3;
    push(c);
    c.size[0] = r.size[0] - 1;
    push(c);
  }
}

void smaller_base(const MeshRecipe& r, const Push& push) {
  switch (r.base) {
    case BaseKind::kGrid:
      return smaller_grid(r, push);
    case BaseKind::kPolycube:
      return smaller_polycube(r, push);
    case BaseKind::kTetsplit:
      return simpler_tetsplit(r, push);
    case BaseKind::kRevolve:
      return smaller_revolve(r, push);
    case BaseKind::kOctree:
      return smaller_octree(r, push);
    case BaseKind::kFan:
      return smaller_fan(r, push);
  }
}

void simpler_operations(const MeshRecipe& r, const Push& push) {
  // Smaller k, seed 0.
  for (std::size_t i = 0; i < r.ops.size(); ++i) {
    const MeshOp& op = r.ops[i];
    if (op.kind == OpKind::kPillowSubset && op.k > 0) {
      MeshRecipe c = r;
      c.ops[i].k = 0;
      push(c);
    }
    if (op.kind == OpKind::kDice && op.k > 2) {
      MeshRecipe c = r;
      c.ops[i].k = 2;
      push(c);
    }
    if (op.seed != 0) {
      MeshRecipe c = r;
      c.ops[i].seed = 0;
      push(c);
    }
  }
}

}  // namespace

std::vector<MeshRecipe> simpler_recipes(const MeshRecipe& r) {
  std::vector<MeshRecipe> out;
  const Push push = [&](MeshRecipe c) {
    if (weight(c) < weight(r)) out.push_back(std::move(c));
  };
  fewer_operations(r, push);
  simpler_kinds(r, push);
  smaller_base(r, push);
  simpler_operations(r, push);
  return out;
}

}  // namespace hexproof::properties
