# bench/bench_<name>.cpp becomes the Google Benchmark executable bench_<name>.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE sharplines benchmark::benchmark)
endforeach()
# bench_step1 runs on huge pages as the tool does (its main).
target_sources(bench_step1 PRIVATE ${PROJECT_SOURCE_DIR}/app/huge_pages.cpp)
target_include_directories(bench_step1 PRIVATE ${PROJECT_SOURCE_DIR}/app)

# Not a Google Benchmark: the quality table of docs/ (precision, recall, F1 per shape).
add_executable(quality_table ${CMAKE_CURRENT_SOURCE_DIR}/quality_table.cpp)
target_link_libraries(quality_table PRIVATE sharplines)

# Peers of scripts/performance.sh (docs/PERFORMANCE.md): normal estimation alone, k = 20.
# The floor needs only the project's own dependencies; PCL's peer is built only when Debian's
# libpcl-dev is installed (never a dependency of the build or of CI).
add_executable(floor_normals ${CMAKE_CURRENT_SOURCE_DIR}/peers/floor_normals.cpp)
target_link_libraries(floor_normals PRIVATE sharplines nanoflann::nanoflann OpenMP::OpenMP_CXX)
# Looked for only when asked (scripts/performance.sh passes -DSHARPLINES_BENCH_PEERS=ON), so a
# machine with a broken PCL or VTK install still builds everything else.
option(SHARPLINES_BENCH_PEERS "Look for PCL and build its normal-estimation peer" OFF)
if(SHARPLINES_BENCH_PEERS)
  # Debian's VTK (pulled in by PCL's config) links MPI::MPI_C, which needs the C language.
  # Without that target (no C compiler, or openmpi's headers missing) VTK's targets file stops
  # the configure with an error that no QUIET turns off, so PCL is then not looked for at all:
  # its peer is skipped, the rest builds.
  include(CheckLanguage)
  check_language(C)
  if(CMAKE_C_COMPILER)
    enable_language(C)
    find_package(MPI QUIET COMPONENTS C)
  endif()
  if(TARGET MPI::MPI_C)
    find_package(PCL QUIET COMPONENTS common features search kdtree io)
  else()
    message(STATUS "PCL peer skipped: MPI for C not found (Debian's VTK, which PCL's config loads, "
                   "links MPI::MPI_C; install a C compiler and libopenmpi-dev to build it)")
  endif()
endif()
if(PCL_FOUND)
  add_executable(pcl_normals ${CMAKE_CURRENT_SOURCE_DIR}/peers/pcl_normals.cpp)
  target_include_directories(pcl_normals SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(pcl_normals PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(pcl_normals PRIVATE sharplines ${PCL_LIBRARIES} OpenMP::OpenMP_CXX)
endif()
