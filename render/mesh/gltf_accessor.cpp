#include "render/mesh/gltf_accessor.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

#include <tiny_gltf.h>

namespace kinsim::mesh_import_detail {
namespace {

namespace fs = std::filesystem;

/// The component types glTF 2.0 allows in accessors (tinygltf also accepts INT and DOUBLE).
bool valid_component_type(int type) {
  return type == TINYGLTF_COMPONENT_TYPE_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         type == TINYGLTF_COMPONENT_TYPE_SHORT || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT || type == TINYGLTF_COMPONENT_TYPE_FLOAT;
}

double read_component(const unsigned char* p, int type, bool normalized) {
  auto load = [p](auto v) {
    std::memcpy(&v, p, sizeof(v));
    return v;
  };
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return load(float{});
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = load(std::int8_t{});
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double v = load(std::uint8_t{});
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double v = load(std::int16_t{});
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double v = load(std::uint16_t{});
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      const double v = load(std::uint32_t{});
      return normalized ? v / 4294967295.0 : v;
    }
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

/// Reads `count` elements of `components` values from bufferView `view_index`, `offset` bytes in.
/// byteStride 0 means tightly packed elements.
void read_view(const tinygltf::Model& doc, const fs::path& file, int view_index, std::size_t offset,
               std::size_t count, int components, int type, bool normalized, double* out) {
  if (!valid_component_type(type)) fail(file, "unsupported component type " + std::to_string(type));
  const tinygltf::BufferView& v = gltf_item(doc.bufferViews, view_index, "bufferView", file);
  const std::vector<unsigned char>& data = gltf_item(doc.buffers, v.buffer, "buffer", file).data;
  if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset) {
    fail(file, "bufferView " + std::to_string(view_index) + " overruns its buffer");
  }
  const std::size_t size = static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(type));
  const std::size_t element = size * components;
  const std::size_t stride = v.byteStride ? v.byteStride : element;
  if (stride < element || stride % size != 0) {
    fail(file, "bufferView " + std::to_string(view_index) + " has an unusable byteStride");
  }
  if (count == 0) return;
  const bool fits = offset <= v.byteLength && element <= v.byteLength - offset &&
                    count - 1 <= (v.byteLength - offset - element) / stride;
  if (!fits) fail(file, "accessor data overruns bufferView " + std::to_string(view_index));
  const unsigned char* base = data.data() + v.byteOffset + offset;
  for (std::size_t i = 0; i < count; ++i) {
    for (int c = 0; c < components; ++c) {
      out[i * components + c] = read_component(base + i * stride + c * size, type, normalized);
    }
  }
}

}  // namespace

GltfAccessor read_gltf_accessor(const tinygltf::Model& doc, int index, const fs::path& file) {
  const tinygltf::Accessor& a = gltf_item(doc.accessors, index, "accessor", file);
  const std::string name = "accessor " + std::to_string(index);
  GltfAccessor out;
  out.components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  if (out.components <= 0) fail(file, name + " has an unknown type");
  if (!valid_component_type(a.componentType)) {
    fail(file, name + " has an unsupported component type");
  }
  const std::size_t element =
      static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(a.componentType)) * out.components;
  // A hostile count must not allocate before read_view's range check can reject it.
  const std::size_t limit =
      a.bufferView >= 0
          ? gltf_item(doc.bufferViews, a.bufferView, "bufferView", file).byteLength / element + 1
          : std::size_t{1} << 24;
  if (a.count > limit) fail(file, name + " holds more elements than its data");
  out.values.assign(a.count * out.components, 0.0);
  if (a.bufferView >= 0) {
    read_view(doc, file, a.bufferView, a.byteOffset, a.count, out.components, a.componentType,
              a.normalized, out.values.data());
  }
  if (!a.sparse.isSparse) return out;
  if (a.sparse.count < 0 || static_cast<std::size_t>(a.sparse.count) > a.count) {
    fail(file, name + " has more sparse values than elements");
  }
  if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0) {
    fail(file, name + " has a negative sparse byteOffset");
  }
  const std::size_t n = static_cast<std::size_t>(a.sparse.count);
  std::vector<double> where(n);
  std::vector<double> values(n * out.components);
  read_view(doc, file, a.sparse.indices.bufferView,
            static_cast<std::size_t>(a.sparse.indices.byteOffset), n, 1,
            a.sparse.indices.componentType, false, where.data());
  read_view(doc, file, a.sparse.values.bufferView,
            static_cast<std::size_t>(a.sparse.values.byteOffset), n, out.components,
            a.componentType, a.normalized, values.data());
  for (std::size_t i = 0; i < n; ++i) {
    if (!(where[i] >= 0.0 && where[i] < static_cast<double>(a.count))) {
      fail(file, name + " has a sparse index out of range");
    }
    std::copy_n(values.begin() + i * out.components, out.components,
                out.values.begin() + static_cast<std::size_t>(where[i]) * out.components);
  }
  return out;
}

}  // namespace kinsim::mesh_import_detail
