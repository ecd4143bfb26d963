# The dashboard sphd serves at / (web/src, bundled by esbuild into ${SPH_WEB_DIST}). Its npm
# packages come from web/package-lock.json (deploy/install-deps runs `npm ci` here); without
# them the build says so and sphd serves the API alone.
set(SPH_WEB_DIST ${CMAKE_BINARY_DIR}/web/dist CACHE INTERNAL "the dashboard's built files")
find_program(SPH_NODE node)
if(SPH_NODE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/esbuild/package.json)
  file(GLOB_RECURSE SPH_WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*
       ${PROJECT_SOURCE_DIR}/cases/*.yaml)
  add_custom_command(OUTPUT ${SPH_WEB_DIST}/index.html ${SPH_WEB_DIST}/app.js
                     COMMAND ${SPH_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs --out ${SPH_WEB_DIST}
                     DEPENDS ${SPH_WEB_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs
                             ${CMAKE_CURRENT_SOURCE_DIR}/index.html ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
                     WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                     COMMENT "Bundling the dashboard (esbuild)")
  add_custom_target(sph_dashboard ALL DEPENDS ${SPH_WEB_DIST}/index.html)
  install(DIRECTORY ${SPH_WEB_DIST}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sph/web)
  set(SPH_HAVE_DASHBOARD ON CACHE INTERNAL "")
else()
  message(WARNING "web/: no node or no web/node_modules (run deploy/install-deps): sphd is built without its dashboard")
  set(SPH_HAVE_DASHBOARD OFF CACHE INTERNAL "")
endif()
