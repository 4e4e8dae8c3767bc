/// kinsim golden check|update: recompute the golden cases and compare them with golden/, or
/// rewrite the files (atomically, so a reviewer sees the change as a diff).

#include <memory>

#include "apps/kinsim/commands.hpp"
#include "harness/golden/golden_run.hpp"

namespace kinsim::cli {

namespace {

void add_common(CLI::App* cmd, GoldenOptions& a) {
  cmd->add_flag("--fast", a.fast, "Only the fast cases (what ctest runs, < 30 s)");
  cmd->add_option("--case", a.cases, "Only these cases (repeatable; see --list)");
  cmd->add_option("--golden-dir", a.golden_dir, "Folder of the golden files");
  cmd->add_option("--threads", a.threads, "Threads (0 = all cores); results do not depend on it")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--list", a.list, "List the selected cases and exit");
}

}  // namespace

void add_golden_command(CLI::App& app) {
  CLI::App* golden = app.add_subcommand(
      "golden", "Recompute the golden results and compare them with golden/ (or rewrite it)");
  golden->require_subcommand(1);
  auto check = std::make_shared<GoldenOptions>();
  CLI::App* c = golden->add_subcommand(
      "check", "Recompute every case, compare with its file; non-zero exit on any difference");
  add_common(c, *check);
  c->callback([check] { check->list ? run_golden_list(*check) : run_golden_check(*check); });
  auto update = std::make_shared<GoldenOptions>();
  CLI::App* u =
      golden->add_subcommand("update", "Recompute the cases and rewrite their golden files");
  add_common(u, *update);
  u->callback([update] { update->list ? run_golden_list(*update) : run_golden_update(*update); });
}

}  // namespace kinsim::cli
