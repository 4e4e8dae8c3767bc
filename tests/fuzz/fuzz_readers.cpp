#include "tests/fuzz/fuzz_readers.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/io/pcd_cloud.hpp"
#include "dataset/dataset_spec.hpp"
#include "recognition/global/vfh_recognizer.hpp"
#include "render/mesh/mesh_import.hpp"
#include "render/scene/noise_loader.hpp"
#include "render/scene/scene_spec.hpp"

namespace kinsim::fuzz {
namespace {

namespace fs = std::filesystem;

/// The path readers take paths, as the commands do: each input goes to a file of this
/// process's own in shared memory (or /tmp).
fs::path input_file(const std::uint8_t* data, std::size_t size, const std::string& ext) {
  static const fs::path dir = fs::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
  const fs::path file = dir / ("kinsim-fuzz-" + std::to_string(::getpid()) + ext);
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `read`, turning the reader's own error type into its message.
template <typename Error, typename Read>
std::string error_of(Read&& read) {
  try {
    read();
  } catch (const Error& e) {
    return e.what()[0] ? e.what() : "(empty message)";
  }
  return "";
}

std::string with_valid_checksum(const std::string& bytes) {
  const std::size_t magic_end = bytes.find('\n');
  const std::size_t header_end =
      magic_end == std::string::npos ? magic_end : bytes.find('\n', magic_end + 1);
  if (header_end == std::string::npos) return bytes;
  nlohmann::json header = nlohmann::json::parse(
      bytes.substr(magic_end + 1, header_end - magic_end - 1), nullptr, /*allow_exceptions=*/false);
  if (!header.is_object()) return bytes;
  const std::string payload = bytes.substr(header_end + 1);
  header["fnv1a"] = std::to_string(recognition::VfhRecognizer::payload_checksum(payload));
  return bytes.substr(0, magic_end + 1) + header.dump() + "\n" + payload;
}

}  // namespace

std::string read_pcd_bytes(const std::uint8_t* data, std::size_t size) {
  const fs::path file = input_file(data, size, ".pcd");
  return error_of<std::runtime_error>([&] {
    const core::PcdCloud cloud = core::read_pcd(file.string());
    if (cloud.height > 1) (void)core::to_organized_cloud(cloud);
  });
}

std::string read_scene_bytes(const std::uint8_t* data, std::size_t size) {
  return error_of<SceneError>(
      [&] { (void)parse_scene(text(data, size), "fuzz.yaml", "/nonexistent"); });
}

std::string read_noise_profile_bytes(const std::uint8_t* data, std::size_t size) {
  const fs::path file = input_file(data, size, ".yaml");
  return error_of<SceneError>([&] { (void)load_noise_profile(file); });
}

std::string read_dataset_spec_bytes(const std::uint8_t* data, std::size_t size) {
  return error_of<SceneError>(
      [&] { (void)parse_dataset_spec(text(data, size), "fuzz.yaml", "/nonexistent"); });
}

std::string read_gltf_bytes(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return "";
  const fs::path file = input_file(data + 1, size - 1, data[0] & 1 ? ".glb" : ".gltf");
  return error_of<MeshError>([&] { (void)import_model(file); });
}

std::string read_mesh_bytes(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return "";
  static const char* const kExtensions[] = {".ply", ".obj", ".off", ".stl"};
  const fs::path file = input_file(data + 1, size - 1, kExtensions[data[0] % 4]);
  return error_of<MeshError>([&] { (void)import_model(file); });
}

std::string read_model_file_bytes(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = with_valid_checksum(text(data, size));
  return error_of<std::runtime_error>(
      [&] { (void)recognition::VfhRecognizer::deserialize(bytes); });
}

}  // namespace kinsim::fuzz
