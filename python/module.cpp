// The `_hexproof` extension: the compiled half of `import hexproof` (the package layer in
// python/hexproof/ re-exports it with docstrings and the meshio conversion).
#include "python/bindings.h"

PYBIND11_MODULE(_hexproof, m) {
  namespace hp = hexproof::python;
  m.doc() = "hexproof's C++ pipeline (use the hexproof package, not this module)";
  hp::bind_exceptions(m);
  hp::bind_mesh(m);
  hp::bind_io(m);
  hp::bind_analysis(m);
  hp::bind_generators(m);
}
