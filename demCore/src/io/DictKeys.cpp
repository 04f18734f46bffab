#include "io/DictKeys.hpp"

#include <sstream>

namespace dem {

std::string shortNumber(double v) {
    std::ostringstream s;
    s.precision(4);
    s << v;
    return s.str();
}

std::filesystem::path casePath(const Dict& d, const std::string& key,
                               const std::filesystem::path& caseDir) {
    const std::filesystem::path f = d.getString(key);
    return f.is_relative() ? caseDir / f : f;
}

Vec3 getDirection(const Dict& d, const std::string& key) {
    const Vec3 v = d.getVec3(key);
    if (!(v.norm() > 0)) d.fail(key, "a non-zero direction");
    return v;
}

Vec3 getDirection(const Dict& d, const std::string& key, const Vec3& fallback) {
    return d.has(key) ? getDirection(d, key) : fallback;
}

Vec3 getScalarOrVec3(const Dict& d, const std::string& key, const Vec3& fallback) {
    if (!d.has(key)) return fallback;
    if (d.isList(key)) return d.getVec3(key);
    const double v = d.getDouble(key);
    return Vec3(v, v, v);
}

} // namespace dem
