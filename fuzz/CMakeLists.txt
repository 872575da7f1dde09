# libFuzzer harnesses, one per reader. Included by the top-level CMakeLists.txt when
# -DHEXPROOF_FUZZ=ON; needs clang (CC=clang CXX=clang++). Each harness links its own copy of
# the readers built with coverage instrumentation and ASan/UBSan.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HEXPROOF_FUZZ=ON needs clang: configure with CC=clang CXX=clang++")
endif()

set(HEXPROOF_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz test (ctest -L fuzz) runs")
set(HEXPROOF_FUZZ_MAX_LEN 65536 CACHE STRING "Largest input in bytes the fuzzers generate")

set(hexproof_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The surface readers (the polygon soup of generators/) read untrusted files too.
file(GLOB hexproof_fuzz_io_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/reference/io/*.cpp ${PROJECT_SOURCE_DIR}/reference/mesh/*.cpp
  ${PROJECT_SOURCE_DIR}/generators/polygon_soup_reader.cpp)
add_library(hexproof_io_fuzz STATIC ${hexproof_fuzz_io_sources})
target_include_directories(hexproof_io_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(hexproof_io_fuzz PRIVATE -fsanitize=fuzzer-no-link ${hexproof_fuzz_sanitizers})
target_link_libraries(hexproof_io_fuzz PRIVATE hexproof_warnings PUBLIC ZLIB::ZLIB)

# Seeds: small files in fuzz/seeds/<reader>/, plus the shipped corpus files of that format
# (copied at configure time into the build tree, which also holds each fuzzer's growing corpus).
set(hexproof_fuzz_ext_medit "mesh")
set(hexproof_fuzz_ext_vtk_legacy "vtk")
set(hexproof_fuzz_ext_vtu "vtu")
set(hexproof_fuzz_ext_ovm "ovm")

# `hexproof_fuzzers` builds the harnesses alone: CI's fuzz step needs nothing else of the tree.
add_custom_target(hexproof_fuzzers)
foreach(reader medit vtk_legacy vtu ovm gzip surface)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  add_dependencies(hexproof_fuzzers fuzz_${reader})
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer ${hexproof_fuzz_sanitizers})
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer ${hexproof_fuzz_sanitizers})
  target_link_libraries(fuzz_${reader} PRIVATE hexproof_io_fuzz hexproof_warnings)

  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${reader})
  set(shipped ${CMAKE_CURRENT_BINARY_DIR}/shipped/${reader})
  file(MAKE_DIRECTORY ${work} ${shipped} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  if(DEFINED hexproof_fuzz_ext_${reader})
    file(GLOB_RECURSE shipped_files ${PROJECT_SOURCE_DIR}/corpus/*.${hexproof_fuzz_ext_${reader}})
    if(shipped_files)
      file(COPY ${shipped_files} DESTINATION ${shipped})
    endif()
  endif()
  set(dict_option)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dicts/${reader}.dict)
    set(dict_option -dict=${CMAKE_CURRENT_SOURCE_DIR}/dicts/${reader}.dict)
  endif()
  # Inputs that once failed (fuzz/findings/<reader>/): fuzzed from again, so a fix stays one.
  set(findings)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/findings/${reader})
    set(findings ${CMAKE_CURRENT_SOURCE_DIR}/findings/${reader})
  endif()
  add_test(NAME fuzz_${reader}
    COMMAND fuzz_${reader} -max_total_time=${HEXPROOF_FUZZ_SECONDS} -max_len=${HEXPROOF_FUZZ_MAX_LEN}
      -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 ${dict_option}
      -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${reader}-
      ${work} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${reader} ${shipped} ${findings})
  set_tests_properties(fuzz_${reader} PROPERTIES LABELS fuzz TIMEOUT 0)
endforeach()
