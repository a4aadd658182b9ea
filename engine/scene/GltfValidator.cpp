// glTF 2.0 JSON checks: property types, required properties, index ranges and byte ranges.
#include "GltfValidator.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <system_error>

#include "cavern/base/Error.h"

namespace cavern {

namespace {

using Json = nlohmann::json;

constexpr std::array<const char*, 2> SUPPORTED_EXTENSIONS = {"KHR_materials_unlit", "KHR_mesh_quantization"};

// Largest accessor without a bufferView (all zeros before sparse substitution), in bytes.
constexpr uint64_t MAX_IMPLIED_ZERO_BYTES = uint64_t{256} << 20;

// The top-level arrays whose elements other properties index.
constexpr std::array<const char*, 13> TOP_ARRAYS = {
    "accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials",
    "meshes",    "nodes",      "samplers", "scenes",     "skins",   "textures"};

// glTF's accessor component types and sizes in bytes.
int componentBytes(uint64_t componentType) {
  switch (componentType) {
    case 5120: case 5121: return 1;  // BYTE, UNSIGNED_BYTE
    case 5122: case 5123: return 2;  // SHORT, UNSIGNED_SHORT
    case 5125: case 5126: return 4;  // UNSIGNED_INT, FLOAT
    default: return 0;
  }
}

// Columns and rows of an accessor type ("VEC3" = 1 column of 3).
std::optional<std::pair<int, int>> typeShape(const std::string& type) {
  if (type == "SCALAR") return std::pair{1, 1};
  if (type == "VEC2") return std::pair{1, 2};
  if (type == "VEC3") return std::pair{1, 3};
  if (type == "VEC4") return std::pair{1, 4};
  if (type == "MAT2") return std::pair{2, 2};
  if (type == "MAT3") return std::pair{3, 3};
  if (type == "MAT4") return std::pair{4, 4};
  return std::nullopt;
}

// Bytes of one element; matrix columns start on 4-byte boundaries (glTF 2.0 section 3.6.2.4).
uint64_t elementBytes(int columns, int rows, int compBytes) {
  if (columns == 1) return uint64_t(rows) * uint64_t(compBytes);
  const uint64_t column = (uint64_t(rows) * uint64_t(compBytes) + 3) / 4 * 4;
  return column * uint64_t(columns);
}

std::string describe(const Json& v) {
  std::string kind;
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: kind = "the string "; break;
    case Json::value_t::boolean: kind = "the boolean "; break;
    default: kind = "the number "; break;
  }
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return kind + text;
}

// 1-based line of a byte offset in the JSON text.
int lineOf(std::string_view text, size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n'));
}

class Validator {
public:
  Validator(const GltfFile& file, const Json& root) : mFile(file), mRoot(root) {}

  GltfJsonFacts run() {
    if (!mRoot.is_object()) fail("", "the top level must be a JSON object, got " + describe(mRoot));
    checkAsset();
    checkExtensionLists();
    for (const char* name : TOP_ARRAYS) {
      const Json* a = member(mRoot, name);
      if (!a) continue;
      if (!a->is_array()) fail(name, "must be an array, got " + describe(*a));
      for (size_t i = 0; i < a->size(); ++i) checkObject((*a)[i], at(name, i));
    }
    checkCommon(mRoot, "");
    optIndex(mRoot, "scene", "", "scenes");
    checkBuffers();
    checkBufferViews();
    checkAccessors();
    checkImages();
    checkSamplers();
    checkTextures();
    checkMaterials();
    checkMeshes();
    checkNodes();
    checkScenes();
    checkBufferFiles();
    return mFacts;
  }

private:
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw InputError(mFile.name, 0, path, problem);
  }

