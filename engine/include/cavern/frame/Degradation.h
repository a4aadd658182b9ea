// Quality degradation under load: an ordered list of levels (AA samples, then resolution scale), stepped down before a frame would miss its deadline and back up with hysteresis.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cavern {

enum class DegradeStep : uint8_t { Samples, ResolutionScale };

struct DegradationOptions {
  bool enabled = false;
  // What is given up first: each entry expands to its levels (Samples: 16 -> 4 -> 1 from the
  // configured count; ResolutionScale: each of `scales` in turn).
  std::vector<DegradeStep> order{DegradeStep::Samples, DegradeStep::ResolutionScale};
  std::vector<double> scales{0.75, 0.5};  // resolution scales, decreasing, in (0, 1)
  // Step down before a frame whose predicted work (render + present) exceeds this share of the
  // frame budget, and after any frame that missed its deadline.
  double degradeAbove = 0.9;
  // Step up after `recoverFrames` consecutive frames in which the work predicted at the better
  // level stays below this share of the budget (the gap to degradeAbove is the hysteresis).
  double recoverBelow = 0.7;
  int recoverFrames = 45;
};

// One quality level: what is rendered.
struct QualityLevel {
  int samples = 1;       // AA samples per pixel
  double scale = 1.0;    // resolution scale of every wall
};

// Level 0 is full quality (the configured samples, scale 1); the rest follow `order`.
std::vector<QualityLevel> degradationLevels(int samples, const DegradationOptions& options);

// "full", or what a level gives up against level 0, e.g. "AA 4->1, scale 0.75".
std::string describeLevel(const QualityLevel& level, const QualityLevel& full);

struct DegradationStats {
  std::vector<uint64_t> framesAtLevel;   // per level
  std::vector<double> secondsAtLevel;    // per level, frame periods spent there (frames x 1/rate)
  uint64_t stepsDown = 0, stepsUp = 0;
};

// Decides each frame's level from the work of the frames before. Work per level is predicted
// from the newest frame at the current level, scaled by the ratio seen when the level was
// entered (the last frame at the level above / the first one at this one), so a load that does
// not change never makes the level oscillate. Plain arithmetic, no clock.
class DegradationController {
public:
  DegradationController(int samples, DegradationOptions options);

  // The level for the next frame, given the frame budget (seconds). Steps down at most one level
  // per call. Disabled: always 0.
  int chooseLevel(double budgetS);
  // After a frame rendered at `level`: its work (render + present, seconds), whether it missed,
  // the budget. `rendered` false (a re-presented frame): the work says nothing about the level.
  void frameDone(int level, double workS, bool missed, bool rendered, double budgetS);

  int level() const noexcept { return mLevel; }
  const std::vector<QualityLevel>& levels() const noexcept { return mLevels; }
  const QualityLevel& quality(int level) const { return mLevels[size_t(level)]; }
  const DegradationStats& stats() const noexcept { return mStats; }
  const DegradationOptions& options() const noexcept { return mOptions; }
  // The work predicted at `level` (seconds), or a negative value when nothing is known yet.
  double predictedWork(int level) const;

private:
  double priorWork(int level) const;  // relative work of a level, before anything is measured

  DegradationOptions mOptions;
  std::vector<QualityLevel> mLevels;
  int mLevel = 0;
  std::vector<double> mLastWork;     // per level: newest work measured there (< 0: none)
  std::vector<double> mEntryRatio;   // per level L >= 1: work(L - 1) / work(L) when L was entered
  bool mMissed = false;              // the last frame missed
  int mHeadroomFrames = 0;           // consecutive frames the better level was predicted to fit
  bool mEnteredPending = false;      // the first frame at a newly entered lower level is pending
  double mWorkBeforeStep = -1.0;     // newest work at the level stepped down from
  DegradationStats mStats;
};

}  // namespace cavern
