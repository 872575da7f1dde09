// generate grid, polycube, tetsplit, octree and sweep: meshes made from parameters or a surface.
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/generate_kinds.h"
#include "generators/grid.h"
#include "generators/octree.h"
#include "generators/pillow.h"
#include "generators/polycube.h"
#include "generators/quad_surface_reader.h"
#include "generators/revolve.h"
#include "generators/surface_reader.h"
#include "generators/surfaces.h"
#include "generators/sweep.h"
#include "generators/tetgen_tetsplit.h"
#include "reference/mesh/errors.h"

using namespace hexproof::generators;

namespace hexproof::cli::generate {
namespace {

// The built-in closed surfaces of tetsplit and octree.
void add_shape(CLI::App* kind, std::string& shape) {
  kind->add_option("--shape", shape, "Built-in surface")
      ->check(CLI::IsMember({"sphere", "ellipsoid", "torus", "box-hole"}))
      ->capture_default_str();
}

TriangleSurface surface_of(const std::string& shape, const std::string& file) {
  return file.empty() ? builtin_surface(shape) : read_surface(file);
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

}  // namespace

Command add_grid(CLI::App& generate) {
  struct Args {
    std::uint32_t nx = 1, ny = 1, nz = 1;
    std::string warp = "none", out;
  };
  auto a = std::make_shared<Args>();
  auto* kind = generate.add_subcommand("grid", "Structured box of NX x NY x NZ unit cubes");
  kind->add_option("nx", a->nx, "Cells along x")->required()->check(CLI::Range(1u, 100000u));
  kind->add_option("ny", a->ny, "Cells along y")->required()->check(CLI::Range(1u, 100000u));
  kind->add_option("nz", a->nz, "Cells along z")->required()->check(CLI::Range(1u, 100000u));
  kind->add_option("--warp", a->warp, "Move the points without tangling: affine (shear) or smooth (sine)")
      ->check(CLI::IsMember({"none", "affine", "smooth"}))
      ->capture_default_str();
  add_output(kind, a->out);
  add_unused_seed(kind);
  return {kind, [a] {
            const GridWarp warp = a->warp == "affine"   ? GridWarp::kAffine
                                  : a->warp == "smooth" ? GridWarp::kSmooth
                                                        : GridWarp::kIdentity;
            return write_generated(a->out, {}, "", [&] { return warp_grid(make_grid(a->nx, a->ny, a->nz), warp); });
          }};
}

Command add_polycube(CLI::App& generate) {
  struct Args {
    std::string voxels, out;
    std::uint32_t random_count = 0, subdiv = 1;
    std::uint64_t seed = 1;
    bool pad = false;
  };
  auto a = std::make_shared<Args>();
  auto* kind = generate.add_subcommand("polycube", "Union of unit cubes, each split N x N x N, optionally padded");
  auto* cubes = kind->add_option_group("cubes", "The cubes: exactly one of");
  cubes->add_option("--voxels", a->voxels, "Voxels as 'x,y,z;x,y,z;...'");
  cubes
      ->add_option("--random", a->random_count,
                   "Instead, N random face-connected voxels grown from the origin (manifold boundary)")
      ->check(CLI::Range(1u, 100000u));
  cubes->require_option(1);
  kind->add_option("--seed", a->seed, "Seed of --random (same seed, same bytes)")->capture_default_str();
  kind->add_option("--subdiv", a->subdiv, "Subdivisions per cube edge")
      ->check(CLI::Range(1u, 64u))
      ->capture_default_str();
  kind->add_flag("--pad", a->pad, "Add a padding layer under the whole boundary");
  add_output(kind, a->out);
  return {kind, [a] {
            return write_generated(a->out, {}, "", [&] {
              const std::vector<Voxel> voxels =
                  a->random_count > 0 ? random_voxels(a->random_count, a->seed) : parse_voxels(a->voxels);
              HexMesh m = make_polycube(voxels, a->subdiv);
              if (!a->pad) return m;
              HexMesh padded = pad(m);
              require_valid(padded, "polycube --pad");
              return padded;
            });
          }};
}

Command add_tetsplit(CLI::App& generate) {
  struct Args {
    std::string shape = "sphere", surface, out;
    double max_volume = 0, quality = 1.414;
  };
  auto a = std::make_shared<Args>();
  auto* kind =
      generate.add_subcommand("tetsplit", "A closed surface tetrahedralized with TetGen, each tet split into 4 hexes");
  add_shape(kind, a->shape);
  kind->add_option("--surface", a->surface,
                   "A closed surface file instead (.off, .obj, .stl; other formats CGAL reads, such as .ply)");
  kind->add_option("--max-volume", a->max_volume, "TetGen volume bound (0: none)")->check(CLI::NonNegativeNumber);
  kind->add_option("--quality", a->quality, "TetGen radius-edge bound, 0 (no quality refinement) or at least 1")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  add_output(kind, a->out);
  add_unused_seed(kind);
  return {kind, [a] {
            return write_generated(a->out, {a->surface}, "", [&] {
              return tetsplit(surface_of(a->shape, a->surface), {a->quality, a->max_volume});
            });
          }};
}

namespace {
// What octree did, on stderr: leaves per level and how many cells each rule refined.
void print_octree_stats(const OctreeStats& s, std::uint32_t levels) {
  std::string per_level;
  for (std::uint32_t l = 0; l <= levels; ++l) per_level += (l ? ", " : "") + std::to_string(s.leaves_per_level[l]);
  std::fprintf(stderr,
               "hexproof: octree: leaves per level %s; templates: %zu whole, %zu corner, %zu edge, %zu face; "
               "refined %zu cells at the surface, %zu more to balance, %zu more where no template fits\n",
               per_level.c_str(), s.whole, s.corner, s.edge, s.face, s.refined_by_criterion, s.refined_for_balance,
               s.refined_for_templates);
}
}  // namespace

Command add_octree(CLI::App& generate) {
  struct Args {
    std::string shape = "sphere", surface, out;
    OctreeOptions options{2, 4, 0.25};
  };
  auto a = std::make_shared<Args>();
  auto* kind = generate.add_subcommand("octree",
                                       "A box around a closed surface, its cells refined by thirds where they meet the "
                                       "surface, balanced and made conformal with transition templates");
  add_shape(kind, a->shape);
  kind->add_option("--surface", a->surface,
                   "A closed surface file instead (.off, .obj, .stl; other formats CGAL reads, such as .ply)");
  kind->add_option("--levels", a->options.levels, "Refinement levels (each cuts a cell into 3 x 3 x 3)")
      ->check(CLI::Range(0u, kMaxOctreeLevels))
      ->capture_default_str();
  kind->add_option("--resolution", a->options.resolution, "Level-0 cells along the box's longest side")
      ->check(CLI::Range(1u, 1024u))
      ->capture_default_str();
  kind->add_option("--margin", a->options.margin, "Room around the surface, as a fraction of its longest side")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  add_output(kind, a->out);
  add_unused_seed(kind);
  return {kind, [a] {
            return write_generated(a->out, {a->surface}, "", [&] {
              OctreeMesh o = octree_around_surface(surface_of(a->shape, a->surface), a->options);
              print_octree_stats(o.stats, a->options.levels);
              return std::move(o.mesh);
            });
          }};
}

namespace {

struct SweepArgs {
  std::string base, quads, out;
  std::vector<double> direction;
  std::uint32_t cross = 1, steps = 12, quarter_turns = 0, fan = 0, layers = 1, size = 4, revolve_steps = 0;
  double height = 0, angle = 360, twist = 0, radius = 0;
  bool angle_given = false;
};

// The square cross-section revolved with quarter turns (the original form of the command).
HexMesh revolve_the_square(const SweepArgs& a) {
  if (a.twist != 0 || !a.direction.empty() || a.height != 0 || a.angle_given) {
    throw UsageError("sweep: --twist, --direction, --height and --angle need --base or --quads");
  }
  return revolve_square(a.cross, a.revolve_steps > 0 ? a.revolve_steps : a.steps, a.quarter_turns);
}

HexMesh make_sweep(const SweepArgs& a) {
  std::string base = a.base;
  std::uint32_t size = a.size;
  if (base.empty() && a.quads.empty() && a.fan >= 3) {
    base = "fan";
    size = a.fan;
  }
  if (base.empty() && a.quads.empty()) return revolve_the_square(a);
  if (!base.empty() && !a.quads.empty()) throw UsageError("sweep: give --base or --quads, not both");
  if (a.quarter_turns != 0)
    throw UsageError("sweep: --quarter-turns is for the square revolve; use --twist with --base");
  QuadSurface section = a.quads.empty() ? builtin_quads(base, size) : read_quad_surface(a.quads);
  SweepOptions o;
  o.revolve = a.revolve_steps > 0 || a.angle_given;
  o.twist_degrees = a.twist;
  if (o.revolve) {
    if (!a.direction.empty() || a.height != 0) {
      throw UsageError("sweep: --direction and --height extrude; they do not go with a revolution");
    }
    o.layers = a.revolve_steps > 0 ? a.revolve_steps : 12;
    o.angle_degrees = a.angle;
    // Built-in sections sit in the plane z = 0 around the origin: stand them beside the axis.
    if (a.quads.empty()) section = place_for_revolve(std::move(section), a.radius > 0 ? a.radius : 2.0);
  } else {
    o.layers = a.layers;
    o.height = a.height > 0 ? a.height : static_cast<double>(a.layers);
    if (!a.direction.empty()) {
      const std::vector<double>& d = a.direction;
      if (d[0] == 0 && d[1] == 0 && d[2] == 0) throw UsageError("--direction must not be zero");
      o.direction = {d[0], d[1], d[2]};
    }
  }
  return sweep(section, o);
}

// The options of the square revolve and of the built-in cross-sections.
void add_cross_section_options(CLI::App* kind, SweepArgs& a) {
  kind->add_option("--cross-section", a.cross, "Cells per side of the square cross-section")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  kind->add_option("--steps", a.steps, "Steps around the loop")->check(CLI::Range(3u, 100000u))->capture_default_str();
  kind->add_option("--quarter-turns", a.quarter_turns,
                   "Quarter turns of the cross-section over the loop (1: a "
                   "self-intersecting sheet, 2: Moebius sheets)")
      ->capture_default_str();
  kind->add_option("--fan", a.fan, "Extrude a K-gon split into K quads instead (centre valence K)")
      ->check(CLI::Range(3u, 64u));
  kind->add_option("--layers", a.layers, "Layers of the extrusion")
      ->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  kind->add_option("--base", a.base, "Built-in cross-section: disk (O-grid), annulus, fan or square")
      ->check(CLI::IsMember({"disk", "annulus", "fan", "square"}));
  kind->add_option("--size", a.size, "Resolution of the built-in cross-section (cells; sides of the fan)")
      ->check(CLI::Range(1u, 4096u))
      ->capture_default_str();
  kind->add_option("--quads", a.quads, "A quad surface to sweep instead (.mesh with Quadrilaterals, or .obj)");
}

// The options of the path: a line or a revolution about the z axis, and the twist.
void add_path_options(CLI::App* kind, SweepArgs& a) {
  kind->add_option("--height", a.height, "Extrusion: total length (default: 1 per layer)")->check(CLI::PositiveNumber);
  add_numbers(kind, "--direction", a.direction, 3,
              "Extrusion direction dx,dy,dz (default: the surface's average normal)");
  kind->add_option("--revolve-steps", a.revolve_steps, "Revolve around the z axis in S steps")
      ->check(CLI::Range(1u, 100000u));
  kind->add_option_function<double>(
          "--angle",
          [&a](double v) {
            a.angle = v;
            a.angle_given = true;
          },
          "Revolve through this many degrees (360: a closed loop; default 360)")
      ->check(CLI::Range(0.0, 360.0));
  kind->add_option("--twist", a.twist, "Degrees each layer turns about the sweep axis");
  kind->add_option("--radius", a.radius, "Revolution: distance of a built-in cross-section's centre from the axis")
      ->check(CLI::PositiveNumber);
}

}  // namespace

Command add_sweep(CLI::App& generate) {
  auto a = std::make_shared<SweepArgs>();
  auto* kind = generate.add_subcommand("sweep",
                                       "Sweep a quad surface (--base disk|annulus|fan|square or --quads FILE) along a "
                                       "line (--layers) or around the z axis (--revolve-steps), optionally twisted; "
                                       "without one, revolve an M x M square with quarter turns");
  add_cross_section_options(kind, *a);
  add_path_options(kind, *a);
  add_output(kind, a->out);
  add_unused_seed(kind);
  return {kind, [a] { return write_generated(a->out, {a->quads}, "", [&] { return make_sweep(*a); }); }};
}

}  // namespace hexproof::cli::generate
