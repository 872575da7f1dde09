#include "generators/surface_reader.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <stdexcept>

namespace hexproof::generators {

TriangleSurface read_surface(const std::filesystem::path& path) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Kernel::Point_3;
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(path.string(), points, polygons) || points.empty()) {
    throw std::runtime_error(path.string() + ": cannot read a surface (expected .off, .obj or .stl)");
  }
  PMP::orient_polygon_soup(points, polygons);
  CGAL::Surface_mesh<Point> mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  if (!CGAL::is_closed(mesh)) throw std::runtime_error(path.string() + ": the surface is not closed");
  PMP::triangulate_faces(mesh);
  TriangleSurface s;
  std::vector<std::uint32_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  for (auto v : mesh.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(s.points.size() / 3);
    const Point& p = mesh.point(v);
    s.points.insert(s.points.end(), {p.x(), p.y(), p.z()});
  }
  for (auto f : mesh.faces()) {
    std::array<std::uint32_t, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (k < 3) t[k] = index[v.idx()];
      ++k;
    }
    if (k != 3) throw std::runtime_error(path.string() + ": a face is not a triangle after triangulation");
    s.triangles.push_back(t);
  }
  return s;
}

}  // namespace hexproof::generators
