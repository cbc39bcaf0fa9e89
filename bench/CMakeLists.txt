# bench/bench_<name>.cpp becomes the Google Benchmark executable bench_<name>.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE sharplines benchmark::benchmark)
endforeach()

# Not a Google Benchmark: the quality table of docs/ (precision, recall, F1 per shape).
add_executable(quality_table ${CMAKE_CURRENT_SOURCE_DIR}/quality_table.cpp)
target_link_libraries(quality_table PRIVATE sharplines)
