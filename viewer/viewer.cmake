# The viewer page's files, embedded into sharplines_render at build time (viewer/embed.cmake):
# `npm ci` fetches the pinned three.js into build/viewer; without npm or the network the build
# still succeeds and `sharplines view` / `detect --html` say what is missing (exit 2).
find_program(SHARPLINES_NPM npm)
set(viewer_assets_cpp ${CMAKE_BINARY_DIR}/viewer/viewer_assets.cpp)
set(viewer_sources package.json package-lock.json view.html view.js view.css embed.cmake)
list(TRANSFORM viewer_sources PREPEND ${PROJECT_SOURCE_DIR}/viewer/)
add_custom_command(
  OUTPUT ${viewer_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DNPM=${SHARPLINES_NPM} -DSRC=${PROJECT_SOURCE_DIR}/viewer
          -DWORK=${CMAKE_BINARY_DIR}/viewer -DOUT=${viewer_assets_cpp} -P ${PROJECT_SOURCE_DIR}/viewer/embed.cmake
  DEPENDS ${viewer_sources}
  COMMENT "Viewer page: npm ci (three.js) and embedding viewer/view.*"
  VERBATIM)
target_sources(sharplines_render PRIVATE ${viewer_assets_cpp})
