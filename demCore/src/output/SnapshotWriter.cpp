#include "output/SnapshotWriter.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/Hdf5File.hpp"
#include "io/XdmfIndex.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <sstream>

namespace dem {

namespace fs = std::filesystem;

const std::vector<std::pair<std::string, int>>& snapshotFields() {
    static const std::vector<std::pair<std::string, int>> f = {
        {"position", 3},    {"velocity", 3},   {"angularVelocity", 3},
        {"orientation", 4}, {"force", 3},      {"radius", 1},
        {"id", 1},          {"type", 1},       {"halfAxes", 3},
        {"exponents", 2},   {"shapeTensor", 9}};
    return f;
}

bool SnapshotOptions::wants(const std::string& field) const {
    return fields.empty() || field == "position" || field == "radius" ||
           std::find(fields.begin(), fields.end(), field) != fields.end();
}

namespace {

std::string snapshotName(std::uint64_t step) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "particles_%010llu.h5", static_cast<unsigned long long>(step));
    return buf;
}

} // namespace

bool readSnapshotInfo(const fs::path& file, SnapshotInfo& info) {
    H5E_BEGIN_TRY {
        const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
        if (f < 0) return false;
        bool ok = false;
        double t = 0;
        const hid_t a = H5Aopen(f, "time", H5P_DEFAULT);
        if (a >= 0) {
            ok = H5Aread(a, H5T_NATIVE_DOUBLE, &t) >= 0;
            H5Aclose(a);
        }
        const hid_t ds = H5Dopen2(f, "radius", H5P_DEFAULT);
        hsize_t n = 0;
        if (ds >= 0) {
            const hid_t sp = H5Dget_space(ds);
            H5Sget_simple_extent_dims(sp, &n, nullptr);
            H5Sclose(sp);
            H5Dclose(ds);
        } else {
            ok = false;
        }
        std::vector<std::string> fields;
        bool single = false;
        for (const auto& fc : snapshotFields())
            if (H5Lexists(f, fc.first.c_str(), H5P_DEFAULT) > 0) fields.push_back(fc.first);
        if (const hid_t pos = H5Dopen2(f, "position", H5P_DEFAULT); pos >= 0) {
            const hid_t type = H5Dget_type(pos);
            single = H5Tget_size(type) == 4;
            H5Tclose(type);
            H5Dclose(pos);
        } else {
            ok = false;
        }
        H5Fclose(f);
        if (!ok) return false;
        info = {file.filename().string(), t, static_cast<std::size_t>(n), fields, single};
        return true;
    }
    H5E_END_TRY;
}

void SnapshotWriter::start(bool restart, double time) {
    fs::create_directories(dir_);
    snaps_.clear();
    std::vector<fs::path> stale;
    for (const auto& entry : fs::directory_iterator(dir_)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(".particles_", 0) == 0) { // stale temporary of a killed run
            stale.push_back(entry.path());
            continue;
        }
        if (name.rfind("particles_", 0) != 0 || entry.path().extension() != ".h5") continue;
        SnapshotInfo info;
        const bool valid = readSnapshotInfo(entry.path(), info);
        if (restart && valid && info.time <= time * (1 + 1e-12) + 1e-300)
            snaps_.push_back(info);
        else
            stale.push_back(entry.path());
    }
    std::sort(snaps_.begin(), snaps_.end(),
              [](const SnapshotInfo& a, const SnapshotInfo& b) { return a.time < b.time; });
    // index first, then delete: a run killed in between must not leave an XDMF naming a
    // snapshot that is gone
    writeIndex();
    for (const fs::path& f : stale)
        fs::remove(f);
}

