#include "report/document.hpp"

#include <utility>

namespace kneewalk::figures::report_doc {

Run text(std::string s) { return {Run::Kind::Text, std::move(s), "", ""}; }
Run bold(std::string s) { return {Run::Kind::Bold, std::move(s), "", ""}; }
Run italic(std::string s) { return {Run::Kind::Italic, std::move(s), "", ""}; }
Run code(std::string s) { return {Run::Kind::Code, std::move(s), "", ""}; }
Run small(std::string s) { return {Run::Kind::Small, std::move(s), "", ""}; }
Run markup(std::string s) { return {Run::Kind::Markup, std::move(s), "", ""}; }
Run note(std::string s) { return {Run::Kind::Note, std::move(s), "", ""}; }
Run link(std::string s, std::string href, std::string css) {
  return {Run::Kind::Link, std::move(s), std::move(href), std::move(css)};
}

}  // namespace kneewalk::figures::report_doc
