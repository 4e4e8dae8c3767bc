#pragma once
/// A count out of an untrusted JSON document. nlohmann's get<std::size_t>() converts a float or a
/// negative number as C++ does, which is undefined for 1e300 or -1; a count must be written as a
/// non-negative integer.

#include <cstdint>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace kinsim {

inline std::uint64_t json_count(const nlohmann::json& value, const std::string& what) {
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_number_integer() && value.get<std::int64_t>() >= 0) {
    return static_cast<std::uint64_t>(value.get<std::int64_t>());
  }
  throw std::runtime_error(what + " is not a count (a non-negative integer)");
}

}  // namespace kinsim
