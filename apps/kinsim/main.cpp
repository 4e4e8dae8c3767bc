/// kinsim: a virtual Kinect and point-cloud perception benchmark. Subcommands like git's.

#include <cstdio>
#include <exception>

#include "apps/kinsim/commands.hpp"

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
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kinsim: %s\n", e.what());
    return 1;
  }
  return 0;
}
