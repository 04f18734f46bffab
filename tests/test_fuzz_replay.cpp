// ctest-label: unit
// Replays what the fuzzers keep (tools/fuzz/run.sh): every file under tests/fuzz/corpus/<target>/
// (the minimised corpus: inputs that reach the readers' branches) and tests/fuzz/crashers/<target>/
// (inputs that once crashed, hung or leaked an exception, each fixed since) through the same
// targets the fuzzers run. A target aborts on anything but a clean CaseError/RunError refusal,
// so a reader that regresses kills this test (under the sanitizer build, ASan/UBSan watch too).
#include "fuzz/FuzzTargets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <vector>

namespace fs = std::filesystem;

namespace demfuzz {
// ctest names the parameter by this
void PrintTo(const NamedTarget& t, std::ostream* os) {
    *os << t.name;
}
} // namespace demfuzz

namespace {

std::vector<fs::path> filesUnder(const fs::path& dir) {
    std::vector<fs::path> out;
    if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_regular_file() && e.path().filename().string()[0] != '.')
                out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::uint8_t> bytesOf(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const fs::path kFuzz = fs::path(DEM_SOURCE_DIR) / "tests" / "fuzz";

class FuzzReplay : public ::testing::TestWithParam<demfuzz::NamedTarget> {};

TEST_P(FuzzReplay, KeptInputsAreReadOrRefusedCleanly) {
    const demfuzz::NamedTarget& t = GetParam();
    const std::vector<fs::path> corpus = filesUnder(kFuzz / "corpus" / t.name);
    // a target with no corpus would replay nothing and pass: the seeds must be there
    ASSERT_FALSE(corpus.empty()) << "no corpus in tests/fuzz/corpus/" << t.name;
    std::vector<fs::path> all = corpus;
    for (const fs::path& f : filesUnder(kFuzz / "crashers" / t.name))
        all.push_back(f);
    for (const fs::path& f : all) {
        SCOPED_TRACE(f.string());
        const std::vector<std::uint8_t> data = bytesOf(f);
        EXPECT_EQ(t.run(data.data(), data.size()), 0);
    }
}

INSTANTIATE_TEST_SUITE_P(Readers, FuzzReplay, ::testing::ValuesIn(demfuzz::targets()),
                         [](const auto& info) { return info.param.name; });

} // namespace
