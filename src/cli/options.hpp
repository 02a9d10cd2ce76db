#pragma once
// Command-line options shared by the subcommands: model and reference parameters.
#include <CLI/CLI.hpp>

#include "model/params.hpp"
#include "sim/walker.hpp"

namespace kneewalk::cli {

struct ModelOptions {
  BipedParams params;
  ReferenceParams ref;
  bool ignore_scuffing = false;
  sim::SimOptions sim() const {
    sim::SimOptions o;
    o.scuff_ends_step = !ignore_scuffing;
    return o;
  }
};

// Adds --Am --Tset --delta --R --a2 --a3 --r2 --r3 --m2 --m3 --mH --l --g --ignore-scuffing.
void add_model_options(CLI::App& app, ModelOptions& m);

// Parses "a,b,c" into three numbers (throws CLI::ValidationError naming the option).
Vec3 parse_triple(const std::string& text, const std::string& option);

}  // namespace kneewalk::cli
