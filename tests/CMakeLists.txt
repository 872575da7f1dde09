find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# Test code is compiled at -O1 even in Release: the code under test is the libraries' (built with
# the configuration's flags), and -O3 on gtest's macros only makes the build slower (about 40% of
# each test file's compile time, which CI pays for every changed file).
add_library(hexproof_test_flags INTERFACE)
target_compile_options(hexproof_test_flags INTERFACE $<$<CONFIG:Release>:-O1>)

# The meshes the suites share, compiled once. The checkout's paths (hexproof_paths) are compiled
# into this library alone: a -D on every test file would make ccache miss them all in another
# checkout (CI's clone), since it hashes the command line.
add_library(hexproof_test_support STATIC support/test_meshes.cpp)
target_include_directories(hexproof_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexproof_test_support PRIVATE hexproof_warnings hexproof_test_flags hexproof_paths
  PUBLIC hexproof_reference GTest::gtest)

# One test executable per source folder, tests mirroring sources one to one.
function(hexproof_test_suite name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} hexproof_test_support hexproof_warnings hexproof_test_flags
    GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
endfunction()

hexproof_test_suite(reference_tests reference hexproof_reference hexproof_generators hexproof_properties hexproof_io
  hexproof_report TBB::tbb rapidcheck rapidcheck_gtest)
hexproof_test_suite(io_tests io hexproof_io hexproof_generators)
hexproof_test_suite(generator_tests generators hexproof_generators hexproof_io hexproof_validators hexproof_analysis)
hexproof_test_suite(validator_tests validators hexproof_validators hexproof_io hexproof_generators TBB::tbb rapidcheck
  rapidcheck_gtest)
hexproof_test_suite(property_tests properties hexproof_properties hexproof_io rapidcheck rapidcheck_gtest)
hexproof_test_suite(constraint_tests constraints hexproof_reference hexproof_generators hexproof_io hexproof_report)
hexproof_test_suite(tour_tests tour hexproof_tour hexproof_generators)
hexproof_test_suite(cli_tests cli hexproof_io hexproof_generators)
# The restart's tunable string is tested on its own, from the binary's source.
if(TARGET cli_tests)
  target_sources(cli_tests PRIVATE ${CMAKE_SOURCE_DIR}/cli/huge_page_heap.cpp)
endif()
# CLI tests too long for every iteration (the survey of the whole shared corpus): label `slow`.
hexproof_test_suite(slow_cli_tests slow hexproof_io hexproof_generators)
# The binary's path, likewise in one source file.
add_library(hexproof_cli_test_support STATIC support/hexproof_binary.cpp)
target_include_directories(hexproof_cli_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(hexproof_cli_test_support PRIVATE HEXPROOF_BINARY="$<TARGET_FILE:hexproof>")
target_link_libraries(hexproof_cli_test_support PRIVATE hexproof_warnings hexproof_test_flags)
foreach(t cli_tests slow_cli_tests)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE hexproof_cli_test_support)
    add_dependencies(${t} hexproof)
  endif()
endforeach()

