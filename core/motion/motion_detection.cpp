#include "core/motion/motion_detection.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "common/numbers.hpp"
#include "common/parallel.hpp"
#include "common/simd.hpp"
#include "core/motion/connected_regions.hpp"
#include "core/motion/turn_noise.hpp"

namespace kinsim::core {

namespace {

/// The per-pixel flags (MotionFlags), and where a pixel an explanation accounts for keeps them
/// until the clean-up (shifted up by kExplainedShift): not motion by itself, but part of a
/// moving region's rim when it touches one (see restore_rim_row).
constexpr std::uint8_t kFlags = MotionFlags::kMovedHere | MotionFlags::kMovedAway;
constexpr int kExplainedShift = 4;

/// Rows per task: a VGA frame splits into a few dozen tasks, enough to balance two cores.
constexpr std::size_t kRowGrain = 16;

/// The per-pixel test, branch-free so that it vectorizes: for one row, the flags each pixel
/// gets from its own depths and normals. `p` and `c` are the rows' x y z triples; `np`, `nc`
/// their normals and `kp`, `kc` their curvatures (normals null: no turn test).
struct RowTest {
  DepthChangeThreshold::Polynomial limit;
  TurnNoise turn;  // per depth band, the dot product below which normals turned
  float max_curvature = 0;
  bool appear_vanish = true;
};

// Bitwise & and | on purpose: short-circuit operators would be branches, and no vectors.
KINSIM_SIMD_CLONES
void candidate_row(const float* p, const float* c, int width, const RowTest& t, std::uint8_t* out) {
  const int av = t.appear_vanish;
  for (int u = 0; u < width; ++u) {
    const float zp = p[3 * u + 2], zc = c[3 * u + 2];
    const int pv = zp == zp, cv = zc == zc;
    const float zm = zp > zc ? zp : zc;
    const float limit = t.limit(zm);
    const float dz = zc - zp;  // NaN unless both have returns: every comparison false
    const int nearer = dz<-limit, farther = dz> limit;
    const int appear = av & (pv ^ 1) & cv, vanish = av & pv & (cv ^ 1);
    out[u] = std::uint8_t((nearer | appear) | ((farther | vanish) << 1));
  }
}

KINSIM_SIMD_CLONES
void candidate_row_turn(const float* p, const float* c, const float* np, const float* nc,
                        const float* kp, const float* kc, int width, const RowTest& t,
                        std::uint8_t* out) {
  const int av = t.appear_vanish;
  for (int u = 0; u < width; ++u) {
    const float zp = p[3 * u + 2], zc = c[3 * u + 2];
    const int pv = zp == zp, cv = zc == zc;
    const float zm = zp > zc ? zp : zc;
    const float limit = t.limit(zm);
    const float dz = zc - zp;
    const int nearer = dz<-limit, farther = dz> limit;
    const float dot =
        np[3 * u] * nc[3 * u] + np[3 * u + 1] * nc[3 * u + 1] + np[3 * u + 2] * nc[3 * u + 2];
    // Trusted normals that turned, where the depth stayed: the same place, a turned surface.
    // NaN normals or curvatures never compare true.
    const int turned = (dz <= limit) & (dz >= -limit) & (dot < t.turn.limit_at(zm)) &
                       (kp[u] <= t.max_curvature) & (kc[u] <= t.max_curvature);
    const int appear = av & (pv ^ 1) & cv, vanish = av & pv & (cv ^ 1);
    out[u] = std::uint8_t((nearer | appear | turned) | ((farther | vanish | turned) << 1));
  }
}

/// Whether some pixel x in (u, reach] of a row with depths `depths` holds a surface nearer than
/// z whose projector shadow reaches pixel u: x - u <= fb (1/zo - 1/z) + margin, evaluated as
/// zo ((x - u - margin) / fb + 1/z) <= 1 for 0 < zo < z (one multiplication a pixel; NaN
/// compares false). Blocks of sixteen pixels are tested without branches, so they vectorize.
KINSIM_SIMD_CLONES
bool shadow_caster(const float* depths, int u, int reach, float z, float inv_fb, int margin) {
  const float inv_z = 1 / z;
  for (int x0 = u + 1; x0 <= reach; x0 += 16) {
    const int x1 = std::min(reach, x0 + 15);
    int hit = 0;
    for (int x = x0; x <= x1; ++x) {
      const float zo = depths[x];
      const float k = float(x - u - margin) * inv_fb + inv_z;
      hit |= int(zo < z) & int(zo * k <= 1.0f);
    }
    if (hit) return true;
  }
  return false;
}

/// The 8-neighbour explanation of pixel i (off the border): the current surface seen at a
/// neighbour before, or the previous one seen at a neighbour now, at the same depth and (with
/// normals) not turned. The neighbours' values are gathered into lanes, one per neighbour, and
/// tested together; the arithmetic is the scalar test's, Eigen's dot order (x + (y + z))
/// included.
KINSIM_SIMD_CLONES
bool nearby_8(const Eigen::Vector3f* prev, const Eigen::Vector3f* cur,
              const Eigen::Vector3f* prev_n, const Eigen::Vector3f* cur_n, const float* prev_c,
              const float* cur_c, std::size_t i, int width,
              const DepthChangeThreshold::Polynomial& limit, const TurnNoise& turn,
              float max_curvature) {
  const std::ptrdiff_t w = width;
  const std::ptrdiff_t offsets[8] = {-w - 1, -w, -w + 1, -1, 1, w - 1, w, w + 1};
  const float zp = prev[i].z(), zc = cur[i].z();
  float zpk[8], zck[8];
  for (int j = 0; j < 8; ++j) {
    const std::size_t k = std::size_t(std::ptrdiff_t(i) + offsets[j]);
    zpk[j] = prev[k].z(), zck[j] = cur[k].z();
  }
  const auto same_depth = [&](float za, float zb) {
    return int(std::abs(zb - za) <= limit(za > zb ? za : zb));
  };
  int found = 0;
  if (!prev_n) {
    for (int j = 0; j < 8; ++j) found |= same_depth(zpk[j], zc) | same_depth(zp, zck[j]);
    return found != 0;
  }
  float pnx[8], pny[8], pnz[8], cnx[8], cny[8], cnz[8], pck[8], cck[8];
  for (int j = 0; j < 8; ++j) {
    const std::size_t k = std::size_t(std::ptrdiff_t(i) + offsets[j]);
    pnx[j] = prev_n[k].x(), pny[j] = prev_n[k].y(), pnz[j] = prev_n[k].z();
    cnx[j] = cur_n[k].x(), cny[j] = cur_n[k].y(), cnz[j] = cur_n[k].z();
    pck[j] = prev_c[k], cck[j] = cur_c[k];
  }
  const Eigen::Vector3f np = prev_n[i], nc = cur_n[i];
  const float cos_angle = turn.limit_at(zp > zc ? zp : zc);
  const int tp = prev_c[i] <= max_curvature, tc = cur_c[i] <= max_curvature;
  for (int j = 0; j < 8; ++j) {
    // The current surface seen at neighbour k before, or the previous one seen at k now.
    const float dot_from = pnx[j] * nc.x() + (pny[j] * nc.y() + pnz[j] * nc.z());
    const float dot_to = np.x() * cnx[j] + (np.y() * cny[j] + np.z() * cnz[j]);
    const int turned_from = tc & int(pck[j] <= max_curvature) & int(dot_from < cos_angle);
    const int turned_to = tp & int(cck[j] <= max_curvature) & int(dot_to < cos_angle);
    found |=
        (same_depth(zpk[j], zc) & (turned_from ^ 1)) | (same_depth(zp, zck[j]) & (turned_to ^ 1));
  }
  return found != 0;
}

/// The explanations that clear a candidate, pixel by pixel: few pixels are candidates.
struct Explanation {
  DepthChangeThreshold::Polynomial limit;
  const TurnNoise* turn = nullptr;
  float max_curvature = 0;
  int search_px = 1;
  float shadow_fb = 0;  // px m: stream focal length * baseline; 0: no shadow test
  int shadow_margin_px = 0;
  int width = 0, height = 0;
  const Eigen::Vector3f *prev = nullptr, *cur = nullptr;      // points
  const Eigen::Vector3f *prev_n = nullptr, *cur_n = nullptr;  // normals, or null
  const float *prev_c = nullptr, *cur_c = nullptr;            // curvatures, with normals

