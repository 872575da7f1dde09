// hexproof generate KIND ... -o OUT: synthetic meshes and sheet operations on a mesh. Each kind
// is a library function of generators/; the same arguments give the same bytes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/output.h"
#include "generators/cut.h"
#include "generators/dice.h"
#include "generators/extract.h"
#include "generators/extrude.h"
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
#include "generators/sweep.h"
#include "generators/tetgen_tetsplit.h"
#include "reference/dual/fine_dual.h"
#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "reference/topology/topology.h"
#include "validators/validate.h"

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
  // octree
  std::uint32_t octree_levels = 2, octree_resolution = 4;
  double octree_margin = 0.25;
  // sweep of a quad surface
  std::string base, quads, direction;
  std::uint32_t size = 4, revolve_steps = 0, random_voxel_count = 0;
  double height = 0, angle = 360, twist = 0, radius = 0;
  bool angle_given = false;
  // pillow regions, smoothing, cut
  std::string box, sphere;
  int smooth = 0, cut_smooth = 2, cut_layers = 2;
  double inset = 0.25;
};

std::vector<std::uint32_t> parse_ids(const std::string& text, const char* what);

// "a,b,c,..." -> exactly n finite numbers; throws UsageError naming the option.
std::vector<double> parse_numbers(const std::string& text, std::size_t n, const char* what) {
  std::vector<double> out;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v)) {
      throw UsageError(std::string(what) + ": '" + item + "' is not a finite number");
    }
    out.push_back(v);
  }
  if (out.size() != n) {
    throw UsageError(std::string(what) + " takes " + std::to_string(n) + " comma-separated numbers");
  }
  return out;
}

HexMesh make_sweep(const GenerateArgs& a) {
  std::string base = a.base;
  std::uint32_t size = a.size;
  if (base.empty() && a.quads.empty() && a.fan >= 3) {
    base = "fan";
    size = a.fan;
  }
  const bool revolve = a.revolve_steps > 0 || a.angle_given;
  if (base.empty() && a.quads.empty()) {
    // The square cross-section revolved with quarter turns (the original form of the command).
    if (a.twist != 0 || !a.direction.empty() || a.height != 0 || a.angle_given) {
      throw UsageError("sweep: --twist, --direction, --height and --angle need --base or --quads");
    }
    return revolve_square(a.cross, a.revolve_steps > 0 ? a.revolve_steps : a.steps, a.quarter_turns);
  }
  if (!base.empty() && !a.quads.empty()) throw UsageError("sweep: give --base or --quads, not both");
  if (a.quarter_turns != 0) {
    throw UsageError("sweep: --quarter-turns is for the square revolve; use --twist with --base");
  }
  QuadSurface section = a.quads.empty() ? builtin_quads(base, size) : read_quad_surface(a.quads);
  SweepOptions o;
  o.revolve = revolve;
  o.twist_degrees = a.twist;
  if (revolve) {
    if (!a.direction.empty() || a.height != 0)
      throw UsageError(
          "sweep: --direction and --height extrude; "
          "they do not go with a revolution");
    o.layers = a.revolve_steps > 0 ? a.revolve_steps : 12;
    o.angle_degrees = a.angle;
    // Built-in sections sit in the plane z = 0 around the origin: stand them beside the axis.
    if (a.quads.empty()) section = place_for_revolve(std::move(section), a.radius > 0 ? a.radius : 2.0);
  } else {
    o.layers = a.layers;
    o.height = a.height > 0 ? a.height : static_cast<double>(a.layers);
    if (!a.direction.empty()) {
      const auto d = parse_numbers(a.direction, 3, "--direction");
      o.direction = {d[0], d[1], d[2]};
      if (d[0] == 0 && d[1] == 0 && d[2] == 0) throw UsageError("--direction must not be zero");
    }
  }
  return sweep(section, o);
}

