// kneewalk: command-line front end of the library. The physics commands run here; the two that
// draw (figure-render, video) run in kneewalk-draw beside this binary, so a script calling
// `kneewalk fixed-point` a thousand times never loads Cairo, OSMesa or libav.
#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>

#include <unistd.h>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/run_app.hpp"

namespace {

// Replaces this process by kneewalk-draw with the same arguments; returns only on failure.
int forward_to_draw(char** argv) {
#ifdef KNEEWALK_NO_DRAW
  std::cerr << "kneewalk: " << argv[1] << " needs the renderers, and this build has none (KNEEWALK_BUILD_RENDER=OFF)\n";
  return kneewalk::cli::kExitFailure;
#endif
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  std::string draw = "kneewalk-draw";
  if (n > 0) {
    const std::string exe(self, static_cast<std::size_t>(n));
    draw = exe.substr(0, exe.rfind('/') + 1) + draw;
  }
  execv(draw.c_str(), argv);  // argv[0] stays: usage lines read "kneewalk video ..."
  std::cerr << "kneewalk: " << argv[1] << " runs " << draw << ", which could not start: " << std::strerror(errno)
            << "\n";
  return kneewalk::cli::kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && kneewalk::cli::is_draw_command(argv[1])) return forward_to_draw(argv);
  CLI::App app{"kneewalk: kneed biped walking by parametric excitation (Harata et al.)"};
  kneewalk::cli::register_fixed_point(app);
  kneewalk::cli::register_simulate(app);
  kneewalk::cli::register_figure(app);
  kneewalk::cli::register_sweep(app);
  kneewalk::cli::register_basin(app);
  kneewalk::cli::register_optimize(app);
  kneewalk::cli::register_terrain(app);
#ifndef KNEEWALK_NO_DRAW
  kneewalk::cli::register_draw_commands_help(app);
#endif
  return kneewalk::cli::run_app(app, argc, argv);
}
