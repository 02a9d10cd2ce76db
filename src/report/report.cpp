#include "report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <sys/utsname.h>
#include <nlohmann/json.hpp>

#include "spec/figure_contract.hpp"
#include "spec/spec.hpp"
#include "io/atomic_file.hpp"
#include "io/dataset.hpp"

namespace kneewalk::figures {

namespace fs = std::filesystem;

int ReportSummary::count(Verdict v, ClaimKind k) const {
  return static_cast<int>(std::count_if(results.begin(), results.end(),
                                        [&](const auto& r) { return r.verdict == v && r.claim.kind == k; }));
}

int ReportSummary::total(ClaimKind k) const {
  return static_cast<int>(std::count_if(results.begin(), results.end(), [k](const auto& r) { return r.claim.kind == k; }));
}

std::string ReportSummary::totals() const {
  const ClaimKind c = ClaimKind::Consistency;
  std::ostringstream os;
  os << count(Verdict::Reproduced) << " reproduced, " << count(Verdict::DiffersExplained) << " differ (explained), "
     << count(Verdict::NotReproduced) << " not reproduced, " << count(Verdict::NotComputed) << " not computed, of "
     << total(ClaimKind::Reproduction) << " claims; consistency checks (not counted as reproductions): "
     << count(Verdict::Reproduced, c) << " hold, " << total(c) - count(Verdict::Reproduced, c) - count(Verdict::NotComputed, c)
     << " fail, " << count(Verdict::NotComputed, c) << " not computed, of " << total(c);
  return os.str();
}

std::string ReportSummary::extras_totals() const {
  const auto n = [&](Verdict v) { return std::count_if(extras.begin(), extras.end(), [v](const auto& r) { return r.verdict == v; }); };
  const auto computed = static_cast<long>(extras.size()) - n(Verdict::NotComputed);
  std::ostringstream os;
  os << "beyond the paper: " << n(Verdict::Reproduced) << " hold, " << computed - n(Verdict::Reproduced) << " fail, "
     << n(Verdict::NotComputed) << " not computed, of " << extras.size() << " results";
  return os.str();
}

std::vector<std::string> ReportSummary::problems() const {
  std::vector<std::string> p;
  for (const auto& f : missing_figures) p.push_back("figure missing: " + f);
  for (const auto& r : results) {
    if (static_cast<int>(r.verdict) > static_cast<int>(r.claim.expected))
      p.push_back("claim " + r.claim.id + " is " + to_string(r.verdict) + ", expected " + to_string(r.claim.expected));
    else if (r.verdict == Verdict::NotReproduced)
      p.push_back("claim " + r.claim.id + " is not reproduced and has no explanation");
  }
  // Extras are judged once built: a result whose study has not run is only "not computed".
  const bool extras_built = std::any_of(extras.begin(), extras.end(), [](const auto& r) { return r.verdict != Verdict::NotComputed; });
  for (const auto& f : missing_extras) p.push_back("extra figure missing: " + f);
  for (const auto& r : extras) {
    if (r.verdict == Verdict::NotComputed && !extras_built) continue;
    if (r.verdict == Verdict::NotComputed)
      p.push_back("result " + r.claim.id + " not computed (its study wrote no " + r.claim.dataset + " sidecar)");
    else if (static_cast<int>(r.verdict) > static_cast<int>(r.claim.expected))
      p.push_back("result " + r.claim.id + " fails");
  }
  return p;
}

namespace {

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string md_escape(std::string s) {
  std::string o;
  for (char c : s) o += (c == '|') ? std::string("\\|") : std::string(1, c);
  return o;
}

struct FigureEntry {
  std::string id, title, caption, assumed, alt, target;
  fs::path spec;
  bool present = false;
  bool ci = false;  // computed at the spec's [ci] resolution
  double data_s = -1, render_s = -1;
};

nlohmann::json read_timing(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nlohmann::json::object();
  try {
    return nlohmann::json::parse(in);
  } catch (...) {
    return nlohmann::json::object();
  }
}

// Every spec in a directory, sorted by id, with what the data and output directories hold of it.
std::vector<FigureEntry> load_figures(const std::string& specs_dir, const ReportInputs& in) {
  std::vector<FigureEntry> figs;
  if (!fs::is_directory(specs_dir)) return figs;
  for (const auto& e : fs::directory_iterator(specs_dir))
    if (e.path().extension() == ".toml") {
      const Spec s = Spec::load(e.path().string());
      FigureEntry f{s.id(), s.text("title"), s.text("caption"), s.text("assumed"), s.text("alt", s.text("title")),
                    s.text("target", "extras"), e.path()};
      f.present = fs::exists(fs::path(in.out_dir) / (f.id + ".png"));
      const nlohmann::json data = read_timing(fs::path(in.data_dir) / (f.id + ".timing.json"));
      f.data_s = data.value("data_s", -1.0);
      f.ci = data.value("profile", "") == "ci";
      f.render_s = read_timing(fs::path(in.out_dir) / (f.id + ".timing.json")).value("render_s", -1.0);
      figs.push_back(f);
    }
  std::sort(figs.begin(), figs.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return figs;
}

// The claims files of a directory, in name order (one per study).
ClaimsFile load_claims_dir(const std::string& dir) {
  ClaimsFile all;
  if (!fs::is_directory(dir)) return all;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    ClaimsFile one = load_claims_file(f.string());
    all.claims.insert(all.claims.end(), one.claims.begin(), one.claims.end());
    all.tables.insert(all.tables.end(), one.tables.begin(), one.tables.end());
  }
  return all;
}

const char* kMisprints[] = {
    "Knee flexion is θ3 − θ2 ≥ 0 (the shank swings back, human-like). Eq. (4) prints (θ2 − θ3)_d = f; "
    "read literally with Appendix A's angles it bends the knee backward and does not give the printed fixed point.",
    "Appendix A, C12 is garbled; the term consistent with M (Christoffel symbols) is "
    "(m2 r2 + m3 a2)(−(l − R) sin(θ1 − θ2) + R sin θ2) θ̇2.",
    "Appendix B, M̃34 is (m2(a2 − r2) + mH a2/2)(a3 − R) cos(θi1 − θi2).",
    "Eq. (23): “(a1 − R)” stands for (a3 − R).",
    "Eq. (18) carries a stray leading minus: eqs. (16)–(17) give θ̇⁺ = (I − M⁻¹Jᵀ(JM⁻¹Jᵀ)⁻¹J) θ̇⁻ "
    "(with the minus every velocity would reverse at the knee lock).",
    "g = 9.81 m/s² (9.8 moves θ̇1 of the fixed point from 1.0992 to 1.0975).",
    "Appendix B's (x_i, z_i) is the centre of foot i, θ_i1 its shank, θ_i2 its thigh; each leg carries half the hip mass.",
};

// One rendered table of the report: header cells and rows of cells (already text).
struct TableView {
  std::string id, title, note;
  std::vector<std::string> headers;
  std::vector<std::vector<std::string>> rows;
  bool computed = false;
};

// A number for people: `digits` significant digits, trailing zeros dropped, whole numbers as
// such, a power of ten beyond 10⁻³ … 10⁶ ("5.6 × 10⁻⁴"). The datasets keep full precision.
std::string human(double v, int digits = 4) {
  if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : (v > 0 ? "∞" : "−∞");
  if (v == 0) return "0";
  if (v == std::round(v) && std::abs(v) < 1e6) return std::to_string(static_cast<long long>(v));
  const int e = static_cast<int>(std::floor(std::log10(std::abs(v))));
  auto trim = [](std::string t) {
    if (t.find('.') == std::string::npos) return t;
    while (t.back() == '0') t.pop_back();
    if (t.back() == '.') t.pop_back();
    return t;
  };
  char buf[64];
  if (e >= -3 && e < 6) {
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, digits - 1 - e), v);
    return trim(buf);
  }
  std::snprintf(buf, sizeof buf, "%.*f", digits - 1, v / std::pow(10.0, e));
  std::string out = trim(buf) + " × 10";
  static const char* sup[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  if (e < 0) out += "⁻";
  for (char c : std::to_string(std::abs(e))) out += sup[c - '0'];
  return out;
}

std::string human(const nlohmann::json& j, int digits = 4) {
  if (j.is_number_integer()) return std::to_string(j.get<long long>());
  if (j.is_number()) return human(j.get<double>(), digits);
  if (j.is_null()) return "none";
  if (j.is_string()) return j.get<std::string>();
  if (j.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < j.size(); ++i) out += (i ? " " : "") + human(j[i], digits);
    return out + "]";
  }
  return j.dump();
}