void SnapshotWriter::write(const ParticleStore& p, double time, std::uint64_t step) {
    const std::string name = snapshotName(step);
    const fs::path target = dir_ / name;
    const std::size_t n = p.nOwned();

    std::vector<double> buf3(3 * n), buf4(4 * n);
    Hdf5Output f(target, {options_.single, options_.compression});
    const SnapshotOptions& o = options_;
    auto vec3 = [&](const char* field, const std::vector<Vec3>& v) {
        if (!o.wants(field)) return;
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k)
                buf3[3 * i + k] = v[i][k];
        f.write(field, buf3.data(), n, 3);
    };
    vec3("position", p.x);
    vec3("velocity", p.v);
    vec3("angularVelocity", p.omega);
    vec3("force", p.force);
    if (o.wants("orientation")) {
        for (std::size_t i = 0; i < n; ++i) {
            buf4[4 * i + 0] = p.q[i].w();
            buf4[4 * i + 1] = p.q[i].x();
            buf4[4 * i + 2] = p.q[i].y();
            buf4[4 * i + 3] = p.q[i].z();
        }
        f.write("orientation", buf4.data(), n, 4);
    }
    f.write("radius", p.radius.data(), n, 1);
    // Shape: half axes and exponents (a sphere is r, r, r with 2, 2), and R diag(a, b, c) R^T,
    // which ParaView's Tensor Glyph filter turns into an oriented, scaled glyph (docs/models/
    // superquadric.md)
    if (n > (std::size_t{1} << 40)) throw RunError("snapshot: particle count out of range");
    const bool axesOut = o.wants("halfAxes"), expoOut = o.wants("exponents"),
               tensorOut = o.wants("shapeTensor");
    std::vector<double> axes(axesOut ? 3 * n : 0), expo(expoOut ? 2 * n : 0),
        tensor(tensorOut ? 9 * n : 0);
    for (std::size_t i = 0; i < n && (axesOut || expoOut || tensorOut); ++i) {
        Vec3 h = Vec3::Constant(p.radius[i]);
        double n1 = 2.0, n2 = 2.0;
        if (!p.isSphere(i)) {
            const Superquadric& g = p.shapes[static_cast<std::size_t>(p.shape[i])].geometry;
            h = g.halfAxes, n1 = g.n1, n2 = g.n2;
        }
        if (axesOut)
            for (int k = 0; k < 3; ++k)
                axes[3 * i + k] = h[k];
        if (expoOut) expo[2 * i] = n1, expo[2 * i + 1] = n2;
        if (tensorOut) {
            const Eigen::Matrix3d R = p.q[i].toRotationMatrix();
            const Eigen::Matrix3d T = R * h.asDiagonal() * R.transpose();
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    tensor[9 * i + 3 * r + c] = T(r, c);
        }
    }
    if (axesOut) f.write("halfAxes", axes.data(), n, 3);
    if (expoOut) f.write("exponents", expo.data(), n, 2);
    if (tensorOut) f.write("shapeTensor", tensor.data(), n, 9);
    if (o.wants("id")) f.write("id", p.id.data(), n, 1);
    if (o.wants("type")) f.write("type", p.type.data(), n, 1);
    // vertex connectivity 0..n-1 for the XDMF Polyvertex topology (see writeIndex)
    std::vector<std::int64_t> conn(n);
    std::iota(conn.begin(), conn.end(), std::int64_t{0});
    f.write("connectivity", conn.data(), n, 1);
    f.attribute("time", time);
    f.attribute("step", static_cast<unsigned long long>(step));
    f.commit();

    snaps_.erase(std::remove_if(snaps_.begin(), snaps_.end(),
                                [&](const SnapshotInfo& s) { return s.file == name; }),
                 snaps_.end());
    std::vector<std::string> written;
    for (const auto& fc : snapshotFields())
        if (options_.wants(fc.first)) written.push_back(fc.first);
    snaps_.push_back({name, time, n, written, options_.single});
    writeIndex();
}

void SnapshotWriter::writeIndex() const {
    std::vector<XdmfGrid> grids;
    for (const SnapshotInfo& s : snaps_) {
        if (s.count == 0) continue; // an empty grid trips some readers
        const std::string N = std::to_string(s.count);
        // with explicit connectivity: without it the Xdmf3 readers (ParaView's default for
        // .xdmf) make points but no cells, and the default Surface view shows nothing
        std::string t = "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + N +
                        "\" NodesPerElement=\"1\">\n     " +
                        xdmfItem(s.file, {"connectivity", N, 1, "Int", 8}) +
                        "\n    </Topology>\n    <Geometry GeometryType=\"XYZ\">\n     " +
                        xdmfItem(s.file, {"position", N, 3, "Float", s.single ? 4 : 8}) +
                        "\n    </Geometry>\n";
        const int floatBytes = s.single ? 4 : 8;
        for (const auto& [field, comps] : snapshotFields()) {
            if (field == "position" ||
                std::find(s.fields.begin(), s.fields.end(), field) == s.fields.end())
                continue;
            const bool integer = field == "id" || field == "type";
            t += xdmfAttribute(s.file, field,
                               {field, N, comps, integer ? "Int" : "Float",
                                integer ? (field == "type" ? 4 : 8) : floatBytes},
                               "Node");
        }
        grids.push_back({s.file, s.time, t});
    }
    writeXdmfIndex(xdmfPath(), "particles", grids);
}

} // namespace dem
