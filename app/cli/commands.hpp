#pragma once
#include <CLI/CLI.hpp>

namespace kneewalk::cli {
// Each registers one subcommand whose callback does the work.
void register_fixed_point(CLI::App& app);
void register_simulate(CLI::App& app);
void register_figure(CLI::App& app);
void register_sweep(CLI::App& app);
void register_basin(CLI::App& app);  // basin, basin-merge, basin-ball
void register_video(CLI::App& app);
void register_terrain(CLI::App& app);  // gsn, mfpt, mfpt-merge
}  // namespace kneewalk::cli