# Independent readers (Debian's python3-meshio) read our output and we read theirs.
find_program(HEXPROOF_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(HEXPROOF_SYSTEM_PYTHON)
  add_test(NAME meshio_interop
    COMMAND ${HEXPROOF_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/interop/meshio_interop.py
      $<TARGET_FILE:hexproof> ${CMAKE_SOURCE_DIR}/corpus)
  set_tests_properties(meshio_interop PROPERTIES LABELS interop)
endif()

# hexproof's structure counts against the authors' released code on the shared corpus; every
# difference must be listed (with its reason) in corpus/PEER_DIFFERENCES.tsv. Skipped (77)
# when the shared corpus is absent.
if(HEXPROOF_SYSTEM_PYTHON)
  add_test(NAME peer_counts
    COMMAND ${HEXPROOF_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR}/tools/peer_compare.py $<TARGET_FILE:hexproof>
      ${HEXPROOF_SHARED_CORPUS} --explained ${CMAKE_SOURCE_DIR}/corpus/PEER_DIFFERENCES.tsv)
  set_tests_properties(peer_counts PROPERTIES LABELS interop SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

# analyze's JSON against the schema, byte-identical reruns, and its ParaView files read back by
# VTK's own reader.
if(HEXPROOF_SYSTEM_PYTHON)
  foreach(mesh 2023_Zoccheddu_HexBox/Rocket.mesh 2023_Zoccheddu_HexBox/Torus.mesh OpenVolumeMesh_testdata/Cylinder.ovm)
    string(REPLACE "/" "_" name ${mesh})
    add_test(NAME analyze_outputs_${name}
      COMMAND ${HEXPROOF_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/interop/analyze_outputs.py $<TARGET_FILE:hexproof>
        ${CMAKE_SOURCE_DIR}/corpus/${mesh} ${CMAKE_SOURCE_DIR}/docs/report.schema.json)
    set_tests_properties(analyze_outputs_${name} PROPERTIES LABELS interop)
  endforeach()
endif()

# Golden reference outputs (corpus/golden, regenerated deliberately by scripts/regen-golden.sh).
if(HEXPROOF_SYSTEM_PYTHON)
  add_test(NAME golden COMMAND ${HEXPROOF_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR}/tools/golden.py check
    $<TARGET_FILE:hexproof> ${CMAKE_SOURCE_DIR})
  set_tests_properties(golden PROPERTIES LABELS interop)
endif()

# scripts/tidy.py (CI's clang-tidy step) reruns exactly the files whose inputs changed.
if(HEXPROOF_SYSTEM_PYTHON)
  add_test(NAME tidy_cache
    COMMAND ${HEXPROOF_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/tidy_cache_test.py ${CMAKE_SOURCE_DIR}
      ${CMAKE_CURRENT_BINARY_DIR}/tidy-cache-test)
  set_tests_properties(tidy_cache PROPERTIES LABELS tools)
endif()

# The installed package: cmake --install, then examples/ built with find_package(hexproof) and
# run. Not in the sanitizer run (the installed static libraries would need its link flags).
if(HEXPROOF_SYSTEM_PYTHON)
  add_test(NAME install_consumer
    COMMAND ${HEXPROOF_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.py
      ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/corpus/2023_Zoccheddu_HexBox/Rocket.mesh)
  set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 300)
endif()

# A short fuzz of Debian's Gmsh (scripts/deps.sh installs it) through tools/gmsh_hex_mesher.sh:
# at least one invalid output, with its cause named (docs/fuzzing-a-mesher.md).
if(HEXPROOF_SYSTEM_PYTHON)
  add_test(NAME gmsh_fuzz
    COMMAND ${HEXPROOF_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/interop/gmsh_fuzz.py $<TARGET_FILE:hexproof>
      ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/gmsh-fuzz-out)
  set_tests_properties(gmsh_fuzz PROPERTIES LABELS interop TIMEOUT 60)
endif()

# The browser explorer in Debian's headless Chromium (playwright-core from explorer/node_modules):
# label `browser`, so that runs without a browser (the sanitizer build) can leave it out.
if(HEXPROOF_EXPLORER)
  # The page's rebuilt arrays against a page that carries them all (node only, no browser).
  add_test(NAME explorer_derived_arrays
    COMMAND ${HEXPROOF_NODE} ${CMAKE_SOURCE_DIR}/explorer/test/derived_arrays.mjs $<TARGET_FILE:hexproof>
      ${CMAKE_CURRENT_BINARY_DIR}/explorer_derived_arrays ${CMAKE_SOURCE_DIR}/corpus/2023_Zoccheddu_HexBox/Rocket.mesh
      "generate:tetsplit --shape sphere" "generate:polycube --random 12 --subdiv 2 --pad")
  set_tests_properties(explorer_derived_arrays PROPERTIES LABELS explorer TIMEOUT 300)
  find_program(HEXPROOF_CHROMIUM NAMES chromium PATHS /usr/bin NO_DEFAULT_PATH)
  if(HEXPROOF_CHROMIUM)
    add_test(NAME explorer_browser
      COMMAND ${HEXPROOF_NODE} ${CMAKE_SOURCE_DIR}/explorer/test/browser_test.mjs $<TARGET_FILE:hexproof>
        ${CMAKE_SOURCE_DIR}/corpus ${CMAKE_CURRENT_BINARY_DIR}/explorer_browser)
    set_tests_properties(explorer_browser PROPERTIES LABELS browser TIMEOUT 300
      ENVIRONMENT "HEXPROOF_CHROMIUM=${HEXPROOF_CHROMIUM}")
  else()
    message(WARNING "chromium not found: the explorer's browser test is not registered (scripts/deps.sh installs it)")
  endif()
  # One page in Firefox (puppeteer-core over WebDriver BiDi). Headless Firefox on Linux has no
  # software WebGL, so it runs headed on a virtual X display (xvfb-run).
  find_program(HEXPROOF_FIREFOX NAMES firefox-esr firefox PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(HEXPROOF_XVFB_RUN NAMES xvfb-run PATHS /usr/bin NO_DEFAULT_PATH)
  if(HEXPROOF_FIREFOX AND HEXPROOF_XVFB_RUN)
    add_test(NAME explorer_firefox
      COMMAND ${HEXPROOF_XVFB_RUN} -a -s "-screen 0 1400x900x24" ${HEXPROOF_NODE}
        ${CMAKE_SOURCE_DIR}/explorer/test/firefox_test.mjs $<TARGET_FILE:hexproof>
        ${CMAKE_SOURCE_DIR}/corpus/2023_Zoccheddu_HexBox/Rocket.mesh ${CMAKE_CURRENT_BINARY_DIR}/explorer_firefox)
    set_tests_properties(explorer_firefox PROPERTIES LABELS browser TIMEOUT 120
      ENVIRONMENT "HEXPROOF_FIREFOX=${HEXPROOF_FIREFOX}")
  else()
    message(WARNING "firefox-esr or xvfb-run not found: the explorer's Firefox test is not registered (scripts/deps.sh installs them)")
  endif()
endif()

# GCC 12 with the sanitizers reports a false -Wmaybe-uninitialized inside std::regex's compiler
# (as for cli/survey_inputs.cpp); the progress test matches its lines with std::regex.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(cli/progress_cli_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
