// Readers of the kinds of key that many sections of a case file share: directions, a number or
// one per axis, files named relative to the case directory. Each fails as Dict does, naming the
// file, line, key and what was expected.
#pragma once

#include "core/Types.hpp"
#include "io/Dict.hpp"

#include <filesystem>
#include <string>

namespace dem {

/// A number as the messages print it (4 significant digits).
std::string shortNumber(double v);

/// The file named under `key`, relative to the case directory unless absolute.
std::filesystem::path casePath(const Dict& d, const std::string& key,
                               const std::filesystem::path& caseDir);

/// A direction under `key` (any length but zero; the caller normalises it where it must).
Vec3 getDirection(const Dict& d, const std::string& key);
Vec3 getDirection(const Dict& d, const std::string& key, const Vec3& fallback);

/// A number, or three numbers (one per axis).
Vec3 getScalarOrVec3(const Dict& d, const std::string& key, const Vec3& fallback);

} // namespace dem
