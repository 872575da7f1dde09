file(GLOB HEXPROOF_PROPERTY_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(hexproof_properties ${HEXPROOF_PROPERTY_SOURCES})
target_link_libraries(hexproof_properties
  PUBLIC hexproof_reference hexproof_validators hexproof_generators
  PRIVATE hexproof_warnings)
