// hexproof generate KIND ... -o OUT: synthetic meshes and sheet operations on a mesh. Each kind
// is a library function of generators/; the same arguments give the same bytes.
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "generators/dice.h"
#include "generators/extract.h"
#include "generators/extrude.h"
#include "generators/grid.h"
#include "generators/perturb.h"
#include "generators/pillow.h"
#include "generators/polycube.h"
#include "generators/relabel.h"
#include "generators/revolve.h"
#include "generators/tetsplit.h"
#include "reference/dual/fine_dual.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "reference/topology/topology.h"

namespace hexproof::cli {
namespace {

struct GenerateArgs {
  std::string kind, input, out;
  std::uint32_t nx = 1, ny = 1, nz = 1;
  std::string voxels, hexes, edge;
  std::uint32_t subdiv = 1, times = 2, steps = 12, cross = 1, quarter_turns = 0, fan = 0, layers = 1;
  bool pad = false, all = false;
  std::uint64_t seed = 1;
  double amplitude = 0.2;
  std::string axis = "x";
  std::string shape = "sphere", surface, warp = "none";
  double max_volume = 0, quality = 1.414;
};

// "x,y,z;x,y,z;..." -> voxels; throws std::invalid_argument naming the bad item.
std::vector<Voxel> parse_voxels(const std::string& text) {
  std::vector<Voxel> out;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ';')) {
    if (item.empty()) continue;
    Voxel v{};
    char c1 = 0, c2 = 0;
    std::stringstream in(item);
    if (!(in >> v[0] >> c1 >> v[1] >> c2 >> v[2]) || c1 != ',' || c2 != ',' || !(in >> std::ws).eof()) {
      throw std::invalid_argument("--voxels: cannot read '" + item + "' (expected x,y,z)");
    }
    out.push_back(v);
  }
  if (out.empty()) throw std::invalid_argument("--voxels: no voxel given");
  return out;
}

std::vector<std::uint32_t> parse_ids(const std::string& text, const char* what) {
  std::vector<std::uint32_t> out;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    try {
      std::size_t used = 0;
      const unsigned long v = std::stoul(item, &used);
      if (used != item.size() || v > 0xFFFFFFFEul) throw std::invalid_argument(item);
      out.push_back(static_cast<std::uint32_t>(v));
    } catch (const std::exception&) {
      throw std::invalid_argument(std::string(what) + ": '" + item + "' is not a non-negative integer");
    }
  }
  return out;
}

HexMesh make(const GenerateArgs& a) {
  if (a.kind == "grid") {
    return warp_grid(make_grid(a.nx, a.ny, a.nz), a.warp == "affine"   ? GridWarp::kAffine
                                                  : a.warp == "smooth" ? GridWarp::kSmooth
                                                                       : GridWarp::kNone);
  }
  if (a.kind == "polycube") {
    HexMesh m = make_polycube(parse_voxels(a.voxels), a.subdiv);
    return a.pad ? pad(m) : m;
  }
  if (a.kind == "tetsplit") {
    const TriangleSurface surface = a.surface.empty() ? builtin_surface(a.shape) : read_surface(a.surface);
    return tetsplit(surface, {a.quality, a.max_volume});
  }
  if (a.kind == "sweep") {
    if (a.fan >= 3) return extrude(polygon_fan(a.fan), a.layers);
    return revolve_square(a.cross, a.steps, a.quarter_turns);
  }
  const HexMesh in = read_mesh(a.input).mesh;
  if (a.kind == "relabel") return relabel(in, a.seed);
  if (a.kind == "perturb") return perturb(in, a.amplitude, a.seed);
  if (a.kind == "mirror") return mirror(in, a.axis == "x" ? 0 : a.axis == "y" ? 1 : 2);
  if (a.kind == "pillow") {
    std::vector<std::uint8_t> shrink(in.hex_count(), a.all ? 1 : 0);
    if (!a.all) {
      for (std::uint32_t h : parse_ids(a.hexes, "--hexes")) {
        if (h >= in.hex_count()) throw std::invalid_argument("--hexes: hex " + std::to_string(h) + " does not exist");
        shrink[h] = 1;
      }
    }
    return pillow(in, shrink);
  }
  if (a.kind == "extract") {
    const auto ends = parse_ids(a.edge, "--edge");
    if (ends.size() != 2) throw std::invalid_argument("--edge takes two vertex ids A,B");
    try {
      return extract_sheet(in, ends[0], ends[1]);
    } catch (const ExtractionRefused& e) {
      throw std::runtime_error(std::string("cannot extract the sheet of edge ") + a.edge + ": " + e.what());
    }
  }
  if (a.kind == "dice") {
    if (a.all) return dice(in, a.times);
    const auto ends = parse_ids(a.edge, "--edge");
    if (ends.size() != 2) throw std::invalid_argument("--edge takes two vertex ids A,B");
    const Topology topo = Topology::build(in);
    std::vector<std::uint8_t> flags(FineDual::build(topo).sheet_count(), 0);
    flags[sheet_of_edge(in, ends[0], ends[1])] = 1;
    return dice(in, a.times, flags);
  }
  throw std::logic_error("unknown generator " + a.kind);
}

}  // namespace

