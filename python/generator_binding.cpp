// hexproof.generate: every kind of `hexproof generate` (cli/generate_command.cpp) as a function
// with the same parameters, names and defaults, calling the same generators/ functions.
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "generators/cut.h"
#include "generators/dice.h"
#include "generators/extract.h"
#include "generators/graft.h"
#include "generators/grid.h"
#include "generators/octree.h"
#include "generators/perturb.h"
#include "generators/pillow.h"
#include "generators/polycube.h"
#include "generators/quad_surface_reader.h"
#include "generators/relabel.h"
#include "generators/revolve.h"
#include "generators/shrink_set.h"
#include "generators/surface_reader.h"
#include "generators/surfaces.h"
#include "generators/sweep.h"
#include "generators/tetgen_tetsplit.h"
#include "python/bindings.h"
#include "reference/dual/fine_dual.h"
#include "reference/topology/topology.h"

using namespace hexproof::generators;

namespace hexproof::python {
namespace {

template <class T>
T in_range(const char* name, T v, T lo, T hi) {
  if (!(v >= lo && v <= hi)) {
    throw py::value_error(std::string(name) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "], got " + std::to_string(v));
  }
  return v;
}

// Like the command line, results that are not valid meshes are refused with the failed checks.
HexMesh require_valid(HexMesh m, const char* what) {
  std::vector<std::string> failed = failed_checks(m);
  if (failed.empty()) return m;
  std::string names;
  for (const auto& f : failed) names += (names.empty() ? "" : ", ") + f;
  throw InvalidMesh{std::string(what) + ": the result would not be a valid mesh (" + names +
                        "); the shrink set probably touches the rest only along an edge or at a corner",
                    failed};
}

TriangleSurface surface_of(const std::string& shape, const std::optional<std::string>& file) {
  if (file) return read_surface(*file);
  static const char* const kShapes[] = {"sphere", "ellipsoid", "torus", "box-hole"};
  if (std::find(std::begin(kShapes), std::end(kShapes), shape) == std::end(kShapes)) {
    throw py::value_error("shape must be sphere, ellipsoid, torus or box-hole, got '" + shape + "'");
  }
  return builtin_surface(shape);
}

std::array<std::uint32_t, 2> edge_of(const std::vector<std::uint32_t>& edge) {
  if (edge.size() != 2) throw py::value_error("edge takes two vertex ids (a, b)");
  return {edge[0], edge[1]};
}

HexMesh grid(std::uint32_t nx, std::uint32_t ny, std::uint32_t nz, const std::string& warp) {
  for (auto [n, v] : {std::pair{"nx", nx}, {"ny", ny}, {"nz", nz}}) in_range(n, v, 1u, 100000u);
  if (warp != "none" && warp != "affine" && warp != "smooth") {
    throw py::value_error("warp must be none, affine or smooth, got '" + warp + "'");
  }
  const GridWarp w = warp == "affine" ? GridWarp::kAffine : warp == "smooth" ? GridWarp::kSmooth : GridWarp::kNone;
  return warp_grid(make_grid(nx, ny, nz), w);
}

HexMesh polycube(const std::optional<std::vector<Voxel>>& voxels, std::uint32_t random, std::uint64_t seed,
                 std::uint32_t subdiv, bool padded) {
  if (voxels.has_value() == (random > 0)) throw py::value_error("polycube needs voxels or random=N (not both)");
  if (voxels && voxels->empty()) throw py::value_error("polycube: no voxel given");
  in_range("subdiv", subdiv, 1u, 64u);
  HexMesh m = make_polycube(voxels ? *voxels : random_voxels(in_range("random", random, 1u, 100000u), seed), subdiv);
  return padded ? require_valid(pad(m), "polycube pad") : m;
}

HexMesh octree(const std::string& shape, const std::optional<std::string>& surface, std::uint32_t levels,
               std::uint32_t resolution, double margin) {
  in_range("levels", levels, 0u, kMaxOctreeLevels);
  in_range("resolution", resolution, 1u, 1024u);
  in_range("margin", margin, 0.0, 10.0);
  return octree_around_surface(surface_of(shape, surface), {levels, resolution, margin}).mesh;
}

struct SweepArgs {
  std::optional<std::string> base, quads;
  std::uint32_t size = 4, fan = 0, layers = 1, revolve_steps = 0, cross_section = 1, steps = 12, quarter_turns = 0;
  double height = 0, twist = 0, radius = 0;
  std::optional<double> angle;
  std::optional<std::array<double, 3>> direction;
};

// The rules of `hexproof generate sweep`: a built-in or given quad surface extruded or
// revolved, or (with neither) the square cross-section revolved with quarter turns.
HexMesh sweep_kind(SweepArgs a) {
  if (!a.base && !a.quads && a.fan > 0) {
    a.base = "fan";
    a.size = in_range("fan", a.fan, 3u, 64u);
  }
  const bool revolve = a.revolve_steps > 0 || a.angle.has_value();
  if (!a.base && !a.quads) {
    if (a.twist != 0 || a.direction || a.height != 0 || a.angle) {
      throw py::value_error("sweep: twist, direction, height and angle need base or quads");
    }
    in_range("cross_section", a.cross_section, 1u, 256u);
    return revolve_square(a.cross_section, in_range("steps", a.revolve_steps > 0 ? a.revolve_steps : a.steps, 3u, 100000u),
                          a.quarter_turns);
  }
  if (a.base && a.quads) throw py::value_error("sweep: give base or quads, not both");
  if (a.quarter_turns != 0) throw py::value_error("sweep: quarter_turns is for the square revolve; use twist with base");
  QuadSurface section = a.quads ? read_quad_surface(*a.quads) : builtin_quads(*a.base, in_range("size", a.size, 1u, 4096u));
  SweepOptions o;
  o.revolve = revolve;
  o.twist_degrees = a.twist;
  if (revolve) {
    if (a.direction || a.height != 0) throw py::value_error("sweep: direction and height extrude; not with a revolution");
    o.layers = a.revolve_steps > 0 ? a.revolve_steps : 12;
    o.angle_degrees = in_range("angle", a.angle.value_or(360.0), 0.0, 360.0);
    if (!a.quads) section = place_for_revolve(std::move(section), a.radius > 0 ? a.radius : 2.0);
  } else {
    o.layers = in_range("layers", a.layers, 1u, 100000u);
    o.height = a.height > 0 ? a.height : static_cast<double>(a.layers);
    if (a.direction) {
      const auto& d = *a.direction;
      if (d[0] == 0 && d[1] == 0 && d[2] == 0) throw py::value_error("direction must not be zero");
      o.direction = {d[0], d[1], d[2]};
    }
  }
  return sweep(section, o);
}

using Box = std::optional<std::array<double, 6>>;
using Ball = std::optional<std::array<double, 4>>;

HexMesh pillow_kind(const HexMesh& in, bool all, const std::optional<std::vector<std::uint32_t>>& hexes, const Box& box,
                    const Ball& sphere, double inset, int smooth) {
  if (int(all) + int(hexes.has_value()) + int(box.has_value()) + int(sphere.has_value()) != 1) {
    throw py::value_error("pillow needs exactly one of all=True, hexes, box or sphere");
  }
  std::vector<std::uint8_t> shrink(in.hex_count(), all ? 1 : 0);
  if (box) shrink = hexes_in_box(in, *box);
  if (sphere) shrink = hexes_in_sphere(in, {(*sphere)[0], (*sphere)[1], (*sphere)[2]}, (*sphere)[3]);
  for (std::uint32_t h : hexes.value_or(std::vector<std::uint32_t>{})) {
    if (h >= in.hex_count()) throw py::value_error("hexes: hex " + std::to_string(h) + " does not exist");
    shrink[h] = 1;
  }
  if (std::count(shrink.begin(), shrink.end(), 1) == 0) {
    throw py::value_error("pillow: the shrink set is empty (no hex centroid in the region)");
  }
  PillowOptions o;
  o.inset = in_range("inset", inset, 0.01, 0.9);
  o.smooth_passes = in_range("smooth", smooth, 0, 100);
  return require_valid(pillow(in, shrink, o), "pillow");
}

HexMesh graft_kind(const HexMesh& in, const Box& box, const Ball& sphere, double inset, int smooth) {
  if (box.has_value() == sphere.has_value()) throw py::value_error("graft needs box or sphere (not both)");
  const auto shrink = box ? hexes_under_boundary_box(in, *box)
                          : hexes_under_boundary_ball(in, {(*sphere)[0], (*sphere)[1], (*sphere)[2]}, (*sphere)[3]);
  return require_valid(graft(in, shrink, in_range("inset", inset, 0.01, 0.9), in_range("smooth", smooth, 0, 100)),
                       "graft");
}

HexMesh cut_kind(const HexMesh& in, const std::string& surface, int layers, int smooth, double inset) {
  CutOptions o;
  o.layers = in_range("layers", layers, 1, 2);
  o.smooth_passes = in_range("smooth", smooth, 0, 100);
  o.inset = in_range("inset", inset, 0.01, 0.9);
  return require_valid(cut(in, read_surface(surface), o).mesh, "cut");
}

HexMesh dice_kind(const HexMesh& in, std::uint32_t times, const std::optional<std::vector<std::uint32_t>>& edge,
                  bool all) {
  in_range("times", times, 1u, 64u);
  if (all == edge.has_value()) throw py::value_error("dice needs all=True or edge=(a, b) (not both)");
  if (all) return dice(in, times);
  const auto [a, b] = edge_of(*edge);
  const Topology topo = Topology::build(in);
  std::vector<std::uint8_t> diced(FineDual::build(topo).sheet_count(), 0);
  diced[sheet_of_edge(in, a, b)] = 1;
  return dice(in, times, diced);
}

HexMesh extract_kind(const HexMesh& in, const std::vector<std::uint32_t>& edge) {
  const auto [a, b] = edge_of(edge);
  try {
    return extract_sheet(in, a, b);
  } catch (const ExtractionRefused& e) {
    throw py::value_error("cannot extract the sheet of edge " + std::to_string(a) + "," + std::to_string(b) + ": " +
                          e.what());
  }
}

int axis_of(const std::string& axis) {
  if (axis == "x") return 0;
  if (axis == "y") return 1;
  if (axis == "z") return 2;
  throw py::value_error("axis must be x, y or z, got '" + axis + "'");
}

}  // namespace

void bind_generators(py::module_& top) {
  py::module_ m = top.def_submodule("_generate", "hexproof generate KIND, as functions");
  using py::arg;
  m.def("grid", &grid, arg("nx"), arg("ny"), arg("nz"), arg("warp") = "none",
        "A box of nx x ny x nz unit cubes; warp \"affine\" (shear) or \"smooth\" (sine) moves the points without tangling");
  m.def("polycube", &polycube, arg("voxels") = py::none(), py::kw_only(), arg("random") = 0u, arg("seed") = 1u,
        arg("subdiv") = 1u, arg("pad") = false,
        "A union of unit cubes (voxels (x, y, z), or random=N face-connected ones from seed), each split subdiv^3 times; pad adds a layer under the boundary");
  m.def(
      "tetsplit",
      [](const std::string& shape, const std::optional<std::string>& surface, double max_volume, double quality) {
        if (!(max_volume >= 0) || !(quality >= 0)) throw py::value_error("max_volume and quality must be >= 0");
        return tetsplit(surface_of(shape, surface), {quality, max_volume});
      },
      arg("shape") = "sphere", py::kw_only(), arg("surface") = py::none(), arg("max_volume") = 0.0,
      arg("quality") = 1.414,
      "A closed surface (built-in shape or a .off/.obj/.stl file) tetrahedralized with TetGen, each tet split into 4 hexes");
  m.def("octree", &octree, arg("shape") = "sphere", py::kw_only(), arg("surface") = py::none(), arg("levels") = 2u,
        arg("resolution") = 4u, arg("margin") = 0.25,
        "A box around a closed surface refined by thirds where its cells meet it, balanced, made conformal with transition templates");
  m.def(
      "sweep",
      [](std::optional<std::string> base, std::optional<std::string> quads, std::uint32_t size, std::uint32_t fan,
         std::uint32_t layers, double height, std::optional<std::array<double, 3>> direction,
         std::uint32_t revolve_steps, std::optional<double> angle, double twist, double radius,
         std::uint32_t cross_section, std::uint32_t steps, std::uint32_t quarter_turns) {
        return sweep_kind({std::move(base), std::move(quads), size, fan, layers, revolve_steps, cross_section, steps,
                           quarter_turns, height, twist, radius, angle, direction});
      },
      py::kw_only(), arg("base") = py::none(), arg("quads") = py::none(), arg("size") = 4u, arg("fan") = 0u,
      arg("layers") = 1u, arg("height") = 0.0, arg("direction") = py::none(), arg("revolve_steps") = 0u,
      arg("angle") = py::none(), arg("twist") = 0.0, arg("radius") = 0.0, arg("cross_section") = 1u,
      arg("steps") = 12u, arg("quarter_turns") = 0u,
      "A quad surface (base disk/annulus/fan/square of size, fan=K, or a quads file) extruded (layers, height, direction) or revolved about z (revolve_steps, angle), twisted per layer; with neither, the square cross_section revolved in steps with quarter_turns");
  m.def("pillow", &pillow_kind, arg("mesh"), py::kw_only(), arg("all") = false, arg("hexes") = py::none(),
        arg("box") = py::none(), arg("sphere") = py::none(), arg("inset") = 0.25, arg("smooth") = 0,
        "Inserts a sheet around a shrink set: all=True, hexes (ids), box (x0, y0, z0, x1, y1, z1) or sphere (cx, cy, cz, r) of hex centroids");
  m.def("graft", &graft_kind, arg("mesh"), py::kw_only(), arg("box") = py::none(), arg("sphere") = py::none(),
        arg("inset") = 0.25, arg("smooth") = 0,
        "Pillows the hexes under a boundary region (box or sphere of boundary-quad centroids) without their boundary quads: captures a loop on the boundary");
  m.def("cut", &cut_kind, arg("mesh"), arg("surface"), py::kw_only(), arg("layers") = 2, arg("smooth") = 2,
        arg("inset") = 0.25,
        "Captures a closed triangle surface (file) with new sheets: pillows the hexes inside it, dices the pillow (layers=2) and moves the quads between onto it");
  m.def("dice", &dice_kind, arg("mesh"), py::kw_only(), arg("times") = 2u, arg("edge") = py::none(),
        arg("all") = false,
        "Splits the sheet of edge (a, b), or every sheet (all=True), into times copies");
  m.def("extract", &extract_kind, arg("mesh"), arg("edge"),
        "Collapses the sheet of edge (a, b); ValueError with the reason when the collapse would degenerate the mesh");
  m.def("relabel", [](const HexMesh& in, std::uint64_t seed) { return relabel(in, seed); }, arg("mesh"),
        py::kw_only(), arg("seed") = 1u,
        "A random renumbering of vertices, hexes and each hex's corners (same seed, same mesh)");
  m.def(
      "perturb",
      [](const HexMesh& in, double amplitude, std::uint64_t seed) {
        return perturb(in, in_range("amplitude", amplitude, 0.0, 1.0), seed);
      },
      arg("mesh"), py::kw_only(), arg("amplitude") = 0.2, arg("seed") = 1u,
      "Random vertex jitter (amplitude: fraction of the shortest edge at the vertex) that keeps every hex untangled");
  m.def("mirror", [](const HexMesh& in, const std::string& axis) { return mirror(in, axis_of(axis)); }, arg("mesh"),
        py::kw_only(), arg("axis") = "x",
        "The reflection in the coordinate plane normal to axis (hexes renumbered to stay positive)");
}

}  // namespace hexproof::python
