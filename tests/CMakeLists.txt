# ctest suite.  Every tests/test_*.c is a cmocka program registered as one test; each area
# may add special tests (data paths, Fortran hosts, CLI golden files) in tests/<area>.cmake.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CMOCKA QUIET cmocka)
endif()
find_path(CMOCKA_INCLUDE_DIR cmocka.h HINTS ${CMOCKA_INCLUDE_DIRS})
find_library(CMOCKA_LIBRARY cmocka HINTS ${CMOCKA_LIBRARY_DIRS})
if(NOT CMOCKA_INCLUDE_DIR OR NOT CMOCKA_LIBRARY)
  message(FATAL_ERROR "cmocka not found: install libcmocka-dev or configure with -DMFMC_BUILD_TESTS=OFF")
endif()

# Test helpers (table runner, tolerances) shared by all test programs.
add_library(mfmc_testutil STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/testutil.c)
target_include_directories(mfmc_testutil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support
                           ${CMOCKA_INCLUDE_DIR})
target_link_libraries(mfmc_testutil PUBLIC mfmc::mfmc ${CMOCKA_LIBRARY} mfmc_warnings)
target_compile_definitions(mfmc_testutil PUBLIC
  MFMC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MFMC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# White-box tests of the core may include src/core headers: name them test_core_*.c.
file(GLOB MFMC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${MFMC_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE mfmc_testutil)
  if(name MATCHES "^test_core_")
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
  endif()
  # White-box tests of a layer (src/road, ...) include its private headers as "road/...":
  # name them test_layer_*.c.
  if(name MATCHES "^test_layer_")
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endforeach()

file(GLOB MFMC_TEST_FRAGMENTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${MFMC_TEST_FRAGMENTS})
  include(${f})
endforeach()
