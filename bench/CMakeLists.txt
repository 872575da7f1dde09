file(GLOB HEXPROOF_BENCH_SOURCES CONFIGURE_DEPENDS *.cpp)
foreach(src ${HEXPROOF_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE hexproof_io hexproof_report hexproof_validators hexproof_generators
    hexproof_warnings hexproof_paths)
endforeach()
