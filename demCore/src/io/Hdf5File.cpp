#include "io/Hdf5File.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

namespace dem {

namespace fs = std::filesystem;

Hdf5Output::Hdf5Output(fs::path target) : target_(std::move(target)) {
    tmp_ = target_.parent_path() / ("." + target_.filename().string() + ".tmp");
    file_ = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file_ < 0) throw RunError("HDF5: cannot create " + tmp_.string());
}

Hdf5Output::~Hdf5Output() {
    if (file_ < 0) return;
    H5Fclose(file_);
    std::error_code ec;
    fs::remove(tmp_, ec);
}

void Hdf5Output::dataset(const char* name, hid_t type, const void* data, std::size_t n, int comps) {
    hsize_t dims[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(comps)};
    const hid_t space = H5Screate_simple(comps == 1 ? 1 : 2, dims, nullptr);
    const hid_t ds = H5Dcreate2(file_, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    herr_t st = -1;
    if (ds >= 0) {
        st = n > 0 ? H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
        H5Dclose(ds);
    }
    H5Sclose(space);
    if (st < 0)
        throw RunError(std::string("HDF5: cannot write dataset ") + name + " to " + tmp_.string());
}

void Hdf5Output::write(const char* name, const double* data, std::size_t n, int comps) {
    dataset(name, H5T_NATIVE_DOUBLE, data, n, comps);
}
void Hdf5Output::write(const char* name, const std::int64_t* data, std::size_t n, int comps) {
    dataset(name, H5T_NATIVE_INT64, data, n, comps);
}
void Hdf5Output::write(const char* name, const int* data, std::size_t n, int comps) {
    dataset(name, H5T_NATIVE_INT, data, n, comps);
}

namespace {
void scalarAttribute(hid_t file, const char* name, hid_t type, const void* v) {
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
    const herr_t st = a >= 0 ? H5Awrite(a, type, v) : -1;
    if (a >= 0) H5Aclose(a);
    H5Sclose(space);
    if (st < 0) throw RunError(std::string("HDF5: cannot write attribute ") + name);
}
} // namespace

void Hdf5Output::write(const char* name, const std::vector<Vec3>& v) {
    // an Eigen 3-vector is three contiguous doubles: the list is an n x 3 array as it is
    static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 is three packed doubles");
    write(name, v.empty() ? nullptr : v.front().data(), v.size(), 3);
}

void Hdf5Output::attribute(const char* name, double v) {
    scalarAttribute(file_, name, H5T_NATIVE_DOUBLE, &v);
}
void Hdf5Output::attribute(const char* name, unsigned long long v) {
    scalarAttribute(file_, name, H5T_NATIVE_ULLONG, &v);
}

void Hdf5Output::commit() {
    const herr_t st = H5Fclose(file_);
    file_ = -1;
    if (st < 0) throw RunError("HDF5: cannot close " + tmp_.string());
    commitFile(tmp_, target_);
}

} // namespace dem
