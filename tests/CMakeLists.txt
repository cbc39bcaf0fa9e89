find_package(GTest REQUIRED)
include(GoogleTest)

# tests/<component>/test_<stage>.cpp becomes the executable test_<stage>, linked to the
# component it tests (and everything below it). tests/e2e/ links the whole library and
# the command-line tool, which it runs as a subprocess.
file(GLOB components RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(component ${components})
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${component} OR component STREQUAL "data")
    continue()
  endif()
  # tests/step/ reads STEP back with OpenCASCADE: only with the optional component.
  if(component STREQUAL "step" AND NOT TARGET sharplines_step)
    message(STATUS "tests/step not built: no OpenCASCADE (STEP output off)")
    continue()
  endif()
  file(GLOB test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/test_*.cpp)
  foreach(src ${test_srcs})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    if(component STREQUAL "e2e")
      target_link_libraries(${name} PRIVATE sharplines GTest::gtest_main)
      add_dependencies(${name} sharplines_cli)
    else()
      target_link_libraries(${name} PRIVATE sharplines_${component} sharplines_synth GTest::gtest_main)
      add_dependencies(${name} sharplines_cli)  # a few (render) also run the tool
    endif()
    if(component STREQUAL "step")
      target_link_libraries(${name} PRIVATE sharplines_pipeline)
    endif()
    if(TARGET sharplines_step)
      target_compile_definitions(${name} PRIVATE SHARPLINES_HAVE_STEP)  # the tool writes STEP
    endif()
    target_compile_definitions(${name} PRIVATE
      SHARPLINES_CLI="$<TARGET_FILE:sharplines_cli>"
      SHARPLINES_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
    # test_corpus is labelled e2e-corpus: ctest -L takes a regular expression, so both -L corpus
    # and -L e2e find it (gtest_discover_tests of CMake 3.25 cannot pass a list of labels).
    # SHARPLINES_CORPUS: where scripts/corpus.sh puts the parts by default, the same for every
    # build folder (the environment variable SHARPLINES_CORPUS overrides it).
    set(labels ${component})
    if(name STREQUAL "test_corpus")
      set(labels e2e-corpus)
      target_compile_definitions(${name} PRIVATE SHARPLINES_CORPUS="${PROJECT_SOURCE_DIR}/build/corpus")
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${labels})
  endforeach()
endforeach()

# The viewer page in a real browser (tests/browser/run.sh: Debian's chromium, headless, driven
# by puppeteer-core from npm): skipped, with a line saying why, when chromium, node, npm or the
# page's three.js is missing.
add_test(NAME browser.view_cube
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh $<TARGET_FILE:sharplines_cli> ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(browser.view_cube PROPERTIES LABELS browser SKIP_RETURN_CODE 77)

# The Python module (python/) with pytest: tests/python/run.py skips (77) without pytest or numpy.
if(TARGET sharplines_python)
  add_test(NAME python.pytest COMMAND ${SHARPLINES_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/run.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.pytest PROPERTIES LABELS python SKIP_RETURN_CODE 77
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SHARPLINES_CLI=$<TARGET_FILE:sharplines_cli>")
endif()

# The installed package, used by a separate CMake project (examples/cpp, find_package). Not in
# the sanitizer build: its static libraries hold ASan's instrumentation, which a user's plain
# build cannot link.
if(NOT SHARPLINES_SANITIZE)
  add_test(NAME package.example_builds_against_the_install
           COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_BINARY_DIR}/package_check -DCLI=$<TARGET_FILE:sharplines_cli>
                   -DCXX=${CMAKE_CXX_COMPILER} -DPYTHON=${SHARPLINES_PYTHON_EXECUTABLE}
                   -DPYTHON_DIR=${SHARPLINES_PYTHON_INSTALL_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check_install.cmake)
  set_tests_properties(package.example_builds_against_the_install PROPERTIES LABELS package)
endif()
