// The invalid stops: small meshes built by hand, each breaking one of the conditions a hex mesh
// (and the sheet arrangement dual to it) must meet, which the validator names.
#include "tour/stops.h"

#include <array>

#include "generators/diagonal_pair.h"

using namespace hexproof::generators;

namespace hexproof::tour {
namespace {

HexMesh unit_cube(double x, double y, double z) {
  HexMesh m;
  const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (const auto& p : c) m.add_vertex(x + p[0], y + p[1], z + p[2]);
  m.add_hex({0, 1, 2, 3, 4, 5, 6, 7});
  return m;
}

// Cube A and a second hex B that wraps around A's vertical edge 2-6 (at x = y = 1): B uses A's
// faces x+ {1,2,6,5} and y+ {3,7,6,2} and two new vertices 8, 9 out at (2, 2). So A and B share
// two faces (a hex doublet), the edge 2-6 lies in those two hexes only (an interior edge of
// valence 2), and the bottom quads {0,1,2,3} of A and {2,1,8,3} of B share the edges 1-2 and 2-3
// (a boundary face doublet). No placement of the points makes both hexes positive.
HexMesh chevron_doublet() {
  HexMesh m = unit_cube(0, 0, 0);
  m.add_vertex(2, 2, 0);  // 8
  m.add_vertex(2, 2, 1);  // 9
  m.add_hex({2, 1, 8, 3, 6, 5, 9, 7});
  return m;
}

// Two unit cubes: the second's corner 0 (and, with `edge`, its corner 4) glued to the first's
// corner 2 (and 6). With a vertex in common they touch at a point; with an edge, along a line.
HexMesh touching_cubes(bool edge) {
  HexMesh m = unit_cube(0, 0, 0);
  const HexMesh b = unit_cube(1, 1, 0);
  std::array<std::uint32_t, 8> ids{};
  for (std::uint32_t v = 0; v < 8; ++v) {
    if (v == 0)
      ids[v] = 2;
    else if (v == 4 && edge)
      ids[v] = 6;
    else {
      ids[v] = static_cast<std::uint32_t>(m.vertex_count());
      const Point3 p = b.point(VertexId(v));
      m.add_vertex(p.x, p.y, p.z);
    }
  }
  m.add_hex(ids);
  return m;
}

// Four hexes around a vertex v on a flat top, whose only two top quads share both top edges at v
// (v-a and v-b, a boundary face doublet) while no two hexes share more than one face. The link
// of v is a disk bounded by two edges (the quads), cut into four triangles (the hexes) by two
// inner points c and d: hexes (a b c), (a c d), (b d c), (b a d). Both top quads have an angle
// of 180 degrees at v, so the two hexes under them are flat there (degenerate_hex).
HexMesh lone_face_doublet() {
  HexMesh m;
  const double p[16][3] = {{0, 0, 0},    {-1, 0, 0},    {1, 0, 0},     {0, 1, 0},     {0, -1, 0},  {0, 0.4, -1},
                           {0, -0.4, -1}, {-1, 0.4, -1}, {1, 0.4, -1}, {0, 0, -2},    {-1, -0.4, -1}, {1, -0.4, -1},
                           {0, 1, -1.5}, {-1, 0, -2},   {1, 0, -2},    {0, -1, -1.5}};
  for (const auto& q : p) m.add_vertex(q[0], q[1], q[2]);
  // v 0, a 1, b 2, top quad corners 3 (y > 0) and 4 (y < 0), c 5, d 6, face corners 7-11, far corners 12-15.
  m.add_hex({0, 1, 3, 2, 5, 7, 12, 8});
  m.add_hex({0, 1, 7, 5, 6, 10, 13, 9});
  m.add_hex({0, 2, 11, 6, 5, 8, 14, 9});
  m.add_hex({0, 2, 4, 1, 6, 11, 15, 10});
  return m;
}

Highlight check_only(const char* name) { return Highlight{{}, name, {}}; }

}  // namespace

Stop hex_doublet_stop() {
  Stop s;
  s.name = "hex-doublet";
  s.mesh = chevron_doublet();
  s.text = {
      "Mitchell's conditions: a hex doublet",
      "Two hexes that share two faces: the validator fails hex_doublet, and no geometry can make both hexes good.",
      {"A hex mesh is dual to an arrangement of sheets only when that arrangement meets a few conditions (Mitchell's, "
       "surveyed in [SJ08]); hexproof checks each in primal form, on the hexes themselves. The first mesh breaking "
       "one: a cube and a second hex bent around one of the cube's vertical edges, so that the two hexes share two "
       "faces. The check hex_doublet lists both hexes.",
       "The edge between the two shared faces lies in these two hexes only: an interior edge of valence 2. Around it "
       "the two shared faces would have to meet at 180 degrees for both hexes to be convex, so at least one hex is "
       "inverted or flat whatever the coordinates (here inverted_hex fails too).",
       "Pillowing (stop 2) is the repair meshers use: a sheet inserted between the two hexes separates the faces."},
      "The pink markers: the centres of the two hexes of hex_doublet, listed in the Validation panel.",
      "Click the other failed checks in the Validation panel (interior_edge_of_valence_2, boundary_face_doublet, "
      "inverted_hex) and watch which markers light up.",
      "[SJ08] §3.1.1, §3.2.1.1"};
  s.highlight = [](const Analysis&) { return check_only("hex_doublet"); };
  return s;
}

Stop valence2_edge_stop() {
  Stop s;
  s.name = "valence-2-edge";
  s.mesh = make_diagonal_pair();
  s.text = {
      "Mitchell's conditions: an interior edge of valence 2",
      "A square prism split along its diagonal into two hexes: the edge in the middle lies in two hexes only, which "
      "the validator reports as interior_edge_of_valence_2.",
      {"Inside a hex mesh every edge is surrounded by its hexes, one wedge each. Each wedge is the hex's angle at "
       "that edge, less than 180 degrees in a good hex, so at least three hexes must meet at an interior edge; four "
       "is the regular case, three and five the usual singular ones.",
       "Here a square prism is cut along its diagonal into two hexes, each a triangular prism whose fourth corner "
       "sits on the diagonal's midpoint. The vertical edge through that midpoint is inside the mesh and lies in "
       "just these two hexes: valence 2, which interior_edge_of_valence_2 reports, naming the edge. Going around "
       "it one crosses the two halves of the diagonal face, both shared by the same two hexes, so the edge always "
       "comes with a hex doublet (hex_doublet names the two hexes). Both hexes are flat at the edge (two angles of "
       "180 degrees: degenerate_hex), and their top and bottom quads share two edges (boundary_face_doublet)."},
      "The pink marker of interior_edge_of_valence_2: the midpoint of the vertical edge in the middle.",
      "Untick \"boundary\" and look from above: the two hexes are the two triangles of the square, each with a "
      "straight angle at the centre.",
      "[SJ08] §3.1.1"};
  s.highlight = [](const Analysis&) { return check_only("interior_edge_of_valence_2"); };
  return s;
}

Stop face_doublet_stop() {
  Stop s;
  s.name = "face-doublet";
  s.mesh = lone_face_doublet();
  s.text = {
      "Mitchell's conditions: a face doublet without a hex doublet",
      "Two boundary quads sharing two edges while no two hexes share two faces: boundary_face_doublet fails, "
      "hex_doublet does not.",
      {"A face doublet is two quads with two edges in common. The previous stop had one as a side effect of its hex "
       "doublet; here there is no hex doublet at all. Four hexes sit around a vertex of a flat top; only two of "
       "them reach the top, and their two top quads both use the two top edges at that vertex. The validator "
       "reports the pair as boundary_face_doublet (inside a mesh the check is interior_face_doublet), and "
       "hex_doublet passes: each pair of these hexes shares at most one face.",
       "On the boundary surface the doublet shows as a vertex with only two quads around it. Each of the two quads "
       "must then turn 180 degrees at that vertex to cover its side, so the hexes under them are flat there "
       "(degenerate_hex): a doublet can be untangled only by removing it, for instance by collapsing one of the "
       "two quads."},
      "The pink markers of boundary_face_doublet: the centres of the two top quads, on either side of the shared "
      "vertex.",
      "Click degenerate_hex in the Validation panel: its two hexes are the ones under the doublet's quads.",
      "[SJ08] §3.1.1"};
  s.highlight = [](const Analysis&) { return check_only("boundary_face_doublet"); };
  return s;
}

Stop vertex_link_stop() {
  Stop s;
  s.name = "vertex-link";
  s.mesh = touching_cubes(false);
  s.text = {
      "Mitchell's conditions: a vertex whose link is not a disk",
      "Two cubes touching at one corner: the shared vertex's link is two triangles, not a disk.",
      {"Around a vertex, the hexes that use it form its star; cutting the star with a small sphere gives the link, "
       "one triangle per hex. In a hex mesh the link of an inside vertex is a sphere and that of a boundary vertex a "
       "disk, so that the sheets around the vertex fill a ball.",
       "Here two cubes share only one corner. The link of that vertex is two separate triangles, neither a disk nor "
       "a sphere, and vertex_link_not_sphere_or_disk fails at it. Mitchell's condition on the boundary (the star of "
       "a boundary vertex is one disk) fails there as well."},
      "The pink marker of vertex_link_not_sphere_or_disk: the one shared vertex, where the two cubes touch.",
      "Click mitchell_4_boundary_star_is_one_disk in the Validation panel: it names the same vertex.",
      "[SJ08] §3.1.1"};
  s.highlight = [](const Analysis&) { return check_only("vertex_link_not_sphere_or_disk"); };
  return s;
}

Stop touching_edge_stop() {
  Stop s;
  s.name = "touching-edge";
  s.mesh = touching_cubes(true);
  s.text = {
      "Mitchell's conditions: two blocks touching along an edge",
      "Two cubes sharing one edge and nothing else: that edge is on four boundary quads, and its hexes form two "
      "separate fans.",
      {"Two cubes that touch along one edge share its two vertices and the edge itself, but no face. Going around "
       "that edge from hex to hex through faces, one cannot get from one cube to the other: the hexes at the edge "
       "form two fans instead of one, and the boundary surface passes through the edge twice (four quads instead of "
       "two).",
       "The validator reports it as boundary_edge_not_in_two_faces. The dual view says the same: the sheets of the "
       "two cubes never meet there, so the arrangement is not the dual of one hex mesh around that edge."},
      "The pink marker of boundary_edge_not_in_two_faces: the middle of the shared edge.",
      "Click mitchell_7_vertex_pair_has_one_edge_fan in the Validation panel: Mitchell's form of the same fault, "
      "named at the same edge.",
      "[SJ08] §3.1.1"};
  s.highlight = [](const Analysis&) { return check_only("boundary_edge_not_in_two_faces"); };
  return s;
}

}  // namespace hexproof::tour
