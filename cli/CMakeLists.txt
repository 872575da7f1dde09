file(GLOB HEXPROOF_CLI_SOURCES CONFIGURE_DEPENDS *.cpp)

# The browser explorer (explorer/): node bundles it into one page, and a generated source
# embeds that page in the binary, so `hexproof explore` needs no file at run time.
option(HEXPROOF_EXPLORER "Build the browser explorer (needs node and npm) and embed it in hexproof" ON)
set(HEXPROOF_EXPLORER_CPP ${CMAKE_BINARY_DIR}/generated/explorer_template.cpp)
if(HEXPROOF_EXPLORER)
  find_program(HEXPROOF_NODE node)
  find_program(HEXPROOF_NPM npm)
  if(NOT HEXPROOF_NODE OR NOT HEXPROOF_NPM)
    message(FATAL_ERROR "HEXPROOF_EXPLORER is ON but node or npm is missing: run scripts/deps.sh, or configure "
      "with -DHEXPROOF_EXPLORER=OFF to build hexproof without the explorer")
  endif()
  set(explorer_dir ${CMAKE_SOURCE_DIR}/explorer)
  set(npm_stamp ${CMAKE_BINARY_DIR}/generated/explorer_npm_ci.stamp)
  add_custom_command(OUTPUT ${npm_stamp}
    COMMAND ${CMAKE_COMMAND} -DNPM=${HEXPROOF_NPM} -DDIR=${explorer_dir} -P ${explorer_dir}/npm_ci.cmake
    COMMAND ${CMAKE_COMMAND} -E touch ${npm_stamp}
    DEPENDS ${explorer_dir}/package.json ${explorer_dir}/package-lock.json ${explorer_dir}/npm_ci.cmake
    COMMENT "explorer: npm ci (when node_modules is missing or the lock changed)" VERBATIM)
  file(GLOB explorer_sources CONFIGURE_DEPENDS ${explorer_dir}/src/*)
  set(HEXPROOF_EXPLORER_PAGE ${CMAKE_BINARY_DIR}/explorer/explorer.html CACHE INTERNAL "the bundled page")
  add_custom_command(OUTPUT ${HEXPROOF_EXPLORER_CPP} ${HEXPROOF_EXPLORER_PAGE}
    COMMAND ${HEXPROOF_NODE} ${explorer_dir}/build.mjs --page ${HEXPROOF_EXPLORER_PAGE} --cpp ${HEXPROOF_EXPLORER_CPP}
    DEPENDS ${npm_stamp} ${explorer_dir}/build.mjs ${explorer_sources}
    WORKING_DIRECTORY ${explorer_dir}
    COMMENT "explorer: bundle explorer/src into one page" VERBATIM)
else()
  configure_file(explorer_template_none.cpp.in ${HEXPROOF_EXPLORER_CPP} COPYONLY)
endif()

add_executable(hexproof ${HEXPROOF_CLI_SOURCES} ${HEXPROOF_EXPLORER_CPP})
target_link_libraries(hexproof PRIVATE hexproof_io hexproof_report hexproof_validators hexproof_generators hexproof_properties
  hexproof_tour hexproof_warnings CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
# The binary lands at build/hexproof, as the README says.
set_target_properties(hexproof PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# GCC 12 with the sanitizers reports a false -Wmaybe-uninitialized inside std::regex's compiler
# (a std::function member of its automaton state); only the survey's --group uses std::regex.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(survey_inputs.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
