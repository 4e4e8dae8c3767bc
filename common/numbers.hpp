#pragma once
/// The project's one pi (as M_PI, without relying on the POSIX macro).

namespace kinsim {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace kinsim
