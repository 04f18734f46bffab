#include "FuzzSupport.hpp"

#include "core/Error.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <typeinfo>

namespace fs = std::filesystem;

namespace demfuzz {

const fs::path& scratchDir() {
    static const fs::path dir = [] {
        const char* tmp = std::getenv("TMPDIR");
        const fs::path d = fs::path(tmp && *tmp ? tmp : "/tmp") /
                           ("demfuzz_" + std::to_string(static_cast<long>(getpid())));
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

fs::path writeInput(const fs::path& dir, const char* name, const std::uint8_t* data,
                    std::size_t size) {
    const fs::path file = dir / name;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
        std::fprintf(stderr, "fuzz: cannot write %s\n", file.c_str());
        std::abort();
    }
    return file;
}

void expectCleanRefusal(const char* target, const std::function<void()>& body) {
    // the readers' warnings (std::cerr) would fill the fuzzer's log a million times over
    struct Silence {
        std::streambuf* saved = std::cerr.rdbuf(nullptr);
        ~Silence() { std::cerr.rdbuf(saved); }
    } silence;
    try {
        body();
    } catch (const dem::CaseError&) {
    } catch (const dem::RunError&) {
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fuzz %s: the reader let through %s: %s\n", target, typeid(e).name(),
                     e.what());
        std::abort();
    } catch (...) {
        std::fprintf(stderr, "fuzz %s: the reader let through a non-standard exception\n", target);
        std::abort();
    }
}

fs::path sourceDir() {
    return fs::path(DEM_SOURCE_DIR) / "tests" / "fuzz";
}

} // namespace demfuzz
