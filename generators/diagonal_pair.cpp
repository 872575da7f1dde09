#include "generators/diagonal_pair.h"

namespace hexproof::generators {

HexMesh make_diagonal_pair() {
  HexMesh m;
  const double p[5][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
  for (double z : {0.0, 1.0})
    for (const auto& q : p) m.add_vertex(q[0], q[1], z);
  m.add_hex({4, 0, 1, 2, 9, 5, 6, 7});
  m.add_hex({4, 2, 3, 0, 9, 7, 8, 5});
  return m;
}

}  // namespace hexproof::generators
