# GoogleTest suite. Each test_<name>.cpp becomes one executable; its label comes from the first
# line "// ctest-label: <unit|validation|mpi|coupled|cases>" (default unit).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB DEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${DEM_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  file(STRINGS ${src} labelLine LIMIT_COUNT 1 REGEX "ctest-label:")
  set(label unit)
  if(labelLine)
    string(REGEX REPLACE ".*ctest-label: *([a-z]+).*" "\\1" label "${labelLine}")
  endif()
  if(DEM_TEST_LABELS AND NOT label IN_LIST DEM_TEST_LABELS)
    continue()
  endif()
  add_executable(${name} ${src})
  if(name STREQUAL "test_fuzz_replay")
    # the fuzz targets themselves, replayed on the kept corpus and crashers
    target_sources(${name} PRIVATE fuzz/FuzzSupport.cpp fuzz/Targets.cpp)
  endif()
  target_link_libraries(${name} PRIVATE demCore couplingModels GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${DEM_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    DEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DEM_RUN_EXE="$<TARGET_FILE:demRun>"
    DEM_OPENFOAM_REASON="${DEM_OPENFOAM_REASON}"
    DEM_OPENFOAM_PROJECT_DIR="${DEM_OPENFOAM_PROJECT_DIR}")
  add_dependencies(${name} demRun)
  if(TARGET demFoam)
    target_compile_definitions(${name} PRIVATE DEM_FOAM_EXE="$<TARGET_FILE:demFoam>"
                               DEM_INTERFOAM_EXE="$<TARGET_FILE:demInterFoam>")
    add_dependencies(${name} demFoam demInterFoam)
  endif()
  # a skipped test shows as skipped, with its reason: one the hardware cannot run, or (only
  # under DEM_ALLOW_MISSING=1) one whose dependency is missing; else that fails (DEM_REQUIRE)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endforeach()

# the folders keep their layers (docs/ARCHITECTURE.md): no include runs up a layer, no loops
add_test(NAME layering COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/checkLayers.py)
set_tests_properties(layering PROPERTIES LABELS unit)
