#pragma once
#include <CLI/CLI.hpp>

namespace kneewalk::cli {

// Parses and runs one subcommand of `app`; every failure becomes a one-line "kneewalk: ..."
// on stderr and the exit code of its kind (kExitUsage for bad input, kExitFailure otherwise).
int run_app(CLI::App& app, int argc, char** argv);

}  // namespace kneewalk::cli
