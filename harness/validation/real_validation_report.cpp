#include "harness/validation/real_validation_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/numbers.hpp"
#include "harness/pictures/svg_plot.hpp"

namespace kinsim::harness {

namespace {

std::string fmt(double v, int digits, double scale = 1.0) {
  if (!std::isfinite(v)) return "-";
  return fixed(v * scale, digits);
}

std::string mm(double m, int digits = 2) {
  return fmt(m, digits, 1000.0);
}

double lag(const std::vector<double>& acf, int k) {
  return int(acf.size()) >= k ? acf[k - 1] : NAN;
}

const char* pass(bool ok) {
  return ok ? "pass" : "FAIL";
}

std::string verdict_lines(const FrameVerdicts& v, const char* prefix) {
  std::ostringstream o;
  o << prefix << "sigma: median |sim/real - 1| " << fmt(v.sigma_median_deviation, 2)
    << " (<= 0.2), worst " << fmt(v.sigma_worst_deviation, 2) << " (<= 0.4): " << pass(v.sigma)
    << "\n"
    << prefix << "normal angle at 3 cm: median sim/real " << fmt(v.angle_ratio_median, 2)
    << " (0.75-1.33): " << pass(v.angle) << "\n"
    << prefix
    << "row autocorrelation, median |sim - real| at 1/8/32 px: " << fmt(v.acf_row_difference[0], 2)
    << " / " << fmt(v.acf_row_difference[1], 2) << " / " << fmt(v.acf_row_difference[2], 2)
    << " (<= 0.15): " << pass(v.acf) << "\n"
    << prefix << "level spacing within 10% or 1 mm: " << v.spacing_failures
    << " band(s) outside: " << pass(v.spacing) << "\n";
  return o.str();
}

std::string band_rows_md(const FrameComparison& f) {
  std::ostringstream o;
  o << "| z (m) | points real / sim | sigma real / sim (mm) | ratio | spacing real / sim (mm) | "
       "row acf 1 / 8 / 32 px real | sim | col acf 1 / 8 / 32 px real | sim | normal angle 1 / 2 / "
       "3 cm real (deg) | sim |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto acf = [](const std::vector<double>& a) {
    return fmt(lag(a, 1), 2) + " / " + fmt(lag(a, 8), 2) + " / " + fmt(lag(a, 32), 2);
  };
  const auto angles = [](const BandStatistics& s) {
    return fmt(s.normal_angle[0], 2) + " / " + fmt(s.normal_angle[1], 2) + " / " +
           fmt(s.normal_angle[2], 2);
  };
  for (const BandComparison& b : f.bands)
    o << "| " << fmt(b.z_lo, 1) << "-" << fmt(b.z_hi, 1) << " | " << b.real.count << " / "
      << b.sim.count << " | " << mm(b.real.sigma) << " / " << mm(b.sim.sigma) << " | "
      << fmt(b.sigma_ratio, 2) << " | " << mm(b.real.spacing, 1) << " / " << mm(b.sim.spacing, 1)
      << " | " << acf(b.real.acf_rows) << " | " << acf(b.sim.acf_rows) << " | "
      << acf(b.real.acf_cols) << " | " << acf(b.sim.acf_cols) << " | " << angles(b.real) << " | "
      << angles(b.sim) << " |\n";
  return o.str();
}

double band_mid(const BandComparison& b) {
  return 0.5 * (b.z_lo + b.z_hi);
}

Plot sigma_plot(const FrameComparison& f) {
  Plot p{"Residual sigma on the plane: " + f.file, "depth z (m)", "sigma (mm)", {}, {}};
  PlotSeries real{"real Kinect", {}, {}, "#d62728", true, false};
  PlotSeries sim{"kinsim", {}, {}, "#1f77b4", true, false};
  for (const BandComparison& b : f.bands) {
    real.x.push_back(band_mid(b)), real.y.push_back(1000 * b.real.sigma);
    if (std::isfinite(b.sim.sigma))
      sim.x.push_back(band_mid(b)), sim.y.push_back(1000 * b.sim.sigma);
  }
  p.series = {real, sim};
  return p;
}

/// Per lag, the median over the frame's bands.
std::vector<double> median_acf(const FrameComparison& f, bool sim, bool rows) {
  std::vector<double> out;
  for (int k = 1; k <= kMaxLag; ++k) {
    std::vector<double> v;
    for (const BandComparison& b : f.bands) {
      const BandStatistics& s = sim ? b.sim : b.real;
      const double x = lag(rows ? s.acf_rows : s.acf_cols, k);
      if (std::isfinite(x)) v.push_back(x);
    }
    std::sort(v.begin(), v.end());
    out.push_back(v.empty() ? NAN : v[v.size() / 2]);
  }
  return out;
}

Plot acf_plot(const FrameComparison& f) {
  Plot p{"Residual autocorrelation (median over bands): " + f.file,
         "lag (px)",
         "autocorrelation",
         {},
         {}};
  const struct {
    const char* label;
    bool sim, rows;
    const char* color;
    bool dashed;
  } kinds[] = {{"real, along rows", false, true, "#d62728", false},
               {"real, along columns", false, false, "#d62728", true},
               {"kinsim, along rows", true, true, "#1f77b4", false},
               {"kinsim, along columns", true, false, "#1f77b4", true}};
  for (const auto& k : kinds) {
    PlotSeries s{k.label, {}, {}, k.color, true, k.dashed};
    const std::vector<double> acf = median_acf(f, k.sim, k.rows);
    for (int lag = 1; lag <= kMaxLag; ++lag)
      if (std::isfinite(acf[lag - 1])) s.x.push_back(lag), s.y.push_back(acf[lag - 1]);
    p.series.push_back(s);
  }
  return p;
}

Plot angle_plot(const FrameComparison& f) {
  Plot p{
      "Median angle of PCA normals to the plane: " + f.file, "depth z (m)", "angle (deg)", {}, {}};
  const char* colors[] = {"#2ca02c", "#ff7f0e", "#9467bd"};
  for (int sim = 0; sim < 2; ++sim)
    for (std::size_t r = 0; r < kNormalRadii.size(); ++r) {
      PlotSeries s{
          std::string(sim ? "kinsim" : "real") + ", r = " + fmt(kNormalRadii[r] * 100, 0) + " cm",
          {},
          {},
          colors[r],
          true,
          sim == 1};
      for (const BandComparison& b : f.bands) {
        const double a = (sim ? b.sim : b.real).normal_angle[r];
        if (std::isfinite(a)) s.x.push_back(band_mid(b)), s.y.push_back(a);
      }
      p.series.push_back(s);
    }
  return p;
}

}  // namespace

