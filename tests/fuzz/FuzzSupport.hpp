// What the fuzz targets share: a scratch directory of this process, writing the input there as
// a file, and the rule for what a reader may throw.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>

namespace demfuzz {

/// A directory of this process under TMPDIR (or /tmp), made once.
const std::filesystem::path& scratchDir();

/// Writes the bytes to dir/name and returns the path.
std::filesystem::path writeInput(const std::filesystem::path& dir, const char* name,
                                 const std::uint8_t* data, std::size_t size);

/// Runs `body`; a dem::CaseError or dem::RunError is a proper refusal and returns; any other
/// exception prints what it was and aborts (a finding).
void expectCleanRefusal(const char* target, const std::function<void()>& body);

/// The source tree's tests/fuzz (DEM_SOURCE_DIR at build time).
std::filesystem::path sourceDir();

} // namespace demfuzz
