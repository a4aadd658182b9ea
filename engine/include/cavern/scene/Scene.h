// A scene ready to render: meshes in local frames, materials, CPU textures, instances in the room.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cavern/math/Bounds.h"
#include "cavern/math/Types.h"

namespace cavern {

// Decoded texture, linear-light RGBA floats (sRGB base-colour images are decoded at load), with
// its glTF sampler state and its mip chain (built in linear light: sRGB-correct minification).
struct Texture {
  // How texture coordinates outside [0, 1] wrap (glTF sampler wrapS / wrapT, OpenGL semantics).
  enum class Wrap : uint8_t { Repeat, ClampToEdge, MirroredRepeat };
  // Filter, from the glTF sampler's minFilter: NEAREST -> Nearest (level 0, nearest texel),
  // LINEAR -> Bilinear (level 0), any *_MIPMAP_* or none given -> Trilinear (mip chain).
  enum class Filter : uint8_t { Nearest, Bilinear, Trilinear };
  // One mip level below level 0: linear RGBA floats, width*height*4, row 0 = v 0.
  struct Level {
    int width = 0;
    int height = 0;
    std::vector<float> texels;
  };

  std::string name;
  int width = 0;
  int height = 0;
  std::vector<float> texels;  // width*height*4, row 0 = the image's top row (glTF v = 0)
  Wrap wrapS = Wrap::Repeat;
  Wrap wrapT = Wrap::Repeat;
  Filter filter = Filter::Trilinear;
  // Levels 1..n (n = floor(log2(max(width, height))), the last 1x1), each the area average of
  // the one above (cavern/scene/Mipmap.h); the loader fills it. Empty: not built (TextureViews
  // then builds the chain itself).
  std::vector<Level> mips;
  // Legacy, kept in sync by the loader: repeatS == (wrapS != ClampToEdge), same for T. Code that
  // sets only these still works: a wrap left at Repeat with its repeat flag false is read as
  // ClampToEdge (TextureViews, like raster::TextureView).
  bool repeatS = true;
  bool repeatT = true;
};

struct SceneMaterial {
  std::string name;
  Vec4f baseColour{1.0f};    // linear RGBA factor
  int baseColourTexture = -1;  // index into Scene::textures, or -1
  bool doubleSided = false;
  bool unlit = false;
  float specular = 0.25f;
  float shininess = 32.0f;
};

// One triangle list with per-vertex normals and optional texture coordinates, model frame.
struct Mesh {
  std::string name;
  std::vector<float> positions;  // xyz, metres
  std::vector<float> normals;    // xyz, unit (computed when the file has none)
  std::vector<float> uvs;        // uv, or empty
  std::vector<uint32_t> indices; // 3 per triangle, counter-clockwise front faces
  int material = -1;             // index into Scene::materials, or -1 (default material)
  Aabb bounds;                   // model frame

  uint32_t triangleCount() const noexcept { return static_cast<uint32_t>(indices.size() / 3); }
  uint32_t vertexCount() const noexcept { return static_cast<uint32_t>(positions.size() / 3); }
};

// A mesh placed in the room. Instances are in depth-first node order, then primitive order, so
// firstPrimitiveId gives the id AOV's numbering (node, then primitive, then triangle).
struct Instance {
  int mesh = -1;
  Mat4d roomFromModel{1.0};  // double: composed from the node hierarchy and the placement
  bool mirrored = false;     // det < 0: winding flips
  uint32_t firstPrimitiveId = 0;
  std::string node;          // node name (for messages and tests)
};

struct SceneLights {
  Vec3d directionalTowardsLight{0.3, 0.8, 0.5};  // room frame, normalized at use
  Vec3d directionalColour{0.8};
  Vec3d pointPosition{0.0, 1.0, 0.0};            // room frame, metres
  Vec3d pointColour{0.6};                        // intensity at 1 m
  Vec3d ambient{0.08};
};

struct Scene {
  std::string source;  // file name, or "<default scene>"
  std::vector<Mesh> meshes;
  std::vector<SceneMaterial> materials;
  std::vector<Texture> textures;
  std::vector<Instance> instances;
  SceneLights lights;
  Vec4f background{0.02f, 0.02f, 0.03f, 1.0f};  // linear
  // What the loader skipped or repaired (points/lines skipped, normals repaired, extensions
  // ignored, ...), one line each, for the CLI to print; empty for a clean file.
  std::vector<std::string> notes;

  uint32_t primitiveCount() const noexcept;  // triangles drawn (instances x triangles)
  Aabb roomBounds() const noexcept;
};

}  // namespace cavern
