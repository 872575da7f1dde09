# The core: mesh model, connectivity and the analysis stages (only TBB, for the parallel stages).
file(GLOB HEXPROOF_CORE_SOURCES CONFIGURE_DEPENDS mesh/*.cpp topology/*.cpp common/*.cpp
  singularity/*.cpp base_complex/*.cpp dual/*.cpp sheets/*.cpp relations/*.cpp matrix/*.cpp
  main_sheets/*.cpp dual_surface/*.cpp constraints/*.cpp)
add_library(hexproof_reference ${HEXPROOF_CORE_SOURCES})
target_include_directories(hexproof_reference PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hexproof>)
# TBB: the per-start cover walks run in parallel (deterministic merge).
target_link_libraries(hexproof_reference PRIVATE hexproof_warnings TBB::tbb)

# Readers and writers.
file(GLOB HEXPROOF_IO_SOURCES CONFIGURE_DEPENDS io/*.cpp)
add_library(hexproof_io ${HEXPROOF_IO_SOURCES})
target_link_libraries(hexproof_io PUBLIC hexproof_reference PRIVATE hexproof_warnings ZLIB::ZLIB)

# The pipeline's one entry point (hexproof::analyze): every stage, validation included.
file(GLOB HEXPROOF_ANALYSIS_SOURCES CONFIGURE_DEPENDS analysis/*.cpp)
add_library(hexproof_analysis ${HEXPROOF_ANALYSIS_SOURCES})
target_link_libraries(hexproof_analysis PUBLIC hexproof_reference hexproof_validators
  PRIVATE hexproof_warnings TBB::tbb)

# JSON reports and ParaView files of the analysis stages.
file(GLOB HEXPROOF_REPORT_SOURCES CONFIGURE_DEPENDS report/*.cpp export/*.cpp)
add_library(hexproof_report ${HEXPROOF_REPORT_SOURCES})
# TBB: the JSON writer renders chunks of the large lists in parallel.
target_link_libraries(hexproof_report PUBLIC hexproof_reference hexproof_io hexproof_analysis nlohmann_json::nlohmann_json
  PRIVATE hexproof_warnings ZLIB::ZLIB TBB::tbb PkgConfig::LIBDEFLATE)
