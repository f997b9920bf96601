# Hardening tests (tests/hardening/README.md): the batch API against the scalar calls, the domain
# sweep, thread safety, the no-writable-globals check on the built library, a sanitizer
# sub-build running this whole suite, valgrind memcheck of the CLI, and libFuzzer targets.
set(MFMC_HARD_DIR ${CMAKE_CURRENT_SOURCE_DIR}/hardening)

# ---- cmocka programs ----------------------------------------------------------------------
foreach(name batch_test sweep_test thread_test)
  if(EXISTS ${MFMC_HARD_DIR}/${name}.c)
    add_executable(hardening_${name} ${MFMC_HARD_DIR}/${name}.c)
    target_link_libraries(hardening_${name} PRIVATE mfmc_testutil)
    target_include_directories(hardening_${name} PRIVATE ${MFMC_HARD_DIR})
    add_test(NAME hardening_${name} COMMAND hardening_${name})
    set_tests_properties(hardening_${name} PROPERTIES TIMEOUT 600)
  endif()
endforeach()
if(TARGET hardening_thread_test)
  find_package(Threads REQUIRED)
  target_link_libraries(hardening_thread_test PRIVATE Threads::Threads)
endif()

# ---- no writable global data in the library -------------------------------------------------
# Sanitizer and coverage instrumentation add writable data of their own: the check runs on
# the uninstrumented build only.
if(NOT MFMC_SANITIZE AND CMAKE_OBJDUMP)
  add_test(NAME hardening_no_writable_globals
           COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP} -DLIB=$<TARGET_FILE:mfmc_static>
                   -P ${MFMC_HARD_DIR}/check_symbols.cmake)
  set_tests_properties(hardening_no_writable_globals PROPERTIES
                       PASS_REGULAR_EXPRESSION "writable symbols: none")
  # the negative control: the same check must find exactly the two writable objects
  add_library(mfmc_writable_control STATIC ${MFMC_HARD_DIR}/writable_control.c)
  set_target_properties(mfmc_writable_control PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_test(NAME hardening_no_writable_globals_control
           COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP}
                   -DLIB=$<TARGET_FILE:mfmc_writable_control>
                   -P ${MFMC_HARD_DIR}/check_symbols.cmake)
  set_tests_properties(hardening_no_writable_globals_control PROPERTIES
                       PASS_REGULAR_EXPRESSION
                       "writable symbols: control_cache mfmc_control_counter\n")
endif()

