// generate pillow, graft, cut, dice and extract: sheets inserted into, split in or collapsed out
// of an input mesh. The results of pillow, graft and cut are validated before they are written.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/generate_kinds.h"
#include "generators/cut.h"
#include "generators/dice.h"
#include "generators/extract.h"
#include "generators/graft.h"
#include "generators/pillow.h"
#include "generators/shrink_set.h"
#include "generators/surface_reader.h"
#include "generators/surfaces.h"
#include "reference/dual/fine_dual.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "reference/topology/topology.h"

using namespace hexproof::generators;

namespace hexproof::cli::generate {
namespace {

// How far the inner copies move, and the smoothing passes after, as pillow, graft and cut take them.
void add_inset(CLI::App* kind, double& inset, const char* description) {
  kind->add_option("--inset", inset, description)->check(CLI::Range(0.01, 0.9))->capture_default_str();
}
void add_smooth(CLI::App* kind, int& passes, const char* description) {
  kind->add_option("--smooth", passes, description)->check(CLI::Range(0, 100))->capture_default_str();
}

struct PillowArgs {
  std::string input, out;
  bool all = false;
  std::vector<std::uint32_t> hexes;
  std::vector<double> box, sphere;
  int smooth = 0;
  double inset = 0.25;
};

// The shrink set of pillow: one of --all, --hexes, --box, --sphere (the option group sees to it).
std::vector<std::uint8_t> pillow_shrink_set(const HexMesh& in, const PillowArgs& a) {
  if (a.all) return std::vector<std::uint8_t>(in.hex_count(), 1);
  const std::vector<double>& b = a.box.empty() ? a.sphere : a.box;
  if (!a.box.empty()) return hexes_in_box(in, {b[0], b[1], b[2], b[3], b[4], b[5]});
  if (!a.sphere.empty()) return hexes_in_sphere(in, {b[0], b[1], b[2]}, b[3]);
  std::vector<std::uint8_t> shrink(in.hex_count(), 0);
  for (std::uint32_t h : a.hexes) {
    if (h >= in.hex_count()) throw UsageError("--hexes: hex " + std::to_string(h) + " does not exist");
    shrink[h] = 1;
  }
  return shrink;
}

HexMesh make_pillow(const PillowArgs& a) {
  const HexMesh in = read_mesh(a.input).mesh;
  const std::vector<std::uint8_t> shrink = pillow_shrink_set(in, a);
  const auto n = std::count(shrink.begin(), shrink.end(), 1);
  if (n == 0) throw UsageError("pillow: the shrink set is empty (no hex centroid in the region)");
  PillowOptions o;
  o.inset = a.inset;
  o.smooth_passes = a.smooth;
  HexMesh m = pillow(in, shrink, o);
  std::fprintf(stderr, "hexproof: pillowed %lld hexes: %zu new hexes\n", static_cast<long long>(n),
               m.hex_count() - in.hex_count());
  require_valid(m, "pillow", &in);
  return m;
}

}  // namespace

Command add_pillow(CLI::App& generate) {
  auto a = std::make_shared<PillowArgs>();
  auto* kind = generate.add_subcommand("pillow", "Insert a sheet around a shrink set of hexes (--all: padding)");
  add_input(kind, a->input);
  auto* region = kind->add_option_group("shrink set", "The hexes to pillow: exactly one of");
  region->add_flag("--all", a->all, "Shrink set = the whole mesh");
  add_ids(region, "--hexes", a->hexes, 0, "Shrink set as hex ids 'a,b,c' (0-based)");
  add_numbers(region, "--box", a->box, 6, "Shrink set = hexes with their centroid in the box x0,y0,z0,x1,y1,z1");
  add_numbers(region, "--sphere", a->sphere, 4, "Shrink set = hexes with their centroid in the ball cx,cy,cz,r");
  region->require_option(1);
  add_smooth(kind, a->smooth,
             "Laplacian passes over the new inner vertices (moves that would make a "
             "scaled Jacobian non-positive are not made)");
  add_inset(kind, a->inset, "How far the inner copies move towards their hexes' centroids");
  add_output(kind, a->out);
  add_unused_seed(kind);
  return {kind, [a] { return write_generated(a->out, {a->input}, a->input, [&] { return make_pillow(*a); }); }};
}

namespace {
struct GraftArgs {
  std::string input, out;
  std::vector<double> box, sphere;
  int smooth = 0;
  double inset = 0.25;
};

HexMesh make_graft(const GraftArgs& a) {
  const HexMesh in = read_mesh(a.input).mesh;
  const std::vector<double>& b = a.box.empty() ? a.sphere : a.box;
  const std::vector<std::uint8_t> shrink = a.box.empty()
                                               ? hexes_under_boundary_ball(in, {b[0], b[1], b[2]}, b[3])
                                               : hexes_under_boundary_box(in, {b[0], b[1], b[2], b[3], b[4], b[5]});
  HexMesh m = graft(in, shrink, a.inset, a.smooth);
  std::fprintf(stderr, "hexproof: graft: %lld hexes under the region, %zu new hexes\n",
               static_cast<long long>(std::count(shrink.begin(), shrink.end(), 1)), m.hex_count() - in.hex_count());
  require_valid(m, "graft", &in);
  return m;
}
}  // namespace

Command add_graft(CLI::App& generate) {
  auto a = std::make_shared<GraftArgs>();
  auto* kind = generate.add_subcommand("graft",
                                       "Capture a loop on the boundary: pillow the hexes under a boundary region "
                                       "without their boundary quads ([SJ08], grafting)");
  add_input(kind, a->input);
  auto* region = kind->add_option_group("region", "The boundary region: exactly one of");
  add_numbers(region, "--box", a->box, 6, "Region: boundary quads with their centroid in the box x0,y0,z0,x1,y1,z1");
  add_numbers(region, "--sphere", a->sphere, 4, "Region: boundary quads with their centroid in the ball cx,cy,cz,r");
  region->require_option(1);
  add_smooth(kind, a->smooth, "Laplacian passes over the new inner vertices off the boundary");
  add_inset(kind, a->inset, "How far the inner copies move towards their hexes' centroids");
  add_output(kind, a->out);
  add_unused_seed(kind);
  return {kind, [a] { return write_generated(a->out, {a->input}, a->input, [&] { return make_graft(*a); }); }};
}

namespace {
struct CutArgs {
  std::string input, surface, out;
  CutOptions options;
};

HexMesh make_cut(const CutArgs& a) {
  const HexMesh in = read_mesh(a.input).mesh;
  const CutOptions& o = a.options;
  CutResult r = cut(in, read_surface(a.surface), o);
  std::fprintf(stderr,
               "hexproof: cut: %zu hexes inside, %zu interface quads, %d-sheet form, %zu new hexes, %zu %s "
               "vertices: %zu on the surface, %zu part of the way, %zu not moved (a move would invert a hex), %zu "
               "kept on the mesh boundary\n",
               r.shrink_hexes, r.interface_quads, o.layers, r.mesh.hex_count() - in.hex_count(), r.interface_vertices,
               o.layers == 2 ? "middle" : "interface", r.projected, r.partly_projected, r.not_projected,
               r.on_mesh_boundary);
  require_valid(r.mesh, "cut", &in);
  return std::move(r.mesh);
}
}  // namespace

Command add_cut(CLI::App& generate) {
  auto a = std::make_shared<CutArgs>();
  a->options.inset = 0.25;
  a->options.smooth_passes = 2;
  a->options.layers = 2;
  auto* kind =
      generate.add_subcommand("cut",
                              "Capture a closed triangle surface with new sheets: pillow the hexes inside it, "
                              "dice it into two sheets and move the quads between them onto it ([SJ08], mesh cutting)");
  add_input(kind, a->input);
  kind->add_option("--surface", a->surface, "Closed surface (.off, .obj, .stl; other formats CGAL reads, such as .ply)")
      ->required();
  kind->add_option("--layers", a->options.layers,
                   "New sheets: 2 dices the pillow and puts the quads between the two sheets on the surface, "
                   "1 puts the pillow's outer quads there")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
  add_smooth(kind, a->options.smooth_passes, "Laplacian passes over the new inner vertices afterwards");
  add_inset(kind, a->options.inset, "How far the inner copies sit towards their hexes' centroids");
  kind->add_option("-o,--output", a->out, "File to write (.mesh, .vtk, .vtu, + .gz); without it, only the counts");
  add_unused_seed(kind);
  return {kind, [a] {
            if (!a->out.empty()) {
              return write_generated(a->out, {a->input, a->surface}, a->input, [&] { return make_cut(*a); });
            }
            const HexMesh m = make_cut(*a);  // without -o: the counts only
            std::fprintf(stderr, "hexproof: %zu vertices, %zu hexes (not written)\n", m.vertex_count(), m.hex_count());
            return 0;
          }};
}

Command add_dice(CLI::App& generate) {
  struct Args {
    std::string input, out;
    bool all = false;
    std::vector<std::uint32_t> edge;
    std::uint32_t times = 2;
  };
  auto a = std::make_shared<Args>();
  auto* kind = generate.add_subcommand("dice", "Split one sheet (--edge A,B) or every sheet (--all) K times");
  add_input(kind, a->input);
  auto* sheets = kind->add_option_group("sheets", "The sheets to dice: exactly one of");
  sheets->add_flag("--all", a->all, "Dice every sheet");
  add_ids(sheets, "--edge", a->edge, 2, "Dice the sheet of the edge between vertices A,B (0-based)");
  sheets->require_option(1);
  kind->add_option("--times", a->times, "Copies of each diced sheet")
      ->check(CLI::Range(1u, 64u))
      ->capture_default_str();
  add_output(kind, a->out);
  add_unused_seed(kind);
  return {kind, [a] {
            return write_generated(a->out, {a->input}, a->input, [&] {
              const HexMesh in = read_mesh(a->input).mesh;
              if (a->all) return dice(in, a->times);
              const Topology topo = Topology::build(in);
              std::vector<std::uint8_t> flags(FineDual::build(topo).sheet_count(), 0);
              flags[sheet_of_edge(in, a->edge[0], a->edge[1])] = 1;
              return dice(in, a->times, flags);
            });
          }};
}

Command add_extract(CLI::App& generate) {
  struct Args {
    std::string input, out;
    std::vector<std::uint32_t> edge;
  };
  auto a = std::make_shared<Args>();
  auto* kind = generate.add_subcommand("extract",
                                       "Collapse the sheet of the edge A,B (refused, with the reason, when the "
                                       "collapse would degenerate the mesh)");
  add_input(kind, a->input);
  add_ids(kind, "--edge", a->edge, 2, "The edge between vertices A,B (0-based)")->required();
  add_output(kind, a->out);
  add_unused_seed(kind);
  return {kind, [a] {
            return write_generated(a->out, {a->input}, a->input, [&] {
              const HexMesh in = read_mesh(a->input).mesh;
              try {
                return extract_sheet(in, a->edge[0], a->edge[1]);
              } catch (const ExtractionRefused& e) {
                throw std::runtime_error("cannot extract the sheet of edge " + std::to_string(a->edge[0]) + "," +
                                         std::to_string(a->edge[1]) + ": " + e.what());
              }
            });
          }};
}

}  // namespace hexproof::cli::generate
