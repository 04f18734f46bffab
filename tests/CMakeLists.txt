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
  # Alltest runs ctest -j2 with one OpenMP thread a test. A test that needs both cores (two
  # threads or two runs at once: ", 2 cores" on its label line; every `cases` test) runs alone
  # with two threads; one that starts MPI ranks (the coupled tests, or any that uses mpirun)
  # runs alone: ranks oversubscribed beside another test wait for each other's time slices.
  set(alone)
  file(STRINGS ${src} mpiLine LIMIT_COUNT 1 REGEX "mpirun|CoupledSupport.hpp")
  if(label STREQUAL "coupled" OR mpiLine)
    set(alone RUN_SERIAL TRUE ENVIRONMENT OMP_NUM_THREADS=2)
  elseif(label STREQUAL "cases" OR labelLine MATCHES "2 cores")
    set(alone PROCESSORS 2 ENVIRONMENT OMP_NUM_THREADS=2)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label} ${alone}
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endforeach()

# the folders keep their layers (docs/ARCHITECTURE.md): no include runs up a layer, no loops
add_test(NAME layering COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/checkLayers.py)
set_tests_properties(layering PROPERTIES LABELS unit)
