file(GLOB HEXPROOF_PROPERTY_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(hexproof_properties ${HEXPROOF_PROPERTY_SOURCES})
# hexproof_report builds the reference report crosscheck compares against; hexproof_io writes
# the meshes handed to other programs and reads theirs back.
target_link_libraries(hexproof_properties
  PUBLIC hexproof_reference hexproof_validators hexproof_generators hexproof_report hexproof_io
  PRIVATE hexproof_warnings)
# CGAL checks and writes the fuzzer's surfaces (fuzz_inputs.cpp only).
target_link_libraries(hexproof_properties PRIVATE CGAL::CGAL)
