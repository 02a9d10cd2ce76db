// `kneewalk figure-render` (run by kneewalk-draw): the render stage of the figure pipeline.
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/figure_spec.hpp"
#include "cli/options.hpp"
#include "pipeline/render_stages.hpp"

namespace kneewalk::cli {

namespace {

struct RenderArgs {
  std::string id, spec, out, data;
  double dpi = 0;
  bool ci = false;
};

}  // namespace

void register_figure_render(CLI::App& app) {
  auto r = std::make_shared<RenderArgs>();
  CLI::App* render = app.add_subcommand(
      "figure-render",
      "render a figure from its datasets (PNG, PDF, SVG; spec by default the project's paper/specs/<id>.toml, else paper/extra/<id>.toml)");
  render->add_option("id", r->id, "figure id, e.g. fig10")->required();
  render->add_option("--spec", r->spec, help::kSpec);
  render->add_option("--data", r->data, help::kDataDir)->required();
  add_out(*render, r->out, Output::Figure);
  render->add_option("--dpi", r->dpi, "PNG resolution, overriding the spec")
      ->check(in({.lo = 0.0, .hi = 2400.0, .lo_open = true}));
  render->add_flag("--ci", r->ci, help::kCi);
  render->callback([r] {
    require_out(r->out);
    check_out(r->out, Output::Figure);
    const figures::Spec loaded = load_figure_spec(r->id, r->spec, r->ci);
    const figures::Spec spec = r->dpi > 0 ? loaded.with_dpi(r->dpi) : loaded;
    const auto t0 = std::chrono::steady_clock::now();
    pipeline::render_stage(r->id)(spec, r->data, r->out);
    if (r->dpi == 0) record_time(r->out + ".timing.json", "render_s", t0, spec);
  });
}

}  // namespace kneewalk::cli
