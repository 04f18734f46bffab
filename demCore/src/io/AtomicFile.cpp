#include "io/AtomicFile.hpp"

#include "core/Error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sstream>
#include <unistd.h>

namespace dem {

namespace fs = std::filesystem;

fs::path temporaryPathFor(const fs::path& target) {
    return target.parent_path() /
           ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
}

/// fsync; false (errno set) if it failed. A full disk can show first here, where the file
/// system allocates the blocks it had promised.
static bool syncPath(const fs::path& p, bool directory) {
    const int fd = ::open(p.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
    if (fd < 0) return false;
    const bool ok = ::fsync(fd) == 0;
    const int err = errno;
    ::close(fd);
    errno = err;
    return ok;
}

void commitFile(const fs::path& tmp, const fs::path& target) {
    if (!syncPath(tmp, false)) {
        const std::string why = std::strerror(errno);
        std::error_code ec;
        fs::remove(tmp, ec);
        throw WriteError("cannot write " + target.string() + ": " + why);
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec)
        throw WriteError("cannot rename " + tmp.string() + " to " + target.string() + ": " +
                         ec.message());
    syncPath(target.parent_path().empty() ? fs::path(".") : target.parent_path(), true);
}

void writeFileAtomically(const fs::path& target, const char* data, std::size_t size) {
    const fs::path tmp = temporaryPathFor(target);
    FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw WriteError("cannot write " + target.string() + ": " + std::strerror(errno));
    const bool ok = std::fwrite(data, 1, size, f) == size && std::fflush(f) == 0;
    const int err = ok ? 0 : errno;
    if (std::fclose(f) != 0 || !ok) {
        const std::string why = std::strerror(err ? err : errno);
        std::error_code ec;
        fs::remove(tmp, ec);
        throw WriteError("cannot write " + target.string() + ": " + why +
                         " (a full disk or a file-size limit?)");
    }
    commitFile(tmp, target);
}

void writeFileAtomically(const fs::path& target, const std::string& content) {
    writeFileAtomically(target, content.data(), content.size());
}

std::string timeName(double t) {
    std::ostringstream s;
    s.precision(6);
    s << t;
    return s.str();
}

} // namespace dem
