# ctest python_install: `cmake --install` of the python component into a scratch DESTDIR, then
# an import of the installed package (not the build tree's) that runs a small analysis.
#   cmake -DBUILD_DIR=... -DDESTDIR=... -DPYTHON=... -DSITE=... -P install_check.cmake
file(REMOVE_RECURSE ${DESTDIR})
execute_process(COMMAND ${CMAKE_COMMAND} -E env DESTDIR=${DESTDIR} ${CMAKE_COMMAND} --install ${BUILD_DIR}
    --component python RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install --component python failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${DESTDIR}${SITE} PYTHONDONTWRITEBYTECODE=1 ${PYTHON} -c
    "import hexproof, sys; assert hexproof.__file__.startswith(sys.argv[1]), hexproof.__file__; r = hexproof.analyze(hexproof.generate.grid(2, 2, 2)); assert r['base_complex']['components'] == 1; print('installed', hexproof.__file__)"
    ${DESTDIR} WORKING_DIRECTORY ${DESTDIR} RESULT_VARIABLE rc)  # not the build tree's package in the cwd
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed hexproof package does not import or analyse (${rc})")
endif()
