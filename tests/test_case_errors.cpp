// ctest-label: unit
// Malformed case files must fail to load with a dem::CaseError that names the place and the
// problem. The corpus is tests/cases/bad/*.yaml: each is a small, otherwise valid case with one
// defect, and its leading "# expect: <text>" comment lines give what the message must contain.
// A file is loaded as <fresh dir>/dem.yaml, so line references read "dem.yaml:LINE:".
// Set DEM_SHOW_MESSAGES=1 to print every message (docs/caseFileErrors.md quotes them).
#include "TestSupport.hpp"

#include "core/Error.hpp"
#include "case/Case.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <typeinfo>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = fs::path(DEM_SOURCE_DIR) / "tests" / "cases" / "bad";

std::vector<std::string> corpusNames() {
    std::vector<std::string> names;
    if (!fs::is_directory(kCorpus)) return names;
    for (const auto& e : fs::directory_iterator(kCorpus))
        if (e.is_regular_file() && e.path().extension() == ".yaml")
            names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

/// The "# expect:" lines of the file's leading comment block.
std::vector<std::string> expectations(const fs::path& file) {
    std::ifstream in(file);
    std::vector<std::string> out;
    const std::string tag = "# expect:";
    std::string line;
    while (std::getline(in, line) && line.rfind("#", 0) == 0) {
        if (line.rfind(tag, 0) != 0) continue;
        std::string e = line.substr(tag.size());
        e.erase(0, e.find_first_not_of(' '));
        e.erase(e.find_last_not_of(" \r") + 1);
        if (!e.empty()) out.push_back(e);
    }
    return out;
}

/// Copies the corpus file into a fresh case directory as dem.yaml.
fs::path stage(const std::string& name) {
    const fs::path dir = demtest::freshDir("bad_" + name);
    fs::copy_file(kCorpus / (name + ".yaml"), dir / "dem.yaml");
    return dir;
}

std::string slurp(const fs::path& f) {
    std::ifstream in(f);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The CaseError message of loading `dir`; a test failure for anything else.
std::string caseErrorOf(const fs::path& dir) {
    try {
        dem::loadCase(dir);
    } catch (const dem::CaseError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "threw " << typeid(e).name() << " instead of dem::CaseError: " << e.what();
        return {};
    } catch (...) {
        ADD_FAILURE() << "threw something that is not a std::exception";
        return {};
    }
    ADD_FAILURE() << "the case loaded without error";
    return {};
}

} // namespace

class BadCase : public ::testing::TestWithParam<std::string> {};

TEST_P(BadCase, ThrowsCaseErrorNamingTheProblem) {
    const std::vector<std::string> expects = expectations(kCorpus / (GetParam() + ".yaml"));
    ASSERT_FALSE(expects.empty()) << GetParam() << ".yaml has no '# expect:' first line";
    const fs::path dir = stage(GetParam());
    const std::string message = caseErrorOf(dir);
    if (std::getenv("DEM_SHOW_MESSAGES")) std::cout << GetParam() << ": " << message << "\n";
    if (message.empty()) return; // already reported
    // every message starts with the file it is about
    const std::string file = (dir / "dem.yaml").string();
    EXPECT_EQ(message.rfind(file, 0), 0u) << "message does not start with " << file << ":\n"
                                          << message;
    for (const std::string& e : expects)
        EXPECT_NE(message.find(e), std::string::npos)
            << "message:\n  " << message << "\nlacks:\n  " << e;
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadCase, ::testing::ValuesIn(corpusNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string n = info.param;
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });

TEST(BadCaseCorpus, HasAtLeastThirtyFiles) {
    EXPECT_GE(corpusNames().size(), 30u) << "corpus: " << kCorpus;
}

TEST(BadCaseCorpus, DemRunExitsWithTwoAndPrintsTheMessage) {
    for (const std::string name : {"typo_time_endTime", "restitution_above_one"}) {
        SCOPED_TRACE(name);
        const fs::path dir = stage(name);
        const std::string message = caseErrorOf(dir);
        ASSERT_FALSE(message.empty());
        const fs::path err = dir / "stderr.txt";
        const std::string cmd = std::string("\"") + DEM_RUN_EXE + "\" \"" + dir.string() +
                                "\" > /dev/null 2> \"" + err.string() + "\"";
        const int status = std::system(cmd.c_str());
        ASSERT_TRUE(WIFEXITED(status)) << cmd;
        EXPECT_EQ(WEXITSTATUS(status), 2) << cmd;
        const std::string text = slurp(err);
        EXPECT_NE(text.find("Error in case: " + message), std::string::npos)
            << "stderr:\n"
            << text << "\nexpected the message:\n"
            << message;
        for (const std::string& e : expectations(kCorpus / (name + ".yaml")))
            EXPECT_NE(text.find(e), std::string::npos) << "stderr lacks: " << e;
        fs::remove_all(dir);
    }
}
