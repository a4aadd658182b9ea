// glTF 2.0 loading: file checks, tinygltf parsing, conversion of nodes, meshes, materials and
// textures into a Scene, and placement in the room.
#include "cavern/scene/GltfLoader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <new>
#include <set>

#include "GltfAccessor.h"
#include "GltfFile.h"
#include "GltfValidator.h"
#include "MeshTools.h"
#include "ScenePlacement.h"
#include "SrgbDecode.h"
#include "cavern/base/Error.h"
#include "cavern/math/Quaternion.h"
#include "cavern/scene/Mipmap.h"

namespace cavern {

namespace {

// The largest id the id AOV can hold (0xFFFFFFFF is its background).
constexpr uint64_t MAX_PRIMITIVE_IDS = 0xFFFFFFFFull;

// ---- tinygltf callbacks -------------------------------------------------------------------

struct LoadContext {
  std::string baseDirPrefix;               // absolute folder of the file, with a trailing '/'
  const GltfJsonFacts* facts = nullptr;
  std::map<int, std::string> imageErrors;  // images[i] that failed to decode: the decoder's message
};

// Files are only looked up beside the glTF (tinygltf would also try the working directory).
bool fileExistsBesideGltf(const std::string& absFilename, void* user) {
  const auto* ctx = static_cast<const LoadContext*>(user);
  if (absFilename.rfind(ctx->baseDirPrefix, 0) != 0) return false;
  return tinygltf::FileExists(absFilename, nullptr);
}

std::string expandNothing(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  return tinygltf::ReadWholeFile(out, err, path, nullptr);
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "cavern never writes glTF files\n";
  return false;
}

// Decodes only the images some material uses as base colour; a failure is kept for a precise
// message later instead of failing the whole load (an unused image may be in a format stb
// cannot read).
bool loadImage(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int reqWidth,
               int reqHeight, const unsigned char* bytes, int size, void* user) {
  auto* ctx = static_cast<LoadContext*>(user);
  const auto& used = ctx->facts->baseColourImage;
  if (index < 0 || static_cast<size_t>(index) >= used.size() || !used[static_cast<size_t>(index)]) return true;
  std::string decodeError;
  if (!tinygltf::LoadImageData(image, index, &decodeError, warn, reqWidth, reqHeight, bytes, size, nullptr)) {
    ctx->imageErrors[index] = decodeError.empty() ? "cannot decode the image" : decodeError;
    image->image.clear();
  }
  (void)err;
  return true;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char& c : s)
    if (c == '\n') c = ';';
  return s;
}

tinygltf::Model parseWithTinygltf(const GltfFile& file, const GltfJsonFacts& facts, LoadContext& ctx) {
  ctx.facts = &facts;
  ctx.baseDirPrefix = file.baseDir.string();
  if (ctx.baseDirPrefix.empty() || ctx.baseDirPrefix.back() != '/') ctx.baseDirPrefix += '/';
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&loadImage, &ctx);
  tinygltf::FsCallbacks fs{};
  fs.FileExists = &fileExistsBesideGltf;
  fs.ExpandFilePath = &expandNothing;
  fs.ReadWholeFile = &readWholeFile;
  fs.WriteWholeFile = &refuseWrite;
  fs.user_data = &ctx;
  loader.SetFsCallbacks(fs);
  tinygltf::Model model;
  std::string err, warn;
  bool ok;
  if (file.binary) {
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, file.bytes.data(), static_cast<unsigned int>(file.bytes.size()),
                                     file.baseDir.string());
  } else {
    const std::string_view json = file.json();
    ok = loader.LoadASCIIFromString(&model, &err, &warn, json.data(), static_cast<unsigned int>(json.size()),
                                    file.baseDir.string());
  }
  if (!ok) throw InputError(file.name, 0, "", "tinygltf cannot read it: " + trimmed(err));
  return model;
}

// ---- conversion --------------------------------------------------------------------------

const char* modeName(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return "POINTS";
    case TINYGLTF_MODE_LINE: return "LINES";
    case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLES: return "TRIANGLES";
    case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
    default: return "?";
  }
}

