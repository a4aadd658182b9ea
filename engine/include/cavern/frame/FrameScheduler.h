// The frame loop at the display rate: the pose sampled as late as possible and predicted to the frame's display time, one pose for every wall, render, present, per-frame timings, deadline misses and degradation.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cavern/frame/Degradation.h"
#include "cavern/frame/FrameClock.h"
#include "cavern/frame/FrameCostModel.h"
#include "cavern/frame/FrameRenderer.h"

namespace cavern {

// A head pose asked for at a display time (what the frame loop needs of a pose source; the CLI
// adapts cavern::PoseSource, the engine never sees a tracker).
struct HeadSample {
  Pose roomFromHead;    // head pose in the room frame, predicted to the time asked for
  bool valid = false;   // false: the source has no usable pose
  double age = 0.0;     // seconds from the measurement the pose is built from to the time asked for
};

enum class PoseStatus : uint8_t {
  Fresh,    // the source's pose for this frame
  Missing,  // no pose (valid false): the last good one held
  Invalid,  // non-finite or not a unit quaternion: the last good one held
  Stale,    // older than staleAfterS: the last good one held
};
const char* poseStatusName(PoseStatus s) noexcept;  // "fresh", "missing", "invalid", "stale"

enum class FrameClockMode : uint8_t {
  // Frames paced on the clock: each frame is aimed at the first vsync (t0 + n / rate) its
  // predicted work can still make, started as late as that allows; a late frame drops vsyncs.
  Realtime,
  // The frame clock: frame k is at t = startTime + k / rate (its pose is the source's at t, no
  // prediction), whatever the work took (nothing waits, nothing is dropped); a frame misses when
  // its work exceeds the period. Deterministic poses: what `cavern replay` runs on.
  FrameClock,
};

// What one process decided for a frame before rendering it, offered to a cluster's agreement
// hook (FrameSchedulerOptions::agree) so that every rank renders the same frame.
struct FrameAgreement {
  uint64_t index = 0;
  double displayTime = 0.0;
  Pose roomFromHead;              // the pose every wall of the frame is rendered with
  PoseStatus pose = PoseStatus::Fresh;
  double poseAgeMs = 0.0;
  int level = 0;                  // degradation level (index into the controller's levels)
};

struct FrameSchedulerOptions {
  double rateHz = 90.0;      // one rate per process (DisplayConfig::viewer.rateHz)
  FrameClockMode mode = FrameClockMode::Realtime;
  double startTime = 0.0;    // FrameClock mode: display time of frame 0 (seconds)
  double latchMarginS = 0.001;  // Realtime: start this much before the predicted work would need to
  int estimateFrames = 8;    // Realtime: the work estimate is the largest of this many recent frames
                             // rendered at the current level (frame 0, a cold start, not counted)
  double staleAfterS = 0.25; // a pose older than this (at its display time) is held; <= 0: never stale
  Pose fallbackPose;         // held until the first good pose arrives (the display's default head)
  bool reuseUnchanged = true;  // same pose, scene and quality as the last frame: re-present it
  bool overlay = false;      // statistics drawn into the presented images (toggle: setOverlay)
  DegradationOptions degradation;
  // A cluster's agreement (empty: none): called once per frame after this process chose the
  // frame's display time, pose and quality level, before rendering. A cluster's rank 0 sends its
  // choice; every other rank replaces its own with rank 0's (and runs on FrameClockMode::FrameClock,
  // paced by rank 0's broadcasts rather than its own clock). The level must be one of this
  // scheduler's (every rank builds the same levels from the same options).
  std::function<void(FrameAgreement&)> agree;
};

// Timings and decisions of one frame. Times are seconds on the scheduler's clock, durations ms.
struct FrameRecord {
  uint64_t index = 0;
  double displayTime = 0.0;   // the vsync the frame is aimed at; the pose is predicted to it
  double renderStart = 0.0;   // when the pose was sampled and rendering began
  double intervalMs = 0.0;    // displayTime minus the previous frame's
  int vsyncsDropped = 0;      // Realtime: vsyncs between this frame and the previous without a new frame
  PoseStatus pose = PoseStatus::Fresh;
  double poseAgeMs = 0.0;     // at render start: renderStart - time of the measurement used (held: grows)
  double predictionMs = 0.0;  // displayTime - renderStart: how far the pose was predicted ahead of rendering
                              // (FrameClock mode: 0, renderStart = displayTime)
  std::vector<double> viewMs; // per wall and eye (Frame::views order): render thread time, 0 if not rasterized
  double renderMs = 0.0;      // charged by the cost model (measured: wall clock of the whole frame)
  double presentMs = 0.0;     // compose (upscale, overlay) + present
  double totalMs = 0.0;       // renderMs + presentMs: the frame's work
  bool missed = false;        // Realtime: finished after displayTime; FrameClock: work > 1 / rate
  bool reused = false;        // unchanged pose, scene and quality: the last frame re-presented
  int level = 0;              // degradation level (0: full quality)
  int samples = 1;
  double scale = 1.0;
  int viewsRasterized = 0, viewsCleared = 0, viewsCopied = 0;
};

struct FrameLoopStats {
  uint64_t frames = 0;
  uint64_t missed = 0;
  uint64_t vsyncsDropped = 0;
  uint64_t reused = 0;
  uint64_t posesHeld[4] = {0, 0, 0, 0};  // by PoseStatus (index 0: fresh poses used)
  uint64_t viewsRasterized = 0, viewsCleared = 0, viewsCopied = 0;
};

class FrameScheduler {
public:
  using HeadAt = std::function<HeadSample(double displayTime)>;
  using PresentFn = std::function<void(const Frame& frame, uint64_t frameNumber)>;

