// Loads figures/index.html (written by `make figures`) in headless Chromium, checks that every
// image loaded, every embedded video loaded and played its first frame, and every claim of
// paper/claims.toml has its row; then, at 1400 and 390 px wide, that the verdict comes first and
// stays in view, and saves both screenshots into the build tree. Also, without a browser: the
// page's thumbnails and their badges, alt texts, videos (or the note saying how to make them),
// the captions' links and commands, and numbers for people.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <nlohmann/json.hpp>

#include "report/claims.hpp"
#include "report/report.hpp"
#include "spec/figure_contract.hpp"
#include "spec/spec.hpp"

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
         " --disable-component-update --disable-sync --user-data-dir=" +
         profile.string() + " " + args + " 2>/dev/null";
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
  // The page plays no video by itself; #play-videos asks its test hook to load and play each.
  const std::string dom =
      run(chromium("--virtual-time-budget=15000 --dump-dom file://" + page_.string() + "#play-videos"));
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

  // Each video: its first frame decoded (data-loaded: the frame width) and playing (data-played).
  const std::regex video(R"re(<video[^>]*>)re");
  int videos = 0;
  for (auto it = std::sregex_iterator(dom.begin(), dom.end(), video); it != std::sregex_iterator(); ++it) {
    ++videos;
    const std::string tag = it->str();
    std::smatch m;
    EXPECT_TRUE(std::regex_search(tag, m, std::regex(R"re(data-loaded="(\d+)")re")) && std::stoi(m[1]) > 0)
        << "video did not load its first frame: " << tag;
    EXPECT_NE(tag.find("data-played=\"1\""), std::string::npos) << "video did not play: " << tag;
  }
  const bool made = fs::exists(kSource / "figures/gait_2d.mp4");
  if (made) {
    EXPECT_GE(videos, 1) << "figures/*.mp4 exist but the page embeds no video";
  }
  std::printf("videos embedded and played: %d\n", videos);

  const auto claims = kneewalk::figures::load_claims((kSource / "paper/claims.toml").string());
  for (const auto& c : claims)
    EXPECT_NE(dom.find("id=\"claim-" + c.id + "\""), std::string::npos) << "no row for claim " << c.id;
}

namespace {

// What the test hook measured on the page (data-* of <body>): -1 when absent.
double measured(const std::string& dom, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(dom, m, std::regex("<body[^>]*\\sdata-" + name + "=\"(-?[0-9.]+)\""))) return -1;
  return std::stod(m[1]);
}

// Chromium's headless window is never narrower than 500 px, so the page is laid out in an iframe
// of the width wanted, inside a harness page that copies what the page's test hook measured and
// reads the page's text and videos (file:// pages may read each other with
// --allow-file-access-from-files).
fs::path harness(const fs::path& page, int width, int height) {
  const fs::path h = fs::temp_directory_path() /
                     ("kneewalk_report_harness_" + std::to_string(width) + "_" + std::to_string(::getpid()) + ".html");
  std::ofstream(h)
      << "<!DOCTYPE html><html><body style=\"margin:0\"><iframe id=\"f\" src=\"file://" << page.string()
      << "\" style=\"width:" << width << "px;height:" << height << "px;border:0;display:block\"></iframe>"
      << "<script>f.addEventListener('load',()=>setTimeout(()=>{const p=f.contentDocument,d=document.body.dataset;"
         "for(const k in p.body.dataset)d[k]=p.body.dataset[k];"
         "d.escapedTags=/<\\/?(sub|sup|i|b|em)>/.test(p.body.innerText)?1:0;"
         "d.videoEntries=p.querySelectorAll('.video-entry').length;d.videos=p.querySelectorAll('video').length;"
         "const t=p.querySelector('.totals'),v=p.querySelector('.video-entry');"
         "d.totalsFirst=t&&v&&(t.compareDocumentPosition(v)&Node.DOCUMENT_POSITION_FOLLOWING)?1:0},1000))"
         "</script></body></html>";
  return h;
}

}  // namespace

