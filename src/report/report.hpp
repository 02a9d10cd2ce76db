#pragma once
// The reproduction report: every figure with our caption, the paper's claims beside ours,
// the misprints and assumptions, and provenance. Built once as a document (report/document.hpp)
// and written as HTML (self-contained, no JavaScript needed) and as Markdown.
#include <string>
#include <vector>

#include "report/claims.hpp"

namespace kneewalk::figures {

struct ReportInputs {
  std::string claims = "paper/claims.toml";
  std::string specs_dir = "paper/specs";
  std::string data_dir = "figures/data";
  std::string out_dir = "figures";
  // The studies beyond the paper (make extras): their specs, and their results in claims files
  // of the paper's format. Shown in a section of their own and counted apart.
  std::string extra_specs_dir = "paper/extra";
  std::string extra_claims_dir = "paper/extra/claims";
  // The checkout the captions link into (each figure's spec, compute and render source), as
  // paths relative to out_dir so that they work from figures/index.html in the checkout.
  std::string source_root = ".";
};

struct ReportSummary {
  std::vector<ClaimResult> results;
  std::vector<std::string> missing_figures;  // specs whose PNG is absent
  std::vector<ClaimResult> extras;           // results beyond the paper (never among the paper's totals)
  // Extras `make extras` builds whose PNG is absent, listed once any of them is built: a study
  // that stopped writing is then caught, while `make figures` alone needs none.
  std::vector<std::string> missing_extras;
  int count(Verdict v, ClaimKind k = ClaimKind::Reproduction) const;
  int total(ClaimKind k) const;
  // "47 reproduced, ... of 60 reproductions; consistency checks: 9 hold, 0 fail (of 9)".
  std::string totals() const;
  // "beyond the paper: 9 hold, 0 fail, 0 not computed, of 9 results".
  std::string extras_totals() const;
  // Problems CI fails on: missing figures, claims worse than expected, unexplained failures.
  std::vector<std::string> problems() const;
};

// The verdicts on one figure's claims (those whose dataset is the figure's id), as its thumbnail
// shows them: the worst, and how many of each ("3 reproduced · 1 differs (explained)").
struct FigureBadge {
  Verdict worst = Verdict::Reproduced;
  std::vector<std::pair<std::string, int>> counts;  // by label, best verdict first
  int claims() const;
  std::string text() const;  // "no claims" when it has none
};
// `extra`: results beyond the paper, which hold or fail like consistency checks.
FigureBadge figure_badge(const std::string& id, const std::vector<ClaimResult>& results, bool extra = false);

// Writes out_dir/index.html and out_dir/REPORT.md (atomically) and returns what it found.
ReportSummary write_report(const ReportInputs& in);

}  // namespace kneewalk::figures
