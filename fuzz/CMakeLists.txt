# libFuzzer targets (clang only; enabled with -DSHARPLINES_FUZZ=ON, see scripts/fuzz.sh).
# Everything, the library included, is built with ASan + UBSan and coverage instrumentation,
# so a bug anywhere below a reader or the pipeline stops the fuzzer with a report.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SHARPLINES_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
target_compile_options(sharplines_options INTERFACE
  -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(sharplines_options INTERFACE -fsanitize=address,undefined)

# fuzz_<name>.cpp becomes the target fuzz_<name>; its seeds are in tests/fuzz_corpus/<name>/.
file(GLOB fuzz_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzz_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE sharplines)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
