// Renders the demo figure for a visual check: plot_demo [out.png|out.pdf|out.svg ...]
#include <cstdio>
#include <exception>

#include "demo_figure.hpp"

int main(int argc, char** argv) {
  try {
    const kneewalk::plot::Figure fig = kneewalk::plot::demo::make_figure();
    if (argc < 2) {
      fig.save("/tmp/plot_demo.png");
      return 0;
    }
    for (int i = 1; i < argc; ++i) fig.save(argv[i]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plot_demo: %s\n", e.what());
    return 1;
  }
  return 0;
}
