#pragma once
// A config value a study refuses, with the config field it belongs to ("fps", "steps", "walks").
// `detail` says what is wrong with it without naming it ("1e-09 must be positive"); what() is
// "<field> <detail>". Each front end names the field in its own words: the command line by its
// flag ("--fps 1e-09 must be positive"), Python by its keyword.
#include <stdexcept>
#include <string>
#include <utility>

namespace kneewalk::study {

struct FieldError : std::invalid_argument {
  FieldError(std::string field_name, std::string what_is_wrong)
      : std::invalid_argument(field_name + " " + what_is_wrong),
        field(std::move(field_name)),
        detail(std::move(what_is_wrong)) {}
  std::string field;
  std::string detail;
};

}  // namespace kneewalk::study
