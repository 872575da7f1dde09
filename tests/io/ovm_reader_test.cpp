// OpenVolumeMesh .ovm reader: hexes rebuilt from half-faces, their orientation, and errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "io_test_util.h"

namespace hexproof {
namespace {

using testing::expect_contains;
using testing::read_error;
using testing::read_text;

struct OvmOptions {
  bool store_faces_reversed = false;  // define each face inward, use half-face 2f+1
  int rotate_loops = 0;               // start each face loop at another corner
  bool reverse_edges = false;         // store edges b-a, use half-edge 2e+1
  int first_face = 4;                 // which local face the polyhedron lists first
};

// Writes a hex mesh as OVM ASCII the way OpenVolumeMesh does: shared edges and faces, each
// cell listing its six half-faces with normals pointing into the cell (what Cylinder.ovm
// shows, see CylinderHexesComeOutPositive).
std::string to_ovm(const HexMesh& m, const OvmOptions& o = {}) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> edge_of;  // sorted pair -> edge
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::map<std::vector<std::uint32_t>, std::uint32_t> face_of;  // sorted vertices -> face
  std::vector<std::vector<std::uint32_t>> faces;                // stored loops
  std::vector<std::vector<std::uint32_t>> cells;
  auto half_edge = [&](std::uint32_t a, std::uint32_t b) {
    const auto key = std::minmax(a, b);
    auto it = edge_of.find({key.first, key.second});
    if (it == edge_of.end()) {
      it = edge_of.emplace(std::pair{key.first, key.second}, static_cast<std::uint32_t>(edges.size())).first;
      edges.push_back(o.reverse_edges ? std::pair{key.second, key.first} : std::pair{key.first, key.second});
    }
    const auto e = it->second;
    return 2 * e + (edges[e].first == a ? 0u : 1u);
  };
  for (HexId h : m.hexes()) {
    std::vector<std::uint32_t> cell;
    for (int j = 0; j < 6; ++j) {
      const int f = (o.first_face + j) % 6;
      std::vector<std::uint32_t> loop;  // inward: the outward reference face run backwards
      for (int k = 0; k < 4; ++k) {
        loop.push_back(m.hex(h)[cell::kFaceVertices[f][(4 - k + o.rotate_loops) % 4]]);
      }
      std::vector<std::uint32_t> key = loop;
      std::sort(key.begin(), key.end());
      auto it = face_of.find(key);
      if (it == face_of.end()) {
        std::vector<std::uint32_t> stored = loop;
        if (o.store_faces_reversed) std::reverse(stored.begin(), stored.end());
        it = face_of.emplace(key, static_cast<std::uint32_t>(faces.size())).first;
        faces.push_back(stored);
      }
      const std::uint32_t face = it->second;
      // Same orientation as stored: half-face 2f, else 2f+1.
      const auto& s = faces[face];
      const auto at = std::find(s.begin(), s.end(), loop[0]) - s.begin();
      const bool same = s[(at + 1) % 4] == loop[1];
      cell.push_back(2 * face + (same ? 0 : 1));
    }
    cells.push_back(cell);
  }
  // Half-edges of the faces, in loop order.
  std::vector<std::vector<std::uint32_t>> face_half_edges;
  for (const auto& loop : faces) {
    std::vector<std::uint32_t> hes;
    for (std::size_t k = 0; k < loop.size(); ++k) hes.push_back(half_edge(loop[k], loop[(k + 1) % loop.size()]));
    face_half_edges.push_back(hes);
  }
  std::string out = "OVM ASCII\nVertices\n" + std::to_string(m.vertex_count()) + "\n";
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    out += std::to_string(m.coords[3 * v]) + " " + std::to_string(m.coords[3 * v + 1]) + " " +
           std::to_string(m.coords[3 * v + 2]) + "\n";
  }
  out += "Edges\n" + std::to_string(edges.size()) + "\n";
  for (auto [a, b] : edges) out += std::to_string(a) + " " + std::to_string(b) + "\n";
  out += "Faces\n" + std::to_string(faces.size()) + "\n";
  for (const auto& hes : face_half_edges) {
    out += std::to_string(hes.size());
    for (auto h : hes) {  // two appends: GCC 12 -O3 warns (-Wrestrict, a false positive) on " " + string
      out += ' ';
      out += std::to_string(h);
    }
    out += "\n";
  }
  out += "Polyhedra\n" + std::to_string(cells.size()) + "\n";
  for (const auto& c : cells) {
    out += std::to_string(c.size());
    for (auto hf : c) {
      out += ' ';
      out += std::to_string(hf);
    }
    out += "\n";
  }
  return out;
}

