// The application runtime on a cluster: rank 0's input, wand and navigation to every rank at each frame's start, its display time, pose and quality at render, the swap barrier, and every rank's figures on rank 0.
#pragma once

#include <cstdint>
#include <vector>

#include "cavern/app/Application.h"
#include "cavern/cluster/ClusterNode.h"
#include "cavern/cluster/ClusterStatsLog.h"
#include "cavern/frame/FrameScheduler.h"
#include "cavern/nav/NavigationTransform.h"

namespace cavern {

// The navigation transform in ClusterFrameState::navigation's layout (translation xyz, rotation
// w x y (informative), yaw, scale); unpacking keeps `like`'s up axis (every rank's own config).
void packNavigation(const NavigationTransform& nav, double out[8]) noexcept;
NavigationTransform unpackNavigation(const double in[8], const NavigationTransform& like) noexcept;

// A hash of what a scene renders: its instances (mesh, roomFromModel bits), meshes (sizes,
// material) and materials (factors, flags). Equal scenes give equal digests on every node.
uint64_t sceneDigest(const Scene& scene) noexcept;

// Every rank runs the same application on the same inputs, so their scene edits agree without
// sending the scene: rank 0 owns the devices (tracker, wand, keyboard and mouse, SpaceMouse), the
// navigation and the frame clock, and sends what it read; the other ranks replay it.
class AppCluster {
public:
  explicit AppCluster(ClusterNode& node) : mNode(&node) {}

  // Start of frame k: rank 0 sends whether the run goes on, its input, its wand (pose and buttons;
  // each rank picks with it against its own, identical, scene) and its navigation; the others
  // receive them into the same variables, with the keys rank 0 acted on after the previous frame
  // (overlay, packing, eye swap, alignment: `handledKeys`). Returns whether the run goes on.
  bool shareInputs(uint64_t frame, bool go, PresentInput& input, WandState& wand, NavigationTransform& navigation,
                   std::vector<Key>& handledKeys);
  // FrameSchedulerOptions::agree: rank 0's display time, pose (with its status and age) and quality
  // level for every rank; the perturbation test moves the head on its rank here.
  void agree(FrameAgreement& a);
  // Before every present: the swap barrier (remembered for the frame's figures).
  void swapBarrier(uint64_t frame);
  // AppFrame::shareFromRoot: rank 0's bytes to every rank.
  void shareFromRoot(uint64_t frame, std::vector<uint8_t>& bytes);
  // After each frame: this rank's figures, with the digest of the scene it rendered, to rank 0,
  // which ends the job (naming the rank and frame) when a rank's scene is not rank 0's.
  void frameDone(const FrameRecord& record, uint64_t sceneDigest);

  ClusterNode& node() noexcept { return *mNode; }
  const ClusterStatsLog& log() const noexcept { return mLog; }

private:
  ClusterNode* mNode;
  ClusterStatsLog mLog;
  double mSyncMs = 0.0, mBarrierMs = 0.0;
};

}  // namespace cavern
