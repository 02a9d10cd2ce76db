#include "track.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kneewalk::video {

std::vector<double> follow_camera(const std::vector<AnimationSample>& samples, double sigma_s) {
  if (!(sigma_s > 0.0))
    throw std::invalid_argument("follow_camera: sigma_s " + std::to_string(sigma_s) + " must be positive");
  const std::size_t n = samples.size();
  std::vector<double> out(n);
  const double reach = 3.0 * sigma_s;  // weights beyond 3 sigma are negligible
  for (std::size_t k = 0; k < n; ++k) {
    const double tk = samples[k].pose.t;
    // Weighted least squares x(t) ~ a + b (t - tk); the camera takes a.
    double sw = 0, st = 0, stt = 0, sx = 0, stx = 0;
    auto add = [&](std::size_t j) {
      const double dt = samples[j].pose.t - tk;
      const double w = std::exp(-0.5 * (dt * dt) / (sigma_s * sigma_s));
      const double x = samples[j].pose.legs[0].hip.x;
      sw += w;
      st += w * dt;
      stt += w * dt * dt;
      sx += w * x;
      stx += w * dt * x;
    };
    for (std::size_t j = k; j < n && samples[j].pose.t - tk <= reach; ++j) add(j);
    for (std::size_t j = k; j-- > 0 && tk - samples[j].pose.t <= reach;) add(j);
    const double det = sw * stt - st * st;
    // A single sample (or all at one time) has no slope to fit: use the weighted mean.
    out[k] = det > 1e-12 * sw * sw ? (stt * sx - st * stx) / det : sx / sw;
  }
  return out;
}

std::vector<Footprint> footprints(const std::vector<AnimationSample>& samples) {
  std::vector<Footprint> out;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const WalkerPose& p = samples[k].pose;
    if (k == 0 || p.step != samples[k - 1].pose.step) out.push_back({p.legs[0].foot_centre.x, p.step, k});
  }
  return out;
}

}  // namespace kneewalk::video