// At a desktop's and a phone's width: the totals before the first video, no escaped tag in the
// text, six video entries, every verdict column inside the viewport, nothing wider than it.
TEST_F(Report, TheVerdictComesFirstAndStaysInViewAt1400And390) {
  const fs::path artifacts = KNEEWALK_ARTIFACT_DIR;
  fs::create_directories(artifacts);
  int mp4s = 0;
  for (const auto& e : fs::directory_iterator(kSource / "figures")) mp4s += e.path().extension() == ".mp4";
  for (const int width : {1400, 390}) {
    SCOPED_TRACE("at " + std::to_string(width) + " px");
    const int height = width == 390 ? 844 : 1000;
    const fs::path h = harness(page_, width, height);
    const std::string window = "--allow-file-access-from-files --window-size=" + std::to_string(std::max(width, 500)) +
                               "," + std::to_string(height) + " ";
    const std::string dom = run(chromium(window + "--virtual-time-budget=5000 --dump-dom file://" + h.string()));
    ASSERT_NE(dom.find("</html>"), std::string::npos) << "no page dumped";
    ASSERT_EQ(measured(dom, "viewport"), width) << "the page is not " << width << " px wide";
    const double totals = measured(dom, "totals-top"), video = measured(dom, "first-video-top");
    EXPECT_GE(totals, 0) << "no totals";
    EXPECT_GT(video, totals) << "a video comes before the totals";
    EXPECT_EQ(measured(dom, "totals-first"), 1) << "the totals are not before the first video";
    EXPECT_EQ(measured(dom, "escaped-tags"), 0) << "an escaped tag (\"<sub>\") in the page's text";
    EXPECT_EQ(measured(dom, "video-entries"), 6) << "the six videos of make videos, made or not";
    EXPECT_EQ(measured(dom, "videos"), mp4s) << "one <video> for each figures/*.mp4";
    EXPECT_GE(measured(dom, "verdict-columns"), 3) << "claims, consistency checks and results beyond the paper";
    EXPECT_GE(measured(dom, "verdict-left"), 0) << "a verdict column is off-screen";
    EXPECT_LE(measured(dom, "verdict-right"), width) << "a verdict column is off-screen";
    EXPECT_EQ(measured(dom, "overflow"), 0) << "the page is wider than the window";
    std::printf("page at %d px: %.0f px high; verdict columns at %.0f-%.0f px\n", width, measured(dom, "height"),
                measured(dom, "verdict-left"), measured(dom, "verdict-right"));

    // The first screen as a reader sees it (at 390 px, the window's left 390 of 500 px).
    const fs::path shot = artifacts / ("report-" + std::to_string(width) + ".png");
    fs::remove(shot);
    run(chromium(window + "--virtual-time-budget=3000 --screenshot=" + shot.string() + " file://" + h.string()));
    fs::remove(h);
    ASSERT_TRUE(fs::exists(shot)) << shot;
    EXPECT_GT(fs::file_size(shot), 10000u) << "blank screenshot " << shot;
    std::printf("screenshot (test artifact): %s\n", shot.c_str());
  }
}

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Each <figure id="..."> of a page with what it holds, by id.
std::map<std::string, std::string> figures_of(const std::string& page) {
  std::map<std::string, std::string> out;
  const std::string open = "<figure id=\"";
  for (auto at = page.find(open); at != std::string::npos; at = page.find(open, at + 1)) {
    const auto id_end = page.find('"', at + open.size()), end = page.find("</figure>", at);
    out[page.substr(at + open.size(), id_end - at - open.size())] = page.substr(id_end, end - id_end);
  }
  return out;
}

// The page from the real specs and claims, over a scratch output folder holding what the test
// puts there (placeholder PNGs and videos: the page only links them).
class Page : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kneewalk_report_page_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "data");
    for (const auto& e : fs::directory_iterator(kSource / "paper/specs"))
      std::ofstream(dir_ / (e.path().stem().string() + ".png")) << "png";
    std::ofstream(dir_ / "data/fig09.timing.json") << R"({"data_s": 0.38999999999999999})";
    std::ofstream(dir_ / "fig10.timing.json") << R"({"render_s": 46.119999999999997})";
  }
  void TearDown() override { fs::remove_all(dir_); }
  kneewalk::figures::ReportInputs inputs() const {
    kneewalk::figures::ReportInputs in{(kSource / "paper/claims.toml").string(), (kSource / "paper/specs").string(),
                                       (dir_ / "data").string(), dir_.string()};
    in.source_root = kSource.string();
    return in;
  }
  std::string write() {
    kneewalk::figures::write_report(inputs());
    return slurp(dir_ / "index.html");
  }
  fs::path dir_;
};

}  // namespace