Command add_generate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("generate", "Generate a synthetic hex mesh, or apply a sheet operation to one");
  cmd->require_subcommand(1);
  auto a = std::make_shared<GenerateArgs>();
  auto output = [&](CLI::App* sub) {
    sub->add_option("-o,--output", a->out, "File to write (.mesh, .vtk, .vtu, + .gz)")->required();
  };
  auto input = [&](CLI::App* sub) { sub->add_option("input", a->input, "Mesh to read")->required(); };

  auto* grid = cmd->add_subcommand("grid", "Structured box of NX x NY x NZ unit cubes");
  grid->add_option("nx", a->nx, "Cells along x")->required()->check(CLI::Range(1u, 100000u));
  grid->add_option("ny", a->ny, "Cells along y")->required()->check(CLI::Range(1u, 100000u));
  grid->add_option("nz", a->nz, "Cells along z")->required()->check(CLI::Range(1u, 100000u));
  grid->add_option("--warp", a->warp, "Move the points without tangling: affine (shear) or smooth (sine)")
      ->check(CLI::IsMember({"none", "affine", "smooth"}))
      ->capture_default_str();
  output(grid);

  auto* poly = cmd->add_subcommand("polycube", "Union of unit cubes, each split N x N x N, optionally padded");
  poly->add_option("--voxels", a->voxels, "Voxels as 'x,y,z;x,y,z;...'")->required();
  poly->add_option("--subdiv", a->subdiv, "Subdivisions per cube edge")
      ->check(CLI::Range(1u, 64u))
      ->capture_default_str();
  poly->add_flag("--pad", a->pad, "Add a padding layer under the whole boundary");
  output(poly);

  auto* tet =
      cmd->add_subcommand("tetsplit", "A closed surface tetrahedralized with TetGen, each tet split into 4 hexes");
  tet->add_option("--shape", a->shape, "Built-in surface")
      ->check(CLI::IsMember({"sphere", "ellipsoid", "torus", "box-hole"}))
      ->capture_default_str();
  tet->add_option("--surface", a->surface, "A closed surface file instead (.off, .obj, .stl, read with CGAL)");
  tet->add_option("--max-volume", a->max_volume, "TetGen volume bound (0: none)")->check(CLI::NonNegativeNumber);
  tet->add_option("--quality", a->quality, "TetGen radius-edge bound (0: no quality refinement)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  output(tet);

  auto* sweep = cmd->add_subcommand("sweep",
                                    "Revolve an M x M square around the z axis (optionally with quarter turns), "
                                    "or extrude a K-gon fan (--fan K) along z");
  sweep->add_option("--cross-section", a->cross, "Cells per side of the square cross-section")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  sweep->add_option("--steps", a->steps, "Steps around the loop")
      ->check(CLI::Range(3u, 100000u))
      ->capture_default_str();
  sweep
      ->add_option("--quarter-turns", a->quarter_turns,
                   "Quarter turns of the cross-section over the loop (1: a "
                   "self-intersecting sheet, 2: Moebius sheets)")
      ->capture_default_str();
  sweep->add_option("--fan", a->fan, "Extrude a K-gon split into K quads instead (centre valence K)")
      ->check(CLI::Range(3u, 64u));
  sweep->add_option("--layers", a->layers, "Layers of the extrusion")
      ->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  output(sweep);

  auto* pil = cmd->add_subcommand("pillow", "Insert a sheet around a shrink set of hexes (--all: padding)");
  input(pil);
  auto* pil_all = pil->add_flag("--all", a->all, "Shrink set = the whole mesh");
  pil->add_option("--hexes", a->hexes, "Shrink set as hex ids 'a,b,c' (0-based)")->excludes(pil_all);
  output(pil);

  auto* dic = cmd->add_subcommand("dice", "Split one sheet (--edge A,B) or every sheet (--all) K times");
  input(dic);
  auto* dice_all = dic->add_flag("--all", a->all, "Dice every sheet");
  dic->add_option("--edge", a->edge, "Dice the sheet of the edge between vertices A,B (0-based)")->excludes(dice_all);
  dic->add_option("--times", a->times, "Copies of each diced sheet")->check(CLI::Range(1u, 64u))->capture_default_str();
  output(dic);

  auto* ext = cmd->add_subcommand("extract",
                                  "Collapse the sheet of the edge A,B (refused, with the reason, when the "
                                  "collapse would degenerate the mesh)");
  input(ext);
  ext->add_option("--edge", a->edge, "The edge between vertices A,B (0-based)")->required();
  output(ext);

  auto* rel = cmd->add_subcommand("relabel", "Random renumbering of vertices, hexes and each hex's corners");
  input(rel);
  rel->add_option("--seed", a->seed, "Seed (same seed, same bytes)")->capture_default_str();
  output(rel);

  auto* per = cmd->add_subcommand("perturb", "Random vertex jitter that keeps every hex untangled");
  input(per);
  per->add_option("--amplitude", a->amplitude, "Largest move, as a fraction of the shortest edge at the vertex")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  per->add_option("--seed", a->seed, "Seed (same seed, same bytes)")->capture_default_str();
  output(per);

  auto* mir = cmd->add_subcommand("mirror", "Reflect in a coordinate plane (hexes renumbered to stay positive)");
  input(mir);
  mir->add_option("--axis", a->axis, "Normal of the mirror plane")
      ->check(CLI::IsMember({"x", "y", "z"}))
      ->capture_default_str();
  output(mir);

  return {cmd, [a, cmd]() {
            for (auto* sub : cmd->get_subcommands()) a->kind = sub->get_name();
            if (a->kind == "pillow" && !a->all && a->hexes.empty())
              throw std::invalid_argument("pillow needs --all or --hexes");
            if (a->kind == "dice" && !a->all && a->edge.empty())
              throw std::invalid_argument("dice needs --all or --edge A,B");
            if (a->kind == "polycube" && a->voxels.empty()) throw std::invalid_argument("polycube needs --voxels");
            format_from_name(a->out);
            const HexMesh m = make(*a);
            write_mesh(m, a->out);
            std::fprintf(stderr, "hexproof: wrote %s (%zu vertices, %zu hexes)\n", a->out.c_str(), m.vertex_count(),
                         m.hex_count());
            return 0;
          }};
}

}  // namespace hexproof::cli
