file(GLOB HEXPROOF_VALIDATOR_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(hexproof_validators ${HEXPROOF_VALIDATOR_SOURCES})
target_link_libraries(hexproof_validators
  PUBLIC hexproof_reference nlohmann_json::nlohmann_json
  PRIVATE hexproof_warnings CGAL::CGAL TBB::tbb)
# The geometric checks' floating-point measures, vectorised: CGAL's -frounding-math, errno-setting
# square roots and trapping comparisons each stop GCC from vectorising their loops. The file
# includes no CGAL, runs in the default rounding mode, never reads errno or the floating-point
# exception flags and enables no traps, so its values are the same bits either way
# (hex_measures.cpp; no fused multiply-adds either, which would change them).
set_source_files_properties(hex_measures.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-rounding-math;-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
