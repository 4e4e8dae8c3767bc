/// The noise validation's report: report.json, report.md, the plots and the printed table of
/// `kinsim validate-noise`.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/numbers.hpp"
#include "common/stopwatch.hpp"
#include "harness/pictures/svg_plot.hpp"
#include "harness/usage.hpp"
#include "harness/validation/noise_validation.hpp"
#include "render/io/png_io.hpp"
#include "render/io/preview.hpp"
#include "render/noise/noise_config_json.hpp"

namespace kinsim::harness {

namespace {

using nlohmann::json;

/// NaN (no measurement) as JSON null.
json num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

std::string mm(double m, int digits = 2) {
  if (!std::isfinite(m)) return "-";
  return fixed(m * 1000, digits);
}

std::string pct(double f) {
  if (!std::isfinite(f)) return "-";
  return fixed(100 * f, 1) + "%";
}

std::string value(const NoiseCriterion& c, double v) {
  if (!std::isfinite(v)) return "-";
  if (c.unit == "m") return fixed(v * 1000, 2) + " mm";
  return fixed(v, 2) + " " + c.unit;
}

std::string tolerance(const NoiseCriterion& c) {
  if (c.relative) return fixed(100 * c.tolerance, 0) + "%";
  return fixed(c.tolerance, 1) + " " + c.unit;
}

std::string report_md(const NoiseValidation& r, double seconds) {
  std::ostringstream o;
  int passed = 0;
  for (const NoiseCriterion& c : r.criteria) passed += c.passed;
  o << "# Kinect v1 noise model: validation\n\n"
    << "Produced by `kinsim validate-noise` (" << fixed(seconds, 1) << " s). Sensor "
    << r.sensor.name << " (f = " << r.sensor.fx << " px, b = " << r.sensor.baseline
    << " m, f b = " << r.fb << " px m), noise `kinect` with its defaults (docs/noise-model.md), "
    << "seed 1. **" << passed << " of " << r.criteria.size() << " criteria met.**\n\n"
    << "How each figure is measured:\n\n"
    << "- *sigma_z*: standard deviation of depth minus ground truth over every pixel of the "
       "target, with only the axial stage on, so that quantization and jitter do not enter the "
       "comparison with Nguyen et al.'s curve. *sigma with quantization*: every stage on, "
       "against sqrt(sigma_z^2 + step^2/12 + (1 mm)^2/12), the variance a rounding to steps adds.\n"
    << "- *level spacing*: the median gap between the distinct depths on a plane (levels seen "
       "at least 20 times), every stage on but the 1 mm output rounding, which would otherwise "
       "blur steps of 1-3 mm by up to a millimetre; the spacing after rounding is listed too.\n"
    << "- *tilted planes*: the central 81 x 81 pixels within 10% of 1.5 m; the expected sigma "
       "uses each pixel's own depth and incidence angle. Dropouts with every stage on.\n"
    << "- *shadow band*: median over the box's middle rows of the run of pixels with no return "
       "next to the box edge, shadow stage alone (with every stage, window dropouts widen it).\n"
    << "- *real Kinect*: distinct depths (mm) of PCL's office1.pcd in 0.25 m bins; the median "
       "gap between neighbouring levels.\n\n";
  o << "## Criteria\n\n| group | criterion | measured | expected | tolerance | "
       "|\n|---|---|---|---|---|---|\n";
  for (const NoiseCriterion& c : r.criteria)
    o << "| " << c.group << " | " << c.name << " | " << value(c, c.measured) << " | "
      << value(c, c.expected) << " | " << tolerance(c) << " | " << (c.passed ? "pass" : "**FAIL**")
      << " |\n";
  o << "\n## Planes facing the "
       "sensor\n\n![sigma_z](sigma_z.svg)\n\n![spacing](level_spacing.svg)\n\n"
    << "| sensor | z (m) | sigma_z (mm) | Nguyen (mm) | sigma all stages (mm) | expected (mm) | "
       "valid | levels | spacing (mm) | spacing, mm output | z^2/(8fb) (mm) | 2.85e-3 z^2 (mm) |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const PlaneMeasurement& m : r.planes)
    o << "| " << m.sensor << " | " << m.z << " | " << mm(m.sigma_axial) << " | "
      << mm(m.sigma_nguyen) << " | " << mm(m.sigma_total) << " | " << mm(m.sigma_total_expected)
      << " | " << pct(m.valid_fraction) << " | " << m.levels << " | " << mm(m.spacing_lattice)
      << " | " << mm(m.spacing_reported, 1) << " | " << mm(m.step_formula) << " | "
      << mm(m.step_khoshelham) << " |\n";
  o << "\n## Real Kinect frame (office1.pcd)\n\n| depth bin (m) | median depth (m) | pixels | "
       "levels | spacing (mm) | model z^2/(8fb) (mm) | implied f b (px m) |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const RealLevelBin& b : r.real_levels)
    o << "| " << fixed(b.z_lo, 2) << "-" << fixed(b.z_hi, 2) << " | " << fixed(b.z_median, 3)
      << " | " << b.pixels << " | " << b.levels << " | " << mm(b.spacing, 1) << " | "
      << mm(b.step_formula, 1) << " | " << fixed(b.implied_fb, 1) << " |\n";
  if (r.real_levels.empty()) o << "\n(" << r.real_file << " not found.)\n";
  o << "\n## Tilted planes at 1.5 m\n\n![incidence](incidence.svg)\n\n![dropouts](dropouts.svg)\n\n"
    << "| angle (deg) | pixels | sigma_z (mm) | expected (mm) | Nguyen at 1.5 m (mm) | "
       "sigma all stages (mm) | expected (mm) | returns | dropouts |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (const TiltMeasurement& m : r.tilts)
    o << "| " << m.angle_deg << " | " << m.pixels << " | " << mm(m.sigma_axial) << " | "
      << mm(m.sigma_expected) << " | " << mm(m.sigma_nominal) << " | " << mm(m.sigma_total) << " | "
      << mm(m.sigma_total_expected) << " | " << m.valid << " | " << pct(m.dropout_fraction)
      << " |\n";
  o << "\n## Projector shadow: box face at 1.0 m before a wall at 1.5 m\n\n"
    << "![shadow](shadow_band.svg)\n\n![depth](step_edge.png)\n\n"
    << "| sensor | expected f b (1/z_near - 1/z_far) | left, shadow stage | right, shadow stage | "
       "left, all stages | right, all stages | rows |\n|---|---|---|---|---|---|---|\n";
  for (const ShadowMeasurement& m : r.shadows)
    o << "| " << m.sensor << " | " << m.expected_px << " px | " << m.left_px << " px | "
      << m.right_px << " px | " << m.left_full_px << " px | " << m.right_full_px << " px | "
      << m.rows << " |\n";
  o << "\nThe projector sits at +x (image right): the band falls left of the foreground edge.\n";
  return o.str();
}

constexpr const char* kBlue = "#1f77b4";
constexpr const char* kOrange = "#ff7f0e";
constexpr const char* kGreen = "#2ca02c";
constexpr const char* kRed = "#d62728";
constexpr const char* kGrey = "#555555";

/// sigma_z of the planes facing the sensor against Nguyen et al.'s curve.
Plot sigma_z_plot(const NoiseValidation& r) {
  Plot p{"Axial noise of a plane facing the sensor", "depth z (m)", "sigma (mm)", {}, {}};
  PlotSeries curve{"Nguyen et al. 2012", {}, {}, kGrey, true, false};
  PlotSeries total{"+ quantization (expected)", {}, {}, kGrey, true, true};
  const AxialNoiseConfig a;
  for (double z = 0.5; z <= 4.05; z += 0.05) {
    const double s = a.base + a.quadratic * (z - a.z_offset) * (z - a.z_offset);
    const double step = z * z / (8 * r.fb);
    curve.x.push_back(z), curve.y.push_back(1000 * s);
    total.x.push_back(z), total.y.push_back(1000 * std::sqrt(s * s + step * step / 12 + 1e-6 / 12));
  }
  PlotSeries axial{"kinsim, axial stage", {}, {}, kBlue, false, false};
  PlotSeries all{"kinsim, every stage", {}, {}, kOrange, false, false};
  for (const PlaneMeasurement& m : r.planes) {
    if (m.sensor != "kinect-vga") continue;
    axial.x.push_back(m.z), axial.y.push_back(1000 * m.sigma_axial);
    all.x.push_back(m.z), all.y.push_back(1000 * m.sigma_total);
  }
  p.series = {curve, total, axial, all};
  return p;
}

/// The spacing of the depth levels against z^2 / (8 f b), Khoshelham's fit and the real cloud.
Plot level_spacing_plot(const NoiseValidation& r) {
  Plot p{"Spacing of depth levels", "depth z (m)", "spacing (mm)", {}, {}};
  PlotSeries formula{"z^2 / (8 f b)", {}, {}, kGrey, true, false};
  PlotSeries kh{"2.85e-3 z^2 (Khoshelham)", {}, {}, kGrey, true, true};
  for (double z = 0.5; z <= 5.55; z += 0.05) {
    formula.x.push_back(z), formula.y.push_back(1000 * z * z / (8 * r.fb));
    kh.x.push_back(z), kh.y.push_back(1000 * 2.85e-3 * z * z);
  }
  PlotSeries sim{"kinsim VGA planes", {}, {}, kBlue, false, false};
  PlotSeries qvga{"kinsim QVGA planes", {}, {}, kGreen, false, false};
  PlotSeries real{"real Kinect, office1.pcd", {}, {}, kRed, false, false};
  for (const PlaneMeasurement& m : r.planes) {
    PlotSeries& s = m.sensor == "kinect-vga" ? sim : qvga;
    s.x.push_back(m.z), s.y.push_back(1000 * m.spacing_lattice);
  }
  for (const RealLevelBin& b : r.real_levels)
    real.x.push_back(b.z_median), real.y.push_back(1000 * b.spacing);
  p.series = {formula, kh, sim, qvga, real};
  return p;
}

/// sigma_z of the tilted planes against the incidence angle.
Plot incidence_plot(const NoiseValidation& r) {
  Plot p{"Axial noise of a plane at 1.5 m against incidence", "angle (deg)", "sigma (mm)", {}, {}};
  PlotSeries expected{"Nguyen et al., per pixel", {}, {}, kGrey, true, false};
  PlotSeries nominal{"Nguyen et al. at 1.5 m", {}, {}, kGrey, true, true};
  PlotSeries axial{"kinsim, axial stage", {}, {}, kBlue, false, false};
  PlotSeries all{"kinsim, every stage", {}, {}, kOrange, false, false};
  for (const TiltMeasurement& m : r.tilts) {
    expected.x.push_back(m.angle_deg), expected.y.push_back(1000 * m.sigma_expected);
    nominal.x.push_back(m.angle_deg), nominal.y.push_back(1000 * m.sigma_nominal);
    axial.x.push_back(m.angle_deg), axial.y.push_back(1000 * m.sigma_axial);
    all.x.push_back(m.angle_deg), all.y.push_back(1000 * m.sigma_total);
  }
  p.series = {expected, nominal, axial, all};
  return p;
}

/// The tilted planes' dropouts against the incidence angle.
Plot dropout_plot(const NoiseValidation& r) {
  Plot d{"Dropouts of a plane at 1.5 m against incidence", "angle (deg)", "no return (%)", {}, {}};
  PlotSeries drop{"kinsim, every stage", {}, {}, kRed, true, false};
  for (const TiltMeasurement& m : r.tilts)
    drop.x.push_back(m.angle_deg), drop.y.push_back(100 * m.dropout_fraction);
  d.series = {drop};
  return d;
}

/// The step edge's middle row: ground truth, the shadow stage and every stage, with the
/// predicted band.
Plot shadow_band_plot(const ShadowMeasurement& m) {
  Plot p{"Middle row of the step edge (VGA): box at 1.0 m, wall at 1.5 m",
         "column u (px)",
         "depth (m, 0 = no return)",
         {},
         {}};
  PlotSeries gt{"ground truth", {}, {}, kGrey, true, true};
  PlotSeries shadow{"shadow stage", {}, {}, kBlue, true, false};
  PlotSeries full{"every stage", {}, {}, kOrange, true, false};
  const int u0 = std::max(0, m.box_left_u - 60),
            u1 = std::min(int(m.gt_row.size()), m.box_left_u + 40);
  for (int u = u0; u < u1; ++u) {
    gt.x.push_back(u), gt.y.push_back(m.gt_row[u]);
    shadow.x.push_back(u), shadow.y.push_back(m.shadow_row[u]);
    full.x.push_back(u), full.y.push_back(m.full_row[u]);
  }
  p.series = {gt, full, shadow};
  p.markers = {{m.box_left_u - m.expected_px, "predicted band"}, {m.box_left_u, "box edge"}};
  return p;
}

void write_plots(const NoiseValidation& r, const std::filesystem::path& dir) {
  write_file_atomic(dir / "sigma_z.svg", sigma_z_plot(r).svg());
  write_file_atomic(dir / "level_spacing.svg", level_spacing_plot(r).svg());
  write_file_atomic(dir / "incidence.svg", incidence_plot(r).svg());
  write_file_atomic(dir / "dropouts.svg", dropout_plot(r).svg());
  for (const ShadowMeasurement& m : r.shadows)
    if (m.sensor == "kinect-vga")
      write_file_atomic(dir / "shadow_band.svg", shadow_band_plot(m).svg());
  const Picture pic = depth_picture(r.step_edge_depth, r.sensor);
  write_png_rgb8(dir / "step_edge.png", pic.width, pic.height, pic.rgb.data());
}

/// One line per target; the full criteria list is in report.md. Failed criteria are listed.
void print_table(const NoiseValidation& r) {
  std::printf(
      "planes facing the sensor (mm)    sigma_z Nguyen | all stages expected | spacing "
      "z^2/8fb 2.85e-3z^2\n");
  for (const PlaneMeasurement& m : r.planes)
    std::printf("  %-11s z = %.1f m          %6s %6s | %10s %8s | %7s %7s %7s\n", m.sensor.c_str(),
                m.z, mm(m.sigma_axial).c_str(), mm(m.sigma_nguyen).c_str(),
                mm(m.sigma_total).c_str(), mm(m.sigma_total_expected).c_str(),
                mm(m.spacing_lattice).c_str(), mm(m.step_formula).c_str(),
                mm(m.step_khoshelham).c_str());
  std::printf(
      "tilted planes at 1.5 m (mm)      sigma_z expected | all stages expected | dropouts\n");
  for (const TiltMeasurement& m : r.tilts)
    std::printf("  %4.0f deg                        %6s %8s | %10s %8s | %8s\n", m.angle_deg,
                mm(m.sigma_axial).c_str(), mm(m.sigma_expected).c_str(), mm(m.sigma_total).c_str(),
                mm(m.sigma_total_expected).c_str(), pct(m.dropout_fraction).c_str());
  std::printf(
      "shadow band, box at 1.0 m before a wall at 1.5 m: expected | left right | all stages\n");
  for (const ShadowMeasurement& m : r.shadows)
    std::printf("  %-11s                      %5.2f px | %4.0f %5.0f | %4.0f %4.0f px\n",
                m.sensor.c_str(), m.expected_px, m.left_px, m.right_px, m.left_full_px,
                m.right_full_px);
  if (!r.real_levels.empty()) {
    std::printf("real Kinect office1.pcd, level spacing (mm): real | model | implied f b (px m)\n");
    for (const RealLevelBin& b : r.real_levels)
      std::printf("  %.2f-%.2f m                      %6s | %5s | %.1f\n", b.z_lo, b.z_hi,
                  mm(b.spacing, 1).c_str(), mm(b.step_formula, 1).c_str(), b.implied_fb);
  }
  for (const NoiseCriterion& c : r.criteria)
    if (!c.passed)
      std::printf("FAILED %s: %s: %s, expected %s within %s\n", c.group.c_str(), c.name.c_str(),
                  value(c, c.measured).c_str(), value(c, c.expected).c_str(), tolerance(c).c_str());
}

}  // namespace

void run_validate_noise(const ValidateNoiseOptions& a) {
  Stopwatch sw;
  const NoiseValidation r = validate_noise(a.threads);
  const double seconds = sw.seconds();
  const std::filesystem::path dir(a.out);
  const std::string json_text = noise_validation_report(r).dump(2) + "\n";
  write_file_atomic(dir / "report.json", json_text);
  write_file_atomic(dir / "report.md", report_md(r, seconds));
  write_plots(r, dir);
  if (!a.golden.empty()) write_file_atomic(a.golden, json_text);
  print_table(r);
  int passed = 0;
  for (const NoiseCriterion& c : r.criteria) passed += c.passed;
  std::printf("\n%d of %zu criteria met in %.1f s; report in %s/report.md\n", passed,
              r.criteria.size(), seconds, a.out.c_str());
  if (!r.all_passed())
    throw std::runtime_error("validate-noise: " + std::to_string(r.criteria.size() - passed) +
                             " criteria not met (see " + a.out + "/report.md)");
}

nlohmann::json noise_validation_report(const NoiseValidation& r) {
  using nlohmann::json;
  json j;
  j["all_criteria_met"] = r.all_passed();
  int passed = 0;
  json criteria = json::array();
  for (const NoiseCriterion& c : r.criteria) {
    passed += c.passed;
    criteria.push_back({{"group", c.group},
                        {"name", c.name},
                        {"unit", c.unit},
                        {"measured", num(c.measured)},
                        {"expected", num(c.expected)},
                        {"tolerance", c.tolerance},
                        {"relative", c.relative},
                        {"passed", c.passed}});
  }
  j["criteria_passed"] = passed;
  j["criteria_total"] = r.criteria.size();
  j["criteria"] = criteria;
  j["sensor"] = {{"name", r.sensor.name},
                 {"width", r.sensor.width},
                 {"fx", r.sensor.fx},
                 {"baseline", r.sensor.baseline}};
  j["fb_px_m"] = r.fb;
  j["noise"] = noise_config_json(r.noise);
  json planes = json::array();
  for (const PlaneMeasurement& m : r.planes)
    planes.push_back({{"sensor", m.sensor},
                      {"z_m", m.z},
                      {"pixels", m.pixels},
                      {"sigma_axial_m", num(m.sigma_axial)},
                      {"sigma_nguyen_m", num(m.sigma_nguyen)},
                      {"sigma_total_m", num(m.sigma_total)},
                      {"sigma_total_expected_m", num(m.sigma_total_expected)},
                      {"valid_fraction", num(m.valid_fraction)},
                      {"levels", m.levels},
                      {"spacing_lattice_m", num(m.spacing_lattice)},
                      {"spacing_reported_m", num(m.spacing_reported)},
                      {"step_formula_m", num(m.step_formula)},
                      {"step_khoshelham_m", num(m.step_khoshelham)}});
  j["planes"] = planes;
  json tilts = json::array();
  for (const TiltMeasurement& m : r.tilts)
    tilts.push_back({{"angle_deg", m.angle_deg},
                     {"pixels", m.pixels},
                     {"valid", m.valid},
                     {"sigma_axial_m", num(m.sigma_axial)},
                     {"sigma_expected_m", num(m.sigma_expected)},
                     {"sigma_nominal_m", num(m.sigma_nominal)},
                     {"sigma_total_m", num(m.sigma_total)},
                     {"sigma_total_expected_m", num(m.sigma_total_expected)},
                     {"dropout_fraction", num(m.dropout_fraction)}});
  j["tilted_planes"] = tilts;
  json shadows = json::array();
  for (const ShadowMeasurement& m : r.shadows)
    shadows.push_back({{"sensor", m.sensor},
                       {"expected_px", m.expected_px},
                       {"rows", m.rows},
                       {"left_px", num(m.left_px)},
                       {"right_px", num(m.right_px)},
                       {"left_all_stages_px", num(m.left_full_px)},
                       {"right_all_stages_px", num(m.right_full_px)}});
  j["shadow_band"] = shadows;
  json real = json::array();
  for (const RealLevelBin& b : r.real_levels)
    real.push_back({{"z_lo_m", b.z_lo},
                    {"z_hi_m", b.z_hi},
                    {"z_median_m", b.z_median},
                    {"pixels", b.pixels},
                    {"levels", b.levels},
                    {"spacing_m", num(b.spacing)},
                    {"step_formula_m", num(b.step_formula)},
                    {"implied_fb_px_m", num(b.implied_fb)}});
  j["real_kinect"] = {{"file", "tests/data/office1.pcd"}, {"bins", real}};
  return j;
}

}  // namespace kinsim::harness
