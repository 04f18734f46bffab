// The fuzz targets: one per reader of user files. Each takes the bytes of one file, hands them
// to the reader as a file on disk, and returns normally when the reader either accepts the file
// or refuses it with the project's own errors (CaseError / RunError: a message for the user).
// Anything else is a finding and aborts: another exception (std::bad_alloc, std::out_of_range,
// a YAML exception leaking out), or what the sanitizers catch. An accepted case or restart is
// also stepped, so a file that loads but cannot run is found too.
//
// Built two ways: as libFuzzer executables (FuzzMain.cpp, tools/fuzz/run.sh, clang with
// -fsanitize=fuzzer,address,undefined) and into the unit test test_fuzz_replay.cpp, which
// replays every file under tests/fuzz/corpus/<target>/ and tests/fuzz/crashers/<target>/.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace demfuzz {

using Target = int (*)(const std::uint8_t* data, std::size_t size);

/// dem.yaml, loaded with loadCase from a directory holding the aux files a case may name
/// (tests/fuzz/caseFiles/: an STL, a particle file, a height grid, a motion table).
int caseFile(const std::uint8_t* data, std::size_t size);
/// An STL file, ASCII or binary, read and made a mesh wall.
int stlFile(const std::uint8_t* data, std::size_t size);
/// The number tables; the first byte picks the reader (mod 3): particle file, height grid,
/// motion table.
int numberTable(const std::uint8_t* data, std::size_t size);
/// A restart file, read into the simulation of tests/fuzz/restartCase/ and stepped.
int restartFile(const std::uint8_t* data, std::size_t size);

struct NamedTarget {
    std::string name; ///< the folder under corpus/ and crashers/
    Target run;
};
const std::vector<NamedTarget>& targets();

} // namespace demfuzz
