// Loads figures/index.html (written by `make figures`) in headless Chromium, checks that every
// image loaded and every claim of paper/claims.toml has its row, and takes a screenshot.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include "report/claims.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kSource = KNEEWALK_SOURCE_DIR;
const char* kChromium = "/usr/bin/chromium";

std::string run(const std::string& cmd) {
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 65536> buf;
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  pclose(p);
  return out;
}

// Flags that keep Chromium off the (closed) network and out of the user's profile.
std::string chromium(const std::string& args) {
  const fs::path profile = fs::temp_directory_path() / ("kneewalk_chromium_" + std::to_string(::getpid()));
  return std::string(kChromium) +
         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
         " --disable-component-update --disable-sync --user-data-dir=" + profile.string() + " " + args + " 2>/dev/null";
}

class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    page_ = kSource / "figures/index.html";
    if (!fs::exists(kChromium)) GTEST_SKIP() << "no Chromium (make test installs it)";
    if (!fs::exists(page_)) GTEST_SKIP() << "no " << page_ << " (make figures writes it)";
  }
  fs::path page_;
};

}  // namespace

TEST_F(Report, EveryImageLoadsAndEveryClaimHasARow) {
  const std::string dom = run(chromium("--virtual-time-budget=15000 --dump-dom file://" + page_.string()));
  ASSERT_NE(dom.find("</html>"), std::string::npos) << "no page dumped";

  const std::regex img(R"re(<img[^>]*>)re");
  int images = 0, loaded = 0;
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), img); it != std::sregex_iterator(); ++it) {
    ++images;
    std::smatch m;
    const std::string tag = it->str();
    if (std::regex_search(tag, m, std::regex(R"re(data-loaded="(\d+)")re")) && std::stoi(m[1]) > 0) {
      ++loaded;
    } else {
      ADD_FAILURE() << "image did not load: " << tag;
    }
  }
  EXPECT_GE(images, 6);
  EXPECT_EQ(loaded, images);

  const auto claims = kneewalk::figures::load_claims((kSource / "paper/claims.toml").string());
  for (const auto& c : claims)
    EXPECT_NE(dom.find("id=\"claim-" + c.id + "\""), std::string::npos) << "no row for claim " << c.id;
}

TEST_F(Report, ScreenshotsOnPhoneAndDesktop) {
  for (const char* size : {"390,2400", "1280,2400"}) {
    const fs::path shot = fs::temp_directory_path() / (std::string("kneewalk_report_") + (size[0] == '3' ? "phone" : "desktop") + ".png");
    fs::remove(shot);
    run(chromium("--window-size=" + std::string(size) + " --screenshot=" + shot.string() + " file://" + page_.string()));
    ASSERT_TRUE(fs::exists(shot)) << size;
    EXPECT_GT(fs::file_size(shot), 10000u) << "blank screenshot at " << size;
    std::printf("screenshot: %s\n", shot.c_str());
  }
}
