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
};

}  // namespace

void writeSceneCache(const Scene& s, const std::filesystem::path& file) {
  Writer w{std::ofstream(file, std::ios::binary)};
  if (!w.out) throw std::runtime_error("scene cache: cannot write " + file.string());
  w.pod(MAGIC);
  w.str(s.source);
  w.pod(uint64_t(s.meshes.size()));
  for (const Mesh& m : s.meshes) {
    w.str(m.name);
    w.vec(m.positions);
    w.vec(m.normals);
    w.vec(m.uvs);
    w.vec(m.indices);
    w.pod(m.material);
    w.pod(m.bounds);
  }
  w.pod(uint64_t(s.materials.size()));
  for (const SceneMaterial& m : s.materials) {
    w.str(m.name);
    w.pod(m.baseColour);
    w.pod(m.baseColourTexture);
    w.pod(m.doubleSided);
    w.pod(m.unlit);
    w.pod(m.specular);
    w.pod(m.shininess);
  }
  w.pod(uint64_t(s.textures.size()));
  for (const Texture& t : s.textures) {
    w.str(t.name);
    w.pod(t.width);
    w.pod(t.height);
    w.vec(t.texels);
    w.pod(t.wrapS);
    w.pod(t.wrapT);
    w.pod(t.filter);
    w.pod(t.repeatS);
    w.pod(t.repeatT);
  }
  w.pod(uint64_t(s.instances.size()));
  for (const Instance& i : s.instances) {
    w.pod(i.mesh);
    w.pod(i.roomFromModel);
    w.pod(i.mirrored);
    w.pod(i.firstPrimitiveId);
  }
  w.pod(s.lights);
  w.pod(s.background);
}

Scene readSceneCache(const std::filesystem::path& file) {
  Reader r{std::ifstream(file, std::ios::binary)};
  if (!r.in) throw std::runtime_error("scene cache: cannot read " + file.string());
  uint64_t magic = 0, n = 0;
  r.pod(magic);
  if (magic != MAGIC) throw std::runtime_error("scene cache: " + file.string() + " is not a scene cache");
  Scene s;
  r.str(s.source);
  r.pod(n);
  s.meshes.resize(n);
  for (Mesh& m : s.meshes) {
    r.str(m.name);
    r.vec(m.positions);
    r.vec(m.normals);
    r.vec(m.uvs);
    r.vec(m.indices);
    r.pod(m.material);
    r.pod(m.bounds);
  }
  r.pod(n);
  s.materials.resize(n);
  for (SceneMaterial& m : s.materials) {
    r.str(m.name);
    r.pod(m.baseColour);
    r.pod(m.baseColourTexture);
    r.pod(m.doubleSided);
    r.pod(m.unlit);
    r.pod(m.specular);
    r.pod(m.shininess);
  }
  r.pod(n);
  s.textures.resize(n);
  for (Texture& t : s.textures) {
    r.str(t.name);
    r.pod(t.width);
    r.pod(t.height);
    r.vec(t.texels);
    r.pod(t.wrapS);
    r.pod(t.wrapT);
    r.pod(t.filter);
    r.pod(t.repeatS);
    r.pod(t.repeatT);
  }
  r.pod(n);
  s.instances.resize(n);
  for (Instance& i : s.instances) {
    r.pod(i.mesh);
    r.pod(i.roomFromModel);
    r.pod(i.mirrored);
    r.pod(i.firstPrimitiveId);
  }
  r.pod(s.lights);
  r.pod(s.background);
  return s;
}

}  // namespace cavern::bench