// Region options of pillow: at most one of --all, --hexes, --box, --sphere.
std::vector<std::uint8_t> pillow_shrink_set(const HexMesh& in, const GenerateArgs& a) {
  if (a.all) return std::vector<std::uint8_t>(in.hex_count(), 1);
  if (!a.box.empty()) {
    const auto b = parse_numbers(a.box, 6, "--box");
    return hexes_in_box(in, {b[0], b[1], b[2], b[3], b[4], b[5]});
  }
  if (!a.sphere.empty()) {
    const auto b = parse_numbers(a.sphere, 4, "--sphere");
    return hexes_in_sphere(in, {b[0], b[1], b[2]}, b[3]);
  }
  std::vector<std::uint8_t> shrink(in.hex_count(), 0);
  for (std::uint32_t h : parse_ids(a.hexes, "--hexes")) {
    if (h >= in.hex_count()) throw UsageError("--hexes: hex " + std::to_string(h) + " does not exist");
    shrink[h] = 1;
  }
  return shrink;
}

// pillow and cut can be given shrink sets whose hexes meet the rest only along an edge or at a
// corner; the pillow of such a set is not a manifold mesh. Refused here, with the failed checks,
// rather than written.
std::string failed_checks(const HexMesh& m) {
  const Topology topo = Topology::build(m);
  const ValidationReport report = validate(m, topo);
  std::string failed;
  for (const CheckResult& c : report.checks) {
    if (!c.failed()) continue;
    if (!failed.empty()) failed += ", ";
    failed += c.name;
  }
  return failed;
}

// `input`, when given, is validated only when the result is not valid, to tell an input that
// was already invalid from a shrink set the operation cannot handle.
void require_valid(const HexMesh& m, const char* what, const HexMesh* input = nullptr) {
  const std::string failed = failed_checks(m);
  if (failed.empty()) return;
  if (input != nullptr) {
    const std::string input_failed = failed_checks(*input);
    if (!input_failed.empty()) {
      throw InvalidMeshError(std::string(what) + ": the input is not a valid mesh (" + input_failed +
                             "; see hexproof validate), so neither is the result");
    }
  }
  throw InvalidMeshError(std::string(what) + ": the result would not be a valid mesh (" + failed +
                         "); the shrink set probably touches the rest only along an edge or at a corner, "
                         "or its boundary has a saddle corner no straight-edged pillow can untangle");
}

