// Scene cache: meshes, materials, textures (with mips), instances, lights, in native byte order.
#include "SceneCache.h"

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <type_traits>

namespace cavern::bench {

namespace {

constexpr uint64_t MAGIC = 0x31454843534e5643ull;  // "CVNSCHE1"

struct Writer {
  std::ofstream out;
  template <class T> void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T> void vec(const std::vector<T>& v) {
    pod(uint64_t(v.size()));
    out.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
  }
  void str(const std::string& s) {
    pod(uint64_t(s.size()));
    out.write(s.data(), std::streamsize(s.size()));
  }
  // The element count of a list whose elements follow one by one.
  template <class T> void count(const std::vector<T>& v) { pod(uint64_t(v.size())); }
};

struct Reader {
  std::ifstream in;
  template <class T> void pod(T& v) {
    if (!in.read(reinterpret_cast<char*>(&v), sizeof v)) throw std::runtime_error("scene cache: truncated");
  }
  template <class T> void vec(std::vector<T>& v) {
    uint64_t n = 0;
    pod(n);
    if (n > (uint64_t(1) << 34) / sizeof(T)) throw std::runtime_error("scene cache: bad size");
    v.resize(n);
    if (!in.read(reinterpret_cast<char*>(v.data()), std::streamsize(n * sizeof(T))))
      throw std::runtime_error("scene cache: truncated");
  }
  void str(std::string& s) {
    std::vector<char> c;
    vec(c);
    s.assign(c.begin(), c.end());
  }
  template <class T> void count(std::vector<T>& v) {
    uint64_t n = 0;
    pod(n);
    if (n > (uint64_t(1) << 24)) throw std::runtime_error("scene cache: bad count");
    v.resize(n);
  }
};

// The one field order both directions use: io is a Writer (scene const) or a Reader.
template <class IO, class SceneT> void transfer(IO& io, SceneT& s) {
  io.str(s.source);
  io.count(s.meshes);
  for (auto& m : s.meshes) {
    io.str(m.name);
    io.vec(m.positions);
    io.vec(m.normals);
    io.vec(m.uvs);
    io.vec(m.indices);
    io.pod(m.material);
    io.pod(m.bounds);
  }
  io.count(s.materials);
  for (auto& m : s.materials) {
    io.str(m.name);
    io.pod(m.baseColour);
    io.pod(m.baseColourTexture);
    io.pod(m.doubleSided);
    io.pod(m.unlit);
    io.pod(m.specular);
    io.pod(m.shininess);
  }
  io.count(s.textures);
  for (auto& t : s.textures) {
    io.str(t.name);
    io.pod(t.width);
    io.pod(t.height);
    io.vec(t.texels);
    io.pod(t.wrapS);
    io.pod(t.wrapT);
    io.pod(t.filter);
    io.pod(t.repeatS);
    io.pod(t.repeatT);
  }
  io.count(s.instances);
  for (auto& i : s.instances) {
    io.pod(i.mesh);
    io.pod(i.roomFromModel);
    io.pod(i.mirrored);
    io.pod(i.firstPrimitiveId);
  }
  io.pod(s.lights);
  io.pod(s.background);
}

}  // namespace

void writeSceneCache(const Scene& s, const std::filesystem::path& file) {
  Writer w{std::ofstream(file, std::ios::binary)};
  if (!w.out) throw std::runtime_error("scene cache: cannot write " + file.string());
  w.pod(MAGIC);
  transfer(w, s);
}

Scene readSceneCache(const std::filesystem::path& file) {
  Reader r{std::ifstream(file, std::ios::binary)};
  if (!r.in) throw std::runtime_error("scene cache: cannot read " + file.string());
  uint64_t magic = 0;
  r.pod(magic);
  if (magic != MAGIC) throw std::runtime_error("scene cache: " + file.string() + " is not a scene cache");
  Scene s;
  transfer(r, s);
  return s;
}

}  // namespace cavern::bench