  /// Both normals are known and trusted, and turn by more than the angle.
  bool turned(std::size_t a, std::size_t b) const {
    if (!prev_n) return false;
    if (!(prev_c[a] <= max_curvature && cur_c[b] <= max_curvature)) return false;
    return prev_n[a].dot(cur_n[b]) < turn->limit_at(std::max(prev[a].z(), cur[b].z()));
  }

  /// Depths za (previous frame) and zb (current) are the same surface's: within the threshold.
  /// False when either is NaN.
  bool same_depth(float za, float zb) const {
    return std::abs(zb - za) <= limit(za > zb ? za : zb);
  }

  /// Lateral noise moves a static picture by about a pixel (sigma 0.5 px, Nguyen et al. 2012;
  /// Handa et al. 2014): a change is explained when the current surface was seen within
  /// search_px pixels in the previous frame, or the previous surface is still seen that near
  /// (same depth within the threshold, normals not turned).
  bool nearby(int u, int v) const {
    if (search_px == 1 && u > 0 && v > 0 && u + 1 < width && v + 1 < height)
      return nearby_interior(std::size_t(v) * width + u);
    const std::size_t i = std::size_t(v) * width + u;
    const float zp = prev[i].z(), zc = cur[i].z();
    const int v0 = std::max(0, v - search_px), v1 = std::min(height - 1, v + search_px);
    const int u0 = std::max(0, u - search_px), u1 = std::min(width - 1, u + search_px);
    for (int y = v0; y <= v1; ++y)
      for (int x = u0; x <= u1; ++x) {
        const std::size_t k = std::size_t(y) * width + x;
        if (k == i) continue;
        if (same_depth(prev[k].z(), zc) && !turned(k, i)) return true;
        if (same_depth(zp, cur[k].z()) && !turned(i, k)) return true;
      }
    return false;
  }