std::string real_validation_markdown(const RealValidation& r) {
  std::ostringstream o;
  o << "# Real Kinect frames against kinsim\n\nProduced by `" << r.command << "`. Noise `"
    << r.noise_name << "`, seed " << r.options.seed << ". Per " << fmt(r.options.band_width, 1)
    << " m depth band of each frame's dominant plane (RANSAC, least-squares refinement), the same "
       "plane rendered by kinsim at the same camera-frame pose and measured on the same pixels: "
       "residual sigma (MAD x 1.4826) to the band's own least-squares plane, depth-level spacing, "
       "residual autocorrelation along rows and columns, median angle of PCA normals to the "
       "plane. **"
    << (r.passed() ? "Inside" : "Outside") << " the tolerances.**\n";
  for (std::size_t k = 0; k < r.frames.size(); ++k) {
    const FrameComparison& f = r.frames[k];
    const std::string stem = "frame" + std::to_string(k + 1);
    const Eigen::Vector3d& n = f.plane.normal;
    o << "\n## " << f.file << "\n\n"
      << f.width << " x " << f.height << "; plane normal (" << fmt(n.x(), 3) << ", "
      << fmt(n.y(), 3) << ", " << fmt(n.z(), 3) << "), distance " << fmt(f.plane.offset, 3)
      << " m, " << f.mask_pixels << " pixels in the mask, mean colour " << f.plane_color[0] << " "
      << f.plane_color[1] << " " << f.plane_color[2] << "; loss " << fmt(real_frame_loss(f), 3)
      << ".\n\n"
      << band_rows_md(f) << "\n"
      << verdict_lines(f.verdicts, "- ") << "\n![sigma](" << stem << "_sigma.svg)\n\n![acf]("
      << stem << "_autocorrelation.svg)\n\n![angle](" << stem << "_normal_angle.svg)\n";
  }
  return o.str();
}

void write_real_validation_plots(const RealValidation& r, const std::filesystem::path& dir) {
  for (std::size_t k = 0; k < r.frames.size(); ++k) {
    const std::string stem = "frame" + std::to_string(k + 1);
    write_file_atomic(dir / (stem + "_sigma.svg"), sigma_plot(r.frames[k]).svg());
    write_file_atomic(dir / (stem + "_autocorrelation.svg"), acf_plot(r.frames[k]).svg());
    write_file_atomic(dir / (stem + "_normal_angle.svg"), angle_plot(r.frames[k]).svg());
  }
}

void write_real_validation_report(const RealValidation& r, const std::filesystem::path& dir) {
  write_file_atomic(dir / "result.json", real_validation_json(r).dump(2) + "\n");
  write_file_atomic(dir / "result.md", real_validation_markdown(r));
  write_real_validation_plots(r, dir);
}

void print_real_validation_table(const RealValidation& r, std::FILE* out) {
  for (const FrameComparison& f : r.frames) {
    std::fprintf(out, "%s (%d x %d, plane of %d pixels)\n", f.file.c_str(), f.width, f.height,
                 f.mask_pixels);
    std::fprintf(out,
                 "  z (m)     points  sigma real/sim (mm)  spacing real/sim  row acf 1/8/32 real"
                 "  | sim             angle 3cm real/sim\n");
    for (const BandComparison& b : f.bands)
      std::fprintf(out,
                   "  %.1f-%.1f %7d  %6s %6s        %5s %5s      %5s %5s %5s | %5s %5s %5s  "
                   "%6s %6s\n",
                   b.z_lo, b.z_hi, b.real.count, mm(b.real.sigma).c_str(), mm(b.sim.sigma).c_str(),
                   mm(b.real.spacing, 1).c_str(), mm(b.sim.spacing, 1).c_str(),
                   fmt(lag(b.real.acf_rows, 1), 2).c_str(), fmt(lag(b.real.acf_rows, 8), 2).c_str(),
                   fmt(lag(b.real.acf_rows, 32), 2).c_str(), fmt(lag(b.sim.acf_rows, 1), 2).c_str(),
                   fmt(lag(b.sim.acf_rows, 8), 2).c_str(), fmt(lag(b.sim.acf_rows, 32), 2).c_str(),
                   fmt(b.real.normal_angle[2], 2).c_str(), fmt(b.sim.normal_angle[2], 2).c_str());
    std::fputs(verdict_lines(f.verdicts, "  ").c_str(), out);
  }
}

}  // namespace kinsim::harness
