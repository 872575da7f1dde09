# The Python module `import hexproof` (pybind11 from Debian). HEXPROOF_PYTHON is on by default
# when pybind11 and the interpreter's headers are found; the module is built into
# build/python/hexproof/ next to a copy of the pure-Python package, so that
# PYTHONPATH=build/python is enough to import it from the build tree.
# Debian's interpreter (where python3-numpy and python3-pybind11 live), not another python3 on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
set(HEXPROOF_PYBIND11_FOUND OFF)
if(Python3_FOUND AND Python3_NumPy_FOUND)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pybind11; print(pybind11.get_cmake_dir())"
    OUTPUT_VARIABLE HEXPROOF_PYBIND11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  find_package(pybind11 CONFIG QUIET HINTS ${HEXPROOF_PYBIND11_DIR})
  if(pybind11_FOUND)
    set(HEXPROOF_PYBIND11_FOUND ON)
  endif()
endif()
# Off by default in the sanitizer and fuzz configurations: a sanitized extension cannot be
# loaded by an unsanitized interpreter without preloading the runtime.
set(HEXPROOF_PYTHON_DEFAULT ${HEXPROOF_PYBIND11_FOUND})
if(HEXPROOF_SANITIZE OR HEXPROOF_FUZZ)
  set(HEXPROOF_PYTHON_DEFAULT OFF)
endif()
option(HEXPROOF_PYTHON "Build the Python module (needs pybind11-dev, python3-dev, python3-numpy)"
  ${HEXPROOF_PYTHON_DEFAULT})
if(NOT HEXPROOF_PYTHON)
  return()
endif()
if(NOT HEXPROOF_PYBIND11_FOUND)
  message(FATAL_ERROR "HEXPROOF_PYTHON is ON but pybind11, python3-dev or python3-numpy is missing "
    "(Debian: pybind11-dev python3-pybind11 python3-dev python3-numpy)")
endif()

# The module is a shared object: every static library it links must be position independent.
set_target_properties(hexproof_reference hexproof_io hexproof_analysis hexproof_report hexproof_validators
  hexproof_generators PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(HEXPROOF_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/hexproof)
pybind11_add_module(_hexproof NO_EXTRAS module.cpp mesh_binding.cpp analysis_binding.cpp generator_binding.cpp
  exception_binding.cpp io_binding.cpp)
target_include_directories(_hexproof PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_hexproof PRIVATE hexproof_report hexproof_analysis hexproof_io hexproof_validators
  hexproof_generators hexproof_warnings)
set_target_properties(_hexproof PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HEXPROOF_PYTHON_PACKAGE_DIR})

# The pure-Python layer (re-exports, meshio conversion, docstrings, stubs), copied at build time.
set(HEXPROOF_PYTHON_FILES __init__.py __init__.pyi _hexproof.pyi generate.py generate.pyi py.typed)
foreach(f ${HEXPROOF_PYTHON_FILES})
  add_custom_command(OUTPUT ${HEXPROOF_PYTHON_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/hexproof/${f}
      ${HEXPROOF_PYTHON_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hexproof/${f})
  list(APPEND HEXPROOF_PYTHON_OUTPUTS ${HEXPROOF_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(hexproof_python_package ALL DEPENDS ${HEXPROOF_PYTHON_OUTPUTS})
add_dependencies(_hexproof hexproof_python_package)

# cmake --install: into the interpreter's site-packages (its platlib, e.g.
# /usr/local/lib/python3/dist-packages on Debian), or HEXPROOF_PYTHON_INSTALL_DIR.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE HEXPROOF_DEFAULT_PYTHON_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
set(HEXPROOF_PYTHON_INSTALL_DIR ${HEXPROOF_DEFAULT_PYTHON_DIR} CACHE PATH "Where cmake --install puts the hexproof package")
install(TARGETS _hexproof LIBRARY DESTINATION ${HEXPROOF_PYTHON_INSTALL_DIR}/hexproof COMPONENT python)
install(FILES ${HEXPROOF_PYTHON_OUTPUTS} DESTINATION ${HEXPROOF_PYTHON_INSTALL_DIR}/hexproof COMPONENT python)

# pytest, registered in ctest (label python). Exit code 5 (no test collected) is a failure.
if(HEXPROOF_TESTS)
  add_test(NAME python_module
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PYTHONDONTWRITEBYTECODE=1
      HEXPROOF_BINARY=$<TARGET_FILE:hexproof> HEXPROOF_SHARED_CORPUS=${HEXPROOF_SHARED_CORPUS}
      HEXPROOF_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_module PROPERTIES LABELS python TIMEOUT 300)
  add_test(NAME python_install
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DDESTDIR=${CMAKE_CURRENT_BINARY_DIR}/install_check
      -DPYTHON=${Python3_EXECUTABLE} -DSITE=${HEXPROOF_PYTHON_INSTALL_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)
  set_tests_properties(python_install PROPERTIES LABELS python TIMEOUT 120)
endif()
