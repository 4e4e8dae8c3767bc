/// `kinsim recognize MODEL CLOUD.pcd [--k K] [--nearest-distance] [--camera-pose ... --rerank N
/// --extent-weight W [--extent-no-width] [--profile-share-weight S] [--profile-width-weight P]]`:
/// the K training views nearest to a segmented object cloud by the chi-square distance of their
/// VFHs (class, instance, pose, distance), as JSON on stdout; optionally searched at the training
/// distance nearest to the cloud's range only, and the first N re-ranked by the view's metric size
/// and height profile (recognition/global/view_retrieval.hpp), as `kinsim experiment retrieval`
/// chooses.

#include <memory>

#include "apps/kinsim/commands.hpp"
#include "harness/tools/model_tools.hpp"

namespace kinsim::cli {

void add_recognize_command(CLI::App& app) {
  auto a = std::make_shared<RecognizeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "recognize",
      "The nearest training views of a segmented object cloud (class, instance, pose; JSON)");
  cmd->add_option("model", a->model, "Model file from kinsim train")->required();
  cmd->add_option("cloud", a->cloud, "Object cloud (PCD, in the sensor's frame)")->required();
  cmd->add_option("--k", a->k, "Number of views")->capture_default_str();
  cmd->add_flag("--nearest-distance", a->nearest_distance,
                "Search only the training views at the distance nearest to the cloud's median "
                "range");
  cmd->add_option("--camera-pose", a->camera_pose,
                  "The sensor's optical frame in the world (floor z = 0, z up): X Y Z QW QX QY "
                  "QZ, as a dataset manifest's camera_pose; gives the view's metric size")
      ->expected(7);
  cmd->add_option("--rerank", a->rerank,
                  "Re-rank the first N chi-square matches by chi-square + W x size mismatch "
                  "(m; needs --camera-pose and --extent-weight)")
      ->capture_default_str();
  cmd->add_option("--extent-weight", a->extent_weight,
                  "W: chi-square units per m of summed |difference| in top height, height span "
                  "and width")
      ->capture_default_str();
  cmd->add_flag("--extent-no-width", a->extent_no_width,
                "Leave the width out of the size mismatch (it changes as the object turns)");
  cmd->add_option("--profile-share-weight", a->profile_share_weight,
                  "S: chi-square units per unit of L1 distance between the height profiles' "
                  "point shares per 12.5 cm band (0..2; with --rerank and --camera-pose)")
      ->capture_default_str();
  cmd->add_option("--profile-width-weight", a->profile_width_weight,
                  "P: chi-square units per m of summed |difference| in the height bands' "
                  "silhouette widths (with --rerank and --camera-pose)")
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "Threads (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([a] { run_recognize(*a); });
}

}  // namespace kinsim::cli