TEST_F(Page, ThumbnailsOfEveryFigureWithTheirAltTextsComeFirst) {
  const std::string page = write();
  const auto nav = page.find("<nav class=\"thumbs\"");
  ASSERT_NE(nav, std::string::npos);
  EXPECT_LT(nav, page.find("id=\"claims\"")) << "the thumbnails are not at the top";
  for (const auto& e : fs::directory_iterator(kSource / "paper/specs")) {
    const kneewalk::figures::Spec spec = kneewalk::figures::Spec::load(e.path().string());
    const std::string alt = spec.text("alt");
    EXPECT_FALSE(alt.empty()) << spec.id() << " has no alt text (paper/specs/" << spec.id() << ".toml: alt)";
    EXPECT_NE(alt, spec.text("title")) << spec.id() << ": the alt text only repeats the title";
    EXPECT_NE(page.find("<a href=\"#" + spec.id() + "\"><img src=\"" + spec.id() + ".png\""), std::string::npos)
        << "no thumbnail for " << spec.id();
  }
  const std::regex img(R"re(<img [^>]*>)re");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), img); it != std::sregex_iterator(); ++it)
    EXPECT_NE(it->str().find("alt=\""), std::string::npos) << it->str();
  EXPECT_EQ(page.find("alt=\"\""), std::string::npos) << "an empty alt text";
}

TEST_F(Page, VideosEmbeddedWhenMadeAndOtherwiseTheCommand) {
  std::string page = write();
  EXPECT_EQ(page.find("<video"), std::string::npos);
  EXPECT_NE(page.find("<code>make videos</code>"), std::string::npos) << "no note saying how to make the videos";
  std::ofstream(dir_ / "gait_2d.mp4") << "mp4";
  std::ofstream(dir_ / "gait_2d.poster.png") << "png";
  std::ofstream(dir_ / "pendulum_2d.mp4") << "mp4";
  page = write();
  EXPECT_NE(page.find("poster=\"gait_2d.poster.png\""), std::string::npos);
  EXPECT_NE(page.find("<source src=\"gait_2d.mp4\" type=\"video/mp4\">"), std::string::npos);
  EXPECT_NE(page.find("<source src=\"pendulum_2d.mp4\" type=\"video/mp4\">"), std::string::npos);
  EXPECT_EQ(page.find("telescopic_2d.mp4"), std::string::npos) << "a video that was not made is embedded";
  EXPECT_NE(page.find("controls"), std::string::npos) << "the videos play without the page's script";
  // Played on a click only, and the four not made each say how to make them.
  EXPECT_EQ(page.find("autoplay"), std::string::npos);
  EXPECT_EQ(page.find("preload=\"auto\""), std::string::npos);
  EXPECT_NE(page.find("<video controls muted playsinline preload=\"none\" poster=\"gait_2d.poster.png\""),
            std::string::npos);
  const std::string missing = "<div class=\"video-missing\">not built — <code>make videos</code></div>";
  int noted = 0;
  for (auto at = page.find(missing); at != std::string::npos; at = page.find(missing, at + 1)) ++noted;
  EXPECT_EQ(noted, 4);
  for (const char* name : {"dfc_controlled", "dfc_uncontrolled"})
    EXPECT_NE(page.find(std::string("id=\"video-") + name + "\""), std::string::npos) << name;
}

