// kneewalk: command-line front end of the library.
#include <cstdio>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "model/params.hpp"

int main(int argc, char** argv) {
  CLI::App app{"kneewalk: kneed biped walking by parametric excitation (Harata et al.)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(KNEEWALK_VERSION) + " (" KNEEWALK_COMMIT ")");
  kneewalk::cli::register_fixed_point(app);
  kneewalk::cli::register_simulate(app);
  kneewalk::cli::register_figure(app);
  kneewalk::cli::register_sweep(app);
  kneewalk::cli::register_basin(app);
  kneewalk::cli::register_video(app);
  // CLI11 would only say "a subcommand is required": name the word it did not know.
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) known |= sub->get_name() == argv[1];
    if (!known) {
      std::cerr << "kneewalk: unknown command '" << argv[1] << "' (see kneewalk --help)\n";
      return 2;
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
    return 2;
  } catch (const kneewalk::ParameterError& e) {
    std::cerr << "kneewalk: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "kneewalk: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