  /// nearby() for the 8-neighbourhood of a pixel off the border, without branches: all 16
  /// comparisons, combined with bitwise operators (a candidate's outcome is unpredictable).
  bool nearby_interior(std::size_t i) const {
    return nearby_8(prev, cur, prev_n, cur_n, prev_c, cur_c, i, width, limit, *turn, max_curvature);
  }

  /// Pixel u of a row, at depth z in one frame, has no return in the other, whose depths along
  /// that row are `depths`, because a nearer surface there stands between it and the projector
  /// (at +x): it lies in that surface's projector shadow, f b (1/z' - 1/z) pixels wide, widened
  /// by the correlation window's dropouts beside the edge.
  bool shadowed(const float* depths, int u, float z) const {
    if (!(shadow_fb > 0)) return false;
    // No surface nearer than the Kinect's nearest return (0.5 m, OpenNI) casts a wider shadow.
    constexpr float kNearest = 0.5f;
    const int reach =
        std::min(width - 1, u + int(shadow_fb * (1 / kNearest - 1 / z)) + shadow_margin_px);
    return shadow_caster(depths, u, reach, z, 1 / shadow_fb, shadow_margin_px);
  }

  /// Clears the candidates of row v that an explanation accounts for; `depths` is scratch for
  /// the row's depths in both frames (2·width floats).
  void apply(int v, std::uint8_t* flags, float* depths) const {
    const std::size_t row = std::size_t(v) * width;
    bool gathered = false;
    float* prev_z = depths;
    float* cur_z = depths + width;
    for (int u = 0; u < width; ++u) {
      // Candidates are few: skip eight clear pixels at a time.
      if (u + 8 <= width) {
        std::uint64_t word;
        std::memcpy(&word, flags + u, 8);
        if (word == 0) {
          u += 7;
          continue;
        }
      }
      if (!flags[u]) continue;
      const float zp = prev[row + u].z(), zc = cur[row + u].z();
      const bool pv = !std::isnan(zp), cv = !std::isnan(zc);
      // A return regained from, or lost to, a nearer surface's projector shadow.
      if (pv != cv && !gathered) {
        for (int x = 0; x < width; ++x) prev_z[x] = prev[row + x].z(), cur_z[x] = cur[row + x].z();
        gathered = true;
      }
      if (pv != cv && (cv ? shadowed(prev_z, u, zc) : shadowed(cur_z, u, zp)))
        flags[u] = 0;
      else if (search_px > 0 && nearby(u, v))
        flags[u] = std::uint8_t(flags[u] << kExplainedShift);
    }
  }
};

/// KTH Algorithm 1's neighbour test on one row of the padded change image (stride width + 2,
/// `row` points at the row's first interior pixel): keep a changed pixel with at least
/// min_neighbours changed 8-neighbours.
KINSIM_SIMD_CLONES
void neighbour_row(const std::uint8_t* row, std::size_t stride, int width, int min_neighbours,
                   std::uint8_t* out, int counts[3]) {
  const std::uint8_t* up = row - stride;
  const std::uint8_t* down = row + stride;
  int changed = 0, kept = 0, explained = 0;
  auto on = [](std::uint8_t f) { return (f & kFlags) != 0; };
  for (int u = 0; u < width; ++u) {
    const int count = on(up[u - 1]) + on(up[u]) + on(up[u + 1]) + on(row[u - 1]) + on(row[u + 1]) +
                      on(down[u - 1]) + on(down[u]) + on(down[u + 1]);
    const std::uint8_t own = row[u] & kFlags;
    const std::uint8_t f = count >= min_neighbours ? own : std::uint8_t(0);
    out[u] = f;
    changed += own != 0;
    kept += f != 0;
    explained += (row[u] >> kExplainedShift) != 0;
  }
  counts[0] = changed, counts[1] = kept, counts[2] = explained;
}

/// The neighbour test takes a pixel off every region's rim, where fewer neighbours can be
/// inside it, and the lateral-noise explanation takes the outermost ring of a moving surface (a
/// pixel away it saw itself): a changed or explained pixel that touches a kept one
/// (8-neighbourhood of the padded kept image) comes back, so regions keep their outline while
/// lone noise and static edges stay gone.
KINSIM_SIMD_CLONES
void restore_rim_row(const std::uint8_t* changed, const std::uint8_t* kept, std::size_t stride,
                     int width, std::uint8_t* out) {
  const std::uint8_t* up = kept - stride;
  const std::uint8_t* down = kept + stride;
  for (int u = 0; u < width; ++u) {
    const bool touches = (up[u - 1] | up[u] | up[u + 1] | kept[u - 1] | kept[u] | kept[u + 1] |
                          down[u - 1] | down[u] | down[u + 1]) != 0;
    const std::uint8_t flags = (changed[u] & kFlags) | (changed[u] >> kExplainedShift);
    out[u] = touches ? flags : std::uint8_t(0);
  }
}

/// Sizes a padded image (height + 2 rows of `stride`) and zeroes its border; the row loops
/// write every interior pixel.
void pad_border(std::vector<std::uint8_t>& image, std::size_t stride, int height) {
  image.resize(stride * std::size_t(height + 2));
  std::fill(image.begin(), image.begin() + std::ptrdiff_t(stride), 0);
  std::fill(image.end() - std::ptrdiff_t(stride), image.end(), 0);
  for (int v = 1; v <= height; ++v) {
    image[std::size_t(v) * stride] = 0;
    image[std::size_t(v) * stride + stride - 1] = 0;
  }
}

void check_frame(const OrganizedCloud& c, const NormalCloud& normals, const char* which) {
  if (!c.organized()) throw std::invalid_argument(std::string(which) + " cloud is not organized");
  if (!normals.normals.empty() && normals.normals.size() != c.size())
    throw std::invalid_argument(std::string(which) + " normals do not match its points");
  if (!normals.curvature.empty() && normals.curvature.size() != c.size())
    throw std::invalid_argument(std::string(which) + " curvatures do not match its points");
}

/// Drops the regions in which fewer than `min_share` of the pixels changed depth, appeared or
/// vanished: the others carry both flags, the turn test's mark.
void drop_turn_only_regions(std::vector<RegionSpan>& spans, const std::vector<int>& region_pixels,
                            float min_share, std::vector<std::uint8_t>& mask) {
  std::size_t kept = 0;
  for (const RegionSpan& s : spans) {
    std::size_t by_depth = 0;
    for (std::size_t q = s.begin; q < s.end; ++q)
      by_depth += mask[std::size_t(region_pixels[q])] != kFlags;
    if (float(by_depth) >= min_share * float(s.size())) {
      spans[kept++] = s;
      continue;
    }
    for (std::size_t q = s.begin; q < s.end; ++q) mask[std::size_t(region_pixels[q])] = 0;
  }
  spans.resize(kept);
}

/// Each region's box, flag counts and the centroid of its points that moved here.
void summarize_regions(const std::vector<RegionSpan>& spans, const std::vector<int>& region_pixels,
                       const OrganizedCloud& cur, MotionResult& r) {
  const int W = cur.width, H = cur.height;
  r.regions.clear();
  r.moving_pixels = 0;
  for (const RegionSpan& s : spans) {
    MotionRegion g;
    g.u_min = W, g.v_min = H, g.u_max = -1, g.v_max = -1;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t q = s.begin; q < s.end; ++q) {
      const int p = region_pixels[q];
      const int v = p / W, u = p - v * W;
      g.u_min = std::min(g.u_min, u), g.u_max = std::max(g.u_max, u);
      g.v_min = std::min(g.v_min, v), g.v_max = std::max(g.v_max, v);
      const std::uint8_t f = r.mask[std::size_t(p)];
      g.moved_here += (f & MotionFlags::kMovedHere) != 0;
      g.moved_away += (f & MotionFlags::kMovedAway) != 0;
      if ((f & MotionFlags::kMovedHere) && cur.valid(std::size_t(p))) {
        sum += cur.points[std::size_t(p)].cast<double>();
        ++g.points;
      }
    }
    g.pixels = int(s.size());
    if (g.points > 0) g.centroid = (sum / g.points).cast<float>();
    r.moving_pixels += s.size();
    r.regions.push_back(g);
  }
}

/// The valid pixels flagged as moved here, and their points.
void collect_moving_points(const OrganizedCloud& cur, MotionResult& r) {
  const std::size_t n = cur.size();
  r.moving_indices.clear();
  r.moving_points.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (i + 8 <= n && i % 8 == 0) {  // the mask is mostly empty: skip it a word at a time
      std::uint64_t word;
      std::memcpy(&word, &r.mask[i], 8);
      if (word == 0) {
        i += 7;
        continue;
      }
    }
    if ((r.mask[i] & MotionFlags::kMovedHere) && cur.valid(i)) {
      r.moving_indices.push_back(int(i));
      r.moving_points.push_back(cur.points[i]);
    }
  }
}