# ---- the shared library exports the public API only -----------------------------------------
if(NOT MFMC_SANITIZE AND CMAKE_OBJDUMP AND CMAKE_NM AND TARGET mfmc_shared
   AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_test(NAME hardening_exports
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
                   -DLIB=$<TARGET_FILE:mfmc_shared> -DINCLUDE=${PROJECT_SOURCE_DIR}/include/mfmc
                   -P ${MFMC_HARD_DIR}/check_exports.cmake)
  set_tests_properties(hardening_exports PROPERTIES PASS_REGULAR_EXPRESSION
                       "exports: exactly the public API; writable data: the C runtime's only")
endif()

# ---- the whole suite under AddressSanitizer + UBSan ------------------------------------------
# A sub-build of this source tree with MFMC_SANITIZE=ON runs its own ctest.  Inside it
# MFMC_SANITIZE is ON, so this block is skipped there: the sub-build cannot recurse.  The
# -E pattern excludes the same entries once more in case a user sets the option by hand,
# and test_fit_mf: the Magic Formula fits (tool code; 45 s plain) run over ten times
# slower instrumented, and every library call they make is exercised by the other
# instrumented tests.
option(MFMC_TEST_SANITIZED "Add the sanitized_suite test (a full ASan+UBSan sub-build)" ON)
if(NOT MFMC_SANITIZE AND MFMC_TEST_SANITIZED AND CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  add_test(NAME sanitized_suite
           COMMAND ${CMAKE_CTEST_COMMAND}
                   --build-and-test ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/sanitized
                   --build-generator ${CMAKE_GENERATOR}
                   --build-noclean
                   --build-options -DMFMC_SANITIZE=ON -DMFMC_BUILD_BENCH=OFF
                                   -DMFMC_TEST_SANITIZED=OFF -DMFMC_TEST_FUZZ=OFF
                                   -DCMAKE_BUILD_TYPE=RelWithDebInfo
                                   -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
                   --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure -j2
                                  -E "sanitized_suite|fuzz_|valgrind_|no_writable_globals|test_fit_mf")
  set_tests_properties(sanitized_suite PROPERTIES TIMEOUT 3000
                       ENVIRONMENT "CMAKE_BUILD_PARALLEL_LEVEL=2;ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

# ---- valgrind memcheck of the command-line program --------------------------------------------
# Each run: valgrind memcheck (every leak kind an error, exit code 99 on any error) around
# `mfmc eval` on a small input covering the edge cases; the program's own exit status must
# be the expected one (1 with the file:line message for the bad input).
find_program(MFMC_VALGRIND valgrind)
if(MFMC_VALGRIND AND NOT MFMC_SANITIZE AND TARGET mfmc)
  set(vg_tir ${PROJECT_SOURCE_DIR}/tests/data/tir)
  set(vg_in ${MFMC_HARD_DIR}/valgrind)
  set(vg_gold ${PROJECT_SOURCE_DIR}/tests/data)
  set(vg_front ${PROJECT_SOURCE_DIR}/data/front_120_70_ZR17.tir)
  set(vg_runs
      # edge-case inputs of tests/hardening/valgrind
      "mf61_standard|${vg_tir}/MagicFormula61_Parameters.tir|${vg_in}/steady.csv|standard|111|0"
      "mf61_legacy_wheel|${vg_tir}/MagicFormula61_Parameters.tir|${vg_in}/wheel.csv|legacy|111|0"
      "mf61_standard_212|${vg_tir}/MagicFormula61_Parameters.tir|${vg_in}/steady.csv|standard|212|0"
      "mf52_standard|${vg_tir}/MagicFormula52_Parameters.tir|${vg_in}/steady.csv|standard|211|0"
      "mf62_standard_wheel|${vg_tir}/MagicFormula62_Parameters.tir|${vg_in}/wheel.csv|standard|111|0"
      "front_improved|${vg_front}|${vg_in}/steady.csv|improved|111|0"
      "front_legacy_wheel|${vg_front}|${vg_in}/wheel.csv|legacy|111|0"
      "rear_improved_wheel|${PROJECT_SOURCE_DIR}/data/rear_180_55_ZR17.tir|${vg_in}/wheel.csv|improved|111|0"
      "bad_number|${vg_tir}/MagicFormula61_Parameters.tir|${vg_in}/bad.csv|standard|111|1"
      # the inputs of the CLI golden-file tests (tests/cli.cmake)
      "golden_mf61_grid|${vg_tir}/MagicFormula61_Parameters.tir|${vg_gold}/mfeval/grid_in.csv|standard|111|0"
      "golden_mf61_ts_112|${vg_tir}/MagicFormula61_Parameters.tir|${vg_gold}/mfeval/ts61_in.csv|standard|112|0"
      "golden_mf62_po_211|${vg_tir}/MagicFormula62_Parameters.tir|${vg_gold}/mfeval/po_in.csv|standard|211|0"
      "golden_front_steady_legacy|${vg_front}|${vg_gold}/cli/eval_steady_in.csv|legacy|111|0"
      "golden_front_wheel_improved|${vg_front}|${vg_gold}/cli/eval_wheel_in.csv|improved|111|0"
      "golden_front_tdx_improved|${vg_front}|${vg_gold}/cli/eval_steady_in.tdx|improved|111|0")
  foreach(run IN LISTS vg_runs)
    string(REPLACE "|" ";" f "${run}")
    list(GET f 0 id)
    list(GET f 1 tir)
    list(GET f 2 csv)
    list(GET f 3 model)
    list(GET f 4 mode)
    list(GET f 5 expect)
    add_test(NAME valgrind_eval_${id}
             COMMAND ${CMAKE_COMMAND} -DVALGRIND=${MFMC_VALGRIND} -DEXPECT=${expect}
                     "-DMATCH=bad.csv:4: column 'alpha'"
                     -DPROGRAM=$<TARGET_FILE:mfmc> -DTIR=${tir} -DMODEL=${model}
                     -DUSE_MODE=${mode} -DIN=${csv}
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/valgrind_${id}.csv
                     -P ${MFMC_HARD_DIR}/run_valgrind.cmake)
    set_tests_properties(valgrind_eval_${id} PROPERTIES TIMEOUT 600)
  endforeach()
endif()

# ---- libFuzzer targets (tests/fuzz) ------------------------------------------------------------
# fuzz_build compiles the targets with clang in a project of their own (a fixture the
# fuzz_<target> tests need); each fuzz_<target> runs for MFMC_FUZZ_SECONDS from its seed
# corpus tests/fuzz/corpus_<target> (copied into the build tree, where libFuzzer adds what
# it finds) and fails on any crash, leak, sanitizer report or property violation.
option(MFMC_TEST_FUZZ "Add the libFuzzer tests (needs clang with libFuzzer)" ON)
set(MFMC_FUZZ_SECONDS 60 CACHE STRING "Seconds each libFuzzer target runs in ctest")
if(MFMC_TEST_FUZZ AND NOT MFMC_SANITIZE)
  find_program(MFMC_CLANG NAMES clang clang-16 clang-15 clang-14)
  set(fuzz_ok FALSE)
  if(MFMC_CLANG)
    # libFuzzer ships in a separate package on Debian (libclang-rt-<N>-dev): check it links
    set(probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.c)
    file(WRITE ${probe} "#include <stddef.h>\n#include <stdint.h>\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n);\nint LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }\n")
    execute_process(COMMAND ${MFMC_CLANG} -fsanitize=fuzzer,address,undefined ${probe}
                            -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
                    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(fuzz_ok TRUE)
    endif()
  endif()
  if(fuzz_ok)
    add_test(NAME fuzz_build
             COMMAND ${CMAKE_CTEST_COMMAND}
                     --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
                                      ${CMAKE_CURRENT_BINARY_DIR}/fuzz-build
                     --build-generator ${CMAKE_GENERATOR}
                     --build-noclean
                     --build-options -DCMAKE_C_COMPILER=${MFMC_CLANG}
                                     -DMFMC_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                                     -DCMAKE_BUILD_TYPE=RelWithDebInfo)
    set_tests_properties(fuzz_build PROPERTIES TIMEOUT 1200 FIXTURES_SETUP mfmc_fuzz
                         ENVIRONMENT "CMAKE_BUILD_PARALLEL_LEVEL=2")
    foreach(t tir tydex csv sti)
      set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus_${t})
      if(t STREQUAL "tir")
        # every example and every bad file of the .tir tests are seeds too
        list(APPEND seeds ${CMAKE_CURRENT_SOURCE_DIR}/data/tir
                          ${CMAKE_CURRENT_SOURCE_DIR}/data/tir_bad)
      endif()
      string(REPLACE ";" "|" seeds "${seeds}")
      add_test(NAME fuzz_${t}
               COMMAND ${CMAKE_COMMAND}
                       -DFUZZER=${CMAKE_CURRENT_BINARY_DIR}/fuzz-build/fuzz_${t}
                       -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz-work/${t}
                       "-DSEEDS=${seeds}" -DSECONDS=${MFMC_FUZZ_SECONDS}
                       -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.cmake)
      math(EXPR fuzz_timeout "${MFMC_FUZZ_SECONDS} * 3 + 120")
      set_tests_properties(fuzz_${t} PROPERTIES FIXTURES_REQUIRED mfmc_fuzz
                           TIMEOUT ${fuzz_timeout})
    endforeach()
  else()
    # visible in every ctest run: the fuzz targets did not run, and why
    add_test(NAME fuzz_unavailable
             COMMAND sh -c "echo 'clang with libFuzzer not found (Debian: apt-get install clang libclang-rt-14-dev)'; exit 77")
    set_tests_properties(fuzz_unavailable PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endif()

# ---- the thread test under ThreadSanitizer -------------------------------------------------------
# Bit-identical results show that the threads do not disturb each other's numbers;
# ThreadSanitizer shows that no memory is shared unsynchronised at all.  The library's
# sources are compiled again with -fsanitize=thread into this one program (TSan cannot be
# combined with ASan, so not in the sanitized sub-build).
if(NOT MFMC_SANITIZE AND CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  include(CheckCSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=thread")
  set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=thread")
  check_c_source_compiles("int main(void) { return 0; }" MFMC_HAVE_TSAN)
  unset(CMAKE_REQUIRED_FLAGS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(MFMC_HAVE_TSAN)
    file(GLOB tsan_core CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/*.c)
    file(GLOB tsan_layers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tir/*.c
         ${PROJECT_SOURCE_DIR}/src/tydex/*.c ${PROJECT_SOURCE_DIR}/src/sti/*.c
         ${PROJECT_SOURCE_DIR}/src/road/*.c
         ${PROJECT_SOURCE_DIR}/src/*.c)
    add_executable(hardening_thread_tsan ${MFMC_HARD_DIR}/thread_test.c
                   ${CMAKE_CURRENT_SOURCE_DIR}/support/testutil.c ${tsan_core} ${tsan_layers})
    target_include_directories(hardening_thread_tsan PRIVATE ${PROJECT_SOURCE_DIR}/include
                               ${PROJECT_SOURCE_DIR}/src/core ${PROJECT_SOURCE_DIR}/src
                               ${CMAKE_CURRENT_SOURCE_DIR}/support
                               ${MFMC_HARD_DIR} ${CMOCKA_INCLUDE_DIR})
    target_compile_definitions(hardening_thread_tsan PRIVATE MFMC_BUILDING
      MFMC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      MFMC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
    target_compile_options(hardening_thread_tsan PRIVATE -fsanitize=thread -g)
    target_link_options(hardening_thread_tsan PRIVATE -fsanitize=thread)
    find_package(Threads REQUIRED)
    target_link_libraries(hardening_thread_tsan PRIVATE ${CMOCKA_LIBRARY} Threads::Threads)
    if(MFMC_LIBM)
      target_link_libraries(hardening_thread_tsan PRIVATE m)
    endif()
    add_test(NAME hardening_thread_tsan COMMAND hardening_thread_tsan)
    # any report is an error (exit code 66)
    set_tests_properties(hardening_thread_tsan PROPERTIES TIMEOUT 600
                         ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:exitcode=66")
  endif()
endif()

# The batch kernel is vector code (x86-64 with gcc, where mf6_batch.c builds the AVX2 and
# AVX-512 kernels): the generated code is checked, not only the speed.
find_program(MFMC_OBJDUMP objdump)
if(CMAKE_C_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND MFMC_OBJDUMP AND NOT MFMC_SANITIZE)
  add_test(NAME hardening_batch_vectorised
           COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${MFMC_OBJDUMP}
                   "-DOBJS=$<JOIN:$<TARGET_OBJECTS:mfmc_core_obj>,|>"
                   -P ${MFMC_HARD_DIR}/check_vectorised.cmake)
endif()
