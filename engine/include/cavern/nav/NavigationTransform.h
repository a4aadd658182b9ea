// The navigation transform between the physical room and the scene: translate, turn about up, uniform scale.
#pragma once

#include "cavern/math/Pose.h"
#include "cavern/math/Types.h"

namespace cavern {

// roomFromScene: p_room = translation + R(up, yaw) * (scale * p_scene).
// The room, the walls, the head and the wand stay physical (room frame, metres); navigating moves
// the scene. scale is room metres per scene unit: below 1 the world shrinks (hold it in a hand),
// above 1 it grows (walk inside a molecule). yaw turns about the room's up axis only, so the
// scene's up stays the room's up (no motion sickness from a tilted world).
struct NavigationTransform {
  Vec3d up{0.0, 1.0, 0.0};      // the room's up axis, unit
  Vec3d translation{0.0};       // metres, room frame
  double yaw = 0.0;             // radians about `up`, counter-clockwise seen from above
  double scale = 1.0;           // room metres per scene unit, > 0

  Quatd rotation() const noexcept;
  Vec3d roomFromScenePoint(const Vec3d& pScene) const noexcept;
  Vec3d sceneFromRoomPoint(const Vec3d& pRoom) const noexcept;
  Vec3d roomFromSceneVector(const Vec3d& vScene) const noexcept;  // rotation and scale
  Vec3d sceneFromRoomVector(const Vec3d& vRoom) const noexcept;
  // The 4x4 roomFromScene matrix (column-major, double) for instance placement.
  Mat4d roomFromScene() const noexcept;
  // A room pose (head, wand) in scene coordinates; its position is scaled, its orientation only turned.
  Pose sceneFromRoomPose(const Pose& roomPose) const noexcept;

  // Moves the scene by `deltaRoom` (metres, room frame).
  void translate(const Vec3d& deltaRoom) noexcept { translation += deltaRoom; }
  // Turns the scene by `angle` radians about the vertical line through `pivotRoom`.
  void turnAbout(double angle, const Vec3d& pivotRoom) noexcept;
  // Scales the scene by `factor` (> 0) about `pivotRoom`: the scene point at the pivot stays there.
  void scaleAbout(double factor, const Vec3d& pivotRoom) noexcept;
  // True when every field is finite, up is unit and scale > 0.
  bool valid() const noexcept;
};

}  // namespace cavern
