// kneewalk-draw: the commands that draw (figure-render, video), linked against Cairo, OSMesa and
// libav. `kneewalk figure-render ...` and `kneewalk video ...` run this binary.
#include "cli/commands.hpp"
#include "cli/run_app.hpp"

int main(int argc, char** argv) {
  CLI::App app{"kneewalk: kneed biped walking by parametric excitation (Harata et al.), drawing commands"};
  kneewalk::cli::register_figure_render(app);
  kneewalk::cli::register_video(app);
  return kneewalk::cli::run_app(app, argc, argv);
}
