// dsconflict — the command-line front end (docs/design.md §8).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <string>

#include "commands.hpp"
#include "dsc/error.hpp"
#include "dsc/experiment.hpp"

int main(int argc, char** argv) {
  CLI::App app{"dsconflict: Dempster-Shafer conflict indicators for occupancy-grid mapping"};
  app.require_subcommand(1);
  app.set_version_flag("--version", DSC_VERSION);
  dsc::cli::add_plugins_command(app);
  dsc::cli::add_validate_command(app);
  dsc::cli::add_run_command(app);
  dsc::cli::add_new_indicator_command(app);
  dsc::cli::add_simulate_command(app);
  dsc::cli::add_analyze_command(app);
  dsc::cli::add_compare_command(app);
  dsc::cli::add_learn_command(app);
  dsc::cli::add_check_plugin_command(app);
  dsc::cli::add_merge_command(app);
  // An unknown first word is a mistyped command, not "a subcommand is required".
  if (argc >= 2 && argv[1][0] != '-') {
    const std::string word = argv[1];
    std::string names;
    bool known = false;
    const CLI::App& all = app;
    for (const CLI::App* sub : all.get_subcommands([](const CLI::App*) { return true; })) {
      known = known || sub->get_name() == word;
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::fprintf(stderr, "dsconflict: error: unknown command '%s' (commands: %s; see --help)\n",
                   word.c_str(), names.c_str());
      return dsc::cli::kExitBadInput;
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
    // One line, like every other error.
    std::fprintf(stderr, "dsconflict: error: %s (see --help)\n", e.what());
    return dsc::cli::kExitBadInput;
  } catch (const dsc::Interrupted&) {
    std::fprintf(stderr, "dsconflict: interrupted; no results were written\n");
    return 130;
  } catch (const dsc::Error& e) {
    std::fprintf(stderr, "dsconflict: error: %s\n", e.what());
    return dsc::cli::kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    // A file-system problem with a path the user gave (unwritable folder, …).
    std::fprintf(stderr, "dsconflict: error: %s: %s\n", e.path1().string().c_str(),
                 e.code().message().c_str());
    return dsc::cli::kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "dsconflict: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dsconflict: internal error: %s\n", e.what());
    return 1;
  }
  return dsc::cli::exit_status();
}
