# The installed package as a user gets it: cmake --install into a fresh prefix, then the
# separate project examples/cpp configured with find_package(sharplines), built, and run on a
# generated cube (12 curves, 5 cycles). Its compile commands must carry none of sharplines' own
# warning or sanitizer flags (usage requirements only). With the Python module (PYTHON set): the
# installed package imported from the prefix alone, and examples/python run with it.
#   cmake -DBUILD=... -DSRC=... -DWORK=... -DCLI=... -DCXX=... [-DPYTHON=... -DPYTHON_DIR=...] -P check_install.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
foreach(f include/sharplines/pipeline.hpp lib/cmake/sharplines/sharplinesConfig.cmake
          lib/cmake/sharplines/sharplinesConfigVersion.cmake bin/sharplines)
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S ${SRC}/examples/cpp -B ${WORK}/example -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
run(${CMAKE_COMMAND} --build ${WORK}/example)
file(READ ${WORK}/example/compile_commands.json commands)
foreach(flag -Wpedantic -Wextra -fsanitize)
  string(FIND "${commands}" "${flag}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "the installed package leaks ${flag} into its user's build:\n${commands}")
  endif()
endforeach()
string(FIND "${commands}" "${SRC}/include" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "the installed package points its user at the source tree:\n${commands}")
endif()
run(${CLI} generate cube -o ${WORK}/cube.ply --gt ${WORK}/cube_gt.obj)
run(${WORK}/example/detect_lines ${WORK}/cube.ply)
if(NOT out MATCHES "15206 points, 12 curves, 5 cycles")
  message(FATAL_ERROR "unexpected output of the example:\n${out}")
endif()
message(STATUS "installed package works: ${out}")

if(PYTHON)
  set(site ${WORK}/prefix/${PYTHON_DIR})
  if(NOT EXISTS ${site}/sharplines/__init__.py)
    message(FATAL_ERROR "the Python package is not installed in ${site}")
  endif()
  # -I: isolated (no user site, no PYTHONPATH, no current folder): only the prefix given.
  file(WRITE ${WORK}/check.py "import sys\nsys.path.insert(0, '${site}')\nimport sharplines\n"
       "s = sharplines.generate('cube')\nr = sharplines.detect(s.points)\n"
       "print(sharplines.__file__, len(r.lines), r.report['lines']['cycles'])\n")
  run(${PYTHON} -I ${WORK}/check.py)
  if(NOT out MATCHES "${site}/sharplines/__init__.py 12 5")
    message(FATAL_ERROR "the installed Python package gave:\n${out}")
  endif()
  message(STATUS "installed Python package works: ${out}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site} ${PYTHON} ${SRC}/examples/python/detect_and_plot.py
                          -o ${WORK}/lines.png
                  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0 OR NOT out MATCHES "12 curves, 5 cycles" OR NOT EXISTS ${WORK}/lines.png)
    message(FATAL_ERROR "examples/python failed (${code}):\n${out}\n${err}")
  endif()
  message(STATUS "examples/python works: ${out}")
endif()
