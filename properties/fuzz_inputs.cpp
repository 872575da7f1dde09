// CGAL's headers compile in this file only.
#include "properties/fuzz_inputs.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <ostream>
#include <stdexcept>

#include "reference/io/atomic_file.h"

using namespace hexproof::generators;

namespace hexproof::properties {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

void soup(const TriangleSurface& s, std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons) {
  for (std::size_t i = 0; i < s.points.size(); i += 3)
    points.emplace_back(s.points[i], s.points[i + 1], s.points[i + 2]);
  for (const auto& t : s.triangles) polygons.push_back({t[0], t[1], t[2]});
}
}  // namespace

SurfaceRecipe random_surface_recipe(SplitMix64& rng) {
  static const char* shapes[4] = {"sphere", "ellipsoid", "torus", "box-hole"};
  SurfaceRecipe r;
  r.shape = shapes[rng.below(4)];
  r.level = static_cast<int>(rng.below(3));
  if (r.shape == "ellipsoid") {
    r.a = 0.5 + 1.5 * rng.unit();
    r.b = 0.5 + 1.5 * rng.unit();
    r.c = 0.5 + 1.5 * rng.unit();
  } else if (r.shape == "torus") {
    r.a = 1.5 + rng.unit();        // R
    r.b = 0.3 + 0.6 * rng.unit();  // r < R - 0.6
  }
  r.bump = rng.below(2) ? 0.25 * rng.unit() : 0.0;
  r.seed = rng.below(1000);
  return r;
}

std::string describe(const SurfaceRecipe& r) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s level %d axes %.3g %.3g %.3g bump %.3g seed %llu", r.shape.c_str(), r.level, r.a,
                r.b, r.c, r.bump, static_cast<unsigned long long>(r.seed));
  return buf;
}

TriangleSurface build_surface(const SurfaceRecipe& r) {
  TriangleSurface s;
  if (r.shape == "sphere") {
    s = sphere_surface(r.level);
  } else if (r.shape == "ellipsoid") {
    s = ellipsoid_surface(r.a, r.b, r.c, r.level);
  } else if (r.shape == "torus") {
    s = torus_surface(r.a, r.b, 8 + 8 * r.level, 4 + 4 * r.level);
  } else {
    s = box_hole_surface();
  }
  if (r.bump > 0) {
    // A smooth bump around a random direction, pushing points away from the centroid.
    SplitMix64 rng(r.seed);
    double d[3] = {rng.unit() - 0.5, rng.unit() - 0.5, rng.unit() - 0.5};
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) + 1e-12;
    double c[3] = {0, 0, 0};
    const std::size_t np = s.points.size() / 3;
    for (std::size_t i = 0; i < np; ++i)
      for (int k = 0; k < 3; ++k) c[k] += s.points[3 * i + k] / static_cast<double>(np);
    for (std::size_t i = 0; i < np; ++i) {
      double p[3], len = 0, dot = 0;
      for (int k = 0; k < 3; ++k) {
        p[k] = s.points[3 * i + k] - c[k];
        len += p[k] * p[k];
      }
      len = std::sqrt(len) + 1e-12;
      for (int k = 0; k < 3; ++k) dot += p[k] / len * d[k] / n;
      const double f = 1 + r.bump * std::max(0.0, dot) * std::max(0.0, dot);
      for (int k = 0; k < 3; ++k) s.points[3 * i + k] = c[k] + p[k] * f;
    }
  }
  return s;
}

std::vector<SurfaceRecipe> coarser_surfaces(const SurfaceRecipe& r) {
  std::vector<SurfaceRecipe> out;
  if (r.shape != "sphere") {
    SurfaceRecipe s = r;
    s.shape = "sphere";
    s.a = s.b = s.c = 1;
    out.push_back(s);
  }
  if (r.level > 0) {
    SurfaceRecipe s = r;
    s.level = r.level - 1;
    out.push_back(s);
  }
  if (r.bump > 0) {
    SurfaceRecipe s = r;
    s.bump = 0;
    s.seed = 0;
    out.push_back(s);
  }
  return out;
}

bool surface_is_closed_and_embedded(const TriangleSurface& s) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  soup(s, points, polygons);
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return false;
  CGAL::Surface_mesh<Point> mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return CGAL::is_closed(mesh) && !PMP::does_self_intersect(mesh);
}

void write_surface(const TriangleSurface& s, const std::filesystem::path& path) {
  if (path.extension() == ".mesh") {
    io::AtomicFile file(path);
    std::ostream& out = file.stream();
    out.precision(17);
    out << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << s.points.size() / 3 << "\n";
    for (std::size_t i = 0; i < s.points.size(); i += 3)
      out << s.points[i] << " " << s.points[i + 1] << " " << s.points[i + 2] << " 0\n";
    out << "Triangles\n" << s.triangles.size() << "\n";
    for (const auto& t : s.triangles) out << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << " 0\n";
    out << "End\n";
    file.commit();
    return;
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  soup(s, points, polygons);
  if (!CGAL::IO::write_polygon_soup(path.string(), points, polygons, CGAL::parameters::stream_precision(17)))
    throw std::runtime_error(path.string() + ": cannot write the surface");
}

}  // namespace hexproof::properties
