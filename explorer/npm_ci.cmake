# `npm ci` for the explorer, only when node_modules is missing or older than the lock file.
# cmake -DNPM=... -DDIR=... -P npm_ci.cmake
set(hidden_lock "${DIR}/node_modules/.package-lock.json")
if(EXISTS "${hidden_lock}" AND NOT "${DIR}/package-lock.json" IS_NEWER_THAN "${hidden_lock}")
  return()
endif()
message(STATUS "explorer: npm ci in ${DIR}")
execute_process(COMMAND "${NPM}" ci --no-audit --no-fund WORKING_DIRECTORY "${DIR}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "explorer: npm ci failed (${rc}); the npm registry must be reachable, or configure with -DHEXPROOF_EXPLORER=OFF")
endif()
file(TOUCH "${hidden_lock}")
