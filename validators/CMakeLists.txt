file(GLOB HEXPROOF_VALIDATOR_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(hexproof_validators ${HEXPROOF_VALIDATOR_SOURCES})
target_link_libraries(hexproof_validators
  PUBLIC hexproof_reference nlohmann_json::nlohmann_json
  PRIVATE hexproof_warnings CGAL::CGAL TBB::tbb)
