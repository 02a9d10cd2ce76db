// kneewalk: command-line front end of the library.
#include <cstdio>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/options.hpp"
#include "io/build_info.hpp"
#include "model/params.hpp"

int main(int argc, char** argv) {
  CLI::App app{"kneewalk: kneed biped walking by parametric excitation (Harata et al.)"};
  app.require_subcommand(1);
  app.footer(kneewalk::cli::kExitFooter);
  app.set_version_flag("--version", std::string(kneewalk::build::version()) + " (" + kneewalk::build::commit() + ")");
  kneewalk::cli::register_fixed_point(app);
  kneewalk::cli::register_simulate(app);
  kneewalk::cli::register_figure(app);
  kneewalk::cli::register_sweep(app);
  kneewalk::cli::register_basin(app);
  kneewalk::cli::register_video(app);
  kneewalk::cli::register_terrain(app);
  // CLI11 would only say "a subcommand is required": name the word it did not know.
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) known |= sub->get_name() == argv[1];
    if (!known) {
      std::cerr << "kneewalk: unknown command '" << argv[1] << "' (see kneewalk --help)\n";
      return kneewalk::cli::kExitUsage;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "kneewalk: " << e.what() << "\n";
    return kneewalk::cli::kExitUsage;
  } catch (const std::invalid_argument& e) {  // ParameterError among them: an impossible value
    std::cerr << "kneewalk: " << e.what() << "\n";
    return kneewalk::cli::kExitUsage;
  } catch (const std::bad_alloc&) {
    std::cerr << "kneewalk: out of memory\n";
    return kneewalk::cli::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "kneewalk: " << e.what() << "\n";
    return kneewalk::cli::kExitFailure;
  }
  return 0;
}
