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
#include "report/document.hpp"

namespace kneewalk::figures {

namespace fs = std::filesystem;

int ReportSummary::count(Verdict v, ClaimKind k) const {
  return static_cast<int>(std::count_if(results.begin(), results.end(),
                                        [&](const auto& r) { return r.verdict == v && r.claim.kind == k; }));
}

int ReportSummary::total(ClaimKind k) const {
  return static_cast<int>(
      std::count_if(results.begin(), results.end(), [k](const auto& r) { return r.claim.kind == k; }));
}

std::string ReportSummary::totals() const {
  const ClaimKind c = ClaimKind::Consistency;
  std::ostringstream os;
  os << count(Verdict::Reproduced) << " reproduced, " << count(Verdict::DiffersExplained) << " differ (explained), "
     << count(Verdict::NotReproduced) << " not reproduced, " << count(Verdict::NotComputed) << " not computed, of "
     << total(ClaimKind::Reproduction)
     << " claims; consistency checks (not counted as reproductions): " << count(Verdict::Reproduced, c) << " hold, "
     << total(c) - count(Verdict::Reproduced, c) - count(Verdict::NotComputed, c) << " fail, "
     << count(Verdict::NotComputed, c) << " not computed, of " << total(c);
  return os.str();
}

std::string ReportSummary::extras_totals() const {
  const auto n = [&](Verdict v) {
    return std::count_if(extras.begin(), extras.end(), [v](const auto& r) { return r.verdict == v; });
  };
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
  const bool extras_built =
      std::any_of(extras.begin(), extras.end(), [](const auto& r) { return r.verdict != Verdict::NotComputed; });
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
      FigureEntry f{s.id(),
                    s.text("title"),
                    s.text("caption"),
                    s.text("assumed"),
                    s.text("alt", s.text("title")),
                    s.text("target", "extras"),
                    e.path()};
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
    {"dfc_uncontrolled",
     "Beyond the flip (A_m = 1.35 rad, scuffing ignored) without control: the walker settles on period 2"},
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
  if (r.verdict == Verdict::NotComputed || (!extra && r.claim.kind == ClaimKind::Reproduction))
    return to_string(r.verdict);
  return r.verdict == Verdict::Reproduced ? "holds" : "fails";
}

bool shortfall(const ClaimResult& r) {
  return r.claim.kind == ClaimKind::Reproduction && r.verdict != Verdict::Reproduced;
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
    return static_cast<int>(
        std::count_if(s.extras.begin(), s.extras.end(), [v](const auto& r) { return r.verdict == v; }));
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
  os << "Of the paper's " << s.total(ClaimKind::Reproduction) << " checkable statements, "
     << s.count(Verdict::Reproduced) << " are reproduced from source and " << s.count(Verdict::DiffersExplained)
     << " differ from the print for a reason each one states";
  if (s.count(Verdict::NotReproduced)) os << "; " << s.count(Verdict::NotReproduced) << " differ without one";
  if (s.count(Verdict::NotComputed))
    os << "; " << s.count(Verdict::NotComputed) << " are not computed yet (make figures)";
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
                                                         {"check holds", "checks hold"},
                                                         {"check fails", "checks fail"},
                                                         {"holds", "hold"},
                                                         {"fails", "fail"}};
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
  for (const Section& s :
       std::initializer_list<Section>{{"figures", "Figures"},
                                      {"beyond", "Beyond the paper"},
                                      {"videos", "Videos"},
                                      {"misprints", "Misprints and how we read them"},
                                      {"assumptions", "Parameters assumed where the paper is silent"},
                                      {"provenance", "Provenance"}})
    contents.push_back(s);
  // ---- The document, written as the page and as its Markdown twin ----
  namespace d = report_doc;
  d::Document doc{"Biped gait generation based on parametric excitation by knee-joint actuation — reproduction", {}};
  auto add = [&](d::Block b) { doc.blocks.push_back(std::move(b)); };
  auto para = [&](d::Inline content, std::string css = "") { add(d::Paragraph{std::move(content), std::move(css)}); };
  auto heading = [&](int level, std::string id, std::string title) {
    add(d::Heading{level, std::move(id), std::move(title)});
  };
  auto cells = [](std::initializer_list<std::string> texts) {
    std::vector<d::Cell> out;
    for (const std::string& t : texts) out.push_back({{d::text(t)}, ""});
    return out;
  };
  para({d::text("Harata, Asano, Luo, Taji, Uno ("), d::italic("Robotica"),
        d::text("). Every figure and number below was recomputed from source by "), d::code("make figures"),
        d::text(".")});
  // The first screen: the verdict in numbers and in words, the contents, every figure at a glance.
  add(d::LandmarkBegin{"verdict", "Verdict"});
  {
    d::Table t{cells({"category", "claims", "what it means"}), {}, "categories", "table-wrap"};
    for (const Category& c : cats)
      t.rows.push_back(
          {{{{d::bold(c.name)}, "category"}, {{d::text(c.count)}, ""}, {{d::text(c.meaning)}, ""}}, c.css, ""});
    add(std::move(t));
  }
  para({d::text(summary)}, "summary");
  para({d::small(totals + "; " + sum.extras_totals())}, "totals");
  add(d::LandmarkEnd{});
  {
    d::Contents c;
    for (const Section& s : contents) c.sections.push_back({s.id, s.title});
    c.readings_at = readings_at;
    c.readings_label = "Readings of the print";
    for (const Section& r : readings) c.readings.push_back({r.id, r.title});
    add(std::move(c));
  }
  heading(2, "glance", "Every figure at a glance");
  auto thumbs = [&](const std::vector<FigureEntry>& entries, const char* label) {
    d::Thumbs t{label, {}};
    for (const auto& f : entries) {
      const FigureBadge& b = badges.at(f.id);
      t.entries.push_back({f.id, f.title, f.alt, b.text(), b.counts.empty() ? "none" : css_class(b.worst), f.present});
    }
    add(std::move(t));
  };
  thumbs(figs, "Figures");
  if (!extras_shown.empty()) {
    para({d::text("Beyond the paper (our own studies, counted apart):")});
    thumbs(extras_shown, "Studies beyond the paper");
  }
  auto claims_table = [&](const std::vector<const ClaimResult*>& rows, bool with_id, bool extra = false) {
    d::Table t{cells({"verdict", "id", "where", extra ? "result" : "claim", extra ? "expected" : "printed", "ours",
                      "difference", "tolerance"}),
               {},
               "",
               "table-wrap claims-wrap"};
    t.header[0].css = "verdict";
    for (const ClaimResult* r : rows) {
      d::Inline verdict{d::text(verdict_text(*r, extra))};
      if (!r->explanation.empty()) verdict.push_back(d::note(r->explanation));
      d::Row row{cells({"", r->claim.id, r->claim.where, r->claim.claim, r->claim.printed, ours_text(*r),
                        difference_text(*r), tolerance_text(r->claim)}),
                 "claim " + css_class(r->verdict), with_id ? "claim-" + r->claim.id : ""};
      row.cells[0] = {verdict, "verdict"};
      t.rows.push_back(std::move(row));
    }
    add(std::move(t));
  };
  heading(2, "claims", "Claims");
  claims_table(of_kind(ClaimKind::Reproduction), true);
  if (!short_of.empty()) {
    heading(2, "not-reproduced", "Not reproduced");
    para({d::text("Every claim above whose verdict is not “reproduced”, with what we found instead.")});
    d::List l;
    for (const ClaimResult* r : short_of)
      l.items.push_back({d::link(r->claim.id, "#claim-" + r->claim.id),
                         d::text(" (" + r->claim.where + ", " + to_string(r->verdict) + "): printed " +
                                 r->claim.printed + ", ours " + ours_text(*r) + ". " + r->explanation)});
    add(std::move(l));
  }
  heading(2, "consistency", "Consistency checks");
  para(
      {d::text("These hold by construction (a value computed from the printed one, an identity of the model); they "
               "show the machinery is sound and are not counted as reproductions.")});
  claims_table(of_kind(ClaimKind::Consistency), true);
  auto reading_tables = [&](const std::vector<TableView>& views, int level) {
    for (const TableView& v : views) {
      heading(level, "table-" + v.id, v.title);
      if (!v.note.empty()) para({d::text(v.note)});
      if (!v.computed) {
        para({d::bold("not computed")});
        continue;
      }
      d::Table t{{}, {}, "", "table-wrap"};
      for (const auto& x : v.headers) t.header.push_back({{d::text(x)}, ""});
      for (const auto& row : v.rows) {
        d::Row r;
        for (const auto& x : row) r.cells.push_back({{d::text(x)}, ""});
        t.rows.push_back(std::move(r));
      }
      add(std::move(t));
    }
  };
  reading_tables(tables, 2);
  // Where a figure comes from and how to make it again: its spec, its two stages' sources, and
  // the two commands `make figures` (or `make extras`) runs for it, from the repository root.
  auto figures_of = [&](const std::vector<FigureEntry>& entries) {
    for (const auto& f : entries) {
      const std::string spec_path = link_from(f.spec, in.source_root);
      d::Inline origin{d::text("Spec "), d::link(spec_path, link_from(f.spec, in.out_dir), "src")};
      // Once installed there is no source tree: the paths are shown, not linked.
      if (const FigureContract* contract = find_figure_contract(f.id)) {
        const std::pair<const std::string*, const char*> stages[] = {{&contract->compute_source, " (compute)"},
                                                                     {&contract->render_source, " (render)"}};
        for (const auto& [file, role] : stages) {
          const fs::path at = fs::path(in.source_root) / *file;
          origin.push_back(d::text(role == stages[0].second ? "; code " : ", "));
          origin.push_back(d::link(*file, fs::exists(at) ? link_from(at, in.out_dir) : "", "src"));
          origin.push_back(d::text(role));
        }
      }
      const std::string ci = f.ci ? " --ci" : "";
      origin.push_back(d::text("; recompute: "));
      origin.push_back(d::code("kneewalk figure-data " + f.id + " --spec " + spec_path + ci + " --out figures/data"));
      origin.push_back(d::text(" then "));
      origin.push_back(d::code("kneewalk figure-render " + f.id + " --spec " + spec_path + ci +
                               " --data figures/data --out figures/" + f.id));
      add(d::Figure{f.id, f.title, f.alt, f.caption, f.present, f.ci, badges.at(f.id).text(), std::move(origin), 3});
    }
  };
  heading(2, "figures", "Figures");
  figures_of(figs);
  // Beyond the paper: our own studies, apart from the paper's claims.
  heading(2, "beyond", "Beyond the paper");
  para({d::text("Studies the paper does not make, computed from the specs in "), d::code("paper/extra/"),
        d::text(" by "), d::code("make extras"),
        d::text(" through the same pipeline. Their results are our own statements checked against our own "
                "computations: they are not claims of the paper and are not counted with them.")});
  para({d::text(sum.extras_totals())}, "extras-totals");
  if (!extras_built)
    para({d::text("Not built yet: "), d::code("make extras"), d::text(" computes them, then "),
          d::code("kneewalk report"), d::text(" shows them here.")},
         "extras-missing");
  heading(3, "beyond-results", "Results");
  claims_table(extra_rows, true, true);
  reading_tables(extra_tables, 3);
  figures_of(extras_shown);
  // The videos after the figures and played on a click: none loads until then.
  heading(2, "videos", "Videos");
  para({d::text("Each plays on a click; "), d::code("make videos"), d::text(" makes them (figures/*.mp4).")});
  {
    d::Videos v;
    for (const VideoEntry& e : kVideos)
      v.entries.push_back({e.name, e.title, fs::exists(fs::path(in.out_dir) / (std::string(e.name) + ".mp4")),
                           fs::exists(fs::path(in.out_dir) / (std::string(e.name) + ".poster.png"))});
    add(std::move(v));
  }
  heading(2, "misprints", "Misprints and how we read them");
  {
    d::List l;
    for (const char* m : kMisprints) l.items.push_back({d::text(m)});
    add(std::move(l));
  }
  heading(2, "assumptions", "Parameters assumed where the paper is silent");
  {
    d::List l;
    for (const auto& f : figs)
      if (!f.assumed.empty()) l.items.push_back({d::bold(f.id), d::text(": " + f.assumed)});
    add(std::move(l));
  }
  heading(2, "provenance", "Provenance");
  add(d::List{{{d::text("commit " + prov["commit"].get<std::string>())},
               {d::text(prov["compiler"].get<std::string>() + ", Eigen " + prov["eigen"].get<std::string>() +
                        ", Boost " + prov["boost"].get<std::string>())},
               {d::text(std::string("machine: ") + un.sysname + " " + un.release + " " + un.machine)}}});
  {
    d::Table t{cells({"figure", "compute", "render"}), {}, "", "table-wrap"};
    for (const auto* list : std::initializer_list<const std::vector<FigureEntry>*>{&figs, &extras_shown})
      for (const auto& f : *list) t.rows.push_back({cells({f.id, seconds(f.data_s), seconds(f.render_s)}), "", ""});
    add(std::move(t));
  }
  io::write_file_atomic(in.out_dir + "/index.html", d::to_html(doc));
  io::write_file_atomic(in.out_dir + "/REPORT.md", d::to_markdown(doc));
  return sum;
}

}  // namespace kneewalk::figures
