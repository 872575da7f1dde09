// Helpers shared by the reader and writer tests.
#pragma once

#include <functional>

#include <gtest/gtest.h>

#include <array>
#include <initializer_list>
#include <string>

#include "reference/io/mesh_io.h"
#include "reference/mesh/errors.h"
#include "reference/mesh/reference_cell.h"
#include "support/test_meshes.h"

namespace hexproof::testing {

// Writes `text` to a temporary file called `name`, reads it, and returns the ParseError
// message (failing the test if reading succeeds or throws anything else).
inline std::string read_error(const std::string& name, const std::string& text) {
  const auto path = write_temp(name, text);
  try {
    read_mesh(path);
  } catch (const ParseError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ParseError: " << e.what();
    return {};
  }
  ADD_FAILURE() << name << " was read without error";
  return {};
}

// Asserts the message contains each piece (file name, "name:LINE:", the problem...).
inline void expect_contains(const std::string& message, std::initializer_list<std::string> pieces) {
  for (const auto& p : pieces) EXPECT_NE(message.find(p), std::string::npos) << "missing '" << p << "' in: " << message;
}

// The message of the ParseError `f` throws (a test failure when it throws none).
inline std::string parse_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParseError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ParseError";
  return {};
}

inline ReadResult read_text(const std::string& name, const std::string& text) {
  return read_mesh(write_temp(name, text));
}

// The smallest corner determinant of hex h (positive for an untangled, positively oriented hex).
inline double min_corner_jacobian(const HexMesh& m, std::uint32_t h) {
  double smallest = 1e300;
  const auto hex = m.hex(HexId(h));
  for (int v = 0; v < 8; ++v) {
    const Point3 p = m.point(VertexId(hex[v]));
    double e[3][3];
    for (int k = 0; k < 3; ++k) {
      const Point3 q = m.point(VertexId(hex[cell::kCornerNeighbours[v][k]]));
      e[k][0] = q.x - p.x;
      e[k][1] = q.y - p.y;
      e[k][2] = q.z - p.z;
    }
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                       e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    smallest = std::min(smallest, det);
  }
  return smallest;
}

}  // namespace hexproof::testing
