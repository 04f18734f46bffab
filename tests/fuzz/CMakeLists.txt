# libFuzzer harnesses (configured with -DDEM_FUZZ=ON and clang; tools/fuzz/run.sh does both):
# one executable per target in FuzzTargets.hpp, demCore instrumented for coverage with ASan and
# UBSan. The same targets replay the kept corpus in the unit test test_fuzz_replay.
foreach(target caseFile stlFile numberTable restartFile)
  add_executable(fuzz_${target} FuzzMain.cpp FuzzSupport.cpp Targets.cpp)
  target_link_libraries(fuzz_${target} PRIVATE demCore)
  target_compile_definitions(fuzz_${target} PRIVATE DEM_FUZZ_TARGET=${target}
                             DEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
