# What `cmake --install build --prefix P` puts in P: the headers under include/hexproof/ (the
# same relative paths as in the source tree, so #include "reference/analysis/analysis.h" works
# for a consumer as it does here), the static libraries, the hexproof command, and a CMake
# package: find_package(hexproof) gives hexproof::reference (mesh model, readers and writers,
# the analysis pipeline and its reports), hexproof::validators, hexproof::generators and
# hexproof::properties, with their dependencies found again by hexproofConfig.cmake.
include(CMakePackageConfigHelpers)

# The library a consumer links to analyse meshes: the core stages, io, the entry point, reports.
add_library(hexproof_library INTERFACE)
target_link_libraries(hexproof_library INTERFACE hexproof_reference hexproof_io hexproof_analysis hexproof_report)

set(HEXPROOF_EXPORTED_TARGETS hexproof_library hexproof_reference hexproof_io hexproof_analysis
  hexproof_report hexproof_validators hexproof_generators hexproof_properties hexproof_warnings)
set_target_properties(hexproof_library PROPERTIES EXPORT_NAME reference)
set_target_properties(hexproof_reference PROPERTIES EXPORT_NAME core)
foreach(t io analysis report validators generators properties warnings)
  set_target_properties(hexproof_${t} PROPERTIES EXPORT_NAME ${t})
endforeach()
# The same names inside this build, so examples/ also builds with add_subdirectory.
add_library(hexproof::reference ALIAS hexproof_library)
foreach(t validators generators properties)
  add_library(hexproof::${t} ALIAS hexproof_${t})
endforeach()

install(TARGETS ${HEXPROOF_EXPORTED_TARGETS} EXPORT hexproofTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hexproof)
install(TARGETS hexproof RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(folder reference validators generators properties)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hexproof/${folder}
    FILES_MATCHING PATTERN "*.h")
endforeach()

set(HEXPROOF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hexproof)
install(EXPORT hexproofTargets NAMESPACE hexproof:: DESTINATION ${HEXPROOF_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/hexproofConfig.cmake.in
  ${CMAKE_BINARY_DIR}/hexproofConfig.cmake INSTALL_DESTINATION ${HEXPROOF_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/hexproofConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/hexproofConfig.cmake ${CMAKE_BINARY_DIR}/hexproofConfigVersion.cmake
  DESTINATION ${HEXPROOF_CMAKE_DIR})
