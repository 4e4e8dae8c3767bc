#pragma once
/// Every reader of untrusted input, called as the commands call it, for the fuzz targets and for
/// the corpus regression test. Each returns "" when the input was read and the reader's one-line
/// error otherwise; any other exception escapes (and is a finding).

#include <cstddef>
#include <cstdint>
#include <string>

namespace kinsim::fuzz {

using Reader = std::string (*)(const std::uint8_t* data, std::size_t size);

std::string read_pcd_bytes(const std::uint8_t* data, std::size_t size);
std::string read_scene_bytes(const std::uint8_t* data, std::size_t size);
std::string read_noise_profile_bytes(const std::uint8_t* data, std::size_t size);
std::string read_dataset_spec_bytes(const std::uint8_t* data, std::size_t size);
/// First byte: odd .glb, even .gltf; the rest is the file.
std::string read_gltf_bytes(const std::uint8_t* data, std::size_t size);
/// First byte modulo 4: .ply, .obj, .off, .stl; the rest is the file.
std::string read_mesh_bytes(const std::uint8_t* data, std::size_t size);
/// The header's checksum is made valid first, as a deliberate attacker would.
std::string read_model_file_bytes(const std::uint8_t* data, std::size_t size);

struct NamedReader {
  const char* corpus;  ///< folder under tests/fuzz/corpus/
  Reader read;
};

inline constexpr NamedReader kReaders[] = {
    {"pcd", read_pcd_bytes},
    {"scene", read_scene_bytes},
    {"noise_profile", read_noise_profile_bytes},
    {"dataset_spec", read_dataset_spec_bytes},
    {"gltf", read_gltf_bytes},
    {"mesh", read_mesh_bytes},
    {"model_file", read_model_file_bytes},
};

}  // namespace kinsim::fuzz
