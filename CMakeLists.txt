cmake_minimum_required(VERSION 3.25)
project(sharplines VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHARPLINES_TESTS "Build the tests" ON)
option(SHARPLINES_BENCH "Build the benchmarks (needs Google Benchmark)" ON)
option(SHARPLINES_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHARPLINES_FUZZ "Build the libFuzzer targets of fuzz/ (clang only)" OFF)
# STEP output (detect/fit -o lines.step) with OpenCASCADE (Debian's libocct-*-dev): AUTO builds
# it when OpenCASCADE is found, ON requires it, OFF leaves it out.
set(SHARPLINES_STEP AUTO CACHE STRING "STEP output with OpenCASCADE: AUTO, ON or OFF")
# The Python module (python/): AUTO builds it when pybind11 and Python's headers are found, ON
# requires them, OFF leaves it out (the sanitizer and fuzz builds: python cannot load ASan's
# instrumented code without preloading its runtime).
set(SHARPLINES_PYTHON AUTO CACHE STRING "The Python module with pybind11: AUTO, ON or OFF")

# Every dependency comes from Debian's packages (see README, "Dependencies").
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
# Embree 3 (Debian's libembree-dev): the scanner simulator's ray casting (src/synth/scan.cpp);
# its header at build time, its library loaded at run time.
find_package(embree 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# liblzf (Debian's liblzf-dev, no CMake or pkg-config file; its header is <liblzf/lzf.h>):
# PCD binary_compressed. Private to sharplines_io.
find_path(LZF_INCLUDE_DIR liblzf/lzf.h REQUIRED)
find_library(LZF_LIBRARY lzf REQUIRED)

add_library(sharplines_options INTERFACE)
target_compile_options(sharplines_options INTERFACE -Wall -Wextra -Wpedantic)
if(SHARPLINES_SANITIZE)
  target_compile_options(sharplines_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(sharplines_options INTERFACE -fsanitize=address,undefined)
endif()

# The library is built from one static component per folder of src/, so that each part of
# the method (and its tests) builds on its own. `sharplines` is the whole library.
# Installed (cmake --install), each is sharplines::<name> and the whole is sharplines::sharplines
# (find_package(sharplines), cmake/sharplinesConfig.cmake.in). The warning and sanitizer flags
# of sharplines_options reach this project's own targets only ($<BUILD_INTERFACE:...>): they are
# not usage requirements of the library.
function(sharplines_component name)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(sharplines_${name} STATIC ${srcs})
  add_library(sharplines::${name} ALIAS sharplines_${name})
  set_target_properties(sharplines_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(sharplines_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(sharplines_${name} PUBLIC $<BUILD_INTERFACE:sharplines_options> Eigen3::Eigen ${ARGN})
endfunction()
include(GNUInstallDirs)

sharplines_component(core nanoflann::nanoflann OpenMP::OpenMP_CXX)
sharplines_component(io sharplines_core)
target_link_libraries(sharplines_io PRIVATE ${LZF_LIBRARY})
sharplines_component(synth sharplines_core)
# Embree's header only: src/synth/scan.cpp loads the library itself when a scan is made (dlopen).
target_include_directories(sharplines_synth SYSTEM PRIVATE ${EMBREE_INCLUDE_DIRS})
target_link_libraries(sharplines_synth PRIVATE OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
sharplines_component(eval sharplines_io nanoflann::nanoflann)
sharplines_component(pipeline sharplines_core nanoflann::nanoflann OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
# stb's imported target is pkg-config's, which an installed package cannot name: there the
# render component asks for Debian's libstb by name.
sharplines_component(render sharplines_core $<BUILD_INTERFACE:PkgConfig::STB> $<INSTALL_INTERFACE:stb> nlohmann_json::nlohmann_json)
include(viewer/viewer.cmake)

# The optional STEP writer (src/step/), on OpenCASCADE's data-exchange toolkits.
# Debian keeps OpenCASCADE's CMake files in a lower-case folder find_package does not search, and
# its DataExchange targets name Visualization and ApplicationFramework ones (installed with it).
if(NOT SHARPLINES_STEP STREQUAL "OFF")
  set(occt_hints HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/opencascade /usr/lib/cmake/opencascade)
  if(SHARPLINES_STEP STREQUAL "ON")
    find_package(OpenCASCADE REQUIRED COMPONENTS FoundationClasses ModelingData ModelingAlgorithms Visualization ApplicationFramework DataExchange ${occt_hints})
  else()
    find_package(OpenCASCADE QUIET COMPONENTS FoundationClasses ModelingData ModelingAlgorithms Visualization ApplicationFramework DataExchange ${occt_hints})
  endif()
endif()
# A plugin the tool loads (dlopen) only to write STEP: linked into the tool, OpenCASCADE's
# libraries would take 30 to 60 MB of address space at every start (and fail the ulimit -v
# test of ExitCodes.InternalFailureIsOne). Built beside the tool, where it looks for it.
if(OpenCASCADE_FOUND)
  message(STATUS "STEP output: on (OpenCASCADE ${OpenCASCADE_VERSION})")
  add_library(sharplines_step SHARED ${PROJECT_SOURCE_DIR}/src/step/step.cpp)
  target_include_directories(sharplines_step PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_include_directories(sharplines_step SYSTEM PUBLIC ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(sharplines_step PUBLIC sharplines_options Eigen3::Eigen
                        TKernel TKMath TKG3d TKBRep TKTopAlgo TKXSBase TKSTEP)
  set_target_properties(sharplines_step PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
else()
  message(STATUS "STEP output: off (OpenCASCADE not found; Debian: libocct-data-exchange-dev)")
endif()

add_library(sharplines INTERFACE)
add_library(sharplines::sharplines ALIAS sharplines)
target_link_libraries(sharplines INTERFACE sharplines_core sharplines_io sharplines_synth sharplines_eval sharplines_pipeline sharplines_render)

# The installed package: headers, the static components, the command-line tool, and the CMake
# files find_package(sharplines) reads (examples/cpp builds against them; tests/package).
include(CMakePackageConfigHelpers)
install(TARGETS sharplines_core sharplines_io sharplines_synth sharplines_eval sharplines_pipeline sharplines_render sharplines
        EXPORT sharplinesTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/sharplines DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT sharplinesTargets NAMESPACE sharplines:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sharplines)
configure_package_config_file(cmake/sharplinesConfig.cmake.in ${CMAKE_BINARY_DIR}/sharplinesConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sharplines)
# 0.x: a minor release may change the API (SameMinorVersion: 0.1 accepts 0.1.*, not 0.2).
write_basic_package_version_file(${CMAKE_BINARY_DIR}/sharplinesConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/sharplinesConfig.cmake ${CMAKE_BINARY_DIR}/sharplinesConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sharplines)

if(NOT SHARPLINES_PYTHON STREQUAL "OFF" AND NOT SHARPLINES_SANITIZE AND NOT SHARPLINES_FUZZ)
  add_subdirectory(python)
endif()

file(GLOB app_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/*.cpp)
add_executable(sharplines_cli ${app_srcs})
set_target_properties(sharplines_cli PROPERTIES OUTPUT_NAME sharplines)
target_link_libraries(sharplines_cli PRIVATE sharplines CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET sharplines_step)
  add_dependencies(sharplines_cli sharplines_step)
  target_link_libraries(sharplines_cli PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(sharplines_cli PRIVATE SHARPLINES_HAVE_STEP)
endif()
install(TARGETS sharplines_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET sharplines_step)
  # The STEP plugin beside the tool, where the tool looks for it first (app/cad_output.cpp).
  install(TARGETS sharplines_step LIBRARY DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(SHARPLINES_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SHARPLINES_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
if(SHARPLINES_FUZZ)
  add_subdirectory(fuzz)
endif()