// Every number written out in a text (as claims.cpp words the differences) at `digits`.
std::string human_numbers(const std::string& text, int digits) {
  static const std::regex number(R"(-?\d+\.\d+(?:e[+-]?\d+)?|-?\d+e[+-]?\d+)");
  std::string out;
  auto at = text.cbegin();
  for (std::sregex_iterator it(text.begin(), text.end(), number), end; it != end; ++it) {
    out.append(at, (*it)[0].first);
    out += human(std::stod(it->str()), digits);
    at = (*it)[0].second;
  }
  return out.append(at, text.cend());
}

// Compute and render times: two significant digits and the unit ("0.39 s", "46 s").
std::string seconds(double s) { return s >= 0 ? human(s, 2) + " s" : "–"; }

std::string cell(const nlohmann::json& j) { return human(j); }

// The videos `make videos` writes, in the page's order, with what each shows.
struct VideoEntry {
  const char* name;
  const char* title;
};
const VideoEntry kVideos[] = {
    {"gait_2d", "The steady gait (A_m = 1.2 rad, T_set = 0.8 s, δ = 0.2 s), side view"},
    {"gait_3d", "The steady gait in 3-D"},
    {"pendulum_2d", "Section 4's double pendulum pumped by its knee"},
    {"telescopic_2d", "The telescopic-leg biped of Section 3 (Fig. 4)"},
    {"dfc_uncontrolled", "Beyond the flip (A_m = 1.35 rad, scuffing ignored) without control: the walker settles on period 2"},
    {"dfc_controlled", "The same walker with delayed feedback control of θ1 (K = 2): the period-1 gait"},
};

TableView table_view(const ReportTable& t, const std::string& data_dir) {
  TableView v{t.id, t.title, t.note, t.headers, {}, false};
  const std::string data = data_dir + "/" + t.dataset + ".csv";
  if (!fs::exists(data + ".json")) return v;
  const nlohmann::json side = io::read_sidecar(data);
  const nlohmann::json::json_pointer ptr(t.field);
  if (!side.contains(ptr) || !side.at(ptr).is_array())
    throw std::runtime_error(data + ".json: table " + t.id + " needs an array at " + t.field);
  for (const auto& row : side.at(ptr)) {
    std::vector<std::string> cells;
    for (const auto& c : t.columns) cells.push_back(row.contains(c) ? cell(row.at(c)) : "–");
    v.rows.push_back(std::move(cells));
  }
  v.computed = true;
  return v;
}

std::string css_class(Verdict v) {
  std::string cls = to_string(v);
  std::replace(cls.begin(), cls.end(), ' ', '-');
  return cls;
}

std::string tolerance_text(const Claim& c) {
  if (!c.check.starts_with("close")) return "";
  return "±" + human(c.tolerance, 2) + " (" + c.tolerance_basis + ")";
}

// Significant digits of the first number the paper printed for a claim (4 when none).
int printed_digits(const Claim& c) {
  static const std::regex number(R"(\d+(?:\.\d+)?)");
  std::smatch m;
  if (!std::regex_search(c.printed, m, number)) return 4;
  std::string d = m.str();
  d.erase(std::remove(d.begin(), d.end(), '.'), d.end());
  const auto first = d.find_first_not_of('0');
  return first == std::string::npos ? 1 : static_cast<int>(d.size() - first);
}

