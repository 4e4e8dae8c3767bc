/// kinsim dataset: a spec to a folder of labeled samples, resumable and splittable into shards;
/// --merge joins the shards' manifests, --verify re-checks every file, --browse writes a page to
/// look through it.

#include <memory>

#include "apps/kinsim/commands.hpp"
#include "harness/tools/scene_tools.hpp"

namespace kinsim::cli {

void add_dataset_command(CLI::App& app) {
  auto a = std::make_shared<DatasetOptions>();
  CLI::App* cmd = app.add_subcommand(
      "dataset",
      "Render a labeled dataset from a spec (resumable, shardable); merge, verify or browse one");
  cmd->add_option("spec", a->spec, "Dataset spec YAML (models, views, sensors, noise, seed)");
  cmd->add_option("--out", a->out, "Output folder (rerun on it to finish an interrupted run)");
  cmd->add_option("--format", a->format,
                  "Layout: kinsim (PCD samples; the default) or bop (the BOP 6D-pose benchmark's: "
                  "PNG images and masks, scene JSON files, PLY models in mm)")
      ->check(CLI::IsMember({"kinsim", "bop"}));
  cmd->add_option("--shard", a->shard, "This process's shard, 0..N-1");
  cmd->add_option("--num-shards", a->num_shards,
                  "Split the samples into N contiguous shards (see --merge)");
  cmd->add_option("--threads", a->threads, "Threads (0 = all cores); output does not depend on it");
  cmd->add_option("--merge", a->merge,
                  "Join DIR's shard manifests into manifest.jsonl once every shard has finished");
  cmd->add_option("--verify", a->verify,
                  "Re-check every file of DIR against its SHA-256; one line per bad file");
  cmd->add_option("--browse", a->browse,
                  "Write DIR/index.html: a static page of every sample's depth, label and RGB "
                  "thumbnails (DIR/browse/), filters by class, split and sensor, metadata on "
                  "click");
  cmd->callback([a] { run_dataset(*a); });
}

}  // namespace kinsim::cli
