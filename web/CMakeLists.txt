# The web mission viewer (web/, three.js + Vite). Built with npm into ${CMAKE_BINARY_DIR}/share/rampart/web,
# where rampart finds it at run time (<dir of the program>/../share/rampart/web, see
# rampart::viz::FindViewerAssets), and installed to <prefix>/share/rampart/web. docs/viewer.md.
option(RAMPART_BUILD_WEB "Build the web mission viewer with npm (needs node and npm)" ON)
find_program(RAMPART_NPM npm)
set(RAMPART_WEB_OUT "${CMAKE_BINARY_DIR}/share/rampart/web")
if(RAMPART_BUILD_WEB AND RAMPART_NPM)
  set(web_sources package.json package-lock.json index.html vite.config.js build.sh
      src/main.js src/log.js src/scene.js src/graph.js src/style.css)
  list(TRANSFORM web_sources PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
  add_custom_command(OUTPUT "${RAMPART_WEB_OUT}/index.html"
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/build.sh" "${RAMPART_WEB_OUT}"
    DEPENDS ${web_sources}
    COMMENT "Building the web mission viewer (npm ci if needed, vite build)"
    VERBATIM)
  add_custom_target(rampart_web ALL DEPENDS "${RAMPART_WEB_OUT}/index.html")
  install(DIRECTORY "${RAMPART_WEB_OUT}" DESTINATION "${CMAKE_INSTALL_DATADIR}/rampart" OPTIONAL)
else()
  message(STATUS "rampart: the web mission viewer is not built (RAMPART_BUILD_WEB=${RAMPART_BUILD_WEB}, "
                 "npm: ${RAMPART_NPM}); rampart view and mission viewer directories need it")
endif()