std::string vec3Text(const float* p) {
  return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")";
}

class GltfConverter {
public:
  GltfConverter(const GltfFile& file, const tinygltf::Model& model, const LoadContext& ctx, Scene& scene)
      : mFile(file), mModel(model), mCtx(ctx), mScene(scene), mReader(model, file.name) {
    mQuantized = std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), "KHR_mesh_quantization") !=
                 model.extensionsUsed.end();
    mTextures.assign(model.textures.size(), UNSET);
  }

  void run() {
    const std::vector<int> roots = rootNodes();
    checkTrees();
    mOnPath.assign(mModel.nodes.size(), 0);
    for (int root : roots) visit(root);
    if (mScene.instances.empty()) {
      std::string why;
      for (size_t i = 0; i < mScene.notes.size() && i < 3; ++i) why += (i ? "; " : " (") + mScene.notes[i];
      if (!why.empty()) why += mScene.notes.size() > 3 ? "; ...)" : ")";
      fail(mScenePath, "nothing to draw: no node of the scene has a triangle mesh" + why);
    }
  }

private:
  static constexpr int UNSET = -2;

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw InputError(mFile.name, 0, path, problem);
  }
  void note(const std::string& text) {
    if (mNoted.insert(text).second) mScene.notes.push_back(text);
  }
  static std::string nodePath(int n) { return "nodes[" + std::to_string(n) + "]"; }

  std::vector<int> rootNodes() {
    if (mModel.defaultScene >= 0 || !mModel.scenes.empty()) {
      const int s = mModel.defaultScene >= 0 ? mModel.defaultScene : 0;
      if (static_cast<size_t>(s) >= mModel.scenes.size())
        fail("scene", "index " + std::to_string(s) + " out of range (" + std::to_string(mModel.scenes.size()) + " scenes)");
      if (mModel.defaultScene < 0 && mModel.scenes.size() > 1) note("no default scene given; drawing scenes[0]");
      mScenePath = "scenes[" + std::to_string(s) + "]";
      return mModel.scenes[static_cast<size_t>(s)].nodes;
    }
    // No scenes at all: draw every node that is nobody's child.
    std::vector<char> isChild(mModel.nodes.size(), 0);
    for (const tinygltf::Node& n : mModel.nodes)
      for (int c : n.children)
        if (c >= 0 && static_cast<size_t>(c) < isChild.size()) isChild[static_cast<size_t>(c)] = 1;
    std::vector<int> roots;
    for (size_t i = 0; i < mModel.nodes.size(); ++i)
      if (!isChild[i]) roots.push_back(static_cast<int>(i));
    if (!mModel.nodes.empty()) note("the file has no scenes; drawing every root node");
    mScenePath = "";
    return roots;
  }

  // glTF nodes form disjoint strict trees: no node has two parents.
  void checkTrees() const {
    std::vector<int> parent(mModel.nodes.size(), -1);
    for (size_t i = 0; i < mModel.nodes.size(); ++i) {
      for (int c : mModel.nodes[i].children) {
        if (c < 0 || static_cast<size_t>(c) >= mModel.nodes.size())
          fail(nodePath(static_cast<int>(i)) + ".children", "index " + std::to_string(c) + " out of range");
        if (parent[static_cast<size_t>(c)] >= 0)
          fail(nodePath(c), "has two parents (" + nodePath(parent[static_cast<size_t>(c)]) + " and " +
                                nodePath(static_cast<int>(i)) + "); glTF nodes must form trees");
        parent[static_cast<size_t>(c)] = static_cast<int>(i);
      }
    }
  }

  Mat4d localTransform(int n) const {
    const tinygltf::Node& node = mModel.nodes[static_cast<size_t>(n)];
    if (node.matrix.size() == 16) {
      Mat4d m(1.0);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = node.matrix[static_cast<size_t>(c * 4 + r)];
      return m;
    }
    Mat4d t(1.0), r(1.0), s(1.0);
    if (node.translation.size() == 3)
      t = glm::translate(Mat4d(1.0), Vec3d(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4) {
      // glTF stores x, y, z, w.
      const auto q = normalizedRotation(quatFromWxyz(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
      if (!q) fail(nodePath(n) + ".rotation", "is not a rotation (a zero quaternion)");
      r = glm::mat4_cast(*q);
    }
    if (node.scale.size() == 3) s = glm::scale(Mat4d(1.0), Vec3d(node.scale[0], node.scale[1], node.scale[2]));
    return t * r * s;
  }

  // Depth-first, pre-order, children in file order; an explicit stack so deep files cannot
  // overflow the call stack.
  void visit(int root) {
    struct Frame {
      int node;
      size_t nextChild;
      Mat4d gltfFromNode;
    };
    std::vector<Frame> stack;
    std::vector<char>& onPath = mOnPath;  // all zeros between roots
    auto enter = [&](int n, const Mat4d& parent, const std::string& via) {
      if (n < 0 || static_cast<size_t>(n) >= mModel.nodes.size()) fail(via, "node " + std::to_string(n) + " does not exist");
      if (onPath[static_cast<size_t>(n)])
        fail(via, "node " + std::to_string(n) + " is its own ancestor (the node graph has a cycle)");
      if (mVisited.count(n))
        fail(via, "node " + std::to_string(n) + " is reached twice (a scene root that is also a child?)");
      mVisited.insert(n);
      onPath[static_cast<size_t>(n)] = 1;
      const Mat4d world = parent * localTransform(n);
      if (!isFinite(world)) fail(nodePath(n), "its transform is not finite");
      emit(n, world);
      stack.push_back(Frame{n, 0, world});
    };
    enter(root, Mat4d(1.0), mScenePath.empty() ? "nodes" : mScenePath + ".nodes");
    while (!stack.empty()) {
      Frame& f = stack.back();
      const tinygltf::Node& node = mModel.nodes[static_cast<size_t>(f.node)];
      if (f.nextChild < node.children.size()) {
        const int child = node.children[f.nextChild++];
        const Mat4d parent = f.gltfFromNode;  // `f` may move when the stack grows
        enter(child, parent, nodePath(f.node) + ".children");
      } else {
        onPath[static_cast<size_t>(f.node)] = 0;
        stack.pop_back();
      }
    }
  }

  void emit(int n, const Mat4d& gltfFromNode) {
    const tinygltf::Node& node = mModel.nodes[static_cast<size_t>(n)];
    if (node.mesh < 0) return;
    if (static_cast<size_t>(node.mesh) >= mModel.meshes.size())
      fail(nodePath(n) + ".mesh", "index " + std::to_string(node.mesh) + " out of range");
    if (node.skin >= 0) note(nodePath(n) + ": skinning ignored (the mesh is drawn in its bind pose)");
    if (glm::determinant(Mat3d(gltfFromNode)) == 0.0) {
      // A zero scale collapses the mesh to nothing visible (and has no normal matrix).
      note(nodePath(n) + ": its transform has zero scale; not drawn");
      return;
    }
    const tinygltf::Mesh& mesh = mModel.meshes[static_cast<size_t>(node.mesh)];
    for (size_t k = 0; k < mesh.primitives.size(); ++k) {
      const int m = meshFor(node.mesh, static_cast<int>(k));
      if (m < 0) continue;
      Instance inst;
      inst.mesh = m;
      inst.roomFromModel = gltfFromNode;  // placement comes later
      inst.firstPrimitiveId = static_cast<uint32_t>(mNextPrimitiveId);
      inst.node = node.name.empty() ? nodePath(n) : node.name;
      mNextPrimitiveId += mScene.meshes[static_cast<size_t>(m)].triangleCount();
      if (mNextPrimitiveId >= MAX_PRIMITIVE_IDS)
        fail(nodePath(n), "the scene draws more than 4294967294 triangles, more than the id AOV can number");
      mScene.instances.push_back(std::move(inst));
    }
  }

  // Accessor `index` as floats after checking its kind; `allowed` lists accepted component types.
  std::vector<float> attribute(int index, const std::string& path, const char* name, int type,
                               std::initializer_list<std::pair<int, bool>> allowed, const char* expected,
                               size_t vertexCount) const {
    const tinygltf::Accessor& a = mReader.accessor(index, path);
    bool ok = a.type == type;
    if (ok) {
      ok = false;
      for (const auto& [componentType, normalized] : allowed)
        if (a.componentType == componentType && (componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || a.normalized == normalized))
          ok = true;
    }
    if (!ok)
      fail(path, "accessor " + std::to_string(index) + " is " + accessorKind(a) + "; " + name + " must be " + expected);
    if (vertexCount != SIZE_MAX && a.count != vertexCount)
      fail(path, "has " + std::to_string(a.count) + " elements but POSITION has " + std::to_string(vertexCount));
    return mReader.floats(index, path);
  }

  // The scene mesh for glTF mesh `m`'s primitive `k`, built once; -1 when it draws nothing.
  int meshFor(int m, int k) {
    const auto key = std::make_pair(m, k);
    if (const auto it = mMeshes.find(key); it != mMeshes.end()) return it->second;
    const int built = buildMesh(m, k);
    mMeshes[key] = built;
    return built;
  }

  int buildMesh(int m, int k) {
    const tinygltf::Mesh& gm = mModel.meshes[static_cast<size_t>(m)];
    const tinygltf::Primitive& prim = gm.primitives[static_cast<size_t>(k)];
    const std::string path = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(k) + "]";
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      note(path + ": " + modeName(mode) + " skipped (cavern draws triangles only)");
      return -1;
    }
    const auto position = prim.attributes.find("POSITION");
    if (position == prim.attributes.end()) {
      note(path + ": no POSITION attribute; skipped");
      return -1;
    }
    if (!prim.targets.empty()) note(path + ": morph targets ignored");

    Mesh mesh;
    mesh.name = gm.name.empty() ? "meshes[" + std::to_string(m) + "]" : gm.name;
    if (gm.primitives.size() > 1) mesh.name += "#" + std::to_string(k);
    const std::string ap = path + ".attributes.";

    // POSITION: VEC3 FLOAT (KHR_mesh_quantization adds integer types).
    if (mQuantized) {
      mesh.positions = attribute(position->second, ap + "POSITION", "POSITION", TINYGLTF_TYPE_VEC3,
                                 {{TINYGLTF_COMPONENT_TYPE_FLOAT, false},
                                  {TINYGLTF_COMPONENT_TYPE_BYTE, false}, {TINYGLTF_COMPONENT_TYPE_BYTE, true},
                                  {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, false}, {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, true},
                                  {TINYGLTF_COMPONENT_TYPE_SHORT, false}, {TINYGLTF_COMPONENT_TYPE_SHORT, true},
                                  {TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, false}, {TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, true}},
                                 "VEC3 FLOAT, or VEC3 of (normalized) 8- or 16-bit integers with KHR_mesh_quantization",
                                 SIZE_MAX);
    } else {
      mesh.positions = attribute(position->second, ap + "POSITION", "POSITION", TINYGLTF_TYPE_VEC3,
                                 {{TINYGLTF_COMPONENT_TYPE_FLOAT, false}}, "VEC3 FLOAT", SIZE_MAX);
    }
    const size_t vertexCount = mesh.positions.size() / 3;
    for (size_t v = 0; v < vertexCount; ++v) {
      const float* p = &mesh.positions[v * 3];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        fail(ap + "POSITION", "vertex " + std::to_string(v) + " is not finite " + vec3Text(p));
    }

    // NORMAL: VEC3 FLOAT (quantized: normalized BYTE or SHORT).
    bool hasNormals = false;
    if (const auto normal = prim.attributes.find("NORMAL"); normal != prim.attributes.end()) {
      if (mQuantized) {
        mesh.normals = attribute(normal->second, ap + "NORMAL", "NORMAL", TINYGLTF_TYPE_VEC3,
                                 {{TINYGLTF_COMPONENT_TYPE_FLOAT, false}, {TINYGLTF_COMPONENT_TYPE_BYTE, true},
                                  {TINYGLTF_COMPONENT_TYPE_SHORT, true}},
                                 "VEC3 FLOAT, or normalized BYTE or SHORT with KHR_mesh_quantization", vertexCount);
      } else {
        mesh.normals = attribute(normal->second, ap + "NORMAL", "NORMAL", TINYGLTF_TYPE_VEC3,
                                 {{TINYGLTF_COMPONENT_TYPE_FLOAT, false}}, "VEC3 FLOAT", vertexCount);
      }
      hasNormals = true;
    }

    // Texture coordinates: the set the base colour texture reads.
    const tinygltf::Material* material =
        prim.material >= 0 && static_cast<size_t>(prim.material) < mModel.materials.size()
            ? &mModel.materials[static_cast<size_t>(prim.material)]
            : nullptr;
    if (prim.material >= 0 && !material) fail(path + ".material", "index " + std::to_string(prim.material) + " out of range");
    const bool wantsTexture = material && material->pbrMetallicRoughness.baseColorTexture.index >= 0;
    bool hasUvs = false;
    if (wantsTexture) {
      const int set = std::max(0, material->pbrMetallicRoughness.baseColorTexture.texCoord);
      const std::string name = "TEXCOORD_" + std::to_string(set);
      if (const auto uv = prim.attributes.find(name); uv != prim.attributes.end()) {
        mesh.uvs = attribute(uv->second, ap + name, name.c_str(), TINYGLTF_TYPE_VEC2,
                             {{TINYGLTF_COMPONENT_TYPE_FLOAT, false}, {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, true},
                              {TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, true}},
                             "VEC2 FLOAT, or normalized UNSIGNED_BYTE or UNSIGNED_SHORT", vertexCount);
        for (size_t i = 0; i < mesh.uvs.size(); ++i)
          if (!std::isfinite(mesh.uvs[i]))
            fail(ap + name, "texture coordinate " + std::to_string(i / 2) + " is not finite");
        hasUvs = true;
      } else {
        note(path + ": the base colour texture reads " + name + ", which the primitive lacks; texture not applied");
      }
    }

    // Indices (or none: vertices in order), then triangles from the mode.
    std::vector<uint32_t> order;
    if (prim.indices >= 0) {
      const std::string ip = path + ".indices";
      order = mReader.unsignedInts(prim.indices, ip);
      for (size_t i = 0; i < order.size(); ++i)
        if (order[i] >= vertexCount)
          fail(ip, "index " + std::to_string(order[i]) + " out of range (" + std::to_string(vertexCount) +
                       " vertices) at element " + std::to_string(i));
    } else {
      order.resize(vertexCount);
      for (size_t i = 0; i < vertexCount; ++i) order[i] = static_cast<uint32_t>(i);
    }
    const std::string countWhat = prim.indices >= 0 ? "indices" : "vertices (no indices)";
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (order.size() % 3 != 0)
        fail(prim.indices >= 0 ? path + ".indices" : ap + "POSITION",
             std::to_string(order.size()) + " " + countWhat + " is not a multiple of 3, as TRIANGLES needs");
      mesh.indices = std::move(order);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      mesh.indices = stripToTriangles(order);
    } else {
      mesh.indices = fanToTriangles(order);
    }
    if (mesh.indices.empty()) {
      note(path + ": " + modeName(mode) + " of " + std::to_string(order.size()) + " " + countWhat + " draws no triangle; skipped");
      return -1;
    }

    if (hasNormals) {
      const NormalRepair r = repairNormals(mesh);
      if (r.replaced)
        note(ap + "NORMAL: " + std::to_string(r.replaced) + " zero or non-finite normals replaced by face normals");
      if (r.renormalized) note(ap + "NORMAL: " + std::to_string(r.renormalized) + " normals were not unit length; normalized");
    } else {
      computeFlatNormals(mesh);
    }
    mesh.bounds = positionBounds(mesh.positions);
    if (material) mesh.material = materialFor(prim.material, hasUvs);
    mScene.meshes.push_back(std::move(mesh));
    return static_cast<int>(mScene.meshes.size()) - 1;
  }

  // Blinn-Phong stand-ins for metallic-roughness: glossier and brighter highlights as roughness
  // falls (shininess 2/alpha^2 - 2 with alpha = roughness^2, the usual Beckmann-to-Phong match).
  static void phongFromRoughness(const tinygltf::PbrMetallicRoughness& pbr, SceneMaterial& out) {
    const double roughness = std::clamp(pbr.roughnessFactor, 0.0, 1.0);
    const double metallic = std::clamp(pbr.metallicFactor, 0.0, 1.0);
    const double alpha = std::max(roughness * roughness, 0.03);
    out.shininess = static_cast<float>(std::clamp(2.0 / (alpha * alpha) - 2.0, 1.0, 512.0));
    out.specular = static_cast<float>((0.04 + 0.46 * metallic) * (1.0 - 0.75 * roughness));
  }

  int materialFor(int index, bool withTexture) {
    const auto key = std::make_pair(index, withTexture);
    if (const auto it = mMaterials.find(key); it != mMaterials.end()) return it->second;
    const tinygltf::Material& gm = mModel.materials[static_cast<size_t>(index)];
    const std::string path = "materials[" + std::to_string(index) + "]";
    SceneMaterial mat;
    mat.name = gm.name.empty() ? path : gm.name;
    const std::vector<double>& f = gm.pbrMetallicRoughness.baseColorFactor;
    if (f.size() == 4)
      mat.baseColour = Vec4f(static_cast<float>(f[0]), static_cast<float>(f[1]), static_cast<float>(f[2]), static_cast<float>(f[3]));
    mat.doubleSided = gm.doubleSided;
    mat.unlit = gm.extensions.count("KHR_materials_unlit") > 0;
    phongFromRoughness(gm.pbrMetallicRoughness, mat);
    if (gm.alphaMode == "BLEND" || gm.alphaMode == "MASK") note(path + ": alphaMode " + gm.alphaMode + " drawn opaque");
    const tinygltf::TextureInfo& tex = gm.pbrMetallicRoughness.baseColorTexture;
    if (withTexture && tex.index >= 0) {
      if (tex.extensions.count("KHR_texture_transform"))
        note(path + ".pbrMetallicRoughness.baseColorTexture: KHR_texture_transform ignored");
      mat.baseColourTexture = textureFor(tex.index, path + ".pbrMetallicRoughness.baseColorTexture");
    }
    mScene.materials.push_back(std::move(mat));
    const int out = static_cast<int>(mScene.materials.size()) - 1;
    mMaterials[key] = out;
    return out;
  }

  // glTF sampler wrap (the validator admits only the three GL values; absent = REPEAT).
  static Texture::Wrap wrapOf(int gl) {
    if (gl == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return Texture::Wrap::ClampToEdge;
    if (gl == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return Texture::Wrap::MirroredRepeat;
    return Texture::Wrap::Repeat;
  }

  int textureFor(int t, const std::string& usedBy) {
    if (t < 0 || static_cast<size_t>(t) >= mModel.textures.size()) fail(usedBy + ".index", "index " + std::to_string(t) + " out of range");
    int& slot = mTextures[static_cast<size_t>(t)];
    if (slot != UNSET) return slot;
    const tinygltf::Texture& gt = mModel.textures[static_cast<size_t>(t)];
    const std::string tpath = "textures[" + std::to_string(t) + "]";
    if (gt.source < 0) {
      note(tpath + ": no image cavern can decode (an extension's image format?); base colour texture not applied");
      slot = -1;
      return slot;
    }
    if (static_cast<size_t>(gt.source) >= mModel.images.size()) fail(tpath + ".source", "index out of range");
    const tinygltf::Image& im = mModel.images[static_cast<size_t>(gt.source)];
    const std::string ipath = "images[" + std::to_string(gt.source) + "]";
    if (const auto e = mCtx.imageErrors.find(gt.source); e != mCtx.imageErrors.end())
      fail(ipath, "cannot decode the image: " + trimmed(e->second));
    if (im.image.empty()) {
      if (!im.uri.empty()) fail(ipath + ".uri", "'" + im.uri + "' not found or unreadable (looked beside the glTF file)");
      fail(ipath, "holds no image data");
    }
    const size_t bytesPerComponent = im.bits == 16 ? 2 : 1;
    if (im.component != 4 || (im.bits != 8 && im.bits != 16) || im.width < 1 || im.height < 1 ||
        im.image.size() != size_t(im.width) * size_t(im.height) * 4 * bytesPerComponent)
      fail(ipath, "decoded to an unexpected layout (" + std::to_string(im.width) + "x" + std::to_string(im.height) + ", " +
                      std::to_string(im.component) + " components of " + std::to_string(im.bits) + " bits)");
    Texture tex;
    tex.name = !im.name.empty() ? im.name : !im.uri.empty() && im.uri.rfind("data:", 0) != 0 ? im.uri : ipath;
    tex.width = im.width;
    tex.height = im.height;
    tex.texels = decodeSrgbRgba(im.image.data(), size_t(im.width) * size_t(im.height), im.bits);
    // Sampler: wraps (REPEAT when absent) and the filter from minFilter (glTF: no sampler or no
    // minFilter means "auto", drawn trilinear). magFilter has no separate setting: Nearest
    // magnifies nearest, the others bilinear.
    if (gt.sampler >= 0 && static_cast<size_t>(gt.sampler) < mModel.samplers.size()) {
      const tinygltf::Sampler& s = mModel.samplers[static_cast<size_t>(gt.sampler)];
      tex.wrapS = wrapOf(s.wrapS);
      tex.wrapT = wrapOf(s.wrapT);
      tex.filter = s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST  ? Texture::Filter::Nearest
                   : s.minFilter == TINYGLTF_TEXTURE_FILTER_LINEAR ? Texture::Filter::Bilinear
                                                                   : Texture::Filter::Trilinear;
    }
    tex.repeatS = tex.wrapS != Texture::Wrap::ClampToEdge;  // legacy flags, kept in sync
    tex.repeatT = tex.wrapT != Texture::Wrap::ClampToEdge;
    buildMips(tex);  // in linear light, from the decoded texels
    mScene.textures.push_back(std::move(tex));
    slot = static_cast<int>(mScene.textures.size()) - 1;
    return slot;
  }

  const GltfFile& mFile;
  const tinygltf::Model& mModel;
  const LoadContext& mCtx;
  Scene& mScene;
  AccessorReader mReader;
  bool mQuantized = false;
  std::string mScenePath;
  std::set<int> mVisited;
  std::vector<char> mOnPath;  // per node: on the current root-to-node path
  std::map<std::pair<int, int>, int> mMeshes;      // (glTF mesh, primitive) -> scene mesh or -1
  std::map<std::pair<int, bool>, int> mMaterials;  // (glTF material, has uvs) -> scene material
  std::vector<int> mTextures;                      // glTF texture -> scene texture, -1 none
  std::set<std::string> mNoted;
  uint64_t mNextPrimitiveId = 0;
};

}  // namespace

Scene loadGltf(const std::filesystem::path& path, const Placement& placement) {
  try {
    const GltfFile file = readGltfFile(path);
    const GltfJsonFacts facts = validateGltfJson(file);
    LoadContext ctx;
    const tinygltf::Model model = parseWithTinygltf(file, facts, ctx);
    Scene scene;
    scene.source = file.name;
    GltfConverter(file, model, ctx, scene).run();
    placeInRoom(scene, placement);
    return scene;
  } catch (const std::bad_alloc&) {
    throw InputError(path.string(), 0, "", "not enough memory to load it");
  } catch (const std::length_error&) {
    throw InputError(path.string(), 0, "", "not enough memory to load it");
  }
}

}  // namespace cavern