// The first screen is the verdict: the totals by category, the summary, the contents, every
// figure with its badge; the claims after them, the videos lower still. The Markdown alike.
TEST_F(Page, TotalsSummaryAndContentsComeFirst) {
  const std::string page = write();
  std::vector<std::size_t> at;
  for (const char* mark : {"<table class=\"categories\"", "<p class=\"summary\"", "id=\"contents\"", "id=\"glance\"",
                           "id=\"claims\"", "id=\"figures\"", "class=\"video-entry\""}) {
    at.push_back(page.find(mark));
    EXPECT_NE(at.back(), std::string::npos) << mark;
  }
  EXPECT_TRUE(std::is_sorted(at.begin(), at.end()))
      << "the page is not in the order verdict, contents, figures, videos";
  for (const char* category : {"reproduced", "differs (explained)", "not reproduced", "not computed",
                               "consistency checks", "beyond the paper"})
    EXPECT_NE(page.find(std::string("<td class=\"category\"><b>") + category + "</b>"), std::string::npos) << category;
  for (const char* section : {"claims", "consistency", "figures", "beyond", "videos", "misprints", "provenance"})
    EXPECT_NE(page.find(std::string("<li><a href=\"#") + section + "\">"), std::string::npos)
        << "not in the contents: " << section;

  const std::string md = slurp(dir_ / "REPORT.md");
  std::vector<std::size_t> md_at;
  for (const char* mark : {"| category | claims |", "## Contents", "## Every figure at a glance", "## Claims",
                           "## Figures", "## Videos"}) {
    md_at.push_back(md.find(mark));
    EXPECT_NE(md_at.back(), std::string::npos) << mark;
  }
  EXPECT_TRUE(std::is_sorted(md_at.begin(), md_at.end())) << "REPORT.md is not in the page's order";
}

// Captions carry their few authored tags as tags, and everything else escaped.
TEST_F(Page, CaptionTagsAreTagsAndOtherTextIsEscaped) {
  std::string page = write();
  EXPECT_NE(page.find("θ<sub>1</sub>"), std::string::npos);
  EXPECT_EQ(page.find("&lt;sub&gt;"), std::string::npos);
  const fs::path specs = dir_ / "specs";
  fs::create_directories(specs);
  std::string spec = slurp(kSource / "paper/specs/fig01.toml");
  spec.replace(spec.find("caption = \"\"\""), 13, "caption = \"\"\"<script>x()</script> a<sub>1</sub> & <b>b</b> ");
  std::ofstream(specs / "fig01.toml") << spec;
  auto in = inputs();
  in.specs_dir = specs.string();
  kneewalk::figures::write_report(in);
  page = slurp(dir_ / "index.html");
  EXPECT_NE(page.find("&lt;script&gt;x()&lt;/script&gt; a<sub>1</sub> &amp; <b>b</b>"), std::string::npos);
  EXPECT_EQ(page.find("<script>x()"), std::string::npos);
}

