# src/core/vmath.h beyond accuracy (test_core_vmath, globbed by tests/CMakeLists.txt):
#
#   vmath_vectorized      gcc auto-vectorises a loop y[i] = vm_f(x[i]) for every kernel
#                         (-O3 -fno-trapping-math -fopenmp-simd -march=x86-64-v3, checked
#                         with -fopt-info-vec-optimized).  gcc only.
#   vmath_bit_identical   the kernels give the same bits at -O0 (scalar) and at -O3
#                         -march=x86-64-v3 -mfma (vectorised, FMA available): the guarantee
#                         that the batch API equals the scalar path.  x86-64 with AVX2+FMA.
set(_vm_src ${CMAKE_CURRENT_SOURCE_DIR}/test_core_vmath.c)
set(_vm_inc ${PROJECT_SOURCE_DIR}/src/core)
set(_vm_functions vm_atan vm_sin vm_cos vm_sincos vm_tan vm_exp vm_log vm_pow vm_cbrt)

if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
  set(_vm_script ${CMAKE_CURRENT_BINARY_DIR}/vmath_vectorized.cmake)
  file(WRITE ${_vm_script} [=[
set(failed "")
string(REPLACE "," ";" FUNCTIONS "${FUNCTIONS}")
foreach(fn ${FUNCTIONS})
  execute_process(COMMAND ${CC} -std=c11 -O3 -fno-trapping-math -fopenmp-simd
                          -march=x86-64-v3 -fopt-info-vec-optimized -DVMATH_PROBE=${fn}
                          -I${INC} -c ${SRC} -o ${OUT}/vmath_probe_${fn}.o
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "loop vectorized using 32 byte vectors")
    message("${fn}: NOT vectorized\n${out}")
    list(APPEND failed ${fn})
  else()
    message("${fn}: loop vectorized")
  endif()
endforeach()
if(failed)
  message(FATAL_ERROR "not vectorized: ${failed}")
endif()
]=])
  string(REPLACE ";" "," _vm_fn_arg "${_vm_functions}")
  add_test(NAME vmath_vectorized
           COMMAND ${CMAKE_COMMAND} -DCC=${CMAKE_C_COMPILER} "-DFUNCTIONS=${_vm_fn_arg}"
                   -DINC=${_vm_inc} -DSRC=${_vm_src} -DOUT=${CMAKE_CURRENT_BINARY_DIR}
                   -P ${_vm_script})
endif()

if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_executable(vmath_dump_scalar ${_vm_src})
  add_executable(vmath_dump_vector ${_vm_src})
  foreach(t vmath_dump_scalar vmath_dump_vector)
    target_include_directories(${t} PRIVATE ${_vm_inc})
    target_compile_definitions(${t} PRIVATE VMATH_DUMP)
    target_link_libraries(${t} PRIVATE mfmc_warnings)
    # the library's own flags: C11 without extensions, i.e. no FP contraction
    set_target_properties(${t} PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF)
  endforeach()
  # appended after CMAKE_C_FLAGS_<CONFIG>, so these optimisation levels win
  target_compile_options(vmath_dump_scalar PRIVATE -O0)
  target_compile_options(vmath_dump_vector PRIVATE -O3 -march=x86-64-v3 -mfma
                         -fno-trapping-math -fopenmp-simd)
  target_compile_definitions(vmath_dump_vector PRIVATE VMATH_DUMP_NEEDS_AVX2)
  add_test(NAME vmath_dump_scalar
           COMMAND vmath_dump_scalar ${CMAKE_CURRENT_BINARY_DIR}/vmath_scalar.bin)
  set_tests_properties(vmath_dump_scalar PROPERTIES FIXTURES_SETUP vmath_dumps)
  add_test(NAME vmath_bit_identical
           COMMAND vmath_dump_vector ${CMAKE_CURRENT_BINARY_DIR}/vmath_vector.bin
                   ${CMAKE_CURRENT_BINARY_DIR}/vmath_scalar.bin)
  set_tests_properties(vmath_bit_identical PROPERTIES FIXTURES_REQUIRED vmath_dumps
                       SKIP_RETURN_CODE 77)
endif()
