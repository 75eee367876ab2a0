# web/: the browser viewer, a vite project. `npm ci` installs the locked packages into the source
# tree's node_modules (only when they are missing or package-lock.json changed); vite builds the
# bundle into ${PROJECT_BINARY_DIR}/web, where `sandbox serve` finds it. The bundle is built, never
# committed. Browser tests (label `browser`) drive Debian's chromium through playwright-core.
find_program(MCOP_NPM_EXECUTABLE npm)
find_program(MCOP_NODE_EXECUTABLE NAMES node nodejs)
if(NOT MCOP_NPM_EXECUTABLE OR NOT MCOP_NODE_EXECUTABLE)
  message(FATAL_ERROR "web/: npm and node are needed to build the viewer (or configure with -DMCOP_BUILD_WEB=OFF)")
endif()

set(MCOP_WEB_DIR ${PROJECT_BINARY_DIR}/web)
set(_web_src ${CMAKE_CURRENT_SOURCE_DIR})
set(_npm_stamp ${CMAKE_CURRENT_BINARY_DIR}/npm-ci.stamp)

# npm ci when node_modules is missing or older than the lockfile; the stamp changes only then, so
# the bundle is not rebuilt for nothing.
add_custom_target(web_npm_ci
  COMMAND ${CMAKE_COMMAND}
          -DNPM=${MCOP_NPM_EXECUTABLE}
          -DSOURCE_DIR=${_web_src}
          -DSTAMP=${_npm_stamp}
          -P ${_web_src}/cmake/npm_ci.cmake
  BYPRODUCTS ${_npm_stamp}
  COMMENT "web: checking node_modules against package-lock.json"
  VERBATIM)

file(GLOB MCOP_WEB_SOURCES CONFIGURE_DEPENDS
  ${_web_src}/src/*
  ${_web_src}/public/*)
set(MCOP_WEB_INPUTS
  ${MCOP_WEB_SOURCES}
  ${_web_src}/index.html
  ${_web_src}/vite.config.js
  ${_web_src}/package.json
  ${_web_src}/package-lock.json)

add_custom_command(
  OUTPUT ${MCOP_WEB_DIR}/index.html
  COMMAND ${MCOP_NODE_EXECUTABLE} ${_web_src}/node_modules/vite/bin/vite.js build
          --outDir ${MCOP_WEB_DIR} --emptyOutDir --logLevel warn
  COMMAND ${CMAKE_COMMAND} -E touch ${MCOP_WEB_DIR}/index.html
  DEPENDS ${MCOP_WEB_INPUTS} ${_npm_stamp}
  WORKING_DIRECTORY ${_web_src}
  COMMENT "web: vite build → ${MCOP_WEB_DIR}"
  VERBATIM)

add_custom_target(web ALL DEPENDS ${MCOP_WEB_DIR}/index.html)
add_dependencies(web web_npm_ci)

# `sandbox serve` looks for an installed bundle in share/mcop/web next to bin/.
install(DIRECTORY ${MCOP_WEB_DIR}/ DESTINATION share/mcop/web OPTIONAL)

# ---- browser tests ----------------------------------------------------------------------------
if(TARGET sandbox AND (MCOP_BUILD_TESTS OR BUILD_TESTING))
  set(MCOP_CHROMIUM /usr/bin/chromium CACHE FILEPATH "Chromium for the browser tests")
  if(EXISTS ${MCOP_CHROMIUM})
    add_test(NAME web_browser
      COMMAND ${MCOP_NODE_EXECUTABLE} ${_web_src}/tests/run.mjs
              --sandbox $<TARGET_FILE:sandbox>
              --web ${MCOP_WEB_DIR}
              --lessons ${PROJECT_SOURCE_DIR}/lessons
              --artifacts ${PROJECT_BINARY_DIR}/browser-artifacts
              --chromium ${MCOP_CHROMIUM})
  else()
    add_test(NAME web_browser
      COMMAND ${MCOP_NODE_EXECUTABLE} -e
              "console.log('SKIP: ${MCOP_CHROMIUM} not found (apt-get install chromium)'); process.exit(77)")
  endif()
  set_tests_properties(web_browser PROPERTIES
    LABELS browser
    SKIP_RETURN_CODE 77
    TIMEOUT 240)
endif()
