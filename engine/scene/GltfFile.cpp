// Whole-file reading of glTF assets, GLB container checks and relative URI resolution.
#include "GltfFile.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <system_error>

#include "cavern/base/Error.h"

namespace cavern {

namespace {

constexpr uint32_t GLB_MAGIC = 0x46546C67;       // "glTF"
constexpr uint32_t GLB_CHUNK_JSON = 0x4E4F534A;  // "JSON"
constexpr uint32_t GLB_CHUNK_BIN = 0x004E4942;   // "BIN\0"
// tinygltf takes the GLB size as a 32-bit int; nothing real comes close.
constexpr uintmax_t MAX_FILE_BYTES = 0x7FFFFFFF;

uint32_t readU32(const std::vector<unsigned char>& b, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | b[at + static_cast<size_t>(i)];
  return v;
}

void parseGlb(GltfFile& f) {
  const auto fail = [&](const std::string& problem) -> void {
    throw InputError(f.name, 0, "GLB header", problem);
  };
  const size_t size = f.bytes.size();
  if (size < 20) fail("file is " + std::to_string(size) + " bytes, shorter than a GLB header and chunk header (20)");
  const uint32_t version = readU32(f.bytes, 4);
  const uint32_t length = readU32(f.bytes, 8);
  if (version != 2) fail("GLB version " + std::to_string(version) + " (cavern reads version 2)");
  if (length > size)
    fail("header says " + std::to_string(length) + " bytes but the file has " + std::to_string(size) +
         " (truncated?)");
  if (length < 20) fail("header length " + std::to_string(length) + " is shorter than the headers");
  const uint32_t jsonLength = readU32(f.bytes, 12);
  const uint32_t jsonType = readU32(f.bytes, 16);
  if (jsonType != GLB_CHUNK_JSON) fail("the first chunk is not the JSON chunk");
  if (jsonLength == 0 || uint64_t{jsonLength} + 20 > length)
    fail("JSON chunk of " + std::to_string(jsonLength) + " bytes does not fit in the " +
         std::to_string(length) + "-byte file");
  f.jsonOffset = 20;
  f.jsonLength = jsonLength;
  const uint64_t binAt = 20 + uint64_t{jsonLength};
  if (binAt % 4 != 0) fail("JSON chunk length " + std::to_string(jsonLength) + " is not a multiple of 4");
  if (binAt == length) return;  // no BIN chunk
  if (binAt + 8 > length) fail("trailing bytes after the JSON chunk are too short for a chunk header");
  const uint32_t binLength = readU32(f.bytes, static_cast<size_t>(binAt));
  const uint32_t binType = readU32(f.bytes, static_cast<size_t>(binAt) + 4);
  if (binType != GLB_CHUNK_BIN) fail("the second chunk is not a BIN chunk");
  if (binAt + 8 + uint64_t{binLength} > length)
    fail("BIN chunk of " + std::to_string(binLength) + " bytes runs past the end of the file");
  if (binLength < 4 || binLength % 4 != 0)
    fail("BIN chunk length " + std::to_string(binLength) + " is not a positive multiple of 4");
  f.binLength = binLength;
}

}  // namespace

GltfFile readGltfFile(const std::filesystem::path& file) {
  GltfFile f;
  f.name = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(f.name, 0, "", "file not found");
  if (!std::filesystem::is_regular_file(status)) throw InputError(f.name, 0, "", "not a regular file");
  const uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(f.name, 0, "", "cannot read the file size: " + ec.message());
  if (size == 0) throw InputError(f.name, 0, "", "file is empty");
  if (size > MAX_FILE_BYTES) throw InputError(f.name, 0, "", "file is larger than 2 GiB");
  std::ifstream in(file, std::ios::binary);
  f.bytes.resize(static_cast<size_t>(size));
  if (!in.read(reinterpret_cast<char*>(f.bytes.data()), static_cast<std::streamsize>(size)))
    throw InputError(f.name, 0, "", "cannot read the file");
  f.baseDir = std::filesystem::absolute(file, ec).parent_path();
  if (ec) f.baseDir = file.parent_path();
  f.binary = f.bytes.size() >= 4 && readU32(f.bytes, 0) == GLB_MAGIC;
  if (f.binary) {
    parseGlb(f);
  } else {
    f.jsonOffset = 0;
    f.jsonLength = f.bytes.size();
  }
  return f;
}

std::optional<std::filesystem::path> resolveRelativeUri(const std::filesystem::path& baseDir,
                                                        std::string_view uri) {
  // A scheme is letters, digits, '+', '-', '.' before the first ':' (RFC 3986 section 3.1).
  const size_t colon = uri.find(':');
  const size_t slash = uri.find('/');
  if (colon != std::string_view::npos && (slash == std::string_view::npos || colon < slash)) return std::nullopt;
  if (uri.empty() || uri.front() == '/') return std::nullopt;
  std::string decoded;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size()) {
      auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
      };
      const int hi = hex(uri[i + 1]), lo = hex(uri[i + 2]);
      if (hi >= 0 && lo >= 0) {
        const char c = static_cast<char>(hi * 16 + lo);
        if (c == '\0') return std::nullopt;
        decoded += c;
        i += 2;
        continue;
      }
    }
    // tinygltf decodes '+' as a space (form encoding); resolve as it will, so messages agree.
    decoded += uri[i] == '+' ? ' ' : uri[i];
  }
  return baseDir / std::filesystem::path(decoded);
}

}  // namespace cavern
