// demRun: runs a dry DEM case directory holding dem.yaml.
//   demRun [CASE_DIR] [-restart] [-threads N] [-help]
#include "core/Error.hpp"
#include "case/Case.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

int main(int argc, char** argv) {
    // OpenFOAM habit: single-dash long options. CLI11 wants two dashes; translate.
    std::vector<std::string> args;
    for (int k = 0; k < argc; ++k) {
        std::string a = argv[k];
        if (k > 0 && a.size() > 2 && a[0] == '-' && a[1] != '-') a = "-" + a;
        args.push_back(a);
    }
    std::vector<char*> cargv;
    for (auto& a : args)
        cargv.push_back(a.data());

    CLI::App app{"demRun: discrete element simulation of a case directory holding dem.yaml"};
    std::string caseDir = ".";
    bool restart = false, quiet = false;
    int threads = 0;
    app.add_option("CASE_DIR", caseDir, "case directory (default: the current one)");
    app.add_flag("--restart", restart, "continue from the newest restart in CASE_DIR/restart");
    app.add_option("--threads", threads, "OpenMP threads (default: all cores)")
        ->check(CLI::PositiveNumber);
    app.add_flag("--quiet", quiet, "print only warnings and errors");
    try {
        app.parse(static_cast<int>(cargv.size()), cargv.data());
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }

    try {
        dem::installStopHandlers();
        auto c = dem::loadCase(caseDir);
        dem::RunOptions opt;
        opt.restart = restart;
        opt.threads = threads;
        opt.quiet = quiet;
        opt.terminal = ::isatty(STDOUT_FILENO);
        return dem::runCase(*c, opt);
    } catch (const dem::CaseError& e) {
        std::cerr << "Error in case: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "Error: " << e.what() << "\n";
        return 1;
    }
}
