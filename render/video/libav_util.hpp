#pragma once
// Small helpers shared by the encoder and the probe; internal to kneewalk_video.
extern "C" {
#include <libavutil/error.h>
#include <libavutil/log.h>
}
#include <stdexcept>
#include <string>

namespace kneewalk::video::detail {

inline std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

// Throws "<who>: <what> failed for '<path>': <libav reason>" when ret is a libav error.
inline int check(int ret, const char* who, const char* what, const std::string& path) {
  if (ret < 0)
    throw std::runtime_error(std::string(who) + ": " + what + " failed for '" + path + "': " + av_error(ret));
  return ret;
}

// libav prints per-file banners at its default level; keep the console for real errors
// unless the caller has already chosen a level.
inline void quiet_libav() {
  if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_ERROR);
}

}  // namespace kneewalk::video::detail
