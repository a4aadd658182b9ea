// Bounds-checked reading of glTF accessors (any component type, strided, sparse) into plain arrays.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace cavern {

// Reads accessors of one tinygltf model; every failure is an InputError naming `file` and the
// path the caller gives (the property that refers to the accessor).
class AccessorReader {
public:
  AccessorReader(const tinygltf::Model& model, std::string file) : mModel(model), mFile(std::move(file)) {}

  // count x components floats (SCALAR or VECn only); normalized integers map to [0, 1] or
  // [-1, 1] as glTF 2.0 section 3.11 says, other integers convert to their value.
  std::vector<float> floats(int accessor, const std::string& path) const;

  // count unsigned integers (SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT only).
  std::vector<uint32_t> unsignedInts(int accessor, const std::string& path) const;

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const;

  // The accessor, or an InputError at `path` when the index does not exist.
  const tinygltf::Accessor& accessor(int index, const std::string& path) const;

private:
  // Calls `sink(element, component, value)` for every component of every element, after the
  // sparse substitution; values are converted to double as `floats` describes.
  template <class Sink>
  void read(int accessor, const std::string& path, bool normalizeIntegers, Sink&& sink) const;

  const tinygltf::Model& mModel;
  std::string mFile;
};

// "VEC3 FLOAT" style description of an accessor, for messages.
std::string accessorKind(const tinygltf::Accessor& a);

}  // namespace cavern