// Ours at one significant digit more than the paper printed (at least three), the difference at
// two: every row alike, and ours comparable with the printed value at a glance.
std::string ours_text(const ClaimResult& r) {
  return r.ours ? human(*r.ours, std::max(3, printed_digits(r.claim) + 1)) : r.ours_text;
}
std::string difference_text(const ClaimResult& r) { return human_numbers(r.difference, 2); }

// A consistency check, like a result beyond the paper, either holds or fails; its verdict names say so.
std::string verdict_text(const ClaimResult& r, bool extra = false) {
  if (r.verdict == Verdict::NotComputed || (!extra && r.claim.kind == ClaimKind::Reproduction)) return to_string(r.verdict);
  return r.verdict == Verdict::Reproduced ? "holds" : "fails";
}

bool shortfall(const ClaimResult& r) {
  return r.claim.kind == ClaimKind::Reproduction && r.verdict != Verdict::Reproduced;
}

// Captions are authored in the specs with a few inline tags (θ<sub>1</sub>); everything else in
// them, like every other text on the page, is escaped. Only these bare tags come back as tags.
std::string caption_html(const std::string& s) {
  std::string o = html_escape(s);
  for (const char* tag : {"sub", "sup", "i", "b", "em"})
    for (const std::string close : {"", "/"}) {
      const std::string escaped = "&lt;" + close + tag + "&gt;", real = "<" + close + tag + ">";
      for (auto at = o.find(escaped); at != std::string::npos; at = o.find(escaped, at + real.size()))
        o.replace(at, escaped.size(), real);
    }
  return o;
}

// A path as a link from the page's folder: relative, so that it works wherever the checkout is.
std::string link_from(const fs::path& target, const fs::path& page_dir) {
  const fs::path from = fs::absolute(page_dir).lexically_normal();
  return fs::absolute(target).lexically_normal().lexically_relative(from).generic_string();
}

// The words of a badge: a consistency check, like a result beyond the paper, holds or fails.
std::string badge_label(const ClaimResult& r, bool extra) {
  if (r.verdict == Verdict::NotComputed) return "not computed";
  if (extra) return r.verdict == Verdict::Reproduced ? "holds" : "fails";
  if (r.claim.kind == ClaimKind::Consistency) return r.verdict == Verdict::Reproduced ? "check holds" : "check fails";
  return r.verdict == Verdict::DiffersExplained ? "differs (explained)" : to_string(r.verdict);
}

// A row of the totals that open the page: the category, how many, and what it means.
struct Category {
  std::string name, css, count, meaning;
};

std::vector<Category> categories(const ReportSummary& s) {
  const ClaimKind c = ClaimKind::Consistency;
  const int claims = s.total(ClaimKind::Reproduction);
  const auto of = [](int n, int total) { return std::to_string(n) + " of " + std::to_string(total); };
  const auto extras = [&](Verdict v) {
    return static_cast<int>(std::count_if(s.extras.begin(), s.extras.end(), [v](const auto& r) { return r.verdict == v; }));
  };
  const int extras_n = static_cast<int>(s.extras.size());
  std::vector<Category> out{
      {"reproduced", css_class(Verdict::Reproduced), of(s.count(Verdict::Reproduced), claims),
       "ours passes the paper's statement: within a tolerance that says where it comes from, on the right side of a "
       "bound, or the stated truth value"},
      {"differs (explained)", css_class(Verdict::DiffersExplained), of(s.count(Verdict::DiffersExplained), claims),
       "ours fails the check, and the claim says by how much and why (a misprint, a reading of the print, a grid); "
       "listed under “Not reproduced”"},
      {"not reproduced", css_class(Verdict::NotReproduced), of(s.count(Verdict::NotReproduced), claims),
       "ours fails the check and nothing explains it"},
      {"not computed", css_class(Verdict::NotComputed), of(s.count(Verdict::NotComputed), claims),
       "the dataset the claim reads is not built, or its field is empty"},
      {"consistency checks", "consistency", of(s.count(Verdict::Reproduced, c), s.total(c)) + " hold",
       "statements that hold by construction (a value computed from the printed one, an identity of the model): "
       "they show the machinery is sound and are not counted as reproductions"},
      {"beyond the paper", "beyond",
       of(extras(Verdict::Reproduced), extras_n) + " hold" +
           (extras(Verdict::NotComputed) ? ", " + std::to_string(extras(Verdict::NotComputed)) + " not computed" : ""),
       "our own statements from the studies of paper/extra, checked against our own computations: not claims of the "
       "paper, and counted apart"},
  };
  return out;
}

// The paragraph under the totals, in words a reader takes in at once.
std::string summary_text(const ReportSummary& s) {
  const ClaimKind c = ClaimKind::Consistency;
  std::ostringstream os;
  os << "Of the paper's " << s.total(ClaimKind::Reproduction) << " checkable statements, " << s.count(Verdict::Reproduced)
     << " are reproduced from source and " << s.count(Verdict::DiffersExplained)
     << " differ from the print for a reason each one states";
  if (s.count(Verdict::NotReproduced)) os << "; " << s.count(Verdict::NotReproduced) << " differ without one";
  if (s.count(Verdict::NotComputed)) os << "; " << s.count(Verdict::NotComputed) << " are not computed yet (make figures)";
  os << ". " << s.count(Verdict::Reproduced, c) << " of " << s.total(c)
     << " consistency checks hold; they are not counted as reproductions. ";
  const auto extras = [&](Verdict v) {
    return std::count_if(s.extras.begin(), s.extras.end(), [v](const auto& r) { return r.verdict == v; });
  };
  if (extras(Verdict::NotComputed) < static_cast<long>(s.extras.size()))
    os << "Beyond the paper, " << extras(Verdict::Reproduced) << " of our own " << s.extras.size() << " results hold. ";
  else
    os << "The studies beyond the paper are not built yet (make extras). ";
  os << "Each figure below carries the worst verdict among its claims, and each caption links the spec, the code and "
        "the commands that recompute it.";
  return os.str();
}

}  // namespace

