#pragma once
// A figure's declarative spec (paper/specs/<id>.toml): what to simulate, with which
// parameters, and what to plot. Typed look-ups throw std::runtime_error naming file and key.
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "model/params.hpp"

namespace kneewalk::figures {

// Full: the spec as written. Ci: its [ci] table's sub-tables override the same keys, so CI can
// run a study at reduced resolution through the same code (`kneewalk figure-data ID --ci`).
enum class Profile { Full, Ci };

class Spec {
 public:
  // Throws naming the file on parse errors, and naming the key for an unknown key or table, a
  // value of the wrong type or outside its range (the same ranges as the command line's). The
  // [ci] overrides are checked under either profile, so a bad one fails before CI meets it.
  static Spec load(const std::string& path, Profile profile = Profile::Full);
  const std::string& id() const { return id_; }
  const std::string& path() const { return path_; }
  Profile profile() const { return profile_; }

  // Dotted keys, e.g. "simulation.duration".
  bool has(const std::string& key) const;
  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  int integer(const std::string& key, int fallback) const;
  std::string text(const std::string& key, const std::string& fallback = "") const;
  std::vector<double> numbers(const std::string& key) const;
  std::vector<std::string> texts(const std::string& key) const;

  // The same spec drawn at another PNG resolution (a front end's --dpi): [plot] dpi replaced,
  // so the renderer reads it from the spec it is given. Throws std::invalid_argument unless
  // 0 < dpi <= 2400.
  Spec with_dpi(double dpi) const;

  // [model] and [reference] tables override Table I and the Section 5.2 reference.
  BipedParams biped() const;
  ReferenceParams reference() const;

 private:
  toml::node_view<const toml::node> at(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  void check_schema() const;
  template <class P>
  void validated(const P& p) const;
  void apply_overrides(const toml::table& ci);
  std::string id_, path_;
  Profile profile_ = Profile::Full;
  toml::table table_;
};

}  // namespace kneewalk::figures
