#include "procedural/parameter_draw.hpp"

namespace kinsim::procedural {

namespace {
constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ull;

std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
}  // namespace

ParameterDraw::ParameterDraw(std::string_view generator, std::uint64_t seed) {
  // FNV-1a of the name keeps the streams of different generators apart.
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (char c : generator) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
  state_ = mix(h ^ mix(seed + kGolden));
}

std::uint64_t ParameterDraw::next() {
  state_ += kGolden;
  return mix(state_);
}

double ParameterDraw::uniform(double lo, double hi) {
  const double unit = static_cast<double>(next() >> 11) * 0x1.0p-53;  // [0, 1)
  return lo + (hi - lo) * unit;
}

int ParameterDraw::integer(int lo, int hi) {
  if (hi <= lo) return lo;
  const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
  return lo + static_cast<int>(next() % span);  // bias below 2^-40 for spans this small
}

bool ParameterDraw::chance(double p) {
  return uniform(0.0, 1.0) < p;
}

}  // namespace kinsim::procedural
