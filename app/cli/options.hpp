#pragma once
// Command-line options shared by the subcommands: model and reference parameters.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "analysis/dfc.hpp"
#include "model/fields.hpp"
#include "model/params.hpp"
#include "sim/walker.hpp"

namespace kneewalk::cli {

using ModelOptions = sim::WalkerInputs;

// Adds a flag per field of the model's tables (--Am --Tset --delta, --m2 ... --g) and
// --scuffing (its default: m.scuffing as given).
void add_model_options(CLI::App& app, ModelOptions& m);
// --scuffing ends-step|ignored, the one spelling of the switch on every command.
void add_scuffing_option(CLI::App& app, sim::Scuffing& s);

// --dfc-gain K [--dfc-state th1|dth1|dth2]: step-to-step delayed feedback control of A_m
// (analysis/dfc.hpp); absent or zero gain: no control.
struct DfcOptions {
  std::optional<double> gain;
  std::string state = "th1";
  std::optional<analysis::dfc::Control> control() const;
};
void add_dfc_options(CLI::App& app, DfcOptions& d);

// Checks an option's text against a Range (NaN and infinities are refused): the same words as
// the model's own validation and the spec files'.
CLI::Validator in(const Range& r);

// Exit status, the same for every command: 0 done, 1 the work failed, 2 a usage error.
inline constexpr int kExitFailure = 1, kExitUsage = 2;
inline constexpr const char* kExitFooter =
    "Exit status: 0 on success; 2 for a usage error (unknown command or option, an impossible "
    "option value); 1 when the work fails (a bad input file, I/O, a failed simulation).";

// Parses "a,b,c" into three numbers (throws CLI::ValidationError naming the option).
Vec3 parse_triple(const std::string& text, const std::string& option);

}  // namespace kneewalk::cli
