// Writes that never leave a half-written file behind: data goes to a temporary name in the same
// directory, is flushed to disk, then renamed over the target (rename is atomic on POSIX).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

namespace dem {

/// Temporary sibling name for `target` (unique per process).
std::filesystem::path temporaryPathFor(const std::filesystem::path& target);

/// fsyncs `tmp`, renames it to `target` and fsyncs the directory.
void commitFile(const std::filesystem::path& tmp, const std::filesystem::path& target);

/// Writes `content` to `target` atomically; throws RunError naming the target and the system's
/// reason (a full disk: "No space left on device") and leaves no temporary behind.
void writeFileAtomically(const std::filesystem::path& target, const std::string& content);
void writeFileAtomically(const std::filesystem::path& target, const char* data, std::size_t size);

/// Formats a time the way OpenFOAM names time directories (shortest form: 0, 0.5, 1e-05).
std::string timeName(double t);

} // namespace dem
