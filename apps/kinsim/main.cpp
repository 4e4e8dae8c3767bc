/// kinsim: a virtual Kinect and point-cloud perception benchmark. Subcommands like git's.

#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "apps/kinsim/commands.hpp"
#include "apps/kinsim/value_ranges.hpp"
#include "common/atomic_file.hpp"

#ifndef KINSIM_VERSION
#define KINSIM_VERSION "0.0.0"
#endif

int main(int argc, char** argv) {
  using namespace kinsim::cli;
  set_command_line(argc, argv);
  CLI::App app{"kinsim " KINSIM_VERSION
               " - a virtual Kinect v1 (Embree ray casting, Kinect noise) and point-cloud "
               "perception benchmark"};
  app.set_version_flag("--version", "kinsim " KINSIM_VERSION);
  app.require_subcommand(1);
  app.footer("Run 'kinsim SUBCOMMAND --help' for a subcommand's options.");
  for (auto add : kCommands) add(app);
  add_value_ranges(app);
  kinsim::remove_temporaries_on_interrupt();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Bad usage: one line and exit 2, like other Unix tools.
    std::string what = e.what();
    for (char& c : what) c = c == '\n' ? ' ' : c;
    std::fprintf(stderr, "kinsim: %s (see --help)\n", what.c_str());
    return 2;
  } catch (const std::bad_alloc&) {
    // Readers check what they allocate against their input; this is an extreme valid one.
    std::fprintf(stderr, "kinsim: out of memory (the input is too large for this machine)\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kinsim: %s\n", e.what());
    return 1;
  }
  return 0;
}