int FigureBadge::claims() const {
  int n = 0;
  for (const auto& [label, k] : counts) n += k;
  return n;
}

std::string FigureBadge::text() const {
  if (counts.empty()) return "no claims";
  // The labels are singular ("1 differs (explained)"); more than one takes the plural verb.
  static const std::map<std::string, std::string> plural{{"differs (explained)", "differ (explained)"},
                                                         {"check holds", "checks hold"}, {"check fails", "checks fail"},
                                                         {"holds", "hold"}, {"fails", "fail"}};
  std::string t;
  for (const auto& [label, k] : counts) {
    const auto p = plural.find(label);
    t += (t.empty() ? "" : " · ") + std::to_string(k) + " " + (k != 1 && p != plural.end() ? p->second : label);
  }
  return t;
}

FigureBadge figure_badge(const std::string& id, const std::vector<ClaimResult>& results, bool extra) {
  FigureBadge b;
  // Best first, reproductions before checks; every failing check or result under one rank, as
  // they share one label.
  std::map<std::tuple<int, bool, std::string>, int> n;
  for (const auto& r : results) {
    if (r.claim.dataset != id) continue;
    b.worst = std::max(b.worst, r.verdict);
    const bool holds_or_fails = extra || r.claim.kind == ClaimKind::Consistency;
    const int rank = holds_or_fails && r.verdict != Verdict::Reproduced && r.verdict != Verdict::NotComputed
                         ? static_cast<int>(Verdict::NotReproduced)
                         : static_cast<int>(r.verdict);
    ++n[{rank, !extra && r.claim.kind == ClaimKind::Consistency, badge_label(r, extra)}];
  }
  for (const auto& [key, k] : n) b.counts.emplace_back(std::get<2>(key), k);
  return b;
}

