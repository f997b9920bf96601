# tools/bench/mfmc_bench: evaluations per second of the public API (not a test: the numbers
# depend on the machine).  See tests/hardening/README.md for how to run it and what it reports.
find_package(Threads)
if(NOT Threads_FOUND)
  message(STATUS "mfmc_bench: no thread library, the benchmark is not built")
  return()
endif()
add_executable(mfmc_bench ${CMAKE_CURRENT_SOURCE_DIR}/mfmc_bench.c)
target_link_libraries(mfmc_bench PRIVATE mfmc::mfmc mfmc_warnings Threads::Threads)
target_compile_definitions(mfmc_bench PRIVATE
  MFMC_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  MFMC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# The STI shim is benchmarked once its header is part of the tree.
if(EXISTS ${PROJECT_SOURCE_DIR}/include/mfmc/sti.h)
  target_compile_definitions(mfmc_bench PRIVATE MFMC_BENCH_HAVE_STI=1)
endif()
# tools/bench/vmath_bench: src/core/vmath.h against libm, scalar and vectorised loops
add_executable(vmath_bench ${CMAKE_CURRENT_SOURCE_DIR}/vmath_bench.c)
target_include_directories(vmath_bench PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
target_link_libraries(vmath_bench PRIVATE mfmc_warnings m)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(vmath_bench PRIVATE -O3 -march=x86-64-v3 -fno-trapping-math)
endif()
