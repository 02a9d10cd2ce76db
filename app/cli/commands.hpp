#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace kneewalk::cli {
// Each registers one subcommand whose callback does the work.
// kneewalk (physics; links no drawing library):
void register_fixed_point(CLI::App& app);
void register_simulate(CLI::App& app);
void register_figure(CLI::App& app);  // figure-data, report
void register_sweep(CLI::App& app);
void register_basin(CLI::App& app);  // basin, basin-merge, basin-ball
void register_optimize(CLI::App& app);
void register_terrain(CLI::App& app);  // gsn, mfpt, mfpt-merge
// kneewalk-draw (Cairo, OSMesa, libav):
void register_figure_render(CLI::App& app);
void register_video(CLI::App& app);

// The commands kneewalk hands to kneewalk-draw.
inline bool is_draw_command(const std::string& name) { return name == "figure-render" || name == "video"; }
// Lists them in `kneewalk --help` (they never parse here: main forwards them first).
inline void register_draw_commands_help(CLI::App& app) {
  app.add_subcommand("figure-render", "render a figure from its datasets (PNG, PDF, SVG) [kneewalk-draw]");
  app.add_subcommand("video", "render an MP4 of the gait, the double pendulum or the telescopic biped [kneewalk-draw]");
}
}  // namespace kneewalk::cli
