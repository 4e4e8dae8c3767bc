/// kinsim: a virtual Kinect and point-cloud perception benchmark. Subcommands like git's.

#include <cstdio>
#include <exception>

#include "harness/command.hpp"

#ifndef KINSIM_VERSION
#define KINSIM_VERSION "0.0.0"
#endif

namespace kinsim::cli {

namespace {
std::string g_command_line;
}

const std::string& command_line() {
  return g_command_line;
}

void set_command_line(int argc, char** argv) {
  g_command_line.clear();
  for (int i = 0; i < argc; ++i) {
    if (i) g_command_line += ' ';
    g_command_line += argv[i];
  }
}

}  // namespace kinsim::cli

int main(int argc, char** argv) {
  using namespace kinsim::cli;
  set_command_line(argc, argv);
  CLI::App app{"kinsim " KINSIM_VERSION
               " - a virtual Kinect v1 (Embree ray casting, Kinect noise) and point-cloud "
               "perception benchmark"};
  app.set_version_flag("--version", "kinsim " KINSIM_VERSION);
  app.require_subcommand(1);
  app.footer("Run 'kinsim SUBCOMMAND --help' for a subcommand's options.");
  add_render_command(app);
  add_convert_command(app);
  add_bench_command(app);
  add_demo_command(app);
  add_validate_noise_command(app);
  add_validate_real_command(app);
  add_noise_command(app);
  add_normals_command(app);
  add_describe_command(app);
  add_mesh_command(app);
  add_dataset_command(app);
  add_motion_command(app);
  add_validate_motion_command(app);
  add_experiment_command(app);
  add_golden_command(app);
  add_train_command(app);
  add_classify_command(app);
  add_recognize_command(app);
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
