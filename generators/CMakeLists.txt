file(GLOB HEXPROOF_GENERATOR_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(hexproof_generators ${HEXPROOF_GENERATOR_SOURCES})
# TetGen (libtet1.5-dev) is used as a library: its header needs TETLIBRARY.
find_library(HEXPROOF_TETGEN_LIBRARY NAMES tet REQUIRED)
target_compile_definitions(hexproof_generators PRIVATE TETLIBRARY)
# hexproof_io for the line-numbered quad surface readers, hexproof_validators for the scaled
# Jacobian that sweeps, smoothing and cutting check their geometry with.
target_link_libraries(hexproof_generators PUBLIC hexproof_reference
  PRIVATE hexproof_warnings hexproof_io hexproof_validators CGAL::CGAL ${HEXPROOF_TETGEN_LIBRARY})
