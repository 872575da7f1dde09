file(GLOB HEXPROOF_CLI_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(hexproof ${HEXPROOF_CLI_SOURCES})
target_link_libraries(hexproof PRIVATE hexproof_io hexproof_report hexproof_validators hexproof_generators hexproof_properties
  hexproof_warnings CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
# The binary lands at build/hexproof, as the README says.
set_target_properties(hexproof PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
