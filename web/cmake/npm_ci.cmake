# cmake -DNPM=… -DSOURCE_DIR=… -DSTAMP=… -P npm_ci.cmake
# Runs `npm ci` in SOURCE_DIR when node_modules is missing or package-lock.json is newer than the
# last install (npm writes node_modules/.package-lock.json on every install), then touches STAMP.
set(_lock ${SOURCE_DIR}/package-lock.json)
set(_installed ${SOURCE_DIR}/node_modules/.package-lock.json)
set(_need FALSE)
if(NOT EXISTS ${_installed} OR NOT EXISTS ${SOURCE_DIR}/node_modules/vite/bin/vite.js)
  set(_need TRUE)
elseif(${_lock} IS_NEWER_THAN ${_installed})
  set(_need TRUE)
endif()
if(_need)
  message(STATUS "web: npm ci in ${SOURCE_DIR}")
  execute_process(
    COMMAND ${NPM} ci --no-audit --no-fund
    WORKING_DIRECTORY ${SOURCE_DIR}
    RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "web: npm ci failed (${_rc})")
  endif()
  file(TOUCH ${_installed})
  file(TOUCH ${STAMP})
elseif(NOT EXISTS ${STAMP})
  file(TOUCH ${STAMP})
endif()