// The same hexes up to the choice of local vertex 0 and axes: compare per hex as sets, and
// check orientation by volume.
void expect_same_hexes_positive(const HexMesh& expected, const HexMesh& got) {
  ASSERT_EQ(got.coords, expected.coords);
  ASSERT_EQ(got.hex_count(), expected.hex_count());
  for (HexId h : got.hexes()) {
    auto a = std::vector<std::uint32_t>(expected.hex(h).begin(), expected.hex(h).end());
    auto b = std::vector<std::uint32_t>(got.hex(h).begin(), got.hex(h).end());
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << "hex " << h.value;
    EXPECT_GT(testing::min_corner_jacobian(got, h.value), 0) << "hex " << h.value;
  }
}

TEST(OvmReader, ReadsACubeInTheReferenceNumbering) {
  const ReadResult r = read_text("cube.ovm", to_ovm(testing::single_hex()));
  // The first half-face (z-, {0,3,2,1}) is the bottom and its first vertex is local 0.
  EXPECT_EQ(r.mesh, testing::single_hex());
  EXPECT_EQ(r.info.format, MeshFormat::kOvm);
  EXPECT_EQ(r.info.format_detail, "ovm ascii");
}

TEST(OvmReader, AnyFaceOrderLoopStartEdgeAndFaceOrientationGivesPositiveHexes) {
  const HexMesh ring = testing::hex_ring(6);
  for (int first = 0; first < 6; ++first) {
    for (int rotate = 0; rotate < 4; ++rotate) {
      for (int flags = 0; flags < 4; ++flags) {
        OvmOptions o;
        o.first_face = first;
        o.rotate_loops = rotate;
        o.store_faces_reversed = flags & 1;
        o.reverse_edges = flags & 2;
        SCOPED_TRACE(::testing::Message() << "first " << first << " rotate " << rotate << " flags " << flags);
        // Coordinates go through std::to_string: compare against the mesh as written.
        const ReadResult written = read_text("ring.ovm", to_ovm(ring, o));
        const ReadResult reference = read_text("ring_ref.ovm", to_ovm(ring));
        expect_same_hexes_positive(reference.mesh, written.mesh);
      }
    }
  }
}

TEST(OvmReader, CylinderHexesComeOutPositive) {
  if (!testing::shared_corpus_present()) GTEST_SKIP() << "shared corpus absent at " << testing::shared_corpus();
  const ReadResult r = read_mesh(testing::shared_corpus() / "OpenVolumeMesh_testdata/Cylinder.ovm");
  ASSERT_EQ(r.mesh.hex_count(), 288u);
  ASSERT_EQ(r.mesh.vertex_count(), 399u);
  int positive = 0;
  for (std::uint32_t h = 0; h < r.mesh.hex_count(); ++h) positive += testing::min_corner_jacobian(r.mesh, h) > 0;
  EXPECT_EQ(positive, 288);
}

TEST(OvmReader, CommentsBlankLinesCrlfAndProperties) {
  std::string text = to_ovm(testing::single_hex());
  std::string crlf;
  for (char c : text) {
    if (c == '\n')
      crlf += "\r\n";
    else
      crlf += c;
  }
  crlf = "# a comment\r\n\r\n" + crlf + "vprop\r\ndouble \"weight\"\r\n1\r\n2\r\n";
  const ReadResult r = read_text("comments.ovm", crlf);
  EXPECT_EQ(r.mesh, testing::single_hex());
  ASSERT_EQ(r.info.skipped.size(), 1u);
  EXPECT_EQ(r.info.skipped[0].rfind("properties from line", 0), 0u);
}

TEST(OvmReader, BinaryOvmbIsRefused) {
  expect_contains(read_error("cyl.ovmb", std::string("OVMB\n\r\n\xff\1\1\3\2", 12)),
                  {"cyl.ovmb: byte 0:", "binary OpenVolumeMesh (.ovmb) is not supported"});
  expect_contains(read_error("renamed.ovm", std::string("OVMB\n\r\n\xff", 8)),
                  {"renamed.ovm: byte 0:", "binary OpenVolumeMesh (.ovmb) is not supported"});
}

TEST(OvmReader, PolyhedronThatIsNotAHex) {
  // A cube cell listing only five of its faces.
  std::string text = to_ovm(testing::single_hex());
  const auto at = text.find("Polyhedra\n1\n6 ");
  ASSERT_NE(at, std::string::npos);
  std::string five = text.substr(0, at) + "Polyhedra\n1\n5 0 2 4 6 8\n";
  const auto line =
      std::to_string(1 + std::count(five.begin(), five.begin() + static_cast<std::ptrdiff_t>(at), '\n') + 2);
  expect_contains(read_error("five.ovm", five),
                  {"five.ovm:" + line + ":", "polyhedron 0 has 5 faces", "not a hexahedron"});
  // Six faces, one used twice.
  std::string twice = text.substr(0, at) + "Polyhedra\n1\n6 0 2 4 6 8 8\n";
  expect_contains(read_error("twice.ovm", twice), {"twice.ovm:" + line + ":", "polyhedron 0 is not a hexahedron"});
  // Six faces, one with the wrong orientation.
  std::string flipped = text.substr(0, at) + "Polyhedra\n1\n6 1 2 4 6 8 10\n";
  expect_contains(read_error("flipped.ovm", flipped),
                  {"flipped.ovm:" + line + ":", "polyhedron 0 is not a hexahedron", "not consistently oriented"});
}

