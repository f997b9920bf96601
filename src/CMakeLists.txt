# libmfmc: the numeric core (src/core) and the thin layers on top of it that use only the
# public headers (src/tir: .tir reader/writer, src/tydex: TYDEX files, src/sti: the STI
# shim, src/road: road surfaces and OpenCRG files).  Needs libc and libm only.
file(GLOB MFMC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.c)
file(GLOB MFMC_LAYER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.c
     ${CMAKE_CURRENT_SOURCE_DIR}/tir/*.c
     ${CMAKE_CURRENT_SOURCE_DIR}/tydex/*.c
     ${CMAKE_CURRENT_SOURCE_DIR}/sti/*.c
     ${CMAKE_CURRENT_SOURCE_DIR}/road/*.c)

find_library(MFMC_LIBM m)

# The core may include its internal headers.
add_library(mfmc_core_obj OBJECT ${MFMC_CORE_SOURCES})
target_include_directories(mfmc_core_obj PRIVATE ${PROJECT_SOURCE_DIR}/include
                           ${CMAKE_CURRENT_SOURCE_DIR}/core)
# The layers see the public headers only (STYLE: "uses only the official API").
add_library(mfmc_layer_obj OBJECT ${MFMC_LAYER_SOURCES})
target_include_directories(mfmc_layer_obj PRIVATE ${PROJECT_SOURCE_DIR}/include
                           ${CMAKE_CURRENT_SOURCE_DIR})
# Value-safe code generation for the core: no contraction into FMA (so that every build,
# scalar or vectorised, rounds the same way), no errno from libm (sqrt inlines) and no
# trapping floating point (branches may become selects).  None of them changes a result.
# '#pragma omp simd' (the vectorised batch, the curves of one point) is honoured without
# OpenMP itself.
target_compile_options(mfmc_core_obj PRIVATE
  $<$<C_COMPILER_ID:GNU,Clang>:-ffp-contract=off -fno-math-errno -fno-trapping-math
  -fopenmp-simd>)
# The x86-64-v3 copies of the scalar entries exist for speed: at -O3 in every optimised build
# (at -O2 gcc 12 leaves the curve loops, once inlined, unvectorised; src/core/mf6.h).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/core/mf6_scalar_v3.c
  ${CMAKE_CURRENT_SOURCE_DIR}/core/mc_scalar_v3.c PROPERTIES
  COMPILE_OPTIONS "$<$<AND:$<C_COMPILER_ID:GNU>,$<NOT:$<CONFIG:Debug>>>:-O3>")
# Hidden visibility: the shared library exports exactly what the public headers declare
# with MFMC_API (mfmc/export.h; tests/hardening/check_exports.cmake).
foreach(t mfmc_core_obj mfmc_layer_obj)
  set_target_properties(${t} PROPERTIES POSITION_INDEPENDENT_CODE ON
                        C_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(${t} PRIVATE mfmc_warnings)
  target_compile_definitions(${t} PRIVATE MFMC_BUILDING)
endforeach()

foreach(kind static shared)
  if(kind STREQUAL "static")
    add_library(mfmc_${kind} STATIC $<TARGET_OBJECTS:mfmc_core_obj> $<TARGET_OBJECTS:mfmc_layer_obj>)
  else()
    add_library(mfmc_${kind} SHARED $<TARGET_OBJECTS:mfmc_core_obj> $<TARGET_OBJECTS:mfmc_layer_obj>)
    set_target_properties(mfmc_${kind} PROPERTIES VERSION ${PROJECT_VERSION}
                          SOVERSION ${PROJECT_VERSION_MAJOR})
  endif()
  set_target_properties(mfmc_${kind} PROPERTIES OUTPUT_NAME mfmc EXPORT_NAME mfmc_${kind})
  target_include_directories(mfmc_${kind} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(MFMC_LIBM)
    target_link_libraries(mfmc_${kind} PUBLIC m)
  endif()
  if(MFMC_SANITIZE)
    target_link_libraries(mfmc_${kind} PRIVATE $<BUILD_INTERFACE:mfmc_warnings>) # not exported
  endif()
endforeach()

# A Windows program that links the static library must not see dllimport (mfmc/export.h).
if(WIN32)
  target_compile_definitions(mfmc_static INTERFACE MFMC_STATIC)
endif()

# mfmc::mfmc is the static library inside this build and the shared one once installed.
add_library(mfmc::mfmc ALIAS mfmc_static)

install(TARGETS mfmc_static mfmc_shared EXPORT mfmcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/mfmc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT mfmcTargets NAMESPACE mfmc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mfmc)

include(CMakePackageConfigHelpers)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/mfmcConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mfmcConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mfmc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mfmcConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mfmcConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/mfmcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mfmc)
file(RELATIVE_PATH MFMC_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/mfmc.pc.in ${CMAKE_CURRENT_BINARY_DIR}/mfmc.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mfmc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
