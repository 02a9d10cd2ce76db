// `kneewalk video`: an MP4 of the gait, of Section 4's double pendulum or of the telescopic-leg
// biped of Fig. 3, rendered headlessly. A thin adapter: the animation study samples the motion at
// the video's frame times, and render/video draws the study's dataset (kept with --data).
#include <filesystem>
#include <memory>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "cli/paths.hpp"
#include "compute/telescopic_config.hpp"
#include "io/atomic_file.hpp"
#include "io/progress.hpp"
#include "study/animation.hpp"
#include "video/walk_video.hpp"

namespace kneewalk::cli {

namespace {

namespace animation = study::animation;

struct VideoArgs {
  ModelOptions model;
  std::string out, data, poster;
  int steps = 0;
  double seconds = animation::kDefaultSeconds;
  double fps = animation::kDefaultFps;
  std::string size = "1280x720";
  std::string view = "2d";
  std::string subject = "gait";
  std::string init;
  std::string spec = animation::kTelescopicSpec;
  bool quiet = false;
  DfcOptions dfc;
  std::vector<const CLI::Option*> model_options;  // the kneed biped's, refused for the telescopic one
};

struct Size {
  int width, height;
};

// "WxH" with both sides even, positive and within the encoder's limit; errors name --size.
Size parse_size(const std::string& text) {
  static const std::regex form(R"(([0-9]{1,6})[xX]([0-9]{1,6}))");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw CLI::ValidationError("--size", "expected WIDTHxHEIGHT, e.g. 1280x720, got '" + text + "'");
  const Size s{std::stoi(m[1]), std::stoi(m[2])};
  for (auto [name, v] : {std::pair{"width", s.width}, std::pair{"height", s.height}}) {
    const std::string what = "--size " + text + ": " + name + " " + std::to_string(v);
    if (v <= 0) throw CLI::ValidationError(what + " must be positive");
    if (v % 2 != 0) throw CLI::ValidationError(what + " must be even (yuv420p halves chroma)");
    if (v > video::kMaxVideoSize) throw CLI::ValidationError(what + " exceeds " + std::to_string(video::kMaxVideoSize));
  }
  return s;
}

// A field of the animation study's config by the flag that sets it.
std::string flag_of(const std::string& field) { return field == "control" ? "--dfc-gain" : "--" + field; }

animation::Subject subject_of(const std::string& name) {
  if (name == "pendulum") return animation::Subject::Pendulum;
  if (name == "telescopic") return animation::Subject::Telescopic;
  return animation::Subject::Gait;
}

// The study's config from the flags: the subject's defaults, overridden by what was given.
animation::AnimationConfig config(const VideoArgs& a, const CLI::App& cmd) {
  animation::AnimationConfig cfg = animation::defaults(subject_of(a.subject));
  const ReferenceParams subject_ref = cfg.model.ref;
  cfg.model = a.model;
  if (cfg.subject == animation::Subject::Pendulum) {  // its own reference unless one was given
    if (!cmd.count("--Tset")) cfg.model.ref.Tset = subject_ref.Tset;
    if (!cmd.count("--delta")) cfg.model.ref.delta = subject_ref.delta;
  }
  cfg.fps = a.fps;
  cfg.steps = a.steps;
  if (cmd.count("--seconds")) cfg.seconds = a.seconds;
  if (!a.init.empty()) cfg.init = parse_triple(a.init, "--init");
  cfg.control = a.dfc.control();
  // The study's limits, worded with the flags that set them ("--seconds 10 at --fps 1e-09 ...").
  try {
    if (cfg.steps > 0)
      animation::check_steps(cfg);
    else
      animation::frame_count(cfg);
  } catch (const animation::FrameLimitError& e) {
    throw CLI::ValidationError(flag_of(e.field) + " " + e.value + " at " + flag_of("fps") + " " + e.fps + " " +
                               e.consequence);
  }
  return cfg;
}

void run(const VideoArgs& a, const CLI::App& cmd) {
  require_out(a.out);
  check_out(a.out, Output::Video);
  check_out(a.data, Output::Dataset, false, "--keep-data");
  if (!a.poster.empty() && std::filesystem::path(a.poster).extension() != ".png")
    throw CLI::ValidationError("--poster " + a.poster + ": the poster frame is a .png file");
  // A path that cannot be written (a directory, a missing folder) fails the run before any work,
  // as on every command: the encoder's own check comes after the animation, and the poster's
  // after the MP4 is in place.
  for (const std::string* path : {&a.out, &a.data, &a.poster})
    if (!path->empty() && !is_stdout(*path)) io::check_replaceable(*path);
  const Size size = parse_size(a.size);
  const bool pendulum = a.subject == "pendulum", telescopic = a.subject == "telescopic";
  if (pendulum && cmd.count("--steps"))
    throw CLI::ValidationError("--steps", "the pendulum takes no steps; give --seconds");
  if (pendulum && cmd.count("--init"))
    throw CLI::ValidationError("--init", "the pendulum starts at rest; --init is for the gait");
  if ((pendulum || telescopic) && cmd.count("--dfc-gain"))
    throw CLI::ValidationError("--dfc-gain", "controls the kneed gait; --subject " + a.subject + " takes none");
  if (!telescopic && cmd.count("--spec")) throw CLI::ValidationError("--spec", "is for --subject telescopic");
  if (telescopic) {
    if (a.view == "3d")
      throw CLI::ValidationError("--view", "3d draws kneed legs only (no masses); the telescopic biped has --view 2d");
    for (const CLI::Option* o : a.model_options)
      if (o->count())
        throw CLI::ValidationError(o->get_name(),
                                   "is a kneed-biped option; the telescopic biped takes its "
                                   "parameters from --spec");
  }
  animation::AnimationConfig cfg = config(a, cmd);

  animation::AnimationResult result;
  try {
    // The telescopic biped's parameters and gait guess, from the file --spec names.
    if (telescopic) cfg.telescopic = figures::telescopic_config(figures::Spec::load(a.spec));
    result = animation::run(cfg);
  } catch (const study::FieldError& e) {
    throw CLI::ValidationError(e.worded(flag_of));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + "; " + a.out + " not written");
  }
  const io::Dataset table = animation::to_dataset(result);
  const nlohmann::json sidecar = animation::sidecar(result);
  // The dataset, the poster and the MP4 are one set: a failed render leaves none of them.
  io::FileSet outputs;
  if (!a.data.empty()) io::add_dataset(outputs, a.data, table, sidecar);