/// The second look at each candidate pixel, with the row test's thresholds.
Explanation explanation(const RowTest& test, const MotionOptions& options,
                        const OrganizedCloud& prev, const OrganizedCloud& cur) {
  Explanation why;
  why.limit = test.limit;
  why.turn = &test.turn;
  why.max_curvature = test.max_curvature;
  why.search_px = options.search_px;
  why.shadow_fb = float(cur.intrinsics.fx * double(options.baseline));
  why.shadow_margin_px = options.shadow_margin_px;
  why.width = cur.width, why.height = cur.height;
  why.prev = prev.points.data(), why.cur = cur.points.data();
  return why;
}

}  // namespace

MotionResult MotionDetector::detect(const OrganizedCloud& prev, const NormalCloud& prev_normals,
                                    const OrganizedCloud& cur, const NormalCloud& cur_normals) {
  MotionResult r;
  detect(prev, prev_normals, cur, cur_normals, r);
  return r;
}

void MotionDetector::detect(const OrganizedCloud& prev, const NormalCloud& prev_normals,
                            const OrganizedCloud& cur, const NormalCloud& cur_normals,
                            MotionResult& r) {
  check_frame(prev, prev_normals, "previous");
  check_frame(cur, cur_normals, "current");
  if (prev.width != cur.width || prev.height != cur.height)
    throw std::invalid_argument("the clouds differ in size");
  const int W = cur.width, H = cur.height;
  const std::size_t n = cur.size(), stride = std::size_t(W) + 2;

  const bool normals = !prev_normals.normals.empty() && !cur_normals.normals.empty();
  const bool curvatures = normals && options_.max_curvature > 0 &&
                          !prev_normals.curvature.empty() && !cur_normals.curvature.empty();
  RowTest test;
  test.limit = options_.depth.polynomial();
  // Without curvatures every normal is trusted: a curvature of 0 against a bound of 1.
  test.max_curvature = curvatures ? options_.max_curvature : 1.0f;
  test.appear_vanish = options_.appear_vanish;
  if (normals && !curvatures) no_curvature_.assign(n, 0.0f);
  const float* prev_c = curvatures ? prev_normals.curvature.data() : no_curvature_.data();
  const float* cur_c = curvatures ? cur_normals.curvature.data() : no_curvature_.data();
  const TurnNoiseOptions turn{options_.normal_angle_deg, options_.turn_median_factor};
  if (normals)
    test.turn = measure_turn_noise(prev.points.data(), cur.points.data(),
                                   prev_normals.normals.data(), cur_normals.normals.data(), prev_c,
                                   cur_c, W, H, test.limit, test.max_curvature, turn);

  Explanation why = explanation(test, options_, prev, cur);
  if (normals) {
    why.prev_n = prev_normals.normals.data(), why.cur_n = cur_normals.normals.data();
    why.prev_c = prev_c, why.cur_c = cur_c;
  }

  // The change image, padded by a border of zeros so the neighbour test needs no bounds checks.
  pad_border(changed_, stride, H);
  r.width = W, r.height = H;
  r.mask.resize(n);
  const int threads = options_.threads;
  parallel_for(
      std::size_t(H), threads,
      [&](std::size_t v) {
        const std::size_t i = v * std::size_t(W);
        std::uint8_t* out = changed_.data() + (v + 1) * stride + 1;
        const float* p = prev.points[i].data();
        const float* c = cur.points[i].data();
        if (normals)
          candidate_row_turn(p, c, prev_normals.normals[i].data(), cur_normals.normals[i].data(),
                             prev_c + i, cur_c + i, W, test, out);
        else
          candidate_row(p, c, W, test, out);
        thread_local std::vector<float> depths;
        depths.resize(2 * std::size_t(W));
        why.apply(int(v), out, depths.data());
      },
      kRowGrain);
  row_counts_.resize(3 * std::size_t(H));
  const bool restore = options_.restore_rim;
  if (restore) pad_border(kept_, stride, H);
  parallel_for(
      std::size_t(H), threads,
      [&](std::size_t v) {
        std::uint8_t* out =
            restore ? kept_.data() + (v + 1) * stride + 1 : r.mask.data() + v * std::size_t(W);
        neighbour_row(changed_.data() + (v + 1) * stride + 1, stride, W, options_.min_neighbours,
                      out, &row_counts_[3 * v]);
      },
      kRowGrain);
  if (restore)
    parallel_for(
        std::size_t(H), threads,
        [&](std::size_t v) {
          std::uint8_t* out = r.mask.data() + v * std::size_t(W);
          const std::uint8_t* kept = kept_.data() + (v + 1) * stride + 1;
          const int* counts = &row_counts_[3 * v];
          // Most rows: nothing changed, or everything that changed was kept.
          if (counts[0] == counts[1] && counts[2] == 0)
            std::copy(kept, kept + W, out);
          else
            restore_rim_row(changed_.data() + (v + 1) * stride + 1, kept, stride, W, out);
        },
        kRowGrain);
  r.changed_pixels = r.kept_pixels = 0;
  for (int v = 0; v < H; ++v) {
    r.changed_pixels += std::size_t(row_counts_[3 * std::size_t(v)]);
    r.kept_pixels += std::size_t(row_counts_[3 * std::size_t(v) + 1]);
  }

  std::vector<RegionSpan> spans =
      connected_regions(r.mask, W, H, options_.min_region_pixels, region_pixels_);
  if (normals && options_.min_depth_share > 0)
    drop_turn_only_regions(spans, region_pixels_, options_.min_depth_share, r.mask);

  // Regions and moving points, one thread: sums in a fixed order.
  summarize_regions(spans, region_pixels_, cur, r);
  collect_moving_points(cur, r);
}

}  // namespace kinsim::core