TEST(OvmReader, TriangleFaceInACell) {
  const std::string text =
      "OVM ASCII\nVertices\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nEdges\n6\n0 1\n1 2\n2 0\n0 3\n1 3\n2 3\n"
      "Faces\n4\n3 0 2 4\n3 6 9 1\n3 8 11 3\n3 10 7 5\nPolyhedra\n1\n4 1 3 5 7\n";
  expect_contains(read_error("tet.ovm", text), {"tet.ovm:24:", "polyhedron 0 has 4 faces"});
  const std::string six =
      "OVM ASCII\nVertices\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nEdges\n6\n0 1\n1 2\n2 0\n0 3\n1 3\n2 3\n"
      "Faces\n4\n3 0 2 4\n3 6 9 1\n3 8 11 3\n3 10 7 5\nPolyhedra\n1\n6 1 3 5 7 1 3\n";
  expect_contains(read_error("tri.ovm", six), {"tri.ovm:24:", "face 0 has 3 sides"});
}

TEST(OvmReader, IndexErrors) {
  const std::string head = "OVM ASCII\nVertices\n2\n0 0 0\n1 0 0\nEdges\n1\n0 2\n";
  expect_contains(read_error("edge.ovm", head),
                  {"edge.ovm:8:", "edge 0 references vertex 2 but the file has 2 vertices"});
  const std::string faces = "OVM ASCII\nVertices\n3\n0 0 0\n1 0 0\n0 1 0\nEdges\n3\n0 1\n1 2\n2 0\nFaces\n1\n3 0 2 6\n";
  expect_contains(read_error("half_edge.ovm", faces),
                  {"half_edge.ovm:14:", "face 0 references half-edge 6 but the file has 6 half-edges"});
  const std::string broken =
      "OVM ASCII\nVertices\n3\n0 0 0\n1 0 0\n0 1 0\nEdges\n3\n0 1\n1 2\n2 0\nFaces\n1\n3 0 4 2\n";
  expect_contains(read_error("loop.ovm", broken),
                  {"loop.ovm:14:", "face 0: half-edge 4 does not start where half-edge 0 ends"});
  std::string cells = to_ovm(testing::single_hex());
  const auto at = cells.find("Polyhedra\n1\n6 ");
  cells = cells.substr(0, at) + "Polyhedra\n1\n6 0 2 4 6 8 12\n";
  expect_contains(read_error("half_face.ovm", cells),
                  {"half_face.ovm:" + std::to_string(std::count(cells.begin(), cells.end(), '\n')) + ":",
                   "references half-face 12 but the file has 12 half-faces"});
}

TEST(OvmReader, HeaderCountsAndTruncation) {
  expect_contains(read_error("header.ovm", "OVM BINARY\n"), {"header.ovm:1:", "expected 'OVM ASCII'"});
  expect_contains(read_error("empty.ovm", ""), {"empty.ovm:1:", "expected 'OVM ASCII'"});
  expect_contains(read_error("noedges.ovm", "OVM ASCII\nVertices\n1\n0 0 0\nFaces\n0\n"),
                  {"noedges.ovm:5:", "expected Edges, found 'Faces'"});
  expect_contains(read_error("count.ovm", "OVM ASCII\nVertices\n-1\n"), {"count.ovm:3:", "negative Vertices count -1"});
  expect_contains(read_error("bigcount.ovm", "OVM ASCII\nVertices\n1000000\n0 0 0\n"),
                  {"bigcount.ovm:3:", "Vertices count 1000000 needs at least"});
  expect_contains(read_error("short.ovm", "OVM ASCII\nVertices\n2\n0.000 0.000 0.000\n1.000 0.000"),
                  {"short.ovm:5:", "unexpected end of file while reading vertex coordinate"});
  expect_contains(read_error("nopoly.ovm", "OVM ASCII\nVertices\n0\nEdges\n0\nFaces\n0\n"),
                  {"nopoly.ovm:8:", "unexpected end of file while reading Polyhedra"});
  expect_contains(read_error("nan.ovm", "OVM ASCII\nVertices\n1\n0 nan 0\n"), {"nan.ovm:4:", "not finite"});
  expect_contains(read_error("valence.ovm", "OVM ASCII\nVertices\n0\nEdges\n0\nFaces\n1\n999999999 1 2 3\n"),
                  {"valence.ovm:8:", "claims 999999999 half-edges"});
}

}  // namespace
}  // namespace hexproof
