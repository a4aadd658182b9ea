// Runs the application runtime's frames in step on every rank of a cluster from rank 0's inputs and decisions.
#include "cavern/app/AppCluster.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace cavern {
namespace {

// Appends and reads trivially copyable values (every node runs a build for the same architecture).
class Bytes {
public:
  explicit Bytes(std::vector<uint8_t>& b) : mB(&b) {}
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const uint8_t*>(&v);
    mB->insert(mB->end(), p, p + sizeof v);
  }
  template <typename T>
  T get() {
    T v{};
    if (mAt + sizeof v > mB->size()) throw std::runtime_error("cluster frame payload is too short");
    std::memcpy(&v, mB->data() + mAt, sizeof v);
    mAt += sizeof v;
    return v;
  }

private:
  std::vector<uint8_t>* mB;
  std::size_t mAt = 0;
};

void putKeys(Bytes& b, const std::vector<Key>& keys) {
  b.put(static_cast<uint32_t>(keys.size()));
  for (Key k : keys) b.put(k);
}

std::vector<Key> getKeys(Bytes& b) {
  std::vector<Key> keys(b.get<uint32_t>());
  for (Key& k : keys) k = b.get<Key>();
  return keys;
}

}  // namespace

void packNavigation(const NavigationTransform& nav, double n[8]) noexcept {
  const Quatd r = nav.rotation();
  const double v[8] = {nav.translation.x, nav.translation.y, nav.translation.z, r.w, r.x, r.y, nav.yaw, nav.scale};
  std::copy(v, v + 8, n);
}

NavigationTransform unpackNavigation(const double n[8], const NavigationTransform& like) noexcept {
  NavigationTransform t = like;
  t.translation = Vec3d(n[0], n[1], n[2]);
  t.yaw = n[6];
  t.scale = n[7];
  return t;
}

bool AppCluster::shareInputs(uint64_t frame, bool go, PresentInput& input, WandState& wand, NavigationTransform& nav,
                             std::vector<Key>& handledKeys) {
  mSyncMs = 0.0;
  ClusterFrameState s;
  std::vector<uint8_t> payload;
  if (mNode->root()) {
    s.frame = static_cast<int64_t>(frame);
    s.flags = go ? 0u : ClusterFrameState::STOP;
    packNavigation(nav, s.navigation);
    Bytes b(payload);
    putKeys(b, input.pressed);
    putKeys(b, input.held);
    putKeys(b, handledKeys);
    b.put(input.mouseDx), b.put(input.mouseDy);
    b.put(static_cast<uint8_t>(input.mouseLeft | (input.mouseRight << 1) | (input.closeRequested << 2)));
    b.put(static_cast<uint8_t>(wand.present)), b.put(wand.roomFromWand), b.put(wand.buttons), b.put(wand.pressed);
    s.payloadBytes = static_cast<uint32_t>(payload.size());
  }
  mSyncMs += mNode->sync->broadcast(s, &payload);
  if (s.frame != static_cast<int64_t>(frame))
    mNode->mpi->abort("inputs for frame " + std::to_string(s.frame) + " arrived at frame " + std::to_string(frame));
  if (mNode->root()) return go;
  Bytes b(payload);
  input.pressed = getKeys(b);
  input.held = getKeys(b);
  handledKeys = getKeys(b);
  input.mouseDx = b.get<double>(), input.mouseDy = b.get<double>();
  const auto buttons = b.get<uint8_t>();
  input.mouseLeft = buttons & 1, input.mouseRight = buttons & 2, input.closeRequested = buttons & 4;
  wand = WandState{};
  wand.present = b.get<uint8_t>() != 0;
  wand.roomFromWand = b.get<Pose>();
  wand.buttons = b.get<uint32_t>();
  wand.pressed = b.get<uint32_t>();
  nav = unpackNavigation(s.navigation, nav);
  return (s.flags & ClusterFrameState::STOP) == 0;
}