ReportSummary write_report(const ReportInputs& in) {
  ReportSummary sum;
  const ClaimsFile file = load_claims_file(in.claims);
  for (const Claim& c : file.claims) sum.results.push_back(evaluate(c, in.data_dir));
  std::vector<TableView> tables;
  for (const ReportTable& t : file.tables) tables.push_back(table_view(t, in.data_dir));

  const std::vector<FigureEntry> figs = load_figures(in.specs_dir, in);
  for (const auto& f : figs)
    if (!f.present) sum.missing_figures.push_back(f.id);

  const ClaimsFile extra_file = load_claims_dir(in.extra_claims_dir);
  for (const Claim& c : extra_file.claims) sum.extras.push_back(evaluate(c, in.data_dir));
  std::vector<TableView> extra_tables;
  for (const ReportTable& t : extra_file.tables) extra_tables.push_back(table_view(t, in.data_dir));
  const std::vector<FigureEntry> extra_figs = load_figures(in.extra_specs_dir, in);
  const bool extras_built = std::any_of(extra_figs.begin(), extra_figs.end(),
                                        [](const auto& f) { return f.present && f.target == "extras"; });
  for (const auto& f : extra_figs)
    if (extras_built && f.target == "extras" && !f.present) sum.missing_extras.push_back(f.id);

  utsname un{};
  uname(&un);
  const nlohmann::json prov = io::provenance();
  const std::string totals = sum.totals();
  auto of_kind = [&](ClaimKind k) {
    std::vector<const ClaimResult*> v;
    for (const auto& r : sum.results)
      if (r.claim.kind == k) v.push_back(&r);
    return v;
  };
  std::vector<const ClaimResult*> short_of;
  for (const auto& r : sum.results)
    if (shortfall(r)) short_of.push_back(&r);

  const std::vector<Category> cats = categories(sum);
  const std::string summary = summary_text(sum);
  std::vector<FigureEntry> extras_shown;
  for (const auto& f : extra_figs)
    if (f.present || f.target == "extras") extras_shown.push_back(f);
  std::vector<const ClaimResult*> extra_rows;
  for (const auto& r : sum.extras) extra_rows.push_back(&r);
  std::map<std::string, FigureBadge> badges;
  for (const auto& f : figs) badges[f.id] = figure_badge(f.id, sum.results);
  for (const auto& f : extras_shown) badges[f.id] = figure_badge(f.id, sum.extras, true);
  // The page's sections in order, for the contents of both the page and the Markdown.
  struct Section {
    std::string id, title;
  };
  std::vector<Section> contents{{"glance", "Every figure at a glance"}, {"claims", "Claims"}};
  if (!short_of.empty()) contents.push_back({"not-reproduced", "Not reproduced"});
  contents.push_back({"consistency", "Consistency checks"});
  const std::size_t readings_at = contents.size();  // the readings' tables, one entry of their own
  std::vector<Section> readings;
  for (const TableView& t : tables) readings.push_back({"table-" + t.id, t.title});
  for (const Section& s : std::initializer_list<Section>{{"figures", "Figures"},
                                                         {"beyond", "Beyond the paper"},
                                                         {"videos", "Videos"},
                                                         {"misprints", "Misprints and how we read them"},
                                                         {"assumptions", "Parameters assumed where the paper is silent"},
                                                         {"provenance", "Provenance"}})
    contents.push_back(s);
  std::vector<const VideoEntry*> videos;
  for (const VideoEntry& v : kVideos)
    if (fs::exists(fs::path(in.out_dir) / (std::string(v.name) + ".mp4"))) videos.push_back(&v);
  // Where a figure comes from and how to make it again: its spec, its two stages' sources, and
  // the two commands `make figures` (or `make extras`) runs for it, from the repository root.
  struct Origin {
    std::string spec_link, spec_path, data_cmd, render_cmd;
    std::vector<std::pair<std::string, std::string>> code;  // (link, path), compute then render
  };
  auto origin = [&](const FigureEntry& f) {
    Origin o;
    o.spec_link = link_from(f.spec, in.out_dir);
    o.spec_path = link_from(f.spec, in.source_root);
    const std::string ci = f.ci ? " --ci" : "";
    o.data_cmd = "kneewalk figure-data " + f.id + " --spec " + o.spec_path + ci + " --out figures/data";
    o.render_cmd = "kneewalk figure-render " + f.id + " --spec " + o.spec_path + ci + " --data figures/data --out figures/" + f.id;
    // Once installed there is no source tree: the paths are shown, not linked.
    if (const FigureContract* contract = find_figure_contract(f.id))
      for (const std::string& file : {contract->compute_source, contract->render_source}) {
        const fs::path at = fs::path(in.source_root) / file;
        o.code.emplace_back(fs::exists(at) ? link_from(at, in.out_dir) : "", file);
      }
    return o;
  };

  // ---- HTML ----
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       "<title>kneewalk — reproduction report</title>\n<style>\n"
       "body{font-family:'DejaVu Sans',sans-serif;max-width:60rem;margin:0 auto;padding:1rem;line-height:1.45;color:#222}\n"
       "img{max-width:100%;height:auto;border:1px solid #ddd;background:#fff}\n"
       "figure{margin:1.5rem 0}figcaption{font-size:.9rem;color:#444}\n"
       ".origin{font-size:.8rem;margin:.3rem 0 0}code{font-size:.85rem;overflow-wrap:anywhere}\n"
       // Numbers and tolerances (whose bases name JSON pointers) break anywhere, so no table is
       // wider than the page for want of a break; headers, ids (at their hyphens) and the prose
       // columns (where, claim, printed) only between words. The verdict comes first and stays put (sticky) while a
       // table too wide for a phone scrolls inside its container: it is in view at any width.
       ".table-wrap{overflow-x:auto}table{border-collapse:collapse;font-size:.85rem;width:100%}\n"
       "th,td{border:1px solid #ccc;padding:.3rem .4rem;vertical-align:top;text-align:left;overflow-wrap:anywhere}\n"
       "th{overflow-wrap:normal}.claims-wrap td:nth-child(n+2):nth-child(-n+5){overflow-wrap:break-word}\n"
       "th.verdict,td.verdict{position:sticky;left:0;z-index:1;background:#fff;min-width:6.5rem;overflow-wrap:normal}\n"
       "@media (max-width:44rem){.claims-wrap table{min-width:46rem}}\n"
       ".reproduced :is(.verdict,.category),.badge.reproduced{background:#d8f5d8}\n"
       ".differs-explained :is(.verdict,.category),.badge.differs-explained{background:#fff2c2}\n"
       ".not-reproduced :is(.verdict,.category),.badge.not-reproduced{background:#f8d0d0}\n"
       ".not-computed :is(.verdict,.category),.badge.not-computed{background:#eee}\n"

       "h1{font-size:1.6rem;line-height:1.25}@media (max-width:44rem){h1{font-size:1.25rem}}\n"
       ".contents{display:flex;flex-wrap:wrap;gap:.1rem 1.4rem;list-style:none;padding:0;font-size:.9rem;margin:.3rem 0 1rem}\n"
       ".contents .readings{flex-basis:100%;font-size:.8rem}\n"
       ".categories td{overflow-wrap:normal}\n"
       ".thumbs{display:grid;grid-template-columns:repeat(auto-fill,minmax(8rem,1fr));gap:.6rem;margin:1rem 0}\n"
       ".thumbs a{display:block;text-decoration:none;color:#222;font-size:.75rem;text-align:center}\n"
       ".thumbs img{width:100%;height:5rem;object-fit:contain}\n"
       ".badge{display:block;margin-top:.2rem;padding:.1rem .2rem;border-radius:.2rem;font-size:.7rem}\n"
       ".badge.none{background:#f4f4f4;color:#666}\n"
       // Two videos side by side where the page is wide enough, one above the other on a phone.
       ".videos{display:grid;grid-template-columns:repeat(auto-fill,minmax(22rem,1fr));gap:0 1rem}\n"
       ".videos figure{margin:.5rem 0}video{width:100%;height:auto;background:#000}\n"
       ".video-missing{padding:1rem;background:#f4f4f4}\n</style>\n"
       // Test hooks only; the page needs no script to work. Each image's decoded width; the layout
       // the browser test checks (page height, where the verdict columns, the totals and the first
       // video are); and, only when the test asks (#play-videos), each video loaded and played.
       "<script>addEventListener('load',()=>{for(const i of document.images)i.dataset.loaded=i.naturalWidth;\n"
       "const d=document.body.dataset,v=[...document.querySelectorAll('th.verdict')].map(e=>e.getBoundingClientRect()),"
       "top=s=>{const e=document.querySelector(s);return e?Math.round(e.getBoundingClientRect().top+scrollY):-1};\n"
       "d.viewport=innerWidth;d.height=document.documentElement.scrollHeight;"
       "d.verdictLeft=Math.round(Math.min(...v.map(r=>r.left)));d.verdictRight=Math.round(Math.max(...v.map(r=>r.right)));"
       "d.verdictColumns=v.length;d.totalsTop=top('.totals');d.firstVideoTop=top('.video-entry');"
       "d.overflow=document.documentElement.scrollWidth>innerWidth?1:0});\n"
       "addEventListener('DOMContentLoaded',()=>{if(location.hash!=='#play-videos')return;"
       "for(const v of document.querySelectorAll('video')){"
       "v.addEventListener('loadeddata',()=>{v.dataset.loaded=v.videoWidth;v.play().catch(e=>v.dataset.error=e.name)});"
       "v.addEventListener('timeupdate',()=>{if(v.currentTime>0)v.dataset.played=1});"
       "v.addEventListener('error',()=>v.dataset.error='load');v.load()}})</script>\n"
       "</head><body>\n<h1>Biped gait generation based on parametric excitation by knee-joint actuation — reproduction</h1>\n"
       "<p>Harata, Asano, Luo, Taji, Uno (<i>Robotica</i>). Every figure and number below was recomputed from source by "
       "<code>make figures</code>.</p>\n";
  // The first screen: the verdict in numbers and in words, the contents, every figure at a glance.
  h << "<section id=\"verdict\" aria-label=\"Verdict\">\n<div class=\"table-wrap\"><table class=\"categories\"><thead><tr>"
       "<th>category</th><th>claims</th><th>what it means</th></tr></thead><tbody>\n";
  for (const Category& c : cats)
    h << "<tr class=\"" << c.css << "\"><td class=\"category\"><b>" << html_escape(c.name) << "</b></td><td>"
      << html_escape(c.count) << "</td><td>" << html_escape(c.meaning) << "</td></tr>\n";
  h << "</tbody></table></div>\n<p class=\"summary\">" << html_escape(summary) << "</p>\n<p class=\"totals\"><small>"
    << html_escape(totals) << "; " << html_escape(sum.extras_totals()) << "</small></p>\n</section>\n";
  h << "<nav aria-label=\"Contents\"><h2 id=\"contents\">Contents</h2><ol class=\"contents\">\n";
  for (std::size_t i = 0; i < contents.size(); ++i) {
    if (i == readings_at && !readings.empty()) {
      h << "<li class=\"readings\">Readings of the print:";
      for (const Section& r : readings) h << " <a href=\"#" << html_escape(r.id) << "\">" << html_escape(r.title) << "</a>;";
      h << "</li>\n";
    }
    h << "<li><a href=\"#" << html_escape(contents[i].id) << "\">" << html_escape(contents[i].title) << "</a></li>\n";
  }
  h << "</ol></nav>\n<h2 id=\"glance\">Every figure at a glance</h2>\n";
  auto html_thumbs = [&](const std::vector<FigureEntry>& entries, const char* label) {
    h << "<nav class=\"thumbs\" aria-label=\"" << label << "\">\n";
    for (const auto& f : entries) {
      const FigureBadge& b = badges.at(f.id);
      h << "<a href=\"#" << f.id << "\">";
      if (f.present) h << "<img src=\"" << f.id << ".png\" alt=\"" << html_escape(f.alt) << "\" loading=\"lazy\">";
      h << html_escape(f.id) << ". " << html_escape(f.title) << "<span class=\"badge "
        << (b.counts.empty() ? "none" : css_class(b.worst)) << "\">" << html_escape(b.text()) << "</span></a>\n";
    }
    h << "</nav>\n";
  };
  html_thumbs(figs, "Figures");
  if (!extras_shown.empty()) {
    h << "<p>Beyond the paper (our own studies, counted apart):</p>\n";
    html_thumbs(extras_shown, "Studies beyond the paper");
  }
  auto html_claims = [&](const std::vector<const ClaimResult*>& rows, bool with_id, bool extra = false) {
    h << "<div class=\"table-wrap claims-wrap\"><table><thead><tr><th class=\"verdict\">verdict</th><th>id</th><th>where</th><th>"
      << (extra ? "result" : "claim") << "</th><th>" << (extra ? "expected" : "printed") << "</th><th>ours</th>"
         "<th>difference</th><th>tolerance</th></tr></thead><tbody>\n";
    for (const ClaimResult* r : rows) {
      h << "<tr class=\"claim " << css_class(r->verdict) << "\"";
      if (with_id) h << " id=\"claim-" << html_escape(r->claim.id) << "\"";
      h << "><td class=\"verdict\">" << html_escape(verdict_text(*r, extra))
        << (r->claim.explanation.empty() ? "" : "<br><small>" + html_escape(r->claim.explanation) + "</small>") << "</td><td>"
        << html_escape(r->claim.id) << "</td><td>" << html_escape(r->claim.where) << "</td><td>"
        << html_escape(r->claim.claim) << "</td><td>" << html_escape(r->claim.printed) << "</td><td>"
        << html_escape(ours_text(*r)) << "</td><td>" << html_escape(difference_text(*r)) << "</td><td>"
        << html_escape(tolerance_text(r->claim)) << "</td></tr>\n";
    }
    h << "</tbody></table></div>\n";
  };
  h << "<h2 id=\"claims\">Claims</h2>\n";
  html_claims(of_kind(ClaimKind::Reproduction), true);
  if (!short_of.empty()) {
    h << "<h2 id=\"not-reproduced\">Not reproduced</h2>\n<p>Every claim above whose verdict is not “reproduced”, "
         "with what we found instead.</p>\n<ul>\n";
    for (const ClaimResult* r : short_of)
      h << "<li><a href=\"#claim-" << html_escape(r->claim.id) << "\">" << html_escape(r->claim.id) << "</a> ("
        << html_escape(r->claim.where) << ", " << html_escape(to_string(r->verdict)) << "): printed "
        << html_escape(r->claim.printed) << ", ours " << html_escape(ours_text(*r)) << ". "
        << html_escape(r->claim.explanation) << "</li>\n";
    h << "</ul>\n";
  }
  h << "<h2 id=\"consistency\">Consistency checks</h2>\n<p>These hold by construction (a value computed from "
       "the printed one, an identity of the model); they show the machinery is sound and are not counted as "
       "reproductions.</p>\n";
  html_claims(of_kind(ClaimKind::Consistency), true);
  auto html_tables = [&](const std::vector<TableView>& views, const char* level) {
    for (const TableView& t : views) {
      h << "<" << level << " id=\"table-" << html_escape(t.id) << "\">" << html_escape(t.title) << "</" << level << ">\n";
      if (!t.note.empty()) h << "<p>" << html_escape(t.note) << "</p>\n";
      if (!t.computed) {
        h << "<p><b>not computed</b></p>\n";
        continue;
      }
      h << "<div class=\"table-wrap\"><table><thead><tr>";
      for (const auto& x : t.headers) h << "<th>" << html_escape(x) << "</th>";
      h << "</tr></thead><tbody>\n";
      for (const auto& row : t.rows) {
        h << "<tr>";
        for (const auto& x : row) h << "<td>" << html_escape(x) << "</td>";
        h << "</tr>\n";
      }
      h << "</tbody></table></div>\n";
    }
  };
  html_tables(tables, "h2");
  auto html_figures = [&](const std::vector<FigureEntry>& entries) {
    for (const auto& f : entries) {
      h << "<figure id=\"" << f.id << "\">";
      if (f.present)
        h << "<img src=\"" << f.id << ".png\" alt=\"" << html_escape(f.alt) << "\" loading=\"lazy\">";
      else
        h << "<p><b>missing</b></p>";
      const Origin o = origin(f);
      h << "<figcaption><b>" << html_escape(f.id) << ". " << html_escape(f.title) << ".</b> " << caption_html(f.caption)
        << (f.ci ? " <i>(computed at CI resolution)</i>" : "") << " <a href=\"" << f.id << ".pdf\">PDF</a> · <a href=\""
        << f.id << ".svg\">SVG</a> · <a href=\"data/" << f.id << ".csv\">data</a> · <span class=\"badge-text\">"
        << html_escape(badges.at(f.id).text()) << "</span>\n<p class=\"origin\">Spec <a class=\"src\" href=\""
        << html_escape(o.spec_link) << "\">" << html_escape(o.spec_path) << "</a>";
      for (std::size_t i = 0; i < o.code.size(); ++i) {
        const auto& [href, path] = o.code[i];
        h << (i ? ", " : "; code ");
        if (href.empty())
          h << "<code>" << html_escape(path) << "</code>";
        else
          h << "<a class=\"src\" href=\"" << html_escape(href) << "\">" << html_escape(path) << "</a>";
        h << (i ? " (render)" : " (compute)");
      }
      h << "; recompute: <code>" << html_escape(o.data_cmd) << "</code> then <code>" << html_escape(o.render_cmd)
        << "</code></p></figcaption></figure>\n";
    }
  };
  h << "<h2 id=\"figures\">Figures</h2>\n";
  html_figures(figs);
  // Beyond the paper: our own studies, apart from the paper's claims.
  h << "<h2 id=\"beyond\">Beyond the paper</h2>\n<p>Studies the paper does not make, computed from the specs in "
       "<code>paper/extra/</code> by <code>make extras</code> through the same pipeline. Their results are our own "
       "statements checked against our own computations: they are not claims of the paper and are not counted with "
       "them.</p>\n<p class=\"extras-totals\">" << html_escape(sum.extras_totals()) << "</p>\n";
  if (!extras_built)
    h << "<p class=\"extras-missing\">Not built yet: <code>make extras</code> computes them, then "
         "<code>kneewalk report</code> shows them here.</p>\n";
  h << "<h3 id=\"beyond-results\">Results</h3>\n";
  html_claims(extra_rows, true, true);
  html_tables(extra_tables, "h3");
  html_figures(extras_shown);
  // The videos after the figures and played on a click: none loads until then.
  h << "<h2 id=\"videos\">Videos</h2>\n<p>Each plays on a click; <code>make videos</code> makes them (figures/*.mp4).</p>\n"
       "<div class=\"videos\">\n";
  for (const VideoEntry& v : kVideos) {
    const std::string mp4 = std::string(v.name) + ".mp4", poster = std::string(v.name) + ".poster.png";
    h << "<figure class=\"video-entry\" id=\"video-" << v.name << "\">";
    if (std::find(videos.begin(), videos.end(), &v) == videos.end()) {
      h << "<div class=\"video-missing\">not built — <code>make videos</code></div><figcaption>" << html_escape(v.title)
        << "</figcaption></figure>\n";
      continue;
    }
    h << "<video controls muted playsinline preload=\"none\"";
    if (fs::exists(fs::path(in.out_dir) / poster)) h << " poster=\"" << poster << "\"";
    h << " aria-label=\"" << html_escape(v.title) << "\"><source src=\"" << mp4 << "\" type=\"video/mp4\">"
      << "<a href=\"" << mp4 << "\">" << mp4 << "</a></video><figcaption>" << html_escape(v.title) << " (<a href=\""
      << mp4 << "\">MP4</a>)</figcaption></figure>\n";
  }
  h << "</div>\n<h2 id=\"misprints\">Misprints and how we read them</h2>\n<ul>\n";
  for (const char* m : kMisprints) h << "<li>" << html_escape(m) << "</li>\n";
  h << "</ul>\n<h2 id=\"assumptions\">Parameters assumed where the paper is silent</h2>\n<ul>\n";
  for (const auto& f : figs)
    if (!f.assumed.empty()) h << "<li><b>" << f.id << "</b>: " << html_escape(f.assumed) << "</li>\n";
  h << "</ul>\n<h2 id=\"provenance\">Provenance</h2>\n<ul>\n<li>commit " << html_escape(prov["commit"].get<std::string>())
    << "</li>\n<li>" << html_escape(prov["compiler"].get<std::string>()) << ", Eigen " << html_escape(prov["eigen"].get<std::string>())
    << ", Boost " << html_escape(prov["boost"].get<std::string>()) << "</li>\n<li>machine: " << html_escape(un.sysname) << " "
    << html_escape(un.release) << " " << html_escape(un.machine) << "</li>\n</ul>\n<div class=\"table-wrap\"><table><thead><tr><th>figure</th>"
       "<th>compute</th><th>render</th></tr></thead><tbody>\n";
  for (const auto* list : std::initializer_list<const std::vector<FigureEntry>*>{&figs, &extras_shown})
    for (const auto& f : *list)
      h << "<tr><td>" << f.id << "</td><td>" << seconds(f.data_s) << "</td><td>" << seconds(f.render_s) << "</td></tr>\n";
  h << "</tbody></table></div>\n</body></html>\n";
  io::write_file_atomic(in.out_dir + "/index.html", h.str());

  // ---- Markdown twin, in the page's order ----
  std::ostringstream m;
  // Explicit anchors, so the contents link alike on every Markdown renderer.
  auto md_heading = [&](const char* level, const std::string& id, const std::string& title) {
    m << "<a id=\"" << id << "\"></a>\n\n" << level << " " << title << "\n\n";
  };
  auto md_claims = [&](const std::vector<const ClaimResult*>& rows, bool extra = false) {
    m << "| verdict | id | where | " << (extra ? "result | expected |" : "claim | printed |")
      << " ours | difference | tolerance |\n|---|---|---|---|---|---|---|---|\n";
    for (const ClaimResult* r : rows)
      m << "| " << verdict_text(*r, extra) << (r->claim.explanation.empty() ? "" : ": " + md_escape(r->claim.explanation))
        << " | " << md_escape(r->claim.id) << " | " << md_escape(r->claim.where) << " | " << md_escape(r->claim.claim) << " | "
        << md_escape(r->claim.printed) << " | " << md_escape(ours_text(*r)) << " | " << md_escape(difference_text(*r)) << " | "
        << md_escape(tolerance_text(r->claim)) << " |\n";
  };
  m << "# Reproduction report\n\n| category | claims | what it means |\n|---|---|---|\n";
  for (const Category& c : cats) m << "| **" << c.name << "** | " << c.count << " | " << md_escape(c.meaning) << " |\n";
  m << "\n" << summary << "\n\n" << totals << "; " << sum.extras_totals() << "\n\n## Contents\n\n";
  for (std::size_t i = 0; i < contents.size(); ++i) {
    if (i == readings_at && !readings.empty()) {
      m << "- Readings of the print:\n";
      for (const Section& r : readings) m << "  - [" << r.title << "](#" << r.id << ")\n";
    }
    m << "- [" << contents[i].title << "](#" << contents[i].id << ")\n";
  }
  m << "\n";
  md_heading("##", "glance", "Every figure at a glance");
  for (const auto* list : std::initializer_list<const std::vector<FigureEntry>*>{&figs, &extras_shown})
    for (const auto& f : *list) m << "- [" << f.id << ". " << f.title << "](#" << f.id << "): " << badges.at(f.id).text() << "\n";
  m << "\n";
  md_heading("##", "claims", "Claims");
  md_claims(of_kind(ClaimKind::Reproduction));
  if (!short_of.empty()) {
    m << "\n";
    md_heading("##", "not-reproduced", "Not reproduced");
    for (const ClaimResult* r : short_of)
      m << "- **" << r->claim.id << "** (" << r->claim.where << ", " << to_string(r->verdict) << "): printed "
        << r->claim.printed << ", ours " << ours_text(*r) << ". " << r->claim.explanation << "\n";
  }
  m << "\n";
  md_heading("##", "consistency", "Consistency checks");
  m << "These hold by construction and are not counted as reproductions.\n\n";
  md_claims(of_kind(ClaimKind::Consistency));
  auto md_tables = [&](const std::vector<TableView>& views, const char* level) {
    for (const TableView& t : views) {
      m << "\n";
      md_heading(level, "table-" + t.id, t.title);
      m << (t.note.empty() ? "" : t.note + "\n\n");
      if (!t.computed) {
        m << "**not computed**\n";
        continue;
      }
      m << "|";
      for (const auto& x : t.headers) m << " " << md_escape(x) << " |";
      m << "\n|";
      for (std::size_t i = 0; i < t.headers.size(); ++i) m << "---|";
      m << "\n";
      for (const auto& row : t.rows) {
        m << "|";
        for (const auto& x : row) m << " " << md_escape(x) << " |";
        m << "\n";
      }
    }
  };
  md_tables(tables, "##");
  auto md_figures = [&](const std::vector<FigureEntry>& entries, const char* level) {
    for (const auto& f : entries) {
      const Origin o = origin(f);
      md_heading(level, f.id, f.id + ". " + f.title);
      m << (f.present ? "![" + md_escape(f.alt) + "](" + f.id + ".png)\n\n" : "**missing**\n\n") << f.caption
        << (f.ci ? " *(computed at CI resolution)*" : "") << "\n\n" << badges.at(f.id).text() << ". Spec [" << o.spec_path
        << "](" << o.spec_link << ")";
      for (std::size_t i = 0; i < o.code.size(); ++i) {
        const auto& [href, path] = o.code[i];
        m << (i ? ", " : "; code ") << (href.empty() ? "`" + path + "`" : "[" + path + "](" + href + ")")
          << (i ? " (render)" : " (compute)");
      }
      m << "; recompute: `" << o.data_cmd << "` then `" << o.render_cmd << "`\n\n";
    }
  };
  m << "\n";
  md_heading("##", "figures", "Figures");
  md_figures(figs, "###");
  md_heading("##", "beyond", "Beyond the paper");
  m << "Studies the paper does not make, computed from the specs in `paper/extra/` by `make extras`. "
       "Their results are our own statements checked against our own computations, not claims of the paper, and are "
       "counted apart.\n\n" << sum.extras_totals() << "\n\n";
  if (!extras_built) m << "Not built yet: `make extras` computes them.\n\n";
  m << "### Results\n\n";
  md_claims(extra_rows, true);
  md_tables(extra_tables, "###");
  m << "\n";
  md_figures(extras_shown, "###");
  md_heading("##", "videos", "Videos");
  for (const VideoEntry& v : kVideos) {
    if (std::find(videos.begin(), videos.end(), &v) == videos.end())
      m << "- " << v.title << ": not built — `make videos`\n";
    else
      m << "- [" << v.title << "](" << v.name << ".mp4)\n";
  }
  m << "\n";
  md_heading("##", "misprints", "Misprints and how we read them");
  for (const char* x : kMisprints) m << "- " << x << "\n";
  m << "\n";
  md_heading("##", "assumptions", "Parameters assumed where the paper is silent");
  for (const auto& f : figs)
    if (!f.assumed.empty()) m << "- **" << f.id << "**: " << f.assumed << "\n";
  m << "\n";
  md_heading("##", "provenance", "Provenance");
  m << "- commit " << prov["commit"].get<std::string>() << "\n- " << prov["compiler"].get<std::string>()
    << ", Eigen " << prov["eigen"].get<std::string>() << ", Boost " << prov["boost"].get<std::string>() << "\n- machine: "
    << un.sysname << " " << un.release << " " << un.machine << "\n";
  io::write_file_atomic(in.out_dir + "/REPORT.md", m.str());
  return sum;
}

}  // namespace kneewalk::figures
