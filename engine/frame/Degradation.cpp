// Degradation levels and the controller that steps through them with hysteresis.
#include "cavern/frame/Degradation.h"

#include <cstdio>
#include <utility>

namespace cavern {

namespace {
int lowerSamples(int s) noexcept { return s >= 16 ? 4 : 1; }

// Relative cost of a sample count against one sample: a guess used only until the level has been
// measured (coverage is per sample, shading per pixel; the resolve grows with the samples).
double samplesFactor(int s) noexcept { return s >= 16 ? 3.0 : s >= 4 ? 1.6 : 1.0; }
}  // namespace

std::vector<QualityLevel> degradationLevels(int samples, const DegradationOptions& options) {
  std::vector<QualityLevel> levels{QualityLevel{samples, 1.0}};
  QualityLevel q = levels.front();
  for (DegradeStep step : options.order) {
    if (step == DegradeStep::Samples) {
      while (q.samples > 1) {
        q.samples = lowerSamples(q.samples);
        levels.push_back(q);
      }
    } else {
      for (double s : options.scales) {
        if (!(s > 0.0 && s < q.scale)) continue;
        q.scale = s;
        levels.push_back(q);
      }
    }
  }
  return levels;
}

std::string describeLevel(const QualityLevel& level, const QualityLevel& full) {
  std::string out;
  if (level.samples != full.samples)
    out += "AA " + std::to_string(full.samples) + "->" + std::to_string(level.samples);
  if (level.scale != full.scale) {
    char b[32];
    std::snprintf(b, sizeof b, "scale %.2f", level.scale);
    if (!out.empty()) out += ", ";
    out += b;
  }
  return out.empty() ? "full" : out;
}

DegradationController::DegradationController(int samples, DegradationOptions options)
    : mOptions(std::move(options)), mLevels(degradationLevels(samples, mOptions)) {
  if (!mOptions.enabled) mLevels.resize(1);
  mLastWork.assign(mLevels.size(), -1.0);
  mEntryRatio.assign(mLevels.size(), -1.0);
  mStats.framesAtLevel.assign(mLevels.size(), 0);
  mStats.secondsAtLevel.assign(mLevels.size(), 0.0);
}

double DegradationController::priorWork(int level) const {
  const QualityLevel& q = mLevels[size_t(level)];
  return q.scale * q.scale * samplesFactor(q.samples);
}

double DegradationController::predictedWork(int level) const {
  if (mLastWork[size_t(level)] >= 0.0) return mLastWork[size_t(level)];
  // Nothing measured here: scale the nearest measured level by the prior.
  for (int d = 1; d < static_cast<int>(mLevels.size()); ++d)
    for (int j : {level - d, level + d})
      if (j >= 0 && j < static_cast<int>(mLevels.size()) && mLastWork[size_t(j)] >= 0.0)
        return mLastWork[size_t(j)] * priorWork(level) / priorWork(j);
  return -1.0;
}

int DegradationController::chooseLevel(double budgetS) {
  if (!mOptions.enabled) return 0;
  const int last = static_cast<int>(mLevels.size()) - 1;
  const double predicted = predictedWork(mLevel);
  if (mLevel < last && (mMissed || (predicted >= 0.0 && predicted > mOptions.degradeAbove * budgetS))) {
    mWorkBeforeStep = mLastWork[size_t(mLevel)];
    ++mLevel;
    mEnteredPending = true;
    mHeadroomFrames = 0;
    mMissed = false;
    ++mStats.stepsDown;
  } else if (mLevel > 0 && mHeadroomFrames >= mOptions.recoverFrames) {
    const double ratio = mEntryRatio[size_t(mLevel)] > 0.0 ? mEntryRatio[size_t(mLevel)]
                                                           : priorWork(mLevel - 1) / priorWork(mLevel);
    const double up = mLastWork[size_t(mLevel)] * ratio;
    --mLevel;
    mLastWork[size_t(mLevel)] = up;  // the prediction stands in until the level is measured
    mHeadroomFrames = 0;
    mEnteredPending = false;
    ++mStats.stepsUp;
  }
  return mLevel;
}

void DegradationController::frameDone(int level, double workS, bool missed, bool rendered, double budgetS) {
  if (level < 0 || level >= static_cast<int>(mLevels.size())) return;
  ++mStats.framesAtLevel[size_t(level)];
  mStats.secondsAtLevel[size_t(level)] += budgetS;
  if (!mOptions.enabled || !rendered) return;
  if (mEnteredPending && level == mLevel) {
    if (mWorkBeforeStep > 0.0 && workS > 0.0) mEntryRatio[size_t(level)] = mWorkBeforeStep / workS;
    mEnteredPending = false;
  }
  mLastWork[size_t(level)] = workS;
  mMissed = missed;
  if (level > 0 && level == mLevel) {
    const double ratio = mEntryRatio[size_t(level)] > 0.0 ? mEntryRatio[size_t(level)]
                                                          : priorWork(level - 1) / priorWork(level);
    if (workS * ratio < mOptions.recoverBelow * budgetS && !missed)
      ++mHeadroomFrames;
    else
      mHeadroomFrames = 0;
  }
}

}  // namespace cavern