void AppCluster::agree(FrameAgreement& a) {
  ClusterFrameState s;
  if (mNode->root()) {
    s.frame = static_cast<int64_t>(a.index);
    s.displayTime = a.displayTime;
    s.setHead(a.roomFromHead);
    s.level = a.level;
    s.poseStatus = static_cast<int32_t>(a.pose);
    s.poseAgeMs = a.poseAgeMs;
  }
  mSyncMs += mNode->sync->broadcast(s);
  if (s.frame != static_cast<int64_t>(a.index))
    mNode->mpi->abort("frame state for frame " + std::to_string(s.frame) + " arrived at frame " + std::to_string(a.index));
  a.displayTime = s.displayTime;
  a.roomFromHead = mNode->perturbed(s.head());
  a.level = s.level;
  a.pose = static_cast<PoseStatus>(s.poseStatus);
  a.poseAgeMs = s.poseAgeMs;
}

void AppCluster::swapBarrier(uint64_t frame) { mBarrierMs = mNode->swapBarrier(static_cast<int64_t>(frame)); }

uint64_t sceneDigest(const Scene& scene) noexcept {
  uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bits
  auto add = [&h](const void* p, std::size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  auto addValue = [&add](const auto& v) { add(&v, sizeof v); };
  addValue(scene.instances.size());
  for (const Instance& in : scene.instances) {
    addValue(in.mesh);
    add(&in.roomFromModel[0][0], sizeof(double) * 16);
  }
  addValue(scene.meshes.size());
  for (const Mesh& m : scene.meshes) {
    addValue(m.positions.size());
    addValue(m.indices.size());
    addValue(m.material);
  }
  addValue(scene.materials.size());
  for (const SceneMaterial& m : scene.materials) {
    add(&m.baseColour[0], sizeof(float) * 4);
    addValue(m.baseColourTexture);
    addValue(m.specular);
    addValue(m.shininess);
    const uint8_t flags = static_cast<uint8_t>(m.doubleSided | (m.unlit << 1));
    addValue(flags);
  }
  return h;
}

void AppCluster::shareFromRoot(uint64_t frame, std::vector<uint8_t>& bytes) {
  ClusterFrameState s;
  s.frame = static_cast<int64_t>(frame);
  if (mNode->root()) s.payloadBytes = static_cast<uint32_t>(bytes.size());
  mSyncMs += mNode->sync->broadcast(s, &bytes);
  if (s.payloadBytes == 0) bytes.clear();
  if (s.frame != static_cast<int64_t>(frame))
    mNode->mpi->abort("shared application data of frame " + std::to_string(s.frame) + " arrived at frame " +
                      std::to_string(frame) + " (every rank's update must call shareFromRoot equally often)");
}

void AppCluster::frameDone(const FrameRecord& rec, uint64_t digest) {
  RankFrameStats st;
  st.frame = static_cast<int64_t>(rec.index);
  st.renderMs = rec.renderMs;
  st.presentMs = rec.presentMs - mBarrierMs;
  st.barrierWaitMs = mBarrierMs;
  st.syncMs = mSyncMs;
  st.viewsRendered = rec.viewsRasterized;
  st.viewsSkipped = rec.viewsCleared + rec.viewsCopied;
  st.level = rec.level;
  st.reused = rec.reused ? 1 : 0;
  st.sceneDigest = digest;
  mLog.gather(*mNode, st);
  if (mNode->root()) {
    const std::vector<RankFrameStats>& all = mLog.frame(mLog.frames() - 1);
    for (std::size_t r = 1; r < all.size(); ++r)
      if (all[r].sceneDigest != all[0].sceneDigest)
        mNode->mpi->abort(mNode->mpi->describeRank(static_cast<int>(r)) + " rendered frame " + std::to_string(rec.index) +
                          " with a scene that differs from rank 0's: the application edited it from something "
                          "other than AppFrame's inputs (pass such data through AppFrame::shareFromRoot)");
  }
  mBarrierMs = 0.0;
}

}  // namespace cavern
