// The frame loop: pacing on the clock, late pose sampling, re-presenting unchanged frames, degradation, per-frame records.
#include "cavern/frame/FrameScheduler.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "cavern/base/Error.h"
#include "cavern/frame/Overlay.h"
#include "cavern/frame/Upscale.h"

namespace cavern {

namespace {

double steadySeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

bool finitePose(const Pose& p) noexcept {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
         std::isfinite(p.orientation.w) && std::isfinite(p.orientation.x) && std::isfinite(p.orientation.y) &&
         std::isfinite(p.orientation.z);
}

bool unitQuaternion(const Quatd& q) noexcept {
  const double n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  return std::abs(n2 - 1.0) < 1e-6;
}

bool samePose(const Pose& a, const Pose& b) noexcept {
  return a.position == b.position && a.orientation.w == b.orientation.w && a.orientation.x == b.orientation.x &&
         a.orientation.y == b.orientation.y && a.orientation.z == b.orientation.z;
}

std::string fixed(double v, int decimals) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

}  // namespace

const char* poseStatusName(PoseStatus s) noexcept {
  switch (s) {
    case PoseStatus::Fresh: return "fresh";
    case PoseStatus::Missing: return "missing";
    case PoseStatus::Invalid: return "invalid";
    case PoseStatus::Stale: return "stale";
  }
  return "?";
}

FrameScheduler::FrameScheduler(FrameRenderer& renderer, HeadAt headAt, PresentFn present,
                               FrameSchedulerOptions options, FrameClock* clock, FrameCostModel* cost)
    : mRenderer(&renderer), mHeadAt(std::move(headAt)), mPresent(std::move(present)), mOptions(std::move(options)),
      mClock(clock), mCost(cost), mDegradation(renderer.samples(), mOptions.degradation) {
  if (!(mOptions.rateHz > 0.0)) mOptions.rateHz = 90.0;
  if (!mClock) {
    mOwnClock = std::make_unique<SteadyFrameClock>();
    mClock = mOwnClock.get();
  }
  if (!mCost) {
    mOwnCost = std::make_unique<MeasuredCost>();
    mCost = mOwnCost.get();
  }
  mGoodPose = mOptions.fallbackPose;
}

double FrameScheduler::workEstimate() const {
  if (!mRecentWork.empty()) return *std::max_element(mRecentWork.begin(), mRecentWork.end());
  const double predicted = mDegradation.predictedWork(mDegradation.level());
  return predicted >= 0.0 ? predicted : mWarmupWork;  // < 0: nothing known yet
}

HeadSample FrameScheduler::sampleHead(double displayTime, double renderStart, FrameRecord& rec) {
  HeadSample s;
  if (mHeadAt) s = mHeadAt(displayTime);
  PoseStatus status = PoseStatus::Fresh;
  if (!mHeadAt || !s.valid)
    status = PoseStatus::Missing;
  else if (!finitePose(s.roomFromHead) || !unitQuaternion(s.roomFromHead.orientation) || !std::isfinite(s.age))
    status = PoseStatus::Invalid;
  else if (mOptions.staleAfterS > 0.0 && s.age > mOptions.staleAfterS)
    status = PoseStatus::Stale;
  if (status == PoseStatus::Fresh) {
    mHaveGood = true;
    mGoodPose = s.roomFromHead;
    mGoodMeasurementTime = displayTime - s.age;
  } else if (!mHaveGood) {
    mGoodMeasurementTime = renderStart;  // the fallback pose is as old as this frame
  }
  rec.pose = status;
  rec.poseAgeMs = (renderStart - mGoodMeasurementTime) * 1000.0;
  rec.predictionMs = (displayTime - renderStart) * 1000.0;
  HeadSample used;
  used.roomFromHead = mGoodPose;
  used.valid = true;
  used.age = displayTime - mGoodMeasurementTime;
  return used;
}

const Frame& FrameScheduler::compose() {
  const bool scaled = mRendered.resolutionScale != 1.0;
  if (!scaled && !mOptions.overlay) return mRendered;
  const DisplayConfig& d = mRenderer->display();
  mComposed.roomFromHead = mRendered.roomFromHead;
  mComposed.renderMs = mRendered.renderMs;
  mComposed.samples = mRendered.samples;
  mComposed.resolutionScale = mRendered.resolutionScale;
  mComposed.viewsRasterized = mRendered.viewsRasterized;
  mComposed.viewsCleared = mRendered.viewsCleared;
  mComposed.viewsCopied = mRendered.viewsCopied;
  mComposed.views.resize(mRendered.views.size());
  std::vector<std::string> lines;
  if (mOptions.overlay) lines = overlayLines();
  for (size_t i = 0; i < mRendered.views.size(); ++i) {
    const WallEyeView& src = mRendered.views[i];
    WallEyeView& dst = mComposed.views[i];
    dst.wall = src.wall;
    dst.eye = src.eye;
    dst.view = src.view;
    dst.stats = src.stats;
    dst.renderMs = src.renderMs;
    dst.work = src.work;
    dst.copiedFrom = src.copiedFrom;
    const WallConfig& wall = d.walls[size_t(src.wall)];
    upscaleColour(src.target, wall.pixelWidth, wall.pixelHeight, dst.target);  // same size: a copy
    if (mOptions.overlay) drawOverlay(dst.target, lines);
  }
  return mComposed;
}

std::vector<std::string> FrameScheduler::overlayLines() const {
  std::vector<std::string> lines;
  const double budgetMs = 1000.0 * budgetS();
  if (mRecords.empty()) {
    lines.push_back("FRAME -- MS  BUDGET " + fixed(budgetMs, 1) + " MS");
    return lines;
  }
  const FrameRecord& r = mRecords.back();
  lines.push_back("FRAME " + fixed(r.totalMs, 1) + " MS  BUDGET " + fixed(budgetMs, 1) + " MS" +
                  (r.reused ? "  (REUSED)" : ""));
  lines.push_back("MISSES " + std::to_string(mStats.missed) + " OF " + std::to_string(mStats.frames));
  std::string pose = "POSE AGE " + fixed(r.poseAgeMs, 1) + " MS";
  if (r.pose != PoseStatus::Fresh) pose += "  HELD (" + std::string(poseStatusName(r.pose)) + ")";
  lines.push_back(pose);
  const QualityLevel& q = mDegradation.quality(r.level);
  lines.push_back("QUALITY " + describeLevel(q, mDegradation.quality(0)));
  return lines;
}

const FrameRecord& FrameScheduler::runFrame() {
  const double T = budgetS();
  FrameRecord rec;
  rec.index = mStats.frames;

  // Quality for this frame, decided before it starts (a frame predicted to miss degrades first).
  int level = mDegradation.chooseLevel(T);
  auto useLevel = [&](int l) {
    if (l != mEstimateLevel) mRecentWork.clear();  // the estimate is per level
    mEstimateLevel = l;
  };
  useLevel(level);

  // When the frame is displayed and when it starts.
  if (mOptions.mode == FrameClockMode::FrameClock) {
    rec.displayTime = mOptions.startTime + static_cast<double>(rec.index) / mOptions.rateHz;
    rec.renderStart = rec.displayTime;  // frame k at t = k / rate: no lead, no prediction
  } else {
    const double now = mClock->now();
    if (rec.index == 0) {
      mT0 = now;
      mLastVsync = 0;
    }
    const double est = workEstimate();
    const double need = (est >= 0.0 ? est : T) + mOptions.latchMarginS;
    long long n = static_cast<long long>(std::ceil((now + need - mT0) / T - 1e-9));
    n = std::max(n, mLastVsync + 1);
    rec.vsyncsDropped = rec.index == 0 ? 0 : static_cast<int>(n - mLastVsync - 1);
    mLastVsync = n;
    rec.displayTime = mT0 + static_cast<double>(n) * T;
    mClock->waitUntil(rec.displayTime - need);  // start as late as the estimate allows
    rec.renderStart = mClock->now();
  }
  // One pose for every wall of the frame, predicted to its display time.
  HeadSample head = sampleHead(rec.displayTime, rec.renderStart, rec);
  if (mOptions.agree) {  // a cluster: rank 0's display time, pose and level for every rank
    FrameAgreement a{rec.index, rec.displayTime, head.roomFromHead, rec.pose, rec.poseAgeMs, level};
    mOptions.agree(a);
    if (a.level < 0 || static_cast<std::size_t>(a.level) >= mDegradation.levels().size())
      throw Error("frame " + std::to_string(rec.index) + ": the agreed quality level " + std::to_string(a.level) +
                  " is not one of this process's " + std::to_string(mDegradation.levels().size()) +
                  " (ranks started with different options?)");
    rec.displayTime = a.displayTime;
    head.roomFromHead = a.roomFromHead;
    rec.pose = a.pose;
    rec.poseAgeMs = a.poseAgeMs;
    level = a.level;
    useLevel(level);
  }
  const QualityLevel& quality = mDegradation.quality(level);
  rec.level = level;
  rec.intervalMs = rec.index == 0 ? T * 1000.0 : (rec.displayTime - mLastDisplay) * 1000.0;
  mLastDisplay = rec.displayTime;

  // Render, or re-present when nothing changed.
  RenderWork work;
  rec.reused = mOptions.reuseUnchanged && mHaveRendered && samePose(head.roomFromHead, mRenderedPose) &&
               mRenderedLevel == level && mRenderedScene == mSceneVersion;
  double renderS = 0.0;
  if (!rec.reused) {
    mRenderer->setSamples(quality.samples);
    mRenderer->setResolutionScale(quality.scale);
    const double m0 = steadySeconds();
    mRenderer->render(head.roomFromHead, mRendered);
    const double measured = steadySeconds() - m0;
    work.viewsRasterized = mRendered.viewsRasterized;
    work.viewsCleared = mRendered.viewsCleared;
    work.viewsCopied = mRendered.viewsCopied;
    for (const WallEyeView& v : mRendered.views)
      if (v.work == ViewWork::Rasterized) work.pixelsRasterized += double(v.target.width) * double(v.target.height);
    work.samples = mRendered.samples;
    work.scale = mRendered.resolutionScale;
    renderS = std::max(0.0, mCost->renderSeconds(work, measured));
    mHaveRendered = true;
    mRenderedPose = head.roomFromHead;
    mRenderedLevel = level;
    mRenderedScene = mSceneVersion;
  } else {
    work.samples = mRendered.samples;
    work.scale = mRendered.resolutionScale;
    renderS = std::max(0.0, mCost->renderSeconds(work, 0.0));
  }
  if (mOptions.mode == FrameClockMode::Realtime) mClock->waitUntil(rec.renderStart + renderS);
  rec.renderMs = renderS * 1000.0;
  rec.viewMs.reserve(mRendered.views.size());
  for (const WallEyeView& v : mRendered.views) rec.viewMs.push_back(rec.reused ? 0.0 : v.renderMs);
  rec.samples = mRendered.samples;
  rec.scale = mRendered.resolutionScale;
  if (!rec.reused) {
    rec.viewsRasterized = mRendered.viewsRasterized;
    rec.viewsCleared = mRendered.viewsCleared;
    rec.viewsCopied = mRendered.viewsCopied;
  }

  // Compose and present.
  const double presentStart = rec.renderStart + renderS;
  const double p0 = steadySeconds();
  mShown = &compose();
  if (mPresent) mPresent(*mShown, rec.index);
  const double presentS = std::max(0.0, mCost->presentSeconds(work, steadySeconds() - p0));
  rec.presentMs = presentS * 1000.0;
  rec.totalMs = rec.renderMs + rec.presentMs;
  if (mOptions.mode == FrameClockMode::Realtime) {
    mClock->waitUntil(presentStart + presentS);
    rec.missed = mClock->now() > rec.displayTime + 1e-9;
  } else {
    rec.missed = renderS + presentS > T;
  }

  // Bookkeeping.
  mDegradation.frameDone(level, renderS + presentS, rec.missed, !rec.reused, T);
  // The first frame (cold caches, first-touch allocations) says little about the next ones: it
  // stands in only until another frame has been measured.
  if (rec.index == 0) mWarmupWork = renderS + presentS;
  if (!rec.reused && rec.index > 0) {
    mRecentWork.push_back(renderS + presentS);
    const size_t keep = static_cast<size_t>(std::max(1, mOptions.estimateFrames));
    if (mRecentWork.size() > keep) mRecentWork.erase(mRecentWork.begin(), mRecentWork.end() - long(keep));
  }
  ++mStats.frames;
  mStats.missed += rec.missed ? 1 : 0;
  mStats.vsyncsDropped += static_cast<uint64_t>(rec.vsyncsDropped);
  mStats.reused += rec.reused ? 1 : 0;
  ++mStats.posesHeld[static_cast<int>(rec.pose)];
  mStats.viewsRasterized += static_cast<uint64_t>(rec.viewsRasterized);
  mStats.viewsCleared += static_cast<uint64_t>(rec.viewsCleared);
  mStats.viewsCopied += static_cast<uint64_t>(rec.viewsCopied);
  mRecords.push_back(std::move(rec));
  return mRecords.back();
}

}  // namespace cavern