// "x,y,z;x,y,z;..." -> voxels; throws UsageError naming the bad item.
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
      throw UsageError("--voxels: cannot read '" + item + "' (expected x,y,z)");
    }
    out.push_back(v);
  }
  if (out.empty()) throw UsageError("--voxels: no voxel given");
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
      if (used != item.size() || v > 0xFFFFFFFEul) throw UsageError(item);
      out.push_back(static_cast<std::uint32_t>(v));
    } catch (const std::exception&) {
      throw UsageError(std::string(what) + ": '" + item + "' is not a non-negative integer");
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
    HexMesh m = make_polycube(
        a.random_voxel_count > 0 ? random_voxels(a.random_voxel_count, a.seed) : parse_voxels(a.voxels), a.subdiv);
    if (!a.pad) return m;
    HexMesh padded = pad(m);
    require_valid(padded, "polycube --pad");
    return padded;
  }
  if (a.kind == "tetsplit") {
    const TriangleSurface surface = a.surface.empty() ? builtin_surface(a.shape) : read_surface(a.surface);
    return tetsplit(surface, {a.quality, a.max_volume});
  }
  if (a.kind == "sweep") return make_sweep(a);
  if (a.kind == "octree") {
    const TriangleSurface surface = a.surface.empty() ? builtin_surface(a.shape) : read_surface(a.surface);
    OctreeMesh o = octree_around_surface(surface, {a.octree_levels, a.octree_resolution, a.octree_margin});
    const OctreeStats& s = o.stats;
    std::string per_level;
    for (std::uint32_t l = 0; l <= a.octree_levels; ++l) {
      per_level += (l ? ", " : "") + std::to_string(s.leaves_per_level[l]);
    }
    std::fprintf(stderr,
                 "hexproof: octree: leaves per level %s; templates: %zu whole, %zu corner, %zu edge, %zu face; "
                 "refined %zu cells at the surface, %zu more to balance, %zu more where no template fits\n",
                 per_level.c_str(), s.whole, s.corner, s.edge, s.face, s.refined_by_criterion, s.refined_for_balance,
                 s.refined_for_templates);
    return std::move(o.mesh);
  }
  const HexMesh in = read_mesh(a.input).mesh;
  if (a.kind == "relabel") return relabel(in, a.seed);
  if (a.kind == "perturb") return perturb(in, a.amplitude, a.seed);
  if (a.kind == "mirror") return mirror(in, a.axis == "x" ? 0 : a.axis == "y" ? 1 : 2);
  if (a.kind == "pillow") {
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
  if (a.kind == "graft") {
    std::vector<std::uint8_t> shrink;
    if (!a.box.empty()) {
      const auto b = parse_numbers(a.box, 6, "--box");
      shrink = hexes_under_boundary_box(in, {b[0], b[1], b[2], b[3], b[4], b[5]});
    } else {
      const auto b = parse_numbers(a.sphere, 4, "--sphere");
      shrink = hexes_under_boundary_ball(in, {b[0], b[1], b[2]}, b[3]);
    }
    HexMesh m = graft(in, shrink, a.inset, a.smooth);
    std::fprintf(stderr, "hexproof: graft: %lld hexes under the region, %zu new hexes\n",
                 static_cast<long long>(std::count(shrink.begin(), shrink.end(), 1)), m.hex_count() - in.hex_count());
    require_valid(m, "graft", &in);
    return m;
  }
  if (a.kind == "cut") {
    CutOptions o;
    o.inset = a.inset;
    o.smooth_passes = a.cut_smooth;
    o.layers = a.cut_layers;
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
  if (a.kind == "extract") {
    const auto ends = parse_ids(a.edge, "--edge");
    if (ends.size() != 2) throw UsageError("--edge takes two vertex ids A,B");
    try {
      return extract_sheet(in, ends[0], ends[1]);
    } catch (const ExtractionRefused& e) {
      throw std::runtime_error(std::string("cannot extract the sheet of edge ") + a.edge + ": " + e.what());
    }
  }
  if (a.kind == "dice") {
    if (a.all) return dice(in, a.times);
    const auto ends = parse_ids(a.edge, "--edge");
    if (ends.size() != 2) throw UsageError("--edge takes two vertex ids A,B");
    const Topology topo = Topology::build(in);
    std::vector<std::uint8_t> flags(FineDual::build(topo).sheet_count(), 0);
    flags[sheet_of_edge(in, ends[0], ends[1])] = 1;
    return dice(in, a.times, flags);
  }
  throw InternalError("unknown generator " + a.kind);
}

// make(), with the input file named in the errors that concern it (ParseError already does).
HexMesh make_naming_input(const GenerateArgs& a) {
  if (a.input.empty()) return make(a);
  try {
    return make(a);
  } catch (const ParseError&) {
    throw;
  } catch (const InvalidMeshError& e) {
    throw InvalidMeshError(a.input + ": " + e.what());
  } catch (const InputError& e) {
    throw InputError(a.input + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(a.input + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(a.input + ": " + e.what());
  }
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
  auto* poly_voxels = poly->add_option("--voxels", a->voxels, "Voxels as 'x,y,z;x,y,z;...'");
  poly->add_option("--random", a->random_voxel_count,
                   "Instead, N random face-connected voxels grown from the origin (manifold boundary)")
      ->check(CLI::Range(1u, 100000u))
      ->excludes(poly_voxels);
  poly->add_option("--seed", a->seed, "Seed of --random (same seed, same bytes)")->capture_default_str();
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

  auto* oct = cmd->add_subcommand("octree",
                                  "A box around a closed surface, its cells refined by thirds where they meet the "
                                  "surface, balanced and made conformal with transition templates");
  oct->add_option("--shape", a->shape, "Built-in surface")
      ->check(CLI::IsMember({"sphere", "ellipsoid", "torus", "box-hole"}))
      ->capture_default_str();
  oct->add_option("--surface", a->surface, "A surface file instead (.off, .obj, .stl, read with CGAL)");
  oct->add_option("--levels", a->octree_levels, "Refinement levels (each cuts a cell into 3 x 3 x 3)")
      ->check(CLI::Range(0u, kMaxOctreeLevels))
      ->capture_default_str();
  oct->add_option("--resolution", a->octree_resolution, "Level-0 cells along the box's longest side")
      ->check(CLI::Range(1u, 1024u))
      ->capture_default_str();
  oct->add_option("--margin", a->octree_margin, "Room around the surface, as a fraction of its longest side")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  output(oct);

  auto* sweep = cmd->add_subcommand("sweep",
                                    "Sweep a quad surface (--base disk|annulus|fan|square or --quads FILE) along a "
                                    "line (--layers) or around the z axis (--revolve-steps), optionally twisted; "
                                    "without one, revolve an M x M square with quarter turns");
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
  sweep->add_option("--base", a->base, "Built-in cross-section: disk (O-grid), annulus, fan or square")
      ->check(CLI::IsMember({"disk", "annulus", "fan", "square"}));
  sweep->add_option("--size", a->size, "Resolution of the built-in cross-section (cells; sides of the fan)")
      ->check(CLI::Range(1u, 4096u))
      ->capture_default_str();
  sweep->add_option("--quads", a->quads, "A quad surface to sweep instead (.mesh with Quadrilaterals, or .obj)");
  sweep->add_option("--height", a->height, "Extrusion: total length (default: 1 per layer)")
      ->check(CLI::PositiveNumber);
  sweep->add_option("--direction", a->direction,
                    "Extrusion direction dx,dy,dz (default: the surface's average normal)");
  sweep->add_option("--revolve-steps", a->revolve_steps, "Revolve around the z axis in S steps")
      ->check(CLI::Range(1u, 100000u));
  sweep
      ->add_option_function<double>(
          "--angle",
          [a](double v) {
            a->angle = v;
            a->angle_given = true;
          },
          "Revolve through this many degrees (360: a closed loop; default 360)")
      ->check(CLI::Range(0.0, 360.0));
  sweep->add_option("--twist", a->twist, "Degrees each layer turns about the sweep axis");
  sweep->add_option("--radius", a->radius, "Revolution: distance of a built-in cross-section's centre from the axis")
      ->check(CLI::PositiveNumber);
  output(sweep);

  auto* pil = cmd->add_subcommand("pillow", "Insert a sheet around a shrink set of hexes (--all: padding)");
  input(pil);
  auto* pil_all = pil->add_flag("--all", a->all, "Shrink set = the whole mesh");
  auto* pil_hexes = pil->add_option("--hexes", a->hexes, "Shrink set as hex ids 'a,b,c' (0-based)")->excludes(pil_all);
  auto* pil_box =
      pil->add_option("--box", a->box, "Shrink set = hexes with their centroid in the box x0,y0,z0,x1,y1,z1")
          ->excludes(pil_all)
          ->excludes(pil_hexes);
  pil->add_option("--sphere", a->sphere, "Shrink set = hexes with their centroid in the ball cx,cy,cz,r")
      ->excludes(pil_all)
      ->excludes(pil_hexes)
      ->excludes(pil_box);
  pil->add_option("--smooth", a->smooth,
                  "Laplacian passes over the new inner vertices (moves that would make a "
                  "scaled Jacobian non-positive are not made)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  pil->add_option("--inset", a->inset, "How far the inner copies move towards their hexes' centroids")
      ->check(CLI::Range(0.01, 0.9))
      ->capture_default_str();
  output(pil);

  auto* gra = cmd->add_subcommand("graft",
                                  "Capture a loop on the boundary: pillow the hexes under a boundary region "
                                  "without their boundary quads ([SJ08], grafting)");
  input(gra);
  auto* gra_box =
      gra->add_option("--box", a->box, "Region: boundary quads with their centroid in the box x0,y0,z0,x1,y1,z1");
  gra->add_option("--sphere", a->sphere, "Region: boundary quads with their centroid in the ball cx,cy,cz,r")
      ->excludes(gra_box);
  gra->add_option("--smooth", a->smooth, "Laplacian passes over the new inner vertices off the boundary")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  gra->add_option("--inset", a->inset, "How far the inner copies move towards their hexes' centroids")
      ->check(CLI::Range(0.01, 0.9))
      ->capture_default_str();
  output(gra);

  auto* cutc =
      cmd->add_subcommand("cut",
                          "Capture a closed triangle surface with new sheets: pillow the hexes inside it, "
                          "dice it into two sheets and move the quads between them onto it ([SJ08], mesh cutting)");
  input(cutc);
  cutc->add_option("--surface", a->surface, "Closed surface (.off, .obj, .stl, read with CGAL)")->required();
  cutc->add_option("--layers", a->cut_layers,
                   "New sheets: 2 dices the pillow and puts the quads between the two sheets on the surface, "
                   "1 puts the pillow's outer quads there")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
  cutc->add_option("--smooth", a->cut_smooth, "Laplacian passes over the new inner vertices afterwards")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cutc->add_option("--inset", a->inset, "How far the inner copies sit towards their hexes' centroids")
      ->check(CLI::Range(0.01, 0.9))
      ->capture_default_str();
  cutc->add_option("-o,--output", a->out, "File to write (.mesh, .vtk, .vtu, + .gz); without it, only the counts");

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

  // Every kind takes --seed, so that scripts can pass one to any of them; the kinds without
  // randomness say so when given one rather than ignoring it silently.
  for (CLI::App* sub : cmd->get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_option_no_throw("--seed") == nullptr) {
      sub->add_option("--seed", a->seed, "Accepted for uniform scripts; this kind has no randomness");
    }
  }

  return {cmd, [a, cmd]() {
            for (auto* sub : cmd->get_subcommands()) {
              a->kind = sub->get_name();
              static const char* const kRandom[] = {"polycube", "relabel", "perturb"};
              const bool random = std::find(std::begin(kRandom), std::end(kRandom), a->kind) != std::end(kRandom);
              if (!random && sub->count("--seed") > 0) {
                std::fprintf(stderr, "hexproof: note: %s has no randomness; --seed does not change its output\n",
                             a->kind.c_str());
              }
            }
            if (a->kind == "pillow" && !a->all && a->hexes.empty() && a->box.empty() && a->sphere.empty())
              throw UsageError("pillow needs --all, --hexes, --box or --sphere");
            if (a->kind == "graft" && a->box.empty() && a->sphere.empty())
              throw UsageError("graft needs --box or --sphere");
            if (a->kind == "dice" && !a->all && a->edge.empty())
              throw UsageError("dice needs --all or --edge A,B");
            if (a->kind == "polycube" && a->voxels.empty() && a->random_voxel_count == 0)
              throw UsageError("polycube needs --voxels or --random N");
            if (a->out.empty()) {  // cut without -o: the counts only
              const HexMesh m = make(*a);
              std::fprintf(stderr, "hexproof: %zu vertices, %zu hexes (not written)\n", m.vertex_count(),
                           m.hex_count());
              return 0;
            }
            writable_format_from_name(a->out);
            refuse_outputs_over_inputs({a->input, a->surface, a->quads}, {a->out});
            const HexMesh m = make_naming_input(*a);
            write_mesh(m, a->out);
            std::fprintf(stderr, "hexproof: wrote %s (%zu vertices, %zu hexes)\n", a->out.c_str(), m.vertex_count(),
                         m.hex_count());
            return 0;
          }};
}

}  // namespace hexproof::cli