  // `renderer` renders (and owns the display and scene); `headAt` gives the pose for a display
  // time (empty: the fallback pose); `present` shows a frame (empty: nothing is shown). clock and
  // cost default to the host clock and measured costs; they must outlive the scheduler.
  FrameScheduler(FrameRenderer& renderer, HeadAt headAt, PresentFn present, FrameSchedulerOptions options,
                 FrameClock* clock = nullptr, FrameCostModel* cost = nullptr);

  // Runs one frame (waits for its start in Realtime mode) and returns its record. Never throws
  // for a pose source's trouble: a missing, invalid or stale pose holds the last good one.
  const FrameRecord& runFrame();

  void setOverlay(bool on) noexcept { mOptions.overlay = on; }
  bool overlay() const noexcept { return mOptions.overlay; }
  // The scene's contents changed: the next frame renders even if the pose did not.
  void sceneChanged() noexcept { ++mSceneVersion; }

  const Frame& renderedFrame() const noexcept { return mRendered; }
  // What was presented last: the rendered frame, upscaled to the walls' pixels and with the
  // overlay when either applies (else the rendered frame itself).
  const Frame& presentedFrame() const noexcept { return *mShown; }
  const std::vector<FrameRecord>& records() const noexcept { return mRecords; }
  const FrameLoopStats& stats() const noexcept { return mStats; }
  const DegradationController& degradation() const noexcept { return mDegradation; }
  const FrameSchedulerOptions& options() const noexcept { return mOptions; }
  double budgetS() const noexcept { return 1.0 / mOptions.rateHz; }
  // The overlay's lines for the statistics so far (what setOverlay(true) draws).
  std::vector<std::string> overlayLines() const;

private:
  HeadSample sampleHead(double displayTime, double renderStart, FrameRecord& rec);
  const Frame& compose();
  double workEstimate() const;

  FrameRenderer* mRenderer;
  HeadAt mHeadAt;
  PresentFn mPresent;
  FrameSchedulerOptions mOptions;
  std::unique_ptr<FrameClock> mOwnClock;
  std::unique_ptr<FrameCostModel> mOwnCost;
  FrameClock* mClock;
  FrameCostModel* mCost;
  DegradationController mDegradation;

  Frame mRendered;             // the renderer's output (at the level's scale)
  Frame mComposed;             // upscaled / overlaid copy when needed
  const Frame* mShown = &mRendered;
  std::vector<FrameRecord> mRecords;
  FrameLoopStats mStats;
  std::vector<double> mRecentWork;  // seconds, rendered frames, newest last (<= estimateFrames)
  int mEstimateLevel = 0;           // the level mRecentWork was measured at
  double mWarmupWork = -1.0;        // seconds, frame 0's work (the estimate until another is measured)

  bool mHaveGood = false;
  Pose mGoodPose;                // the last good pose
  double mGoodMeasurementTime = 0.0;  // clock time of its measurement
  bool mHaveRendered = false;
  Pose mRenderedPose;
  int mRenderedLevel = -1;
  uint64_t mRenderedScene = 0;
  uint64_t mSceneVersion = 0;
  double mT0 = 0.0;              // Realtime: time of vsync 0
  long long mLastVsync = 0;      // Realtime: vsync index of the previous frame
  double mLastDisplay = 0.0;
};

}  // namespace cavern
