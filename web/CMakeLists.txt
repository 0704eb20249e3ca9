# The monitor's browser UI (docs/monitor.md), built at build time, never at run time:
# the sources are copied into the build tree, `npm ci` installs the locked packages
# there (again only when package-lock.json changes), and `npm run build` (Vite) writes
# the static files into ${CADMUS_WEB_ROOT}, which the cadmus process serves. Without npm
# the C++ build goes on and the monitor serves a plain page saying the UI was not built.
set(web_app ${CMAKE_CURRENT_BINARY_DIR}/app)    # sources and node_modules
set(web_dist ${CMAKE_CURRENT_BINARY_DIR}/dist)  # what the server serves
set(CADMUS_WEB_ROOT ${web_dist} CACHE INTERNAL "the built monitor UI")
set(CADMUS_WEB_NODE_MODULES ${web_app}/node_modules CACHE INTERNAL "the UI build's npm packages")

find_program(CADMUS_NPM npm)
if(NOT CADMUS_NPM)
  message(STATUS "npm not found: the monitor's browser UI is not built (the monitor serves a plain page)")
  return()
endif()

set(web_dir ${CMAKE_CURRENT_SOURCE_DIR})
file(GLOB_RECURSE web_sources CONFIGURE_DEPENDS ${web_dir}/src/*)
set(npm_stamp ${web_app}/node_modules/.package-lock.json)  # npm ci writes it last
file(MAKE_DIRECTORY ${web_app})  # the commands' working directory must exist before they run

add_custom_command(OUTPUT ${npm_stamp}
  COMMAND ${CMAKE_COMMAND} -E copy ${web_dir}/package.json ${web_dir}/package-lock.json ${web_app}
  COMMAND ${CADMUS_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${web_app}
  DEPENDS ${web_dir}/package.json ${web_dir}/package-lock.json
  COMMENT "Installing the monitor UI's npm packages (npm ci)"
  VERBATIM)

add_custom_command(OUTPUT ${web_dist}/index.html
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${web_app}/src
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${web_dir}/src ${web_app}/src
  COMMAND ${CMAKE_COMMAND} -E copy ${web_dir}/index.html ${web_dir}/vite.config.js ${web_app}
  COMMAND ${CMAKE_COMMAND} -E env CADMUS_WEB_OUT=${web_dist} ${CADMUS_NPM} run build --silent
  WORKING_DIRECTORY ${web_app}
  DEPENDS ${web_sources} ${web_dir}/index.html ${web_dir}/vite.config.js ${npm_stamp}
  COMMENT "Building the monitor's browser UI (vite build)"
  VERBATIM)

add_custom_target(cadmus_web ALL DEPENDS ${web_dist}/index.html)
