/// docs/cli.md holds every subcommand's `--help` exactly as the binary prints it
/// (docs/make_cli_md.sh rewrites it).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/kinsim_process.hpp"
#include "tests/support/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

using kinsim::testing::slurp;
using Result = kinsim::testing::KinsimRun;

/// Every occurrence of `from` in `text` replaced by `to`.
std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  if (from.empty()) return text;
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

/// `kinsim ARGS --help` with the binary's path written as `kinsim` and trailing newlines dropped,
/// as docs/make_cli_md.sh writes it.
std::string help_of(const std::string& args) {
  const Result r = kinsim::testing::run_kinsim(args + (args.empty() ? "" : " ") + "--help");
  EXPECT_EQ(r.code, 0) << args << ": " << r.err;
  std::string text = replace_all(r.out, KINSIM_BINARY, "kinsim");
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

/// The names in the `Subcommands:` section of a help text: its lines that start with two
/// spaces and a name, up to the first empty line.
std::vector<std::string> subcommands_of(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  std::string line;
  bool on = false;
  while (std::getline(in, line)) {
    if (!on) {
      on = line.rfind("Subcommands:", 0) == 0;
      continue;
    }
    if (line.empty()) break;
    if (line.size() > 2 && line[0] == ' ' && line[1] == ' ' && line[2] != ' ') {
      std::istringstream words(line);
      std::string name;
      words >> name;
      names.push_back(name);
    }
  }
  return names;
}

std::string cli_md() { return slurp(fs::path(KINSIM_SOURCE_DIR) / "docs/cli.md"); }

void expect_documented(const std::string& doc, const std::string& name) {
  EXPECT_NE(doc.find("\n## kinsim " + name + "\n"), std::string::npos)
      << "docs/cli.md has no heading '## kinsim " << name << "'";
  const std::string help = help_of(name);
  EXPECT_NE(doc.find("```\n" + help + "\n```\n"), std::string::npos)
      << "docs/cli.md does not hold the current `kinsim " << name << " --help`; rerun "
      << "docs/make_cli_md.sh build/apps/kinsim/kinsim > docs/cli.md. It prints:\n"
      << help;
}

TEST(CliDoc, EverySubcommandsHelpIsInCliMd) {
  const std::string doc = cli_md();
  ASSERT_FALSE(doc.empty()) << "cannot read docs/cli.md";
  const std::vector<std::string> names = subcommands_of(help_of(""));
  ASSERT_GE(names.size(), 4u) << "no subcommands parsed from `kinsim --help`";
  for (const auto& name : {"render", "bench", "dataset", "noise"})
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  for (const auto& name : names) {
    expect_documented(doc, name);
    for (const auto& sub : subcommands_of(help_of(name))) expect_documented(doc, name + " " + sub);
  }
}

TEST(CliDoc, SynopsisNamesEverySubcommand) {
  const std::string doc = cli_md();
  const std::size_t begin = doc.find("```\n");
  ASSERT_NE(begin, std::string::npos) << "docs/cli.md has no synopsis block";
  const std::string synopsis = doc.substr(begin, doc.find("```\n", begin + 4) - begin);
  for (const auto& name : subcommands_of(help_of("")))
    EXPECT_NE(synopsis.find("\nkinsim " + name + " "), std::string::npos)
        << "the synopsis of docs/cli.md (docs/make_cli_md.sh) has no line for kinsim " << name;
}

TEST(CliDoc, TopLevelHelpIsInCliMd) {
  const std::string doc = cli_md();
  EXPECT_NE(doc.find("```\n" + help_of("") + "\n```\n"), std::string::npos)
      << "docs/cli.md does not hold the current `kinsim --help`";
}

}  // namespace