// Every caption links its spec and its compute and render sources, and each link is a file of
// the checkout; it shows the two commands that recompute the figure.
TEST_F(Page, CaptionsLinkFilesThatExist) {
  const std::string page = write();
  std::map<std::string, int> links;  // by figure
  for (const auto& [id, body] : figures_of(page)) {
    if (!fs::exists(kSource / "paper/specs" / (id + ".toml"))) continue;  // the extras, when run from the checkout
    const std::regex src(R"re(class="src" href="([^"]+)")re");
    for (auto l = std::sregex_iterator(body.begin(), body.end(), src); l != std::sregex_iterator(); ++l) {
      ++links[id];
      EXPECT_TRUE(fs::is_regular_file(dir_ / (*l)[1].str())) << id << " links " << (*l)[1] << ", which does not exist";
    }
    EXPECT_NE(
        body.find("<code>kneewalk figure-data " + id + " --spec paper/specs/" + id + ".toml --out figures/data</code>"),
        std::string::npos)
        << id;
    EXPECT_NE(body.find("<code>kneewalk figure-render " + id + " --spec paper/specs/" + id +
                        ".toml --data figures/data --out figures/" + id + "</code>"),
              std::string::npos)
        << id;
  }
  for (const auto& e : fs::directory_iterator(kSource / "paper/specs"))
    EXPECT_EQ(links[e.path().stem().string()], 3) << e.path().stem() << ": spec, compute and render";
}

// The page `make figures` wrote: from the checkout's figures/, the links are the repository's
// own paths, and each is there.
TEST(PageInTheCheckout, SourceLinksAreRelativeToTheRepository) {
  const fs::path page = kSource / "figures/index.html";
  if (!fs::exists(page)) GTEST_SKIP() << "no " << page << " (make figures writes it)";
  const std::string text = slurp(page);
  EXPECT_NE(text.find("class=\"src\" href=\"../paper/specs/fig11.toml\""), std::string::npos);
  EXPECT_NE(text.find("class=\"src\" href=\"../src/compute/fig10_data.cpp\""), std::string::npos);
  const std::regex src(R"re(class="src" href="([^"]+)")re");
  int links = 0;
  for (auto l = std::sregex_iterator(text.begin(), text.end(), src); l != std::sregex_iterator(); ++l, ++links)
    EXPECT_TRUE(fs::is_regular_file(kSource / "figures" / (*l)[1].str())) << (*l)[1];
  EXPECT_GE(links, 48);
}

// The links come from the figure contracts' sources, checked against the registry: each row of
// app/pipeline's figure table has its contract, and the contract's files define that row's
// compute and render functions.
TEST(FigureSources, EveryRegistryIdHasTheFilesThatDefineItsStages) {
  const std::string table = slurp(kSource / "app/pipeline/figure_table.hpp");
  std::map<std::string, std::pair<std::string, std::string>> stages;  // id -> (compute, render)
  const std::regex row(R"re(ROW\("([a-z0-9_]+)", ([a-z0-9_]+), ([a-z0-9_]+)\))re");
  for (auto it = std::sregex_iterator(table.begin(), table.end(), row); it != std::sregex_iterator(); ++it)
    stages[(*it)[1]] = {(*it)[2], (*it)[3]};
  ASSERT_GT(stages.size(), 20u);
  EXPECT_EQ(stages.size(), kneewalk::figures::figure_contracts().size())
      << "the contracts have ids the registry has not, or lack some";
  for (const auto& [id, fns] : stages) {
    const kneewalk::figures::FigureContract* contract = kneewalk::figures::find_figure_contract(id);
    ASSERT_NE(contract, nullptr) << "no contract for " << id;
    for (const auto& [file, function] :
         {std::pair{contract->compute_source, fns.first}, std::pair{contract->render_source, fns.second}}) {
      ASSERT_TRUE(fs::is_regular_file(kSource / file)) << id << ": " << file << " does not exist";
      EXPECT_TRUE(std::regex_search(slurp(kSource / file), std::regex("\\n[A-Za-z][^\\n;]*\\b" + function + "\\(")))
          << id << ": " << file << " does not define " << function;
    }
  }
  for (const char* dir : {"paper/specs", "paper/extra"})
    for (const auto& e : fs::directory_iterator(kSource / dir)) {
      if (e.path().extension() != ".toml") continue;
      EXPECT_NE(kneewalk::figures::find_figure_contract(e.path().stem().string()), nullptr) << e.path();
    }
}

// A thumbnail's badge: the worst verdict of its figure's claims and how many of each, summing to
// the claims; every claim is on exactly one figure's badge.
TEST(Badge, WorstVerdictAndCountsThatSumToTheClaims) {
  using kneewalk::figures::Verdict;
  std::vector<kneewalk::figures::ClaimResult> results;
  auto add = [&](const char* dataset, Verdict v,
                 kneewalk::figures::ClaimKind kind = kneewalk::figures::ClaimKind::Reproduction) {
    kneewalk::figures::ClaimResult r;
    r.claim.dataset = dataset;
    r.claim.kind = kind;
    r.verdict = v;
    results.push_back(r);
  };
  for (int i = 0; i < 3; ++i) add("fig10", Verdict::Reproduced);
  add("fig10", Verdict::DiffersExplained);
  add("fig10", Verdict::Reproduced, kneewalk::figures::ClaimKind::Consistency);
  add("fig12", Verdict::Reproduced);
  add("fig12", Verdict::Reproduced, kneewalk::figures::ClaimKind::Consistency);
  add("fig12", Verdict::Reproduced, kneewalk::figures::ClaimKind::Consistency);
  EXPECT_EQ(kneewalk::figures::figure_badge("fig12", results).text(), "1 reproduced · 2 checks hold");
  // Beyond the paper a consistency check is one more result that holds.
  EXPECT_EQ(kneewalk::figures::figure_badge("fig12", results, true).text(), "3 hold");
  const auto b = kneewalk::figures::figure_badge("fig10", results);
  EXPECT_EQ(b.worst, Verdict::DiffersExplained);
  EXPECT_EQ(b.text(), "3 reproduced · 1 check holds · 1 differs (explained)");
  EXPECT_EQ(b.claims(), 5);
  EXPECT_EQ(kneewalk::figures::figure_badge("fig11", results).text(), "no claims");
  add("dfc_basin", Verdict::NotReproduced);
  add("dfc_basin", Verdict::DiffersExplained);
  const auto extra = kneewalk::figures::figure_badge("dfc_basin", results, true);
  EXPECT_EQ(extra.text(), "2 fail");
  EXPECT_EQ(extra.worst, Verdict::NotReproduced);

  // The real claims, built or not: the badges of all figures hold every claim once.
  const fs::path data = fs::exists(kSource / "figures/data") ? kSource / "figures/data" : fs::temp_directory_path();
  std::vector<kneewalk::figures::ClaimResult> paper, beyond;
  for (const auto& c : kneewalk::figures::load_claims((kSource / "paper/claims.toml").string()))
    paper.push_back(kneewalk::figures::evaluate(c, data.string()));
  for (const auto& e : fs::directory_iterator(kSource / "paper/extra/claims"))
    for (const auto& c : kneewalk::figures::load_claims(e.path().string()))
      beyond.push_back(kneewalk::figures::evaluate(c, data.string()));
  std::size_t on_badges = 0;
  for (const bool extra : {false, true}) {
    const auto& claims = extra ? beyond : paper;
    for (const auto& e : fs::directory_iterator(kSource / (extra ? "paper/extra" : "paper/specs"))) {
      if (e.path().extension() != ".toml") continue;
      const std::string id = e.path().stem().string();
      const auto badge = kneewalk::figures::figure_badge(id, claims, extra);
      EXPECT_EQ(badge.claims(),
                std::count_if(claims.begin(), claims.end(), [&](const auto& r) { return r.claim.dataset == id; }));
      on_badges += badge.claims();
    }
  }
  EXPECT_EQ(on_badges, paper.size() + beyond.size()) << "a claim whose dataset is no figure's";
}

TEST_F(Page, NumbersAreForPeople) {
  const std::string page = write();
  EXPECT_NE(page.find("<td>0.39 s</td>"), std::string::npos) << "compute time not as 0.39 s";
  EXPECT_NE(page.find("<td>46 s</td>"), std::string::npos) << "render time not as 46 s";
  // No double dumped at full precision anywhere (the claims themselves: with figures/data, below).
  EXPECT_FALSE(std::regex_search(page, std::regex(R"(\d\.\d{7,})"))) << "a number with seven or more decimals";
}

// The studies beyond the paper: their own section after the paper's figures, their results
// counted apart from the paper's claims, and judged (a failed result is a problem) once built.
TEST_F(Page, BeyondThePaperIsApartAndJudgedOnceBuilt) {
  const fs::path claims = dir_ / "extra_claims";
  fs::create_directories(claims);
  std::ofstream(claims / "study.toml") << R"([[claims]]
id = "extra-close"
where = "Beyond the paper: a study"
claim = "x is one"
printed = "1"
dataset = "extra_study"
field = "/x"
check = "close"
value = 1.0
tolerance = 0.1
tolerance_basis = "a stated resolution"

[[claims]]
id = "extra-greater"
where = "Beyond the paper: a study"
claim = "y is positive"
printed = "> 0"
dataset = "extra_study"
field = "/y"
check = "greater"
value = 0.0
)";
  kneewalk::figures::ReportInputs in{(kSource / "paper/claims.toml").string(), (kSource / "paper/specs").string(),
                                     (dir_ / "data").string(), dir_.string()};
  in.extra_specs_dir = (kSource / "paper/extra").string();
  in.extra_claims_dir = claims.string();

  auto summary = kneewalk::figures::write_report(in);
  EXPECT_EQ(summary.extras.size(), 2u);
  EXPECT_EQ(summary.extras_totals(), "beyond the paper: 0 hold, 0 fail, 2 not computed, of 2 results");
  std::vector<std::string> extra_problems;
  for (const std::string& p : summary.problems())
    if (p.find("extra") != std::string::npos) extra_problems.push_back(p);
  EXPECT_TRUE(extra_problems.empty()) << "extras not built are not a failure of `make figures`: "
                                      << ::testing::PrintToString(extra_problems);
  std::string page = slurp(dir_ / "index.html");
  ASSERT_NE(page.find("id=\"beyond\""), std::string::npos);
  EXPECT_LT(page.find("id=\"figures\""), page.find("id=\"beyond\""));
  EXPECT_NE(page.find("<code>make extras</code>"), std::string::npos);

  std::ofstream(dir_ / "data/extra_study.csv.json") << R"({"x": 1.05, "y": -2})";
  summary = kneewalk::figures::write_report(in);
  EXPECT_EQ(summary.extras_totals(), "beyond the paper: 1 hold, 1 fail, 0 not computed, of 2 results");
  const auto problems = summary.problems();
  EXPECT_NE(std::find(problems.begin(), problems.end(), "result extra-greater fails"), problems.end());
  // The paper's totals do not count them.
  EXPECT_EQ(summary.results.size(), kneewalk::figures::load_claims((kSource / "paper/claims.toml").string()).size());
  EXPECT_EQ(summary.total(kneewalk::figures::ClaimKind::Reproduction) +
                summary.total(kneewalk::figures::ClaimKind::Consistency),
            static_cast<int>(summary.results.size()));
  page = slurp(dir_ / "index.html");
  EXPECT_NE(page.find("id=\"claim-extra-greater\""), std::string::npos);
  EXPECT_NE(page.find("<td class=\"verdict\">fails"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "REPORT.md").find("## Beyond the paper"), std::string::npos);
}

// With the build's datasets (make figures), every claim's value and difference at a few
// significant digits.
TEST(PageWithData, ClaimNumbersHaveFewSignificantDigits) {
  const fs::path data = kSource / "figures/data";
  if (!fs::exists(data)) GTEST_SKIP() << "no " << data << " (make figures writes it)";
  const fs::path dir = fs::temp_directory_path() / ("kneewalk_report_data_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  kneewalk::figures::write_report(
      {(kSource / "paper/claims.toml").string(), (kSource / "paper/specs").string(), data.string(), dir.string()});
  const std::string page = slurp(dir / "index.html");
  fs::remove_all(dir);
  const std::regex row(R"re(<tr class="claim[^"]*"[^>]*>(.*?)</tr>)re");
  int rows = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), row); it != std::sregex_iterator(); ++it) {
    ++rows;
    // The columns we write (ours, difference, tolerance): the 6th to 8th cells, after the verdict.
    const std::string r = (*it)[1];
    std::vector<std::string> cells;
    const std::regex td(R"re(<td[^>]*>(.*?)</td>)re");
    for (auto c = std::sregex_iterator(r.begin(), r.end(), td); c != std::sregex_iterator(); ++c)
      cells.push_back((*c)[1]);
    ASSERT_GE(cells.size(), 8u) << r;
    for (int k : {5, 6, 7}) {
      // The number, not the tolerance's basis after it (authored prose that may say "1e-6").
      const std::string c = cells[k].substr(0, cells[k].find(" ("));
      EXPECT_FALSE(std::regex_search(c, std::regex(R"(\de[+-]?\d)"))) << "cell " << k << ": " << c;
      const std::regex number(R"(\d+(\.\d+)?)");
      for (auto n = std::sregex_iterator(c.begin(), c.end(), number); n != std::sregex_iterator(); ++n) {
        std::string digits = n->str();
        digits.erase(std::remove(digits.begin(), digits.end(), '.'), digits.end());
        digits.erase(0, digits.find_first_not_of('0'));
        EXPECT_LE(digits.size(), 6u) << "cell " << k << ": " << c;
      }
    }
  }
  EXPECT_GT(rows, 10);
}
