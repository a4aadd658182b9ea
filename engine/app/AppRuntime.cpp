// The application runtime: one frame loop for `cavern run` and for applications, with navigation, the wand and scene edits between frames.
#include "cavern/app/AppRuntime.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "cavern/app/AppCluster.h"
#include "cavern/app/RunReport.h"
#include "cavern/app/TileCompositor.h"
#include "cavern/base/Error.h"
#include "cavern/base/Format.h"
#include "cavern/base/Json.h"
#include "cavern/cluster/ViewManifest.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/frame/FrameScheduler.h"
#include "cavern/frame/SimulatedHead.h"
#include "cavern/math/Quaternion.h"
#include "cavern/present/AlignmentPattern.h"
#include "cavern/present/ImagePresenter.h"
#include "cavern/present/LensDistortion.h"
#include "cavern/present/WindowPresenter.h"
#include "cavern/trackers/LiveSource.h"
#include "cavern/trackers/hid/HidTrackerSession.h"
#include "cavern/trackers/hid/HidTransport.h"
#include "cavern/trackers/hid/SpaceMouse.h"
#include "cavern/trackers/LiveSourceFromConfig.h"
#include "cavern/trackers/Measurement.h"

namespace cavern {

namespace fs = std::filesystem;

namespace {

bool held(const PresentInput& in, Key k) { return std::find(in.held.begin(), in.held.end(), k) != in.held.end(); }
bool pressed(const PresentInput& in, Key k) {
  return std::find(in.pressed.begin(), in.pressed.end(), k) != in.pressed.end();
}

SimulatedHeadInput headInput(const PresentInput& in) {
  SimulatedHeadInput h;
  h.forward = (held(in, Key::W) ? 1.0 : 0.0) - (held(in, Key::S) ? 1.0 : 0.0);
  h.strafe = (held(in, Key::D) ? 1.0 : 0.0) - (held(in, Key::A) ? 1.0 : 0.0);
  h.turn = (held(in, Key::Right) || held(in, Key::E) ? 1.0 : 0.0) - (held(in, Key::Left) || held(in, Key::Q) ? 1.0 : 0.0);
  h.look = (held(in, Key::Up) ? 1.0 : 0.0) - (held(in, Key::Down) ? 1.0 : 0.0);
  if (in.mouseLeft) {
    h.mouseDx = in.mouseDx;
    h.mouseDy = in.mouseDy;
  }
  h.crouch = held(in, Key::C);
  h.run = held(in, Key::Shift);
  h.reset = pressed(in, Key::Space);
  return h;
}

// Keyboard and mouse navigation (see AppRuntime.h); the flystick's joystick adds to it.
NavigationInput navigationInput(const PresentInput& in, const WandState& wand, const float* axes, int axisCount) {
  NavigationInput n;
  n.travel.z = (held(in, Key::K) ? 1.0 : 0.0) - (held(in, Key::I) ? 1.0 : 0.0);
  if (in.mouseRight) {
    n.turn = std::clamp(-in.mouseDx / 20.0, -1.0, 1.0);
    n.travel.z += std::clamp(in.mouseDy / 20.0, -1.0, 1.0);
  }
  n.zoom = (held(in, Key::Plus) ? 1.0 : 0.0) - (held(in, Key::Minus) ? 1.0 : 0.0);
  n.fast = held(in, Key::Shift);
  if (wand.present && axisCount >= 2) {  // DTrack flystick: joystick x turns, y travels along the wand
    n.turn -= axes[0];
    n.travel.z -= axes[1];
    n.steerByWand = true;
    n.roomFromWand = wand.roomFromWand;
  }
  return n;
}

// Keeps the wand body's buttons and joystick (the pose goes on to the live source).
class ControllerSink final : public MeasurementSink {
public:
  explicit ControllerSink(LiveSource& live) : mLive(&live) {}
  void push(const TrackerMeasurement& m) override {
    {
      std::lock_guard<std::mutex> lock(mMutex);
      mButtons = m.buttons;
      mAxisCount = std::min(m.axisCount, 6);
      std::copy(m.axes, m.axes + 6, mAxes);
    }
    mLive->push(m);
  }
  void reject(const char* why) override { mLive->reject(why); }
  uint32_t buttons(float axes[6], int& count) const {
    std::lock_guard<std::mutex> lock(mMutex);
    std::copy(mAxes, mAxes + 6, axes);
    count = mAxisCount;
    return mButtons;
  }

private:
  LiveSource* mLive;
  mutable std::mutex mMutex;
  uint32_t mButtons = 0;
  float mAxes[6] = {0, 0, 0, 0, 0, 0};
  int mAxisCount = 0;
};

// Keeps the newest axes and buttons of a 6-DoF navigation device (SpaceMouse).
class AxesSink final : public MeasurementSink {
public:
  void push(const TrackerMeasurement& m) override {
    if (m.axisCount < 6) return;
    std::lock_guard<std::mutex> lock(mMutex);
    std::copy(m.axes, m.axes + 6, mAxes);
  }
  void reject(const char*) override {}
  void axes(float out[6]) const {
    std::lock_guard<std::mutex> lock(mMutex);
    std::copy(mAxes, mAxes + 6, out);
  }

private:
  mutable std::mutex mMutex;
  float mAxes[6] = {0, 0, 0, 0, 0, 0};
};

// SpaceMouse deflections (HID axes: x right, y towards the user, z down; rx ry rz about them)
// as navigation rates in the head's frame (x right, y up, z backwards): pushing the cap moves the
// user that way, twisting it about its vertical turns.
void addSixDof(const float a[6], NavigationInput& n) {
  n.travel += Vec3d(a[0], -a[2], a[1]);
  n.turn -= a[5];
}

// The wand's ray: a thin unlit bar from the wand's origin along its -z, one metre long (scaled
// per frame to the hit or to 3 m).
Mesh rayMesh() {
  Mesh m;
  m.name = "wandRay";
  const float h = 0.003f;
  const float xs[2] = {-h, h}, ys[2] = {-h, h}, zs[2] = {-1.0f, 0.0f};
  for (float z : zs)
    for (float y : ys)
      for (float x : xs) {
        m.positions.insert(m.positions.end(), {x, y, z});
        m.normals.insert(m.normals.end(), {0, 0, 1});
        m.bounds.extend(Vec3d(x, y, z));
      }
  // Twelve triangles of the box (vertex i: x = bit 0, y = bit 1, z = bit 2), outward faces.
  m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  return m;
}

std::string navigationRow(uint64_t k, const NavigationTransform& t) {
  std::ostringstream s;
  s << k << "," << jsonNumber(t.translation.x) << "," << jsonNumber(t.translation.y) << ","
    << jsonNumber(t.translation.z) << "," << jsonNumber(t.yaw) << "," << jsonNumber(t.scale);
  return s.str();
}

}  // namespace

int runApplication(Application& app, AppOptions o) {
  DisplayConfig& display = o.display;
  // On a cluster this rank renders and presents its own walls; rank 0 owns the devices.
  std::unique_ptr<AppCluster> cluster;
  if (o.cluster) cluster = std::make_unique<AppCluster>(*o.cluster);
  const bool root = !cluster || o.cluster->root();
  // What this process renders (`own`: its walls, or its sort-first tiles) and shows.
  WallPlan plan(display, o.cluster.get(), o.split);
  const DisplayConfig& own = plan.rendered();
  const DisplayConfig& shownDisplay = plan.shown();
  if (!root) {
    o.head.reset();  // rank 0's pose arrives with every frame
    o.wand.reset();
    o.navigator.clear();
  }
  Scene& scene = o.scene;
  const double rate = o.rateHz > 0 ? o.rateHz : display.viewer.rateHz;
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw Error("cannot create output folder " + o.out.string() + ": " + ec.message());

  // The content: the application's init edits, the wand ray, then the first apply.
  SceneEdits edits(scene);
  NavigatorOptions navOptions;
  NavigationMode mode = NavigationMode::Fly;
  {
    AppContext ctx{display, scene, edits, navOptions, mode};
    app.init(ctx);
  }
  SceneMaterial rayMaterial;
  rayMaterial.name = "wandRay";
  rayMaterial.baseColour = Vec4f(1.0f, 0.85f, 0.1f, 1.0f);
  rayMaterial.unlit = true;
  rayMaterial.doubleSided = true;
  Mesh ray = rayMesh();
  ray.material = edits.addMaterial(rayMaterial);
  const int rayMeshIndex = edits.addMesh(std::move(ray));
  NavigationTransform startNav;
  startNav.up = upVector(display.up);
  Navigator navigator(startNav, navOptions);
  navigator.setMode(mode);
  const InstanceHandle rayHandle = edits.addInstance(rayMeshIndex, Mat4d(0.0), "wandRay");  // hidden until placed
  edits.apply(scene, navigator.transform().roomFromScene());

  // Pose sources: the head (tracker or simulated) and the wand.
  SimulatedHead simulated(display.viewer.defaultHead, display.up);
  std::unique_ptr<LiveSource> wandLive;
  std::unique_ptr<ControllerSink> wandSink;
  std::unique_ptr<TrackerDriver> wandDriver;
  if (o.wand) {
    // The display's tracking calibration and filters, without the head's sensor offset.
    LiveSourceOptions lo = liveSourceOptionsFrom(display.tracking, display.viewer.tracking, display.file);
    lo.calibration.sensorFromHead = Pose{};
    lo.name = "wand";
    if (o.wand->body) lo.body = *o.wand->body;
    wandLive = std::make_unique<LiveSource>(lo);
    wandSink = std::make_unique<ControllerSink>(*wandLive);
    wandDriver = openTrackerDriver(*o.wand, *wandSink);
  }

  // A SpaceMouse for navigation, on its own thread (reconnects after an unplug).
  AxesSink sixDof;
  std::unique_ptr<hid::HidBackend> hidBackend;
  std::unique_ptr<hid::HidTrackerSession> sixDofSession;
  std::jthread sixDofThread;
  if (!o.navigator.empty()) {
    const hid::HidSelectorParse sel = hid::parseHidSelector(o.navigator);
    if (!sel.ok) throw Error("--navigator " + o.navigator + ": " + sel.error);
    hidBackend = hid::makeHidapiBackend();
    sixDofSession = std::make_unique<hid::HidTrackerSession>(*hidBackend, sel.selector,
                                                             std::make_unique<hid::SpaceMouseDriver>(), sixDof,
                                                             hid::HidTrackerSession::Options{});
    sixDofThread = std::jthread([s = sixDofSession.get()](std::stop_token stop) { s->run(stop); });
  }

  // Presentation.
  const char* displayEnv = std::getenv("DISPLAY");
  const bool headless = o.headless || !displayEnv || !*displayEnv;
  if (!o.headless && headless) std::fprintf(stderr, "note: DISPLAY is not set: running headless (no windows)\n");
  std::unique_ptr<Presenter> presenter;
  if (headless) {
    ImagePresenterOptions po;
    if (o.saveFrames) {
      po.directory = o.out / "frames";
      fs::create_directories(po.directory, ec);
      if (ec) throw Error("cannot create " + po.directory.string() + ": " + ec.message());
    }
    presenter = std::make_unique<ImagePresenter>(shownDisplay, po);
    if (o.frames < 0) o.frames = std::max(1L, std::lround(rate));
  } else {
    presenter = makeWindowPresenter(shownDisplay);
  }

  FrameRendererOptions ro;
  ro.threads = o.threads;
  ro.samples = o.samples;
  ro.depth = false;
  ro.ids = false;
  FrameRenderer renderer(own, scene, ro);
  ScenePicker picker(scene);

  FrameSchedulerOptions so;
  so.rateHz = rate;
  // Ranks other than 0 are paced by rank 0's broadcasts, not by their own clocks.
  so.mode = o.frameClock || !root ? FrameClockMode::FrameClock : FrameClockMode::Realtime;
  so.fallbackPose = display.viewer.defaultHead;
  so.overlay = o.overlay;
  so.degradation.enabled = o.degrade && !o.frameClock;
  if (!o.head) so.staleAfterS = 0.0;  // the simulated head is never stale
  if (cluster) so.agree = [&](FrameAgreement& a) { cluster->agree(a); };
  SteadyFrameClock clock;
  double trackStart = -1.0, lastPoll = clock.now();
  FrameScheduler::HeadAt headAt;
  if (o.head) {
    headAt = [&](double displayTime) {
      double t = displayTime;
      if (o.headTimesFromStart) {
        if (trackStart < 0) trackStart = displayTime;
        t = displayTime - trackStart;
      }
      const PoseSample s = o.head->sample(t);
      return HeadSample{s.pose, s.valid, s.age};
    };
  } else {
    headAt = [&](double displayTime) {
      return HeadSample{simulated.roomFromHead(), true, o.frameClock ? 0.0 : std::max(0.0, displayTime - lastPoll)};
    };
  }
  // HMD-style walls with a lens: each eye's image is pre-warped for its lens before it is shown.
  std::vector<std::optional<LensWarp>> lenses(shownDisplay.walls.size());
  bool anyLens = false;
  for (std::size_t w = 0; w < shownDisplay.walls.size(); ++w)
    if (shownDisplay.walls[w].lens && shownDisplay.walls[w].lens->given) {
      lenses[w] = LensWarp::forWall(shownDisplay.walls[w]);
      anyLens = true;
    }
  Frame warped;
  raster::Target panel;
  bool alignMode = false;
  StereoPacking packing = StereoPacking::Mono;  // P cycles from here
  bool swapEyes = false;
  Presenter* shown = presenter.get();
  const bool manifests = o.viewManifests && headless && o.saveFrames;
  auto writeManifests = [&](const Frame& f, uint64_t n) {
    char digits[32];
    std::snprintf(digits, sizeof digits, "%06llu", static_cast<unsigned long long>(n));
    for (const WallEyeView& v : f.views)
      std::ofstream(o.out / "frames" / (shownDisplay.walls[v.wall].output + "_" + std::string(eyeName(v.eye)) + "_" + digits + ".view"))
          << viewManifest(v.view);
  };
  FrameScheduler scheduler(
      renderer, headAt,
      [&, shown](const Frame& rendered, uint64_t n) {
        const Frame& f = plan.compose(n, rendered);  // sort-first tiles into their walls
        if (cluster) cluster->swapBarrier(n);  // every wall shows frame n together
        if (manifests) writeManifests(f, n);
        if (!anyLens && !alignMode) {
          shown->present(f, n);
          return;
        }
        if (alignMode)  // F2: the alignment patterns (cavern align) for the frame's head, instead of the scene
          drawAlignmentFrame(shownDisplay, shownDisplay.viewer.eyes, f.roomFromHead, AlignmentOptions{}, warped);
        else
          warped = f;
        for (WallEyeView& v : warped.views)
          if (lenses[v.wall] && v.eye == lenses[v.wall]->lens().eye) {
            lenses[v.wall]->apply(v.target, panel);
            std::swap(v.target.colour, panel.colour);
          }
        shown->present(warped, n);
      },
      so, &clock);

  std::ofstream navCsv;
  if (root) {
    navCsv.open(o.out / "navigation.csv");
    navCsv << "# cavern navigation track: roomFromScene per frame (translation metres, yaw radians about up, scale)\n"
              "frame,tx,ty,tz,yaw,scale\n";
  }
  const std::string source =
      o.head ? o.head->describe() : std::string("simulated head (keyboard and mouse)");
  if (root)
    std::fprintf(stderr, "%s: %s (%zu walls), scene %s (%u triangles), %s; %g Hz, %s -> %s\n", o.title.c_str(),
               display.name.c_str(), display.walls.size(), scene.source.c_str(), scene.primitiveCount(), source.c_str(),
               rate, presenter->describe().c_str(), o.out.string().c_str());
  const bool progress = root && !o.quiet && isatty(STDERR_FILENO);
  const double wall0 = clock.now();
  PresentInput input;
  Pose lastHead = display.viewer.defaultHead;
  double lastDisplay = -1.0, firstDisplay = 0.0;
  uint32_t lastButtons = 0;
  // Keys that change how frames are shown (O, P, F3, F2): after the frame whose input they came
  // with, so they take effect from the next one (on a cluster, rank 0 passes them on with it).
  auto handleKeys = [&](const PresentInput& in) {
    if (pressed(in, Key::O)) scheduler.setOverlay(!scheduler.overlay());
    if (pressed(in, Key::P)) {  // the next stereo packing on every output (P cycles through them all)
      packing = static_cast<StereoPacking>((static_cast<int>(packing) + 1) % static_cast<int>(StereoPacking::Count));
      const std::string what = presenter->setPacking(packing);
      if (root)
        std::fprintf(stderr, "packing: %s%s%s\n", std::string(packingName(packing)).c_str(), what.empty() ? "" : ": ",
                     what.c_str());
      scheduler.sceneChanged();
    }
    if (pressed(in, Key::F3)) {  // swap the eyes on every output
      swapEyes = !swapEyes;
      presenter->setSwapEyes(swapEyes);
      scheduler.sceneChanged();
    }
    if (pressed(in, Key::F2)) {
      alignMode = !alignMode;
      scheduler.sceneChanged();  // the next frame is presented anew
    }
  };
  bool stop = false;
  uint64_t digest = 0;  // of the scene as applied (on a cluster, compared across ranks every frame)
  std::vector<Key> handledKeys;  // the keys handleKeys saw after the previous frame (rank 0's, on a cluster)
  for (uint64_t k = 0;; ++k) {
    bool go = !stop && (o.frames < 0 || k < static_cast<uint64_t>(o.frames));
    const double dt = (lastDisplay < 0) ? 0.0 : 1.0 / rate;
    // Wand: the tracked body, or on a desktop the head's gaze (G is its button).
    WandState wand;
    float axes[6] = {0, 0, 0, 0, 0, 0};
    int axisCount = 0;
    NavigationTransform shared = navigator.transform();
    if (go && root) {
      if (o.script) input = o.script(k);
      if (wandLive) {
        const PoseSample s = wandLive->sample(hostSeconds());
        wand.present = s.valid;
        wand.roomFromWand = s.pose;
        wand.buttons = wandSink->buttons(axes, axisCount);
      } else if (o.desktopWand) {
        wand.present = true;
        wand.roomFromWand = Pose{lastHead.transformPoint(Vec3d(0.08, -0.12, -0.05)), lastHead.orientation};
        wand.buttons = held(input, Key::G) ? 1u : 0u;
      }
      wand.pressed = wand.buttons & ~lastButtons;
      lastButtons = wand.buttons;
      // Navigation (or its replay) against the scene as rendered last.
      if (o.navigationTrack) {
        if (auto t = o.navigationTrack(k)) {
          t->up = startNav.up;
          navigator.setTransform(*t);
        }
      } else {
        if (pressed(input, Key::Tab))
          navigator.setMode(navigator.mode() == NavigationMode::Fly    ? NavigationMode::Walk
                            : navigator.mode() == NavigationMode::Walk ? NavigationMode::Orbit
                                                                       : NavigationMode::Fly);
        NavigationInput navInput = navigationInput(input, wand, axes, axisCount);
        if (sixDofSession) {
          float a6[6];
          sixDof.axes(a6);
          addSixDof(a6, navInput);
        }
        navigator.update(dt, navInput, lastHead,
                         [&](const Vec3d& from, const Vec3d& dir) -> std::optional<double> {
                           // Ground below, in scene units: the picker works in the room frame.
                           const NavigationTransform& t = navigator.transform();
                           const auto h = picker.pick(t.roomFromScenePoint(from), t.roomFromSceneVector(dir));
                           if (!h || edits.handleAt(h->instance) == rayHandle) return std::nullopt;
                           return h->distance;  // |room dir| = scale: t is in scene units already
                         });
      }
      shared = navigator.transform();
    }
    if (cluster) {  // rank 0's decision to go on, its input, wand and navigation, to every rank
      go = cluster->shareInputs(k, go, input, wand, shared, handledKeys);
      if (!root) {
        PresentInput keys;  // rank 0 handled these after the previous frame: so do we, before this one
        keys.pressed = handledKeys;
        handleKeys(keys);
        navigator.setTransform(shared);
      }
    }
    if (!go) break;
    const NavigationTransform& nav = navigator.transform();
    // The wand's pick against the scene as rendered last (the same on every rank).
    if (wand.present) {
      const Vec3d origin = wand.roomFromWand.position;
      const Vec3d dir = wand.roomFromWand.orientation * Vec3d(0, 0, -1);
      wand.hit = picker.pick(origin, dir, 1e3);
      if (wand.hit && edits.handleAt(wand.hit->instance) == rayHandle) wand.hit.reset();
      if (wand.hit) wand.hitInstance = edits.handleAt(wand.hit->instance);
    }
    // The application's step, then its edits and the ray, applied before this frame renders.
    AppFrame f;
    f.frame = k;
    f.time = lastDisplay < 0 ? 0.0 : lastDisplay - firstDisplay + dt;
    f.dt = dt;
    f.roomFromHead = lastHead;
    f.input = &input;
    f.wand = wand;
    f.navigation = nav;
    f.scene = &scene;
    f.clusterRoot = root;
    if (cluster) f.shareFromRoot = [&cluster, k](std::vector<uint8_t>& bytes) { cluster->shareFromRoot(k, bytes); };
    app.update(f, edits);
    if (wand.present) {
      const double length = wand.hit ? wand.hit->distance : 3.0;
      const Mat4d roomFromRay = glm::translate(Mat4d(1.0), wand.roomFromWand.position) *
                                Mat4d(glm::mat3_cast(wand.roomFromWand.orientation)) *
                                glm::scale(Mat4d(1.0), Vec3d(1.0, 1.0, length));
      edits.setTransform(rayHandle, glm::inverse(nav.roomFromScene()) * roomFromRay);
    }
    const SceneEdits::Applied applied = edits.apply(scene, nav.roomFromScene());
    if (applied.any || k == 0) digest = cluster ? sceneDigest(scene) : 0;
    if (applied.any) {
      SceneChange change;
      change.materials = applied.materials;
      change.meshes = applied.meshes;
      renderer.sceneChanged(change);
      picker.sceneChanged(applied.meshes);
      scheduler.sceneChanged();
    }
    if (root) navCsv << navigationRow(k, nav) << "\n";

    const FrameRecord& r = scheduler.runFrame();
    if (cluster) cluster->frameDone(r, digest);
    const PresentInput polled = presenter->poll();  // keeps every rank's windows responsive
    if (!o.script) input = polled;
    lastPoll = clock.now();
    if (root) {
      handleKeys(input);
      handledKeys = input.pressed;
    }
    if (root && !o.head) simulated.update(headInput(input), lastDisplay < 0 ? 0.0 : r.displayTime - lastDisplay);
    lastHead = o.head || !root ? scheduler.renderedFrame().roomFromHead : simulated.roomFromHead();
    if (lastDisplay < 0) firstDisplay = r.displayTime;
    lastDisplay = r.displayTime;
    if (progress && (k % 30 == 0))
      std::fprintf(stderr, "\r  frame %llu  %.1f ms  missed %llu  level %d   ", static_cast<unsigned long long>(k + 1),
                   r.totalMs, static_cast<unsigned long long>(scheduler.stats().missed), r.level);
    if (input.closeRequested) stop = true;
  }
  if (progress) std::fprintf(stderr, "\n");
  app.shutdown();
  if (sixDofThread.joinable()) {
    sixDofThread.request_stop();
    sixDofThread.join();
  }
  if (wandDriver) wandDriver.reset();
  if (o.writeReport && root) {
    RunReportInfo info;
    info.title = o.title;
    info.rateHz = rate;
    info.wallSeconds = clock.now() - wall0;
    info.threads = o.threads;
    info.samples = o.samples;
    info.degradationEnabled = so.degradation.enabled;
    info.presenter = presenter->describe();
    info.poseSource = source;
    if (cluster) {
      info.clusterLog = &cluster->log();
      info.clusterNode = o.cluster.get();
    }
    writeRunReport(o.out, own, scene, scheduler, info);
  }
  return 0;
}

std::function<std::optional<NavigationTransform>(uint64_t)> readNavigationTrack(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), 0, "", "cannot open the navigation track");
  std::vector<NavigationTransform> rows;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line[0] == '#' || line.rfind("frame,", 0) == 0) continue;
    std::istringstream s(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(s, cell, ',')) {
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || *end != '\0' || !std::isfinite(x))
        throw InputError(file.string(), lineNo, "", "\"" + cell + "\" is not a finite number");
      v.push_back(x);
    }
    if (v.size() != 6) throw InputError(file.string(), lineNo, "", "expected 6 fields: frame,tx,ty,tz,yaw,scale");
    if (v[0] != double(rows.size()))
      throw InputError(file.string(), lineNo, "", "frames must count up from 0 without gaps");
    NavigationTransform t;
    t.translation = Vec3d(v[1], v[2], v[3]);
    t.yaw = v[4];
    t.scale = v[5];
    if (!(t.scale > 0)) throw InputError(file.string(), lineNo, "", "scale must be > 0");
    rows.push_back(t);
  }
  return [rows](uint64_t k) -> std::optional<NavigationTransform> {
    if (k < rows.size()) return rows[k];
    return std::nullopt;
  };
}

}  // namespace cavern
