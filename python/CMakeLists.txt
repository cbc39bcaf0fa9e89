# The Python module (pybind11, Debian's pybind11-dev; numpy at run time, python3-numpy):
# `import sharplines` from build/python, or installed by `cmake --install` (COMPONENT python)
# into the interpreter's own dist-packages under the prefix, or by `pip install .` (setup.py,
# which runs this same build). Built for Debian's /usr/bin/python3 unless Python_EXECUTABLE
# says otherwise: the python3 first on PATH may be another one, without numpy.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
if(SHARPLINES_PYTHON STREQUAL "ON")
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 REQUIRED CONFIG)
else()
  find_package(Python 3.9 QUIET COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    find_package(pybind11 2.6 QUIET CONFIG)
  endif()
endif()
if(NOT pybind11_FOUND)
  message(STATUS "Python module: off (needs python3-dev and pybind11-dev)")
  return()
endif()
message(STATUS "Python module: on (${Python_EXECUTABLE}, pybind11 ${pybind11_VERSION})")

set(package_dir ${CMAKE_BINARY_DIR}/python/sharplines)
# NO_EXTRAS: no link-time optimisation (a serial LTO pass at every build, for nothing measurable).
pybind11_add_module(sharplines_python MODULE NO_EXTRAS ${CMAKE_CURRENT_SOURCE_DIR}/src/module.cpp)
set_target_properties(sharplines_python PROPERTIES OUTPUT_NAME _sharplines LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(sharplines_python PRIVATE sharplines_options sharplines_pipeline sharplines_io sharplines_synth
                      sharplines_eval)
# The pure-Python part beside the module, so that PYTHONPATH=build/python imports the package.
add_custom_command(TARGET sharplines_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/sharplines/__init__.py
                           ${package_dir}/__init__.py)

# Where `cmake --install` puts the package: the interpreter's platform library folder, relative
# to the prefix (Debian: lib/python3.11/dist-packages, on sys.path under /usr/local).
execute_process(COMMAND ${Python_EXECUTABLE} -c
  "import sys, sysconfig; print('lib/python%d.%d/%s' % (sys.version_info[0], sys.version_info[1], 'dist-packages' if 'dist-packages' in sysconfig.get_path('platlib') else 'site-packages'))"
  OUTPUT_VARIABLE python_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SHARPLINES_PYTHON_INSTALL_DIR ${python_dir} CACHE STRING "Where cmake --install puts the Python package, under the prefix")
install(TARGETS sharplines_python LIBRARY DESTINATION ${SHARPLINES_PYTHON_INSTALL_DIR}/sharplines COMPONENT python)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/sharplines/__init__.py DESTINATION ${SHARPLINES_PYTHON_INSTALL_DIR}/sharplines
        COMPONENT python)
# For tests/ (tests/python, tests/package): the interpreter the module is built for.
set(SHARPLINES_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")
