#include "motions/TableMotion.hpp"

#include "core/Error.hpp"
#include "io/DictKeys.hpp"
#include "io/NumberRows.hpp"
#include "motions/MotionTable.hpp"

#include <algorithm>

namespace dem {

void MotionRows::locate(double t, std::size_t& k, double& f) const {
    if (t <= time.front()) {
        k = 0, f = 0.0;
        return;
    }
    if (t >= time.back()) {
        k = time.size() - 2, f = 1.0;
        return;
    }
    k = static_cast<std::size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin()) - 1;
    f = (t - time[k]) / (time[k + 1] - time[k]);
}

Vec3 TableMotion::displacement(double t) const {
    std::size_t k;
    double f;
    rows_->locate(t, k, f);
    return rows_->d[k] + f * (rows_->d[k + 1] - rows_->d[k]);
}

Vec3 TableMotion::displacementRate(double t) const {
    if (!rows_->inside(t)) return Vec3::Zero();
    std::size_t k;
    double f;
    rows_->locate(t, k, f);
    return (rows_->d[k + 1] - rows_->d[k]) / (rows_->time[k + 1] - rows_->time[k]);
}

double TableMotion::angle(double t) const {
    if (rows_->angle.empty()) return 0.0;
    std::size_t k;
    double f;
    rows_->locate(t, k, f);
    return rows_->angle[k] + f * (rows_->angle[k + 1] - rows_->angle[k]);
}

double TableMotion::angularSpeed(double t) const {
    if (rows_->angle.empty() || !rows_->inside(t)) return 0.0;
    std::size_t k;
    double f;
    rows_->locate(t, k, f);
    return (rows_->angle[k + 1] - rows_->angle[k]) / (rows_->time[k + 1] - rows_->time[k]);
}

std::shared_ptr<const MotionRows> readMotionRows(const std::filesystem::path& file) {
    auto t = std::make_shared<MotionRows>();
    std::size_t columns = 0;
    for (const NumberRow& row :
         readNumberRows(file, "motion table", "numbers: t dx dy dz [angle in degrees]")) {
        const std::vector<double>& v = row.values;
        const std::string where = rowWhere(file, row);
        if (v.size() != 4 && v.size() != 5)
            throw CaseError(where + "expected 4 or 5 columns (t dx dy dz [angle]), got " +
                            std::to_string(v.size()));
        if (columns && v.size() != columns)
            throw CaseError(where + "every row needs the same columns as the first");
        columns = v.size();
        if (!t->time.empty() && !(v[0] > t->time.back()))
            throw CaseError(where + "times must increase");
        t->time.push_back(v[0]);
        t->d.emplace_back(v[1], v[2], v[3]);
        if (columns == 5) t->angle.push_back(v[4] * kPi / 180.0);
    }
    if (t->time.size() < 2) throw CaseError(file.string() + ": a motion table needs two rows");
    return t;
}

Motion tableMotion(const Vec3& origin, const Vec3& axis, std::shared_ptr<const MotionRows> rows) {
    Motion m;
    m.origin = origin;
    m.axis = axis.normalized();
    m.law = std::make_shared<TableMotion>(std::move(rows));
    return m;
}

Motion readTableMotion(const MotionInput& in) {
    const Dict& d = in.dict;
    const std::filesystem::path f = casePath(d, "file", in.caseDir);
    std::shared_ptr<const MotionRows> rows;
    try {
        rows = readMotionRows(f);
    } catch (const CaseError& e) {
        d.fail("file", std::string("a motion table: ") + e.what());
    }
    const Vec3 origin = d.getVec3("origin", in.origin);
    const Vec3 axis = getDirection(d, "axis", in.axis);
    return tableMotion(origin, axis, std::move(rows));
}

} // namespace dem