  static std::string join(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  }
  static std::string at(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

  static const Json* member(const Json& o, const char* key) {
    const auto it = o.find(key);
    return it == o.end() ? nullptr : &*it;
  }

  const Json& elements(const char* top) const {
    static const Json EMPTY = Json::array();
    const Json* a = member(mRoot, top);
    return a ? *a : EMPTY;
  }
  size_t count(const char* top) const { return elements(top).size(); }

  // Every glTF object: an object, "name" a string, each "extensions" value an object.
  void checkObject(const Json& v, const std::string& path) const {
    if (!v.is_object()) fail(path, "must be an object, got " + describe(v));
    checkCommon(v, path);
  }
  void checkCommon(const Json& o, const std::string& path) const {
    if (const Json* n = member(o, "name"); n && !n->is_string())
      fail(join(path, "name"), "must be a string, got " + describe(*n));
    if (const Json* e = member(o, "extensions")) {
      if (!e->is_object()) fail(join(path, "extensions"), "must be an object, got " + describe(*e));
      for (auto it = e->begin(); it != e->end(); ++it)
        if (!it.value().is_object())
          fail(join(join(path, "extensions"), it.key()), "an extension must be an object, got " + describe(it.value()));
    }
  }

  const Json& required(const Json& o, const char* key, const std::string& path) const {
    const Json* v = member(o, key);
    if (!v) fail(join(path, key), "required property is missing");
    return *v;
  }

  static std::optional<uint64_t> asInteger(const Json& v) {
    if (v.is_number_unsigned()) return v.get<uint64_t>();
    if (v.is_number_integer()) {
      const int64_t i = v.get<int64_t>();
      return i >= 0 ? std::optional<uint64_t>(uint64_t(i)) : std::nullopt;
    }
    if (v.is_number_float()) {
      const double d = v.get<double>();
      if (std::isfinite(d) && d >= 0 && d <= 9.0e15 && d == std::floor(d)) return uint64_t(d);
    }
    return std::nullopt;
  }

  uint64_t integerValue(const Json& v, const std::string& path, uint64_t min, uint64_t max) const {
    const auto i = asInteger(v);
    if (!i) fail(path, "must be a non-negative integer, got " + describe(v));
    if (*i < min || *i > max)
      fail(path, std::to_string(*i) + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    return *i;
  }
  std::optional<uint64_t> optInteger(const Json& o, const char* key, const std::string& path, uint64_t min,
                                     uint64_t max) const {
    const Json* v = member(o, key);
    if (!v) return std::nullopt;
    return integerValue(*v, join(path, key), min, max);
  }
  uint64_t reqInteger(const Json& o, const char* key, const std::string& path, uint64_t min, uint64_t max) const {
    return integerValue(required(o, key, path), join(path, key), min, max);
  }

  uint64_t indexValue(const Json& v, const std::string& path, const char* target) const {
    const auto i = asInteger(v);
    if (!i) fail(path, "must be an index into " + std::string(target) + " (a non-negative integer), got " + describe(v));
    const size_t n = count(target);
    if (*i >= n)
      fail(path, "index " + std::to_string(*i) + " out of range (" + std::to_string(n) + " " + target + ")");
    return *i;
  }
  std::optional<uint64_t> optIndex(const Json& o, const char* key, const std::string& path, const char* target) const {
    const Json* v = member(o, key);
    if (!v) return std::nullopt;
    return indexValue(*v, join(path, key), target);
  }
  uint64_t reqIndex(const Json& o, const char* key, const std::string& path, const char* target) const {
    return indexValue(required(o, key, path), join(path, key), target);
  }

  double numberValue(const Json& v, const std::string& path, double min, double max) const {
    if (!v.is_number()) fail(path, "must be a number, got " + describe(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "must be a finite number");
    if (d < min || d > max) fail(path, v.dump() + " is out of range [" + Json(min).dump() + ", " + Json(max).dump() + "]");
    return d;
  }
  void optNumber(const Json& o, const char* key, const std::string& path, double min, double max) const {
    if (const Json* v = member(o, key)) numberValue(*v, join(path, key), min, max);
  }
  void optNumbers(const Json& o, const char* key, const std::string& path, size_t n, double min, double max) const {
    const Json* v = member(o, key);
    if (!v) return;
    const std::string p = join(path, key);
    if (!v->is_array()) fail(p, "must be an array of numbers, got " + describe(*v));
    if (n && v->size() != n)
      fail(p, "must hold " + std::to_string(n) + " numbers, has " + std::to_string(v->size()));
    for (size_t i = 0; i < v->size(); ++i) numberValue((*v)[i], at(p, i), min, max);
  }
  std::optional<std::string> optString(const Json& o, const char* key, const std::string& path) const {
    const Json* v = member(o, key);
    if (!v) return std::nullopt;
    if (!v->is_string()) fail(join(path, key), "must be a string, got " + describe(*v));
    return v->get<std::string>();
  }
  void optBool(const Json& o, const char* key, const std::string& path) const {
    if (const Json* v = member(o, key); v && !v->is_boolean())
      fail(join(path, key), "must be true or false, got " + describe(*v));
  }
  void optEnum(const Json& o, const char* key, const std::string& path, std::initializer_list<uint64_t> allowed) const {
    const Json* v = member(o, key);
    if (!v) return;
    const auto i = asInteger(*v);
    if (!i || std::find(allowed.begin(), allowed.end(), *i) == allowed.end()) {
      std::string list;
      for (uint64_t a : allowed) list += (list.empty() ? "" : ", ") + std::to_string(a);
      fail(join(path, key), "must be one of " + list + ", got " + describe(*v));
    }
  }
  const Json* optArray(const Json& o, const char* key, const std::string& path) const {
    const Json* v = member(o, key);
    if (v && !v->is_array()) fail(join(path, key), "must be an array, got " + describe(*v));
    return v;
  }
  const Json* optObject(const Json& o, const char* key, const std::string& path) const {
    const Json* v = member(o, key);
    if (v) checkObject(*v, join(path, key));
    return v;
  }
  // An array of unique indices into `target`.
  void optIndexArray(const Json& o, const char* key, const std::string& path, const char* target) const {
    const Json* a = optArray(o, key, path);
    if (!a) return;
    std::set<uint64_t> seen;
    const std::string p = join(path, key);
    for (size_t i = 0; i < a->size(); ++i) {
      const uint64_t idx = indexValue((*a)[i], at(p, i), target);
      if (!seen.insert(idx).second) fail(at(p, i), "index " + std::to_string(idx) + " is listed twice");
    }
  }

  void checkAsset() {
    const Json* asset = member(mRoot, "asset");
    if (!asset) fail("asset", "required property is missing (is this a glTF 2.0 file?)");
    checkObject(*asset, "asset");
    const Json* version = member(*asset, "version");
    if (!version) fail("asset.version", "required property is missing");
    if (!version->is_string()) fail("asset.version", "must be a string like \"2.0\", got " + describe(*version));
    const std::string v = version->get<std::string>();
    const size_t dot = v.find('.');
    const std::string major = v.substr(0, dot);
    if (dot == std::string::npos || major != "2")
      fail("asset.version", "glTF " + v + " is not supported (cavern reads glTF 2.0)");
    if (const auto minVersion = optString(*asset, "minVersion", "asset")) {
      if (*minVersion != "2.0") fail("asset.minVersion", "the file needs glTF " + *minVersion + " (cavern reads 2.0)");
    }
    optString(*asset, "generator", "asset");
    optString(*asset, "copyright", "asset");
  }

  void checkExtensionLists() {
    for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
      const Json* a = optArray(mRoot, key, "");
      if (!a) continue;
      for (size_t i = 0; i < a->size(); ++i) {
        const Json& e = (*a)[i];
        if (!e.is_string()) fail(at(key, i), "must be an extension name (a string), got " + describe(e));
        if (std::string(key) == "extensionsRequired" && !isSupportedGltfExtension(e.get<std::string>())) {
          std::string list;
          for (const char* s : SUPPORTED_EXTENSIONS) list += (list.empty() ? "" : ", ") + std::string(s);
          fail(at(key, i), "the file requires extension " + e.get<std::string>() +
                               ", which cavern does not implement (it implements " + list + ")");
        }
      }
    }
  }

  // Base64 payload size, or empty when the payload holds a character outside the alphabet.
  static std::optional<uint64_t> base64Bytes(std::string_view payload) {
    size_t n = payload.size();
    while (n > 0 && payload[n - 1] == '=') --n;
    if (payload.size() - n > 2) return std::nullopt;
    for (size_t i = 0; i < n; ++i) {
      const char c = payload[i];
      const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
      if (!ok) return std::nullopt;
    }
    return uint64_t(n) * 3 / 4;
  }

  // The payload of a base64 data URI whose media type is one tinygltf decodes; fails otherwise.
  std::string_view dataUriPayload(std::string_view uri, const std::string& path, bool image) const {
    static const std::array<const char*, 7> BUFFER_TYPES = {
        "application/octet-stream", "application/gltf-buffer", "image/jpeg", "image/png", "image/bmp", "image/gif",
        "text/plain"};
    static const std::array<const char*, 4> IMAGE_TYPES = {"image/jpeg", "image/png", "image/bmp", "image/gif"};
    const size_t comma = uri.find(',');
    const std::string_view head = uri.substr(0, comma);  // "data:<type>;base64"
    const auto matches = [&](const char* type) { return head == "data:" + std::string(type) + ";base64"; };
    const bool ok = comma != std::string_view::npos &&
                    (image ? std::any_of(IMAGE_TYPES.begin(), IMAGE_TYPES.end(), matches)
                           : std::any_of(BUFFER_TYPES.begin(), BUFFER_TYPES.end(), matches));
    if (!ok) {
      std::string shown(head.substr(0, 60));
      fail(path, "unsupported data URI '" + shown + ",...': expected base64 data of type " +
                     (image ? "image/png, image/jpeg, image/bmp or image/gif"
                            : "application/octet-stream or application/gltf-buffer"));
    }
    return uri.substr(comma + 1);
  }

  void checkBuffers() {
    const Json& buffers = elements("buffers");
    for (size_t i = 0; i < buffers.size(); ++i) {
      const Json& b = buffers[i];
      const std::string path = at("buffers", i);
      const uint64_t byteLength = reqInteger(b, "byteLength", path, 1, UINT32_MAX);
      mBufferBytes.push_back(byteLength);
      const auto uri = optString(b, "uri", path);
      if (!uri) {
        if (!mFile.binary) fail(join(path, "uri"), "required in a .gltf file (only a .glb's buffers[0] may omit it)");
        if (i != 0) fail(join(path, "uri"), "required (only buffers[0] can refer to the GLB's BIN chunk)");
        if (!mFile.binLength) fail(path, "refers to the GLB's BIN chunk, but the file has none");
        if (byteLength > *mFile.binLength)
          fail(join(path, "byteLength"), std::to_string(byteLength) + " is larger than the GLB's BIN chunk (" +
                                             std::to_string(*mFile.binLength) + " bytes)");
        continue;
      }
      const std::string uriPath = join(path, "uri");
      if (uri->rfind("data:", 0) == 0) {
        const auto bytes = base64Bytes(dataUriPayload(*uri, uriPath, false));
        if (!bytes) fail(uriPath, "the data URI's base64 payload holds characters outside the base64 alphabet");
        if (*bytes != byteLength)
          fail(uriPath, "the data URI holds " + std::to_string(*bytes) + " bytes but byteLength is " +
                            std::to_string(byteLength));
        continue;
      }
      if (!resolveRelativeUri(mFile.baseDir, *uri))
        fail(uriPath, "'" + *uri + "' is not a relative file reference (only relative paths and data URIs load)");
    }
  }

  // Run after every structural check, so a file that is wrong in itself says so first.
  void checkBufferFiles() const {
    const Json& buffers = elements("buffers");
    for (size_t i = 0; i < buffers.size(); ++i) {
      const Json* uriValue = member(buffers[i], "uri");
      if (!uriValue) continue;
      const std::string uri = uriValue->get<std::string>();
      if (uri.rfind("data:", 0) == 0) continue;
      const std::string uriPath = join(at("buffers", i), "uri");
      const auto file = resolveRelativeUri(mFile.baseDir, uri);
      std::error_code ec;
      if (!file || !std::filesystem::is_regular_file(*file, ec))
        fail(uriPath, "'" + uri + "' not found (looked for " + (file ? file->string() : uri) + ")");
      const uintmax_t size = std::filesystem::file_size(*file, ec);
      if (ec) fail(uriPath, "cannot read '" + uri + "': " + ec.message());
      if (size != mBufferBytes[i])
        fail(uriPath, "'" + uri + "' has " + std::to_string(size) + " bytes but byteLength is " +
                          std::to_string(mBufferBytes[i]));
    }
  }

  void checkBufferViews() {
    const Json& views = elements("bufferViews");
    for (size_t i = 0; i < views.size(); ++i) {
      const Json& v = views[i];
      const std::string path = at("bufferViews", i);
      const uint64_t buffer = reqIndex(v, "buffer", path, "buffers");
      const uint64_t offset = optInteger(v, "byteOffset", path, 0, UINT32_MAX).value_or(0);
      const uint64_t length = reqInteger(v, "byteLength", path, 1, UINT32_MAX);
      const auto stride = optInteger(v, "byteStride", path, 4, 252);
      if (stride && *stride % 4 != 0) fail(join(path, "byteStride"), std::to_string(*stride) + " is not a multiple of 4");
      optEnum(v, "target", path, {34962, 34963});
      if (offset + length > mBufferBytes[buffer])
        fail(path, "bytes [" + std::to_string(offset) + ", " + std::to_string(offset + length) + ") run past the end of buffers[" +
                       std::to_string(buffer) + "] (" + std::to_string(mBufferBytes[buffer]) + " bytes)");
      mViewBytes.push_back(length);
      mViewStride.push_back(stride.value_or(0));
    }
  }

  void checkAccessorRange(const std::string& path, uint64_t view, uint64_t offset, uint64_t count, uint64_t stride,
                          uint64_t elemBytes) const {
    const uint64_t end = offset + (count - 1) * stride + elemBytes;
    if (end > mViewBytes[view])
      fail(path, std::to_string(count) + " elements from byte " + std::to_string(offset) + " need " + std::to_string(end) +
                     " bytes, but bufferViews[" + std::to_string(view) + "] has " + std::to_string(mViewBytes[view]));
  }

  void checkAccessors() {
    const Json& accessors = elements("accessors");
    for (size_t i = 0; i < accessors.size(); ++i) {
      const Json& a = accessors[i];
      const std::string path = at("accessors", i);
      const uint64_t componentType = reqInteger(a, "componentType", path, 0, UINT32_MAX);
      const int compBytes = componentBytes(componentType);
      if (compBytes == 0)
        fail(join(path, "componentType"), std::to_string(componentType) + " is not a glTF component type "
                                          "(5120, 5121, 5122, 5123, 5125, 5126)");
      const Json& typeValue = required(a, "type", path);
      if (!typeValue.is_string()) fail(join(path, "type"), "must be a string, got " + describe(typeValue));
      const auto shape = typeShape(typeValue.get<std::string>());
      if (!shape) fail(join(path, "type"), "'" + typeValue.get<std::string>() + "' is not SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3 or MAT4");
      const uint64_t count = reqInteger(a, "count", path, 1, UINT32_MAX);
      const uint64_t offset = optInteger(a, "byteOffset", path, 0, UINT32_MAX).value_or(0);
      optBool(a, "normalized", path);
      if (member(a, "normalized") && member(a, "normalized")->get<bool>() && (componentType == 5125 || componentType == 5126))
        fail(join(path, "normalized"), "only BYTE, UNSIGNED_BYTE, SHORT and UNSIGNED_SHORT accessors can be normalized");
      const size_t components = size_t(shape->first) * size_t(shape->second);
      optNumbers(a, "min", path, components, -HUGE_VAL, HUGE_VAL);
      optNumbers(a, "max", path, components, -HUGE_VAL, HUGE_VAL);
      const uint64_t elemBytes = elementBytes(shape->first, shape->second, compBytes);
      if (const auto view = optIndex(a, "bufferView", path, "bufferViews")) {
        if (offset % uint64_t(compBytes) != 0)
          fail(join(path, "byteOffset"), std::to_string(offset) + " is not a multiple of the component size (" +
                                             std::to_string(compBytes) + ")");
        const uint64_t viewStride = mViewStride[*view];
        if (viewStride && viewStride < elemBytes)
          fail(path, "bufferViews[" + std::to_string(*view) + "].byteStride " + std::to_string(viewStride) +
                         " is smaller than one element (" + std::to_string(elemBytes) + " bytes)");
        checkAccessorRange(path, *view, offset, count, viewStride ? viewStride : elemBytes, elemBytes);
      } else {
        if (offset != 0) fail(join(path, "byteOffset"), "must not be given without a bufferView");
        // Without a bufferView the elements are zeros (then sparse values): refuse absurd sizes.
        if (count * elemBytes > MAX_IMPLIED_ZERO_BYTES)
          fail(join(path, "count"), std::to_string(count) + " elements without a bufferView would take " +
                                        std::to_string(count * elemBytes) + " bytes of zeros; cavern allows " +
                                        std::to_string(MAX_IMPLIED_ZERO_BYTES));
      }
      if (const Json* sparse = optObject(a, "sparse", path)) checkSparse(*sparse, join(path, "sparse"), count, elemBytes);
    }
  }

  void checkSparse(const Json& s, const std::string& path, uint64_t accessorCount, uint64_t elemBytes) const {
    const uint64_t count = reqInteger(s, "count", path, 1, accessorCount);
    const Json& indices = required(s, "indices", path);
    checkObject(indices, join(path, "indices"));
    const std::string ip = join(path, "indices");
    const uint64_t iview = reqIndex(indices, "bufferView", ip, "bufferViews");
    const uint64_t ioffset = optInteger(indices, "byteOffset", ip, 0, UINT32_MAX).value_or(0);
    const uint64_t itype = reqInteger(indices, "componentType", ip, 0, UINT32_MAX);
    if (itype != 5121 && itype != 5123 && itype != 5125)
      fail(join(ip, "componentType"), "sparse indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
    const uint64_t ibytes = uint64_t(componentBytes(itype));
    checkAccessorRange(ip, iview, ioffset, count, ibytes, ibytes);
    const Json& values = required(s, "values", path);
    checkObject(values, join(path, "values"));
    const std::string vp = join(path, "values");
    const uint64_t vview = reqIndex(values, "bufferView", vp, "bufferViews");
    const uint64_t voffset = optInteger(values, "byteOffset", vp, 0, UINT32_MAX).value_or(0);
    checkAccessorRange(vp, vview, voffset, count, elemBytes, elemBytes);
  }

  void checkImages() {
    const Json& images = elements("images");
    mFacts.baseColourImage.assign(images.size(), 0);
    for (size_t i = 0; i < images.size(); ++i) {
      const Json& im = images[i];
      const std::string path = at("images", i);
      const auto uri = optString(im, "uri", path);
      const auto mime = optString(im, "mimeType", path);
      const auto view = optIndex(im, "bufferView", path, "bufferViews");
      if (uri && view) fail(path, "has both uri and bufferView; it must have one");
      if (!uri && !view) fail(path, "has neither uri nor bufferView; it must have one");
      if (view && !mime) fail(join(path, "mimeType"), "required when the image is in a bufferView");
      if (uri && uri->rfind("data:", 0) == 0) {
        if (!base64Bytes(dataUriPayload(*uri, join(path, "uri"), true)))
          fail(join(path, "uri"), "the data URI's base64 payload holds characters outside the base64 alphabet");
      }
    }
  }

  void checkSamplers() {
    const Json& samplers = elements("samplers");
    for (size_t i = 0; i < samplers.size(); ++i) {
      const std::string path = at("samplers", i);
      optEnum(samplers[i], "magFilter", path, {9728, 9729});
      optEnum(samplers[i], "minFilter", path, {9728, 9729, 9984, 9985, 9986, 9987});
      optEnum(samplers[i], "wrapS", path, {33071, 33648, 10497});
      optEnum(samplers[i], "wrapT", path, {33071, 33648, 10497});
    }
  }

  void checkTextures() {
    const Json& textures = elements("textures");
    for (size_t i = 0; i < textures.size(); ++i) {
      const std::string path = at("textures", i);
      optIndex(textures[i], "sampler", path, "samplers");
      optIndex(textures[i], "source", path, "images");
    }
  }

  // A textureInfo (baseColorTexture, normalTexture, ...); returns the texture index.
  std::optional<uint64_t> optTextureInfo(const Json& o, const char* key, const std::string& path) const {
    const Json* t = optObject(o, key, path);
    if (!t) return std::nullopt;
    const std::string p = join(path, key);
    const uint64_t index = reqIndex(*t, "index", p, "textures");
    optInteger(*t, "texCoord", p, 0, 31);
    return index;
  }

  void checkMaterials() {
    const Json& materials = elements("materials");
    const Json& textures = elements("textures");
    for (size_t i = 0; i < materials.size(); ++i) {
      const Json& m = materials[i];
      const std::string path = at("materials", i);
      if (const Json* pbr = optObject(m, "pbrMetallicRoughness", path)) {
        const std::string pp = join(path, "pbrMetallicRoughness");
        optNumbers(*pbr, "baseColorFactor", pp, 4, 0.0, 1.0);
        if (const auto tex = optTextureInfo(*pbr, "baseColorTexture", pp)) {
          if (const Json* source = member(textures[*tex], "source"))
            mFacts.baseColourImage[size_t(*asInteger(*source))] = 1;
        }
        optNumber(*pbr, "metallicFactor", pp, 0.0, 1.0);
        optNumber(*pbr, "roughnessFactor", pp, 0.0, 1.0);
        optTextureInfo(*pbr, "metallicRoughnessTexture", pp);
      }
      if (optTextureInfo(m, "normalTexture", path))
        optNumber(*member(m, "normalTexture"), "scale", join(path, "normalTexture"), -HUGE_VAL, HUGE_VAL);
      if (optTextureInfo(m, "occlusionTexture", path))
        optNumber(*member(m, "occlusionTexture"), "strength", join(path, "occlusionTexture"), 0.0, 1.0);
      optTextureInfo(m, "emissiveTexture", path);
      optNumbers(m, "emissiveFactor", path, 3, 0.0, 1.0);
      if (const auto mode = optString(m, "alphaMode", path); mode && *mode != "OPAQUE" && *mode != "MASK" && *mode != "BLEND")
        fail(join(path, "alphaMode"), "'" + *mode + "' is not OPAQUE, MASK or BLEND");
      optNumber(m, "alphaCutoff", path, 0.0, HUGE_VAL);
      optBool(m, "doubleSided", path);
    }
  }

  void checkMeshes() {
    const Json& meshes = elements("meshes");
    for (size_t i = 0; i < meshes.size(); ++i) {
      const Json& mesh = meshes[i];
      const std::string path = at("meshes", i);
      const Json& prims = required(mesh, "primitives", path);
      const std::string pp = join(path, "primitives");
      if (!prims.is_array()) fail(pp, "must be an array of primitives, got " + describe(prims));
      if (prims.empty()) fail(pp, "must hold at least one primitive");
      for (size_t k = 0; k < prims.size(); ++k) {
        const Json& p = prims[k];
        const std::string ppk = at(pp, k);
        checkObject(p, ppk);
        const Json& attributes = required(p, "attributes", ppk);
        const std::string ap = join(ppk, "attributes");
        if (!attributes.is_object()) fail(ap, "must be an object mapping attribute names to accessors, got " + describe(attributes));
        for (auto it = attributes.begin(); it != attributes.end(); ++it)
          indexValue(it.value(), join(ap, it.key()), "accessors");
        optIndex(p, "indices", ppk, "accessors");
        optIndex(p, "material", ppk, "materials");
        optEnum(p, "mode", ppk, {0, 1, 2, 3, 4, 5, 6});
        if (const Json* targets = optArray(p, "targets", ppk)) {
          for (size_t t = 0; t < targets->size(); ++t) {
            const std::string tp = at(join(ppk, "targets"), t);
            if (!(*targets)[t].is_object()) fail(tp, "must be an object, got " + describe((*targets)[t]));
            for (auto it = (*targets)[t].begin(); it != (*targets)[t].end(); ++it)
              indexValue(it.value(), join(tp, it.key()), "accessors");
          }
        }
      }
      optNumbers(mesh, "weights", path, 0, -HUGE_VAL, HUGE_VAL);
    }
  }

  void checkNodes() {
    const Json& nodes = elements("nodes");
    for (size_t i = 0; i < nodes.size(); ++i) {
      const Json& n = nodes[i];
      const std::string path = at("nodes", i);
      optIndex(n, "camera", path, "cameras");
      optIndexArray(n, "children", path, "nodes");
      optIndex(n, "skin", path, "skins");
      optIndex(n, "mesh", path, "meshes");
      optNumbers(n, "matrix", path, 16, -HUGE_VAL, HUGE_VAL);
      optNumbers(n, "rotation", path, 4, -1.0, 1.0);
      optNumbers(n, "scale", path, 3, -HUGE_VAL, HUGE_VAL);
      optNumbers(n, "translation", path, 3, -HUGE_VAL, HUGE_VAL);
      optNumbers(n, "weights", path, 0, -HUGE_VAL, HUGE_VAL);
      if (member(n, "matrix") && (member(n, "rotation") || member(n, "scale") || member(n, "translation")))
        fail(path, "has both a matrix and translation/rotation/scale; glTF allows one or the other");
    }
  }

  void checkScenes() {
    const Json& scenes = elements("scenes");
    for (size_t i = 0; i < scenes.size(); ++i) optIndexArray(scenes[i], "nodes", at("scenes", i), "nodes");
  }

  const GltfFile& mFile;
  const Json& mRoot;
  std::vector<uint64_t> mBufferBytes;  // per buffer: declared byteLength
  std::vector<uint64_t> mViewBytes;    // per buffer view: byteLength
  std::vector<uint64_t> mViewStride;   // per buffer view: byteStride, 0 when tightly packed
  GltfJsonFacts mFacts;
};

}  // namespace

bool isSupportedGltfExtension(std::string_view name) noexcept {
  return std::find(SUPPORTED_EXTENSIONS.begin(), SUPPORTED_EXTENSIONS.end(), name) != SUPPORTED_EXTENSIONS.end();
}

GltfJsonFacts validateGltfJson(const GltfFile& file) {
  const std::string_view text = file.json();
  Json root;
  try {
    root = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    // e.byte is 1-based: the byte after the last one read.
    const size_t byte = e.byte > 0 ? e.byte - 1 : 0;
    std::string what = e.what();
    const size_t p = what.find("parse error");
    if (p != std::string::npos) what = what.substr(p);
    throw InputError(file.name, lineOf(text, byte), file.binary ? "GLB JSON chunk" : "", "invalid JSON: " + what);
  } catch (const Json::exception& e) {
    throw InputError(file.name, 0, file.binary ? "GLB JSON chunk" : "", std::string("invalid JSON: ") + e.what());
  }
  return Validator(file, root).run();
}

}  // namespace cavern
