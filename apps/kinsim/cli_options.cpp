#include "apps/kinsim/cli_options.hpp"

namespace kinsim::cli {

void add_scene_overrides(CLI::App* cmd, harness::SceneOverrides& o) {
  cmd->add_option("--sensor", o.sensor,
                  "Sensor preset: kinect-vga (640x480) or kinect-qvga (320x240)");
  cmd->add_option("--frames", o.frames, "Number of frames (overrides the scene's)");
  cmd->add_option("--seed", o.seed, "Random seed (overrides the scene's)");
  cmd->add_option("--noise", o.noise,
                  "Noise model: none, kinect, kinect-fast or kinect-white (overrides the scene's)");
  cmd->add_option("--noise-profile", o.noise_profile,
                  "Noise profile (YAML, as `kinsim noise fit` writes it; overrides the scene's)");
}

void add_motion_options(CLI::App* cmd, harness::MotionRunOptions& o) {
  core::MotionOptions& m = o.motion;
  cmd->add_option("--sigma-factor", m.depth.sigma_factor,
                  "Depth threshold: multiples of the Kinect axial sigma (Nguyen et al. 2012)")
      ->capture_default_str();
  cmd->add_option("--step-factor", m.depth.step_factor,
                  "Depth threshold: multiples of the disparity step z^2/(8 f b)")
      ->capture_default_str();
  cmd->add_option("--fb", m.depth.fb, "Focal length x baseline of the sensor (px m)")
      ->capture_default_str();
  cmd->add_option("--angle", m.normal_angle_deg, "Normal turn that counts as motion (degrees)")
      ->capture_default_str();
  cmd->add_option("--turn-factor", m.turn_median_factor,
                  "... and more than this many times the median turn of static surfaces at the "
                  "same depth (0: the fixed angle alone)")
      ->capture_default_str();
  cmd->add_option("--max-curvature", m.max_curvature,
                  "Normals with a larger curvature are not trusted for the turn test (0: all)")
      ->capture_default_str();
  cmd->add_option("--baseline", m.baseline,
                  "Projector baseline for the shadow test (m, projector at +x; 0: no test)")
      ->capture_default_str();
  cmd->add_option("--shadow-margin", m.shadow_margin_px,
                  "Pixels of correlation-window dropouts beside a shadow")
      ->capture_default_str();
  cmd->add_flag("--no-appear-vanish{false}", m.appear_vanish,
                "Pixels with a return in one frame only do not count as moving");
  cmd->add_option("--search", m.search_px,
                  "A change matched by the other frame within this many pixels is no motion")
      ->capture_default_str();
  cmd->add_option("--min-neighbours", m.min_neighbours,
                  "Moving 8-neighbours a moving pixel needs (0-8)")
      ->capture_default_str();
  cmd->add_option("--min-region", m.min_region_pixels, "Smallest region kept (pixels)")
      ->capture_default_str();
  cmd->add_option("--min-depth-share", m.min_depth_share,
                  "Regions whose pixels turned only, save this share, are dropped (0: none)")
      ->capture_default_str();
  cmd->add_flag("--no-restore-rim{false}", m.restore_rim,
                "The neighbour test's eroded rim stays off (changed pixels touching kept ones "
                "come back by default)");
  cmd->add_option("--normals", o.normal_method, "Normals when needed: fast or exact")
      ->capture_default_str();
  cmd->add_option("--normal-radius", o.normal_radius, "Radius of exact normals (m)")
      ->capture_default_str();
  cmd->add_option("--normal-window", o.normal_window_px, "Window of fast normals (pixels)")
      ->capture_default_str();
}

}  // namespace kinsim::cli
