// glTF accessor decoding with every byte range checked against the loaded buffers.
#include "GltfAccessor.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include "cavern/base/Error.h"

namespace cavern {

static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian; cavern reads them in place");

namespace {

int componentBytes(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

int vectorComponents(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;  // matrices are not read by cavern
  }
}

double component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t v; std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      uint8_t v; std::memcpy(&v, p, 1);
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v; std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v; std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v; std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      float v; std::memcpy(&v, p, 4);
      return v;
    }
  }
}

}  // namespace

std::string accessorKind(const tinygltf::Accessor& a) {
  std::string type;
  switch (a.type) {
    case TINYGLTF_TYPE_SCALAR: type = "SCALAR"; break;
    case TINYGLTF_TYPE_VEC2: type = "VEC2"; break;
    case TINYGLTF_TYPE_VEC3: type = "VEC3"; break;
    case TINYGLTF_TYPE_VEC4: type = "VEC4"; break;
    case TINYGLTF_TYPE_MAT2: type = "MAT2"; break;
    case TINYGLTF_TYPE_MAT3: type = "MAT3"; break;
    case TINYGLTF_TYPE_MAT4: type = "MAT4"; break;
    default: type = "?"; break;
  }
  std::string comp;
  switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: comp = "BYTE"; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: comp = "UNSIGNED_BYTE"; break;
    case TINYGLTF_COMPONENT_TYPE_SHORT: comp = "SHORT"; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: comp = "UNSIGNED_SHORT"; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: comp = "UNSIGNED_INT"; break;
    case TINYGLTF_COMPONENT_TYPE_FLOAT: comp = "FLOAT"; break;
    default: comp = "?"; break;
  }
  return type + " " + (a.normalized ? "normalized " : "") + comp;
}

void AccessorReader::fail(const std::string& path, const std::string& problem) const {
  throw InputError(mFile, 0, path, problem);
}

template <class Sink>
void AccessorReader::read(int index, const std::string& path, bool normalizeIntegers, Sink&& sink) const {
  const tinygltf::Accessor& a = accessor(index, path);
  const std::string where = "accessors[" + std::to_string(index) + "]";
  const int compBytes = componentBytes(a.componentType);
  const int components = vectorComponents(a.type);
  if (compBytes == 0 || components == 0) fail(path, where + " is " + accessorKind(a) + ", which cavern cannot read here");
  const bool normalized = normalizeIntegers && a.normalized;
  const uint64_t elemBytes = uint64_t(compBytes) * uint64_t(components);
  const uint64_t count = a.count;

  // The bytes of `n` elements `stride` apart from `offset` in buffer view `view`, checked.
  auto locate = [&](int view, uint64_t offset, uint64_t n, uint64_t stride, uint64_t bytes,
                    const std::string& what) -> const unsigned char* {
    if (view < 0 || static_cast<size_t>(view) >= mModel.bufferViews.size())
      fail(path, what + ": bufferView " + std::to_string(view) + " does not exist");
    const tinygltf::BufferView& bv = mModel.bufferViews[static_cast<size_t>(view)];
    if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= mModel.buffers.size())
      fail(path, what + ": bufferViews[" + std::to_string(view) + "] refers to a missing buffer");
    const std::vector<unsigned char>& data = mModel.buffers[static_cast<size_t>(bv.buffer)].data;
    const uint64_t end = offset + (n - 1) * stride + bytes;
    if (n == 0 || end > bv.byteLength || uint64_t(bv.byteOffset) + bv.byteLength > data.size())
      fail(path, what + " runs past the end of bufferViews[" + std::to_string(view) + "] or its buffer");
    return data.data() + bv.byteOffset + offset;
  };

  if (a.bufferView >= 0) {
    if (static_cast<size_t>(a.bufferView) >= mModel.bufferViews.size())
      fail(path, where + ": bufferView " + std::to_string(a.bufferView) + " does not exist");
    const tinygltf::BufferView& bv = mModel.bufferViews[static_cast<size_t>(a.bufferView)];
    const uint64_t stride = bv.byteStride ? bv.byteStride : elemBytes;
    if (stride < elemBytes) fail(path, where + ": byteStride is smaller than one element");
    const unsigned char* base = locate(a.bufferView, a.byteOffset, count, stride, elemBytes, where);
    for (uint64_t e = 0; e < count; ++e)
      for (int c = 0; c < components; ++c)
        sink(e, c, component(base + e * stride + uint64_t(c * compBytes), a.componentType, normalized));
  } else {
    for (uint64_t e = 0; e < count; ++e)
      for (int c = 0; c < components; ++c) sink(e, c, 0.0);
  }

  if (a.sparse.isSparse) {
    const uint64_t n = a.sparse.count > 0 ? uint64_t(a.sparse.count) : 0;
    if (n == 0 || n > count) fail(path, where + ".sparse.count " + std::to_string(a.sparse.count) + " is out of range");
    const int indexType = a.sparse.indices.componentType;
    const int indexBytes = componentBytes(indexType);
    if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail(path, where + ".sparse.indices: componentType must be unsigned");
    if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0) fail(path, where + ".sparse: negative byteOffset");
    const unsigned char* indices = locate(a.sparse.indices.bufferView, uint64_t(a.sparse.indices.byteOffset), n,
                                          uint64_t(indexBytes), uint64_t(indexBytes), where + ".sparse.indices");
    const unsigned char* values = locate(a.sparse.values.bufferView, uint64_t(a.sparse.values.byteOffset), n, elemBytes,
                                         elemBytes, where + ".sparse.values");
    uint64_t previous = 0;
    for (uint64_t s = 0; s < n; ++s) {
      const uint64_t target = static_cast<uint64_t>(component(indices + s * uint64_t(indexBytes), indexType, false));
      if (target >= count)
        fail(path, where + ".sparse.indices: index " + std::to_string(target) + " out of range (" +
                       std::to_string(count) + " elements)");
      if (s > 0 && target <= previous) fail(path, where + ".sparse.indices: indices must increase strictly");
      previous = target;
      for (int c = 0; c < components; ++c)
        sink(target, c, component(values + s * elemBytes + uint64_t(c * compBytes), a.componentType, normalized));
    }
  }
}

const tinygltf::Accessor& AccessorReader::accessor(int index, const std::string& path) const {
  if (index < 0 || static_cast<size_t>(index) >= mModel.accessors.size())
    fail(path, "accessor " + std::to_string(index) + " does not exist (" + std::to_string(mModel.accessors.size()) +
                   " accessors)");
  return mModel.accessors[static_cast<size_t>(index)];
}

std::vector<float> AccessorReader::floats(int index, const std::string& path) const {
  const tinygltf::Accessor& a = accessor(index, path);
  const size_t components = static_cast<size_t>(vectorComponents(a.type));
  std::vector<float> out(a.count * components);
  read(index, path, true, [&](uint64_t e, int c, double v) {
    out[static_cast<size_t>(e) * components + static_cast<size_t>(c)] = static_cast<float>(v);
  });
  return out;
}

std::vector<uint32_t> AccessorReader::unsignedInts(int index, const std::string& path) const {
  const tinygltf::Accessor& a = accessor(index, path);
  const bool unsignedType = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                            a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                            a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  if (a.type != TINYGLTF_TYPE_SCALAR || !unsignedType || a.normalized)
    fail(path, "accessor " + std::to_string(index) + " is " + accessorKind(a) +
                   "; indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  std::vector<uint32_t> out(a.count);
  read(index, path, false, [&](uint64_t e, int, double v) { out[static_cast<size_t>(e)] = static_cast<uint32_t>(v); });
  return out;
}

}  // namespace cavern
