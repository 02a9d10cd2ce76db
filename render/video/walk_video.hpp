#pragma once
// One call from motion sampled at frame times to an MP4: renders sample k as frame k and encodes
// it at once. The motion comes as samples or as an animation dataset; nothing here simulates.
//
//   kneewalk::video::VideoOptions opt;
//   opt.out = "walk.mp4";
//   opt.view = kneewalk::video::VideoOptions::ThreeD;
//   kneewalk::video::render_walk_video(samples_at_frame_times, opt);
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "encoder.hpp"
#include "frame3d.hpp"
#include "geometry/pose.hpp"
#include "io/dataset.hpp"

namespace kneewalk::video {

struct VideoOptions {
  std::string out;  // .mp4 path
  int width = 1280, height = 720;
  double fps = 60;
  enum View { TwoD, ThreeD } view = TwoD;
  TraceLabels traces;                                  // what the 2-D panel's traces show
  EncoderOptions encoder;                              // its pixel order is chosen by the driver
  int supersample = 2;                                 // 3-D anti-aliasing factor (1 = off)
  Supersampling supersampling = Supersampling::Edges;  // which 3-D layers it applies to
  std::function<void(int done, int total)> progress;   // called after each frame, if set
  // Encode on a second thread while the next frames render (a few frames in flight). The
  // encoder sees the same frames in the same order, so the bytes are the same either way.
  bool overlap = true;
  // Also the first frame as a PNG at this path (the report's poster frame), written once the
  // video is complete; empty: none.
  std::string poster;
  // Files the caller wrote to go with the video (the animation dataset it is drawn from): the
  // poster and the MP4 join this set, renamed last, and the set is committed once the video is
  // complete, so that all appear or none. Null: the video and its poster alone.
  io::FileSet* companions = nullptr;
};

// samples[k] must be at time samples[0].pose.t + k / fps (within a quarter frame): the caller
// resamples the simulation at frame times. Throws std::invalid_argument for empty or
// mistimed samples and bad options, std::runtime_error for rendering or encoding failures; on
// any failure nothing is left under opt.out (an existing file there is kept). `progress` is
// called on the calling thread, in order, as frames are rendered and handed to the encoder.
void render_walk_video(const std::vector<AnimationSample>& samples, const VideoOptions& opt);

// An animation dataset (study::animation's: io/pose_table's animation columns and a sidecar with
// "fps" and "traces"), rendered as render_walk_video does; the frame rate and the trace labels
// come from the sidecar, whatever opt says. Throws std::runtime_error naming a missing column or
// sidecar key.
void render_animation(const io::Dataset& table, const nlohmann::json& sidecar, VideoOptions opt);

}  // namespace kneewalk::video
