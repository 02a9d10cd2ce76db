// Rendering from Python: a figure's datasets and images as `kneewalk figure-data` and
// `kneewalk figure-render` write them (the pipeline's own stages, app/pipeline), and a video as
// `kneewalk video` renders it (study::animation, then render/video). Only in a build with the
// renderers (KNEEWALK_BUILD_RENDER and the CLI); without them both functions raise RuntimeError
// saying so, so that the module's names and signatures are the same in every build.
#include <chrono>
#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "model/fields.hpp"

#ifdef KNEEWALK_PY_RENDER
#include "cli/figure_spec.hpp"
#include "cli/paths.hpp"
#include "draw/figure_render.hpp"
#include "compute/telescopic_config.hpp"
#include "io/dataset.hpp"
#include "pipeline/data_stages.hpp"
#include "pipeline/render_stages.hpp"
#include "study/animation.hpp"
#include "video/walk_video.hpp"
#endif

namespace kneewalk::python {

namespace {

#ifdef KNEEWALK_PY_RENDER
constexpr bool kRenderers = true;

std::vector<std::string> figure(const std::string& id, const std::string& out_dir,
                                const std::optional<std::string>& spec_path, bool ci,
                                const std::optional<std::string>& data_dir, const std::optional<double>& dpi,
                                int threads) {
  const int n = static_cast<int>(threads_of(threads));
  if (dpi) checked("dpi", *dpi, {.lo = 0.0, .hi = 2400.0, .lo_open = true});
  const std::string data = data_dir.value_or(out_dir + "/data");
  const std::string prefix = out_dir + "/" + id;
  {
    py::gil_scoped_release unlocked;
    const figures::Spec spec = cli::load_figure_spec(id, spec_path.value_or(""), ci);
    std::filesystem::create_directories(data);
    std::filesystem::create_directories(out_dir);
    // figure-data, then figure-render (app/cli/figure_cmd.cpp, figure_render_cmd.cpp).
    auto t0 = std::chrono::steady_clock::now();
    try {
      pipeline::data_stage(id)(spec, data, {.threads = n, .progress = interrupt_progress()});
    } catch (const ParameterError& e) {  // a value the spec implies (e.g. a basin grid too large)
      throw std::runtime_error(spec.path() + ": " + e.what());
    }
    cli::record_time(data + "/" + id + ".timing.json", "data_s", t0, spec);
    t0 = std::chrono::steady_clock::now();
    pipeline::render_stage(id)(dpi ? spec.with_dpi(*dpi) : spec, data, prefix);
    if (!dpi) cli::record_time(prefix + ".timing.json", "render_s", t0, spec);
  }
  return {prefix + ".png", prefix + ".pdf", prefix + ".svg"};
}

void video(const std::string& path, const std::string& subject, const std::optional<BipedParams>& p,
           const std::optional<ReferenceParams>& r, const std::string& scuffing, double slope, int steps,
           const std::optional<double>& seconds, double fps, const std::pair<int, int>& size, const std::string& view,
           const std::optional<Vec3>& init, const std::optional<std::string>& spec,
           const std::optional<std::string>& keep_data, const std::optional<std::string>& poster,
           const std::optional<double>& dfc_gain, const std::string& dfc_state) {
  namespace animation = study::animation;
  if (std::filesystem::path(path).extension() != ".mp4")
    throw std::invalid_argument("path = '" + path + "': the video is an .mp4 file");
  if (poster && std::filesystem::path(*poster).extension() != ".png")
    throw std::invalid_argument("poster = '" + *poster + "': the poster frame is a .png file");
  if (subject != "gait" && subject != "pendulum" && subject != "telescopic")
    throw std::invalid_argument("subject = '" + subject + "': expected 'gait', 'pendulum' or 'telescopic'");
  if (view != "2d" && view != "3d") throw std::invalid_argument("view = '" + view + "': expected '2d' or '3d'");
  const auto [width, height] = size;
  for (auto [name, v] : {std::pair{"width", width}, std::pair{"height", height}}) {
    const std::string what = std::string("size: ") + name + " " + std::to_string(v);
    if (v <= 0) throw std::invalid_argument(what + " must be positive");
    if (v % 2 != 0) throw std::invalid_argument(what + " must be even (yuv420p halves chroma)");
    if (v > video::kMaxVideoSize)
      throw std::invalid_argument(what + " exceeds " + std::to_string(video::kMaxVideoSize));
  }
  checked("fps", fps, {.lo = 0.0, .hi = video::kMaxVideoFps, .lo_open = true});
  if (seconds) checked("seconds", *seconds, {.lo = 0.0, .hi = 1e5, .lo_open = true});
  if (steps != 0) checked_count("steps", steps, ValueDomain::count(1, 1e5));
  if (steps != 0 && seconds) throw std::invalid_argument("give steps or seconds, not both");
  const bool pendulum = subject == "pendulum", telescopic = subject == "telescopic";
  // The refusals of `kneewalk video`, in its order (app/cli/video_cmd.cpp).
  if (pendulum && steps != 0) throw std::invalid_argument("steps: the pendulum takes no steps; give seconds");
  if (pendulum && init) throw std::invalid_argument("init: the pendulum starts at rest; init is for the gait");
  if ((pendulum || telescopic) && dfc_gain)
    throw std::invalid_argument("dfc_gain controls the kneed gait; subject '" + subject + "' takes none");
  if (!telescopic && spec) throw std::invalid_argument("spec is for subject 'telescopic'");
  if (telescopic && view == "3d")
    throw std::invalid_argument("view: 3d draws kneed legs only (no masses); the telescopic biped has view '2d'");
  if (telescopic && (p || r || slope != 0.0))
    throw std::invalid_argument(
        "params, reference and slope are the kneed biped's; the telescopic biped takes its "
        "parameters from spec");
  animation::AnimationConfig cfg = animation::defaults(pendulum     ? animation::Subject::Pendulum
                                                       : telescopic ? animation::Subject::Telescopic
                                                                    : animation::Subject::Gait);
  const ReferenceParams subject_ref = cfg.model.ref;
  cfg.model = walker_inputs(p, r, scuffing, slope);
  if (pendulum && !r) {  // its own reference unless one was given
    cfg.model.ref.Tset = subject_ref.Tset;
    cfg.model.ref.delta = subject_ref.delta;
  }
  cfg.fps = fps;
  cfg.steps = steps;
  if (seconds) cfg.seconds = *seconds;
  cfg.init = init;
  if (telescopic)  // the project's fig04 unless told another, from any directory
    cfg.telescopic =
        figures::telescopic_config(figures::Spec::load(spec ? *spec : cli::project_file(animation::kTelescopicSpec)));
  cfg.control = dfc_arg(dfc_gain, dfc_state);
  if (cfg.steps > 0)
    animation::check_steps(cfg);
  else
    animation::frame_count(cfg);
  py::gil_scoped_release unlocked;
  const animation::AnimationResult result = animation::run(cfg);
  const io::Dataset table = animation::to_dataset(result);
  const nlohmann::json sidecar = animation::sidecar(result);
  if (keep_data) io::write_dataset(*keep_data, table, sidecar);
  video::VideoOptions opt;
  opt.out = path;
  opt.poster = poster.value_or("");
  opt.width = width;
  opt.height = height;
  opt.view = view == "3d" ? video::VideoOptions::ThreeD : video::VideoOptions::TwoD;
  video::render_animation(table, sidecar, opt);
}
#else
constexpr bool kRenderers = false;

[[noreturn]] void no_renderers(const char* what) {
  throw std::runtime_error(std::string(what) +
                           ": this kneewalk module was built without the renderers (KNEEWALK_BUILD_RENDER=OFF)");
}
std::vector<std::string> figure(const std::string&, const std::string&, const std::optional<std::string>&, bool,
                                const std::optional<std::string>&, const std::optional<double>&, int) {
  no_renderers("figure");
}
void video(const std::string&, const std::string&, const std::optional<BipedParams>&,
           const std::optional<ReferenceParams>&, const std::string&, double, int, const std::optional<double>&, double,
           const std::pair<int, int>&, const std::string&, const std::optional<Vec3>&,
           const std::optional<std::string>&, const std::optional<std::string>&, const std::optional<std::string>&,
           const std::optional<double>&, const std::string&) {
  no_renderers("video");
}
#endif

}  // namespace

void bind_render(py::module_& m) {
  m.attr("renderers") = kRenderers;
  m.def("figure", &figure, py::arg("id"), py::arg("out_dir") = "figures", py::kw_only(), py::arg("spec") = py::none(),
        py::arg("ci") = false, py::arg("data_dir") = py::none(), py::arg("dpi") = py::none(), py::arg("threads") = 0,
        "Computes figure `id`'s datasets into data_dir (default out_dir/data) and renders\n"
        "out_dir/<id>.png, .pdf and .svg, exactly as `kneewalk figure-data ID --out DATA` and `kneewalk\n"
        "figure-render ID --data DATA --out OUT_DIR/ID` (with their timing files). spec: the spec file\n"
        "(default the project's paper/specs/<id>.toml, else paper/extra/<id>.toml); ci: its [ci]\n"
        "reductions; dpi: the PNG resolution instead of the spec's; threads as -j.\n\n"
        "Returns the three image paths. Raises RuntimeError in a build without the renderers\n"
        "(kneewalk.renderers is False).");
  m.def("video", &video, py::arg("path"), py::kw_only(), py::arg("subject") = "gait", py::arg("params") = py::none(),
        py::arg("reference") = py::none(), py::arg("scuffing") = "ends-step", py::arg("slope") = 0.0,
        py::arg("steps") = 0, py::arg("seconds") = py::none(), py::arg("fps") = 60.0,
        py::arg("size") = std::pair<int, int>{1280, 720}, py::arg("view") = "2d", py::arg("init") = py::none(),
        py::arg("spec") = py::none(), py::arg("keep_data") = py::none(), py::arg("poster") = py::none(),
        py::arg("dfc_gain") = py::none(), py::arg("dfc_state") = "th1",
        "Renders an MP4 (H.264) to `path` as `kneewalk video` does: subject 'gait', 'pendulum' (Section 4's\n"
        "double pendulum, with its own reference unless one is given) or 'telescopic' (the biped of Fig. 3,\n"
        "its parameters from `spec`, default paper/specs/fig04.toml); steps (whole steps) or seconds\n"
        "(default 10) at fps frames per second; size (width, height), even; view '2d' or '3d'; init the\n"
        "post-impact start; keep_data: also the animation dataset (.csv with its sidecar); poster: the\n"
        "first frame as a PNG; params, reference (objects or dicts), scuffing, slope, dfc_gain, dfc_state\n"
        "as the CLI's model and control flags.\n\n"
        "Raises RuntimeError in a build without the renderers (kneewalk.renderers is False).");
}

}  // namespace kneewalk::python
