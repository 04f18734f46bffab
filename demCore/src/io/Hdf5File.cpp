#include "io/Hdf5File.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

#include <algorithm>
#include <vector>

namespace dem {

namespace fs = std::filesystem;

Hdf5Output::Hdf5Output(fs::path target, Hdf5Storage storage)
    : target_(std::move(target)), storage_(storage) {
    // Built in memory (HDF5's core driver, no backing store) and put on disk by our own atomic
    // writer, which checks every write: HDF5 writing to a full disk itself fails at its close,
    // keeps the file open inside the library, and crashes closing it again at exit.
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fapl_core(fapl, 4 << 20, 0);
    file_ = H5Fcreate(target_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
    if (file_ < 0) throw RunError("HDF5: cannot create " + target_.string() + " in memory");
}

Hdf5Output::~Hdf5Output() {
    if (file_ >= 0) H5Fclose(file_);
}

void Hdf5Output::dataset(const char* name, hid_t type, const void* data, std::size_t n, int comps) {
    hsize_t dims[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(comps)};
    const int rank = comps == 1 ? 1 : 2;
    const hid_t space = H5Screate_simple(rank, dims, nullptr);
    // doubles stored as floats on request (HDF5 converts on write)
    const hid_t fileType = type == H5T_NATIVE_DOUBLE && storage_.single ? H5T_NATIVE_FLOAT : type;
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    if (storage_.compression > 0 && n > 0) {
        // chunks of up to 64 Ki rows: large enough to compress well, small enough for a reader
        // that wants a slice
        hsize_t chunk[2] = {std::min<hsize_t>(dims[0], 65536), dims[1]};
        H5Pset_chunk(dcpl, rank, chunk);
        H5Pset_shuffle(dcpl);
        H5Pset_deflate(dcpl, static_cast<unsigned>(storage_.compression));
    }
    const hid_t ds = H5Dcreate2(file_, name, fileType, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    herr_t st = -1;
    if (ds >= 0) {
        st = n > 0 ? H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
        H5Dclose(ds);
    }
    H5Pclose(dcpl);
    H5Sclose(space);
    if (st < 0)
        throw RunError(std::string("HDF5: cannot write dataset ") + name + " of " +
                       target_.string() + " (out of memory?)");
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
    herr_t st = H5Fflush(file_, H5F_SCOPE_GLOBAL);
    const ssize_t size = st < 0 ? -1 : H5Fget_file_image(file_, nullptr, 0);
    std::vector<char> image(size > 0 ? static_cast<std::size_t>(size) : 0);
    if (size > 0 && H5Fget_file_image(file_, image.data(), image.size()) != size) st = -1;
    H5Fclose(file_);
    file_ = -1;
    if (st < 0 || size <= 0)
        throw RunError("HDF5: cannot build " + target_.string() + " (out of memory?)");
    writeFileAtomically(target_, image.data(), image.size());
}

} // namespace dem
