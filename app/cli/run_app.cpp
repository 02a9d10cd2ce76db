#include "cli/run_app.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>

#include "analysis/parallel.hpp"
#include "cli/options.hpp"
#include "io/build_info.hpp"
#include "study/field_error.hpp"

namespace kneewalk::cli {

namespace {
// What went to standard output must have arrived: a full disk or a closed pipe fails. Help and
// version go through std::cout, the commands through stdio; both are flushed and checked.
// `print` writes the rest (CLI11's help, which may fail inside it: errno is cleared before).
template <class Print>
int checked_stdout(Print print) {
  errno = 0;
  const int code = print();
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::cerr << "kneewalk: cannot write standard output: " << std::strerror(errno ? errno : EIO) << "\n";
    return kExitFailure;
  }
  return code;
}
}  // namespace

int run_app(CLI::App& app, int argc, char** argv) {
  app.require_subcommand(1);
  app.footer(kExitFooter);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) sub->footer(kExitFooter);
  app.set_version_flag("--version", std::string(build::version()) + " (" + build::commit() + ")");
  // CLI11 would only say "a subcommand is required": name the word it did not know.
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) known |= sub->get_name() == argv[1];
    if (!known) {
      std::cerr << "kneewalk: unknown command '" << argv[1] << "' (see kneewalk --help)\n";
      return kExitUsage;
    }
  }
  try {
    analysis::env_threads();  // a bad KNEEWALK_THREADS fails before any work, as a bad -j does
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return checked_stdout([&] { return app.exit(e); });
  } catch (const CLI::CallForAllHelp& e) {
    return checked_stdout([&] { return app.exit(e); });
  } catch (const CLI::CallForVersion& e) {
    return checked_stdout([&] { return app.exit(e); });
  } catch (const CLI::ParseError& e) {
    std::cerr << "kneewalk: " << e.what() << "\n";
    return kExitUsage;
  } catch (const study::FieldError& e) {  // a config value a study refused, named by its flag
    std::cerr << "kneewalk: " << e.worded(flag_of) << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {  // ParameterError among them: an impossible value
    std::cerr << "kneewalk: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    std::cerr << "kneewalk: out of memory\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "kneewalk: " << e.what() << "\n";
    return kExitFailure;
  }
  return checked_stdout([] { return 0; });
}

}  // namespace kneewalk::cli
