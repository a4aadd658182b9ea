// Fly, walk and orbit navigation: device-independent rates in, motion of the scene out.
#include "cavern/nav/Navigator.h"

#include <algorithm>
#include <cmath>

namespace cavern {
namespace {

double clampRate(double v) { return std::isfinite(v) ? std::clamp(v, -1.0, 1.0) : 0.0; }

Vec3d clampRate(const Vec3d& v) { return Vec3d(clampRate(v.x), clampRate(v.y), clampRate(v.z)); }

// v with its component along up removed (zero when v is vertical).
Vec3d horizontal(const Vec3d& v, const Vec3d& up) { return v - glm::dot(v, up) * up; }

}  // namespace

std::string navigationModeName(NavigationMode m) {
  switch (m) {
    case NavigationMode::Fly: return "fly";
    case NavigationMode::Walk: return "walk";
    case NavigationMode::Orbit: return "orbit";
  }
  return "fly";
}

std::optional<NavigationMode> parseNavigationMode(const std::string& s) {
  if (s == "fly") return NavigationMode::Fly;
  if (s == "walk") return NavigationMode::Walk;
  if (s == "orbit") return NavigationMode::Orbit;
  return std::nullopt;
}

Navigator::Navigator(NavigationTransform start, NavigatorOptions options)
    : mTransform(start), mOptions(options) {}

void Navigator::setMode(NavigationMode m) noexcept {
  mMode = m;
  mFallSpeed = 0.0;
}

void Navigator::update(double dt, const NavigationInput& in, const Pose& roomFromHead, const GroundQuery& ground) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return;
  const Vec3d up = mTransform.up;
  const Vec3d travel = clampRate(in.travel);
  const double turn = clampRate(in.turn), zoom = clampRate(in.zoom);
  const double speed = mOptions.speed * (in.fast ? 4.0 : 1.0);
  const Pose& steer = in.steerByWand ? in.roomFromWand : roomFromHead;
  const Vec3d head = roomFromHead.position;
  if (!std::isfinite(head.x) || !std::isfinite(head.y) || !std::isfinite(head.z)) return;
  const NavigationTransform before = mTransform;

  switch (mMode) {
    case NavigationMode::Fly: {
      // The user moves along the steering frame's axes: the scene moves the other way.
      const Vec3d userMotion = steer.orientation * travel * (speed * dt);
      mTransform.translate(-userMotion);
      mTransform.turnAbout(-turn * mOptions.turnRate * dt, head);
      if (zoom != 0.0) mTransform.scaleAbout(std::exp(zoom * mOptions.zoomRate * dt), head);
      break;
    }
    case NavigationMode::Walk: {
      // Travel stays level: forward is the steering frame's -z projected onto the floor.
      const Vec3d forward = horizontal(steer.orientation * Vec3d(0, 0, -1), up);
      const Vec3d right = horizontal(steer.orientation * Vec3d(1, 0, 0), up);
      Vec3d userMotion(0.0);
      if (glm::length(forward) > 1e-9) userMotion += glm::normalize(forward) * (-travel.z);
      if (glm::length(right) > 1e-9) userMotion += glm::normalize(right) * travel.x;
      mTransform.translate(-userMotion * (speed * dt));
      mTransform.turnAbout(-turn * mOptions.turnRate * dt, head);
      // Gravity: the ground under the head (in the scene) is brought to the room floor; ground a
      // step above the feet is stepped onto at once, ground below is fallen to.
      if (ground) {
        const Vec3d feetRoom = head - (glm::dot(head, up) - mOptions.floorHeight) * up;
        const Vec3d probeRoom = feetRoom + mOptions.stepHeight * up;
        const Vec3d fromScene = mTransform.sceneFromRoomPoint(probeRoom);
        const Vec3d downScene = glm::normalize(mTransform.sceneFromRoomVector(-up));
        const std::optional<double> hit = ground(fromScene, downScene);
        if (hit && std::isfinite(*hit)) {
          // Height of the ground above the floor, room metres (negative: below the floor).
          const double groundAbove = mOptions.stepHeight - *hit * mTransform.scale;
          if (groundAbove >= 0.0) {
            mTransform.translate(-groundAbove * up);
            mFallSpeed = 0.0;
          } else {
            mFallSpeed += mOptions.gravity * dt;
            const double fall = std::min(mFallSpeed * dt, -groundAbove);
            mTransform.translate(fall * up);
            if (fall >= -groundAbove) mFallSpeed = 0.0;
          }
        } else {
          mFallSpeed = 0.0;  // nothing below: hover rather than fall forever
        }
      }
      break;
    }
    case NavigationMode::Orbit: {
      const Vec3d centre = mTransform.roomFromScenePoint(mOptions.orbitCentreScene);
      mTransform.turnAbout(turn * mOptions.turnRate * dt, centre);
      if (zoom != 0.0) mTransform.scaleAbout(std::exp(zoom * mOptions.zoomRate * dt), centre);
      // Travel moves the user towards or away from the centre (the scene comes closer).
      const Vec3d toCentre = centre - head;
      if (glm::length(toCentre) > 1e-9) mTransform.translate(glm::normalize(toCentre) * (travel.z * speed * dt));
      break;
    }
  }
  if (!mTransform.valid()) mTransform = before;
}

}  // namespace cavern
