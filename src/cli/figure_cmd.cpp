// `kneewalk figure-data` and `kneewalk figure-render`: the two stages of the figure pipeline.
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "cli/commands.hpp"
#include "figures/figure_data.hpp"
#include "figures/figure_render.hpp"

namespace kneewalk::cli {

namespace {

struct FigureArgs {
  std::string id, spec, out, data;
  int threads = 0;
  double dpi = 0;
};

figures::Spec load_spec(const FigureArgs& a) {
  const std::string path = a.spec.empty() ? "paper/figures/" + a.id + ".toml" : a.spec;
  figures::Spec s = figures::Spec::load(path);
  if (s.id() != a.id) throw std::runtime_error(path + ": id is '" + s.id() + "', expected '" + a.id + "'");
  return s;
}

template <class Registry>
const typename Registry::mapped_type& lookup(const Registry& r, const std::string& id, const char* stage) {
  const auto it = r.find(id);
  if (it == r.end()) throw std::runtime_error("no " + std::string(stage) + " stage for figure '" + id + "'");
  return it->second;
}

}  // namespace

void register_figure(CLI::App& app) {
  auto a = std::make_shared<FigureArgs>();
  CLI::App* data = app.add_subcommand("figure-data", "compute a figure's datasets from its spec");
  data->add_option("id", a->id, "figure id, e.g. fig10")->required();
  data->add_option("--spec", a->spec, "spec file (default paper/figures/<id>.toml)");
  data->add_option("--out", a->out, "data directory")->required();
  data->add_option("-j,--threads", a->threads, "threads (default $KNEEWALK_THREADS or all cores)")
      ->check(CLI::NonNegativeNumber);
  data->callback([a] {
    const figures::Spec spec = load_spec(*a);
    std::filesystem::create_directories(a->out);
    lookup(figures::figure_data_registry(), a->id, "data")(spec, a->out, {a->threads});
  });

  auto r = std::make_shared<FigureArgs>();
  CLI::App* render = app.add_subcommand("figure-render", "render a figure from its datasets (PNG, PDF, SVG)");
  render->add_option("id", r->id, "figure id, e.g. fig10")->required();
  render->add_option("--spec", r->spec, "spec file (default paper/figures/<id>.toml)");
  render->add_option("--data", r->data, "data directory")->required();
  render->add_option("--out", r->out, "output path without extension, e.g. figures/fig10")->required();
  render->add_option("--dpi", r->dpi, "PNG resolution, overriding the spec")->check(CLI::PositiveNumber);
  render->callback([r] {
    const figures::Spec spec = load_spec(*r);
    figures::set_dpi_override(r->dpi);
    lookup(figures::figure_render_registry(), r->id, "render")(spec, r->data, r->out);
  });
}

}  // namespace kneewalk::cli
