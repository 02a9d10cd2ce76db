#pragma once
// A config value a study refuses, with the config fields its message names ("fps", "steps",
// "check_walks"). The message is text and fields in turn: what() names each field as the config
// does ("fps 1e-09 must be positive"), worded(name_of) as a front end does, the command line by
// its flag ("--fps 1e-09 must be positive"), Python by its keyword. A refused value is an
// impossible parameter: whoever reports ParameterErrors in its own terms (a figure stage, with
// its spec's path) reports these as well.
#include <string>
#include <utility>
#include <vector>

#include "model/params.hpp"

namespace kneewalk::study {

struct FieldError : ParameterError {
  // "<field> <what_is_wrong>": what is wrong with the field's value, without naming it.
  FieldError(std::string field_name, std::string what_is_wrong)
      : FieldError({"", std::move(field_name), " " + what_is_wrong}) {}
  // Text, field, text, ..., field, text: {"basin: 3 slices at ", "res", " 4472 hold ...; lower ", "res", ""}.
  explicit FieldError(std::vector<std::string> text_and_fields)
      : ParameterError(worded(text_and_fields, [](const std::string& name) { return name; })),
        field(text_and_fields.at(1)),
        parts(std::move(text_and_fields)) {}

  // The message with each field named by name_of (the command line's flag_of, Python's keyword_of).
  template <class NameOf>
  std::string worded(NameOf name_of) const {
    return worded(parts, name_of);
  }

  std::string field;               // the first field the message names
  std::vector<std::string> parts;  // text and fields in turn, text first and last

 private:
  template <class NameOf>
  static std::string worded(const std::vector<std::string>& text_and_fields, NameOf name_of) {
    std::string out;
    for (std::size_t i = 0; i < text_and_fields.size(); ++i)
      out += i % 2 == 0 ? text_and_fields[i] : std::string(name_of(text_and_fields[i]));
    return out;
  }
};

}  // namespace kneewalk::study