  video::VideoOptions opt;
  opt.out = a.out;
  opt.poster = a.poster;
  opt.companions = &outputs;
  opt.width = size.width;
  opt.height = size.height;
  opt.view = a.view == "3d" ? video::VideoOptions::ThreeD : video::VideoOptions::TwoD;
  io::Progress progress(a.quiet ? std::string() : "video " + a.out, table.rows());
  opt.progress = [&](int, int) { progress.advance(); };
  video::render_animation(table, sidecar, opt);
}

}  // namespace

void register_video(CLI::App& app) {
  auto a = std::make_shared<VideoArgs>();
  CLI::App* cmd =
      app.add_subcommand("video",
                         "render the gait (or the double pendulum, or the telescopic biped, its spec by default "
                         "the project's paper/specs/fig04.toml) to MP4");
  const std::size_t before = cmd->get_options().size();
  add_model_options(*cmd, a->model);
  const auto options = cmd->get_options();
  a->model_options.assign(options.begin() + std::ptrdiff_t(before), options.end());
  add_out(*cmd, a->out, Output::Video);
  cmd->add_option(
      "--keep-data", a->data,
      "also keep the animation dataset the video is drawn from (.csv with its .json sidecar; '-': the CSV on standard output)");
  add_stale_alias(*cmd, "--data", "--keep-data", a->data);
  cmd->add_option("--poster", a->poster, "also write the first frame here as a PNG (the report's poster frame)");
  add_quiet(*cmd, a->quiet);
  auto* steps = cmd->add_option("--steps", a->steps, help::kSteps)->check(in(ValueDomain::count(1, 1e5)));
  cmd->add_option("--seconds", a->seconds, "length of the video [s]")
      ->check(in({.lo = 0.0, .hi = 1e5, .lo_open = true}))
      ->capture_default_str()
      ->excludes(steps);
  cmd->add_option("--fps", a->fps, "frames per second")
      ->check(in({.lo = 0.0, .hi = video::kMaxVideoFps, .lo_open = true}))
      ->capture_default_str();
  cmd->add_option("--size", a->size, "frame size WIDTHxHEIGHT (even numbers)")->capture_default_str();
  cmd->add_option("--view", a->view, "2d (Cairo side view) or 3d (OpenGL solids)")
      ->check(CLI::IsMember({"2d", "3d"}))
      ->capture_default_str();
  cmd->add_option("--subject", a->subject,
                  "gait, pendulum (Section 4's double pendulum) or telescopic (the biped of Fig. 3)")
      ->check(CLI::IsMember({"gait", "pendulum", "telescopic"}))
      ->capture_default_str();
  cmd->add_option("--init", a->init, help::kInit);
  a->spec = project_file(a->spec);
  cmd->add_option("--spec", a->spec, help::kSpec);
  add_dfc_options(*cmd, a->dfc);
  cmd->callback([a, cmd] { run(*a, *cmd); });
}

}  // namespace kneewalk::cli
