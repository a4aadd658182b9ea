// cavern's rasterizer against OpenGL on Mesa llvmpipe: the same scenes, matrices, resolutions and
// thread count; prints ms per frame, Mtriangles/s, Mpixels/s, the llvmpipe/cavern ratio and the
// share of pixels whose coverage and depth agree, and writes them as CSV.
//
//   llvmpipe_compare [--csv PATH] [--threads N] [--frames N] [--warmup N] [--scene LIST]
//                    [--renderer both|cavern|llvmpipe] [--model GLB] [--display JSON] [--dump DIR]
//                    [--quick]
//
// Scenes (--scene: comma-separated prefixes of these names; default all):
//   engine       2CylinderEngine.glb, default 1 m fit (121,496 triangles drawn), single view
//   tori-10k     5 x 5 tori, 10,000 / 100,000 / 1,000,000 triangles in all, single view
//   tori-100k
//   tori-1m
//   fill-32      32 screen-filling quads back to front (overdraw 32), single view
//   cave-engine  cave4.json, stereo, 8 views (six 1024x768, two 1024x1024), 2CylinderEngine at
//                the default fit, the config's default head: cavern's FrameRenderer against GL
//                looping over the same 8 ViewSpecs (one glFinish per frame)
// The single view is 1280x1024, off axis (BenchScenes.h). A frame is timed from building the
// view's draw list to the finished image (cavern: SceneDraws::build, its culling included, and
// render() returning; GL: every instance whole, WholeSceneDraws.h, then glFinish); meshes are
// uploaded before timing; the two renderers' frames alternate. Triangles per frame count what
// the GL side submits (the whole scene per view). cavern renders colour + depth (single views:
// no id buffer, as GL; the CAVE frame is FrameRenderer's as is). Exit status 3 when EGL or
// llvmpipe is unavailable.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "Agreement.h"
#include "BenchScenes.h"
#include "EglContext.h"
#include "FrameTiming.h"
#include "GlSceneRenderer.h"
#include "WholeSceneDraws.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/Projection.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/frame/SceneDraws.h"
#include "cavern/raster/Rasterizer.h"
#include "cavern/scene/GltfLoader.h"

using namespace cavern;
using namespace cavern::bench;

namespace {

constexpr const char* DEFAULT_MODEL = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
constexpr int EXIT_NO_LLVMPIPE = 3;

struct Options {
  std::string csv;
  int threads = 2;
  int frames = 20;
  int warmup = 3;
  std::vector<std::string> scenes;  // substrings; empty: all
  bool runCavern = true, runGl = true;
  std::filesystem::path dump;  // non-empty: write both images of each view as PPM here
  std::filesystem::path model = DEFAULT_MODEL;
  std::filesystem::path display = std::filesystem::path(CAVERN_SOURCE_DIR) / "display_configs" / "cave4.json";
};

void usage(FILE* to) {
  std::fprintf(to,
               "usage: llvmpipe_compare [--csv PATH] [--threads N] [--frames N] [--warmup N] [--scene LIST]\n"
               "                        [--renderer both|cavern|llvmpipe] [--model GLB] [--display JSON] [--dump DIR]\n"
               "                        [--quick]\n"
               "  --threads N   cavern rasterizer / frame renderer threads and LP_NUM_THREADS (default 2)\n"
               "  --frames N    timed frames per scene after warm-up (default 20; --quick: 5)\n"
               "  --warmup N    untimed frames first (default 3; --quick: 1)\n"
               "  --scene LIST  comma-separated prefixes of: engine tori-10k tori-100k tori-1m fill-32 cave-engine\n"
               "  --renderer R  both (default), cavern or llvmpipe (timing only, no agreement)\n"
               "  --dump DIR    write each view's two images as <scene>_<view>_{cavern,llvmpipe}.ppm (colour) and .pgm (depth)\n");
}

Options parse(int argc, char** argv) {
  Options o;
  bool framesGiven = false, warmupGiven = false, quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    auto number = [&](int lo) {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end || n < lo || n > 100000) throw std::invalid_argument(a + ": bad number '" + v + "'");
      return int(n);
    };
    if (a == "--csv") o.csv = value();
    else if (a == "--threads") o.threads = number(1);
    else if (a == "--frames") { o.frames = number(1); framesGiven = true; }
    else if (a == "--warmup") { o.warmup = number(0); warmupGiven = true; }
    else if (a == "--quick") quick = true;
    else if (a == "--model") o.model = value();
    else if (a == "--dump") o.dump = value();
    else if (a == "--display") o.display = value();
    else if (a == "--scene") {
      std::stringstream list(value());
      for (std::string s; std::getline(list, s, ',');)
        if (!s.empty()) o.scenes.push_back(s);
    } else if (a == "--renderer") {
      const std::string r = value();
      if (r == "both") o.runCavern = o.runGl = true;
      else if (r == "cavern") { o.runCavern = true; o.runGl = false; }
      else if (r == "llvmpipe" || r == "gl") { o.runCavern = false; o.runGl = true; }
      else throw std::invalid_argument("--renderer: both, cavern or llvmpipe, not '" + r + "'");
    } else if (a == "--help" || a == "-h") {
      usage(stdout);
      std::exit(0);
    } else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (quick) {
    if (!framesGiven) o.frames = 5;
    if (!warmupGiven) o.warmup = 1;
  }
  return o;
}

// A scene runs when some --scene term is a prefix of its name ("tori" runs all three torus
// fields, "engine" only the single view, "cave" the CAVE frame).
bool wanted(const Options& o, const std::string& name) {
  if (o.scenes.empty()) return true;
  for (const std::string& s : o.scenes)
    if (name.compare(0, s.size(), s) == 0) return true;
  return false;
}

struct Result {
  std::string scene;
  int views = 1, width = 0, height = 0;  // width x height: the (first) view's size
  uint64_t pixels = 0;                   // viewport pixels per frame, all views
  uint64_t triangles = 0;                // triangles submitted per frame, all views
  std::optional<FrameTimes> cavern, gl;
  raster::Stats cavernStats;             // the last timed cavern frame, all views
  std::optional<Agreement> agreement;
};

// Writes colour as binary PPM and depth (n/w scaled to its maximum) as PGM, row 0 at the top.
void dumpImages(const std::filesystem::path& dir, const std::string& stem, const raster::Target& t) {
  std::filesystem::create_directories(dir);
  const size_t n = size_t(t.width) * size_t(t.height);
  std::ofstream c(dir / (stem + ".ppm"), std::ios::binary);
  c << "P6\n" << t.width << " " << t.height << "\n255\n";
  for (size_t i = 0; i < n; ++i) {
    const char rgb[3] = {char(t.colour[i] & 0xFF), char((t.colour[i] >> 8) & 0xFF), char((t.colour[i] >> 16) & 0xFF)};
    c.write(rgb, 3);
  }
  float maxDepth = 0.0f;
  for (size_t i = 0; i < n && i < t.depth.size(); ++i) maxDepth = std::max(maxDepth, t.depth[i]);
  std::ofstream d(dir / (stem + ".pgm"), std::ios::binary);
  d << "P5\n" << t.width << " " << t.height << "\n255\n";
  for (size_t i = 0; i < n; ++i) {
    const float v = i < t.depth.size() && maxDepth > 0 ? t.depth[i] / maxDepth : 0.0f;
    d.put(char(uint8_t(v * 255.0f + 0.5f)));
  }
}

uint64_t submitted(const std::vector<raster::DrawItem>& draws) {
  uint64_t n = 0;
  for (const raster::DrawItem& d : draws) n += d.triangleCount;
  return n;
}

void addStats(raster::Stats& to, const raster::Stats& s) {
  to.trianglesIn += s.trianglesIn;
  to.trianglesBackfacing += s.trianglesBackfacing;
  to.trianglesRasterized += s.trianglesRasterized;
  to.fragmentsShaded += s.fragmentsShaded;
  to.nsFrontEnd += s.nsFrontEnd;
  to.nsRaster += s.nsRaster;
  to.nsResolve += s.nsResolve;
}

// One scene, one view: cavern's Rasterizer and GL draw the same DrawItems.
Result runSingleView(const std::string& name, const Scene& scene, const ViewSpec& spec, const Options& o,
                     raster::Rasterizer& rasterizer, GlSceneRenderer* gl, int glTarget) {
  Result r;
  r.scene = name;
  r.width = SINGLE_VIEW_WIDTH;
  r.height = SINGLE_VIEW_HEIGHT;
  r.pixels = uint64_t(r.width) * uint64_t(r.height);
  // cavern: SceneDraws (its culling included) and the rasterizer, per frame, as FrameRenderer
  // does for one view. GL: every instance whole (wholeSceneDraws), as a plain GL renderer.
  const SceneDraws sceneDraws(scene);
  std::vector<raster::DrawItem> cavernDraws, glDraws;
  wholeSceneDraws(scene, spec, glDraws);
  r.triangles = submitted(glDraws);
  raster::View view = rasterView(spec, r.width, r.height, sceneDraws.lights(spec), scene.background);
  view.writeIds = false;  // GL writes colour and depth only

  raster::Target target;
  std::vector<std::function<void()>> renderers;
  if (o.runCavern)
    renderers.push_back([&] {
      sceneDraws.build(spec, cavernDraws);
      r.cavernStats = raster::Stats{};
      rasterizer.render(view, cavernDraws, target, &r.cavernStats);
    });
  if (gl) {
    gl->upload(glDraws);
    renderers.push_back([&] {
      wholeSceneDraws(scene, spec, glDraws);
      gl->drawView(glTarget, view, glDraws);
      gl->finish();
    });
  }
  std::vector<FrameTimes> times = timeInterleaved(o.warmup, o.frames, renderers);
  if (o.runCavern) r.cavern = times.front();
  if (gl) {
    r.gl = times.back();
    if (o.runCavern) {
      raster::Target glImage;
      gl->readBack(glTarget, glImage);
      Agreement a;
      compareTargets(target, glImage, a);
      r.agreement = a;
      if (!o.dump.empty()) {
        dumpImages(o.dump, name + "_0_cavern", target);
        dumpImages(o.dump, name + "_0_llvmpipe", glImage);
      }
    }
    gl->releaseMeshes();  // this scene's arrays die with it
  }
  return r;
}

// The full CAVE frame: FrameRenderer against GL over the same per-wall, per-eye ViewSpecs.
Result runCave(const Scene& scene, const DisplayConfig& display, const Options& o, GlSceneRenderer* gl) {
  Result r;
  r.scene = "cave-engine";
  const Pose head = display.viewer.defaultHead;
  const Viewer viewer{head, display.viewer.eyes};
  const std::vector<Eye> eyes = viewer.eyes.eyes();
  r.views = int(display.walls.size() * eyes.size());
  r.width = display.walls.at(0).pixelWidth;
  r.height = display.walls.at(0).pixelHeight;
  const SceneDraws sceneDraws(scene);  // for the lights (FrameRenderer has its own for the draws)
  std::vector<raster::DrawItem> draws;
  std::vector<int> targets;
  for (const WallConfig& w : display.walls)
    for (size_t e = 0; e < eyes.size(); ++e) {
      r.pixels += uint64_t(w.pixelWidth) * uint64_t(w.pixelHeight);
      const ViewSpec spec = computeViewSpec(display.screenInRoom(w, head), viewer.eyeInRoom(eyes[e]), eyes[e],
                                            display.viewer.nearCap);
      if (spec.visible) {
        wholeSceneDraws(scene, spec, draws);
        r.triangles += submitted(draws);
        if (gl) gl->upload(draws);
      }
      if (gl) targets.push_back(gl->addTarget(w.pixelWidth, w.pixelHeight));
    }

  Frame frame;
  std::optional<FrameRenderer> renderer;
  std::vector<std::function<void()>> renderers;
  if (o.runCavern) {
    // Colour and depth, as the GL side writes (and as the single views: writeIds = false).
    FrameRendererOptions options;
    options.threads = o.threads;
    options.ids = false;
    renderer.emplace(display, scene, options);
    renderers.push_back([&] { renderer->render(head, frame); });
  }
  if (gl) {
    // What a GL CAVE renderer does per frame: per wall and eye, the view, its draws, its target.
    renderers.push_back([&] {
      size_t k = 0;
      for (const WallConfig& w : display.walls) {
        const Screen screen = display.screenInRoom(w, head);
        for (Eye e : eyes) {
          const ViewSpec spec = computeViewSpec(screen, viewer.eyeInRoom(e), e, display.viewer.nearCap);
          if (spec.visible)
            wholeSceneDraws(scene, spec, draws);
          else
            draws.clear();
          const raster::View view = rasterView(spec, w.pixelWidth, w.pixelHeight, sceneDraws.lights(spec), scene.background);
          gl->drawView(targets[k++], view, draws);
        }
      }
      gl->finish();
    });
  }
  std::vector<FrameTimes> times = timeInterleaved(o.warmup, o.frames, renderers);
  if (o.runCavern) {
    r.cavern = times.front();
    for (const WallEyeView& v : frame.views) addStats(r.cavernStats, v.stats);
  }
  if (gl) {
    r.gl = times.back();
    if (o.runCavern) {
      Agreement a;
      raster::Target glImage;
      for (size_t k = 0; k < frame.views.size(); ++k) {
        gl->readBack(targets[k], glImage);
        compareTargets(frame.views[k].target, glImage, a);
        if (!o.dump.empty()) {
          const WallEyeView& v = frame.views[k];
          const std::string stem = r.scene + "_" + display.walls[size_t(v.wall)].name + "_" + std::string(eyeName(v.eye));
          dumpImages(o.dump, stem + "_cavern", v.target);
          dumpImages(o.dump, stem + "_llvmpipe", glImage);
        }
      }
      r.agreement = a;
    }
    gl->releaseMeshes();
  }
  return r;
}

double mega(uint64_t count, double ms) { return ms > 0 ? double(count) / (ms * 1e3) : 0.0; }

// A CSV field without quoting (commas become semicolons), so plain `awk -F,` reads the file.
std::string csvField(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '"' || c == '\n') c = ';';
  return s;
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void printTable(const std::vector<Result>& results) {
  std::printf("\n%-12s %5s %9s %10s | %17s %17s | %7s %7s | %8s %8s | %8s %8s | %7s | %7s %8s %8s %8s\n", "scene", "views",
              "Mpx/frame", "tris/frame", "cavern ms med/best", "llvmpipe med/best", "cav cpu", "lp cpu", "cav Mt/s", "cav Mp/s",
              "lp Mt/s", "lp Mp/s", "lp/cav", "covered", "coverage", "cov+dep", "colour");
  for (const Result& r : results) {
    auto times = [](const std::optional<FrameTimes>& t) {
      return t ? fixed(t->median, 2) + " / " + fixed(t->best, 2) : std::string("-");
    };
    auto rate = [](const std::optional<FrameTimes>& t, uint64_t n) { return t ? fixed(mega(n, t->median), 1) : std::string("-"); };
    const std::string ratio = r.cavern && r.gl && r.cavern->median > 0 ? fixed(r.gl->median / r.cavern->median, 3) : "-";
    auto pct = [&](double v) { return r.agreement ? fixed(100.0 * v, 3) + "%" : std::string("-"); };
    const std::string covered =
        r.agreement && r.agreement->pixels ? fixed(100.0 * r.agreement->bothCovered / r.agreement->pixels, 1) + "%" : "-";
    auto cpu = [](const std::optional<FrameTimes>& t) { return t ? fixed(t->cpuMedian, 1) : std::string("-"); };
    std::printf("%-12s %5d %9.3f %10llu | %17s %17s | %7s %7s | %8s %8s | %8s %8s | %7s | %7s %8s %8s %8s\n", r.scene.c_str(),
                r.views, r.pixels / 1e6, static_cast<unsigned long long>(r.triangles), times(r.cavern).c_str(),
                times(r.gl).c_str(), cpu(r.cavern).c_str(), cpu(r.gl).c_str(),
                rate(r.cavern, r.triangles).c_str(), rate(r.cavern, r.pixels).c_str(), rate(r.gl, r.triangles).c_str(),
                rate(r.gl, r.pixels).c_str(), ratio.c_str(), covered.c_str(), pct(r.agreement ? r.agreement->coverageShare() : 0).c_str(),
                pct(r.agreement ? r.agreement->depthShare() : 0).c_str(),
                pct(r.agreement ? r.agreement->colourShare() : 0).c_str());
  }
  std::printf("(ms: wall clock, frames of the two renderers interleaved; cpu: median process CPU ms per frame, all threads;\n"
              " Mt/s = triangles submitted / median time; Mp/s = viewport pixels / median time; lp/cav = llvmpipe median / "
              "cavern median;\n coverage = both background or both covered; cov+dep = and depth within %g relative; "
              "colour = of pixels both covered, RGB within %d codes)\n",
              DEPTH_REL_TOL, COLOUR_TOL);
}

void writeCsv(const std::string& path, const std::vector<Result>& results, const Options& o, const std::string& renderer,
              const std::string& mallocMode) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "scene,views,width,height,pixels_per_frame,triangles_per_frame,threads,frames,malloc,gl_renderer,"
       "cavern_ms_median,cavern_ms_best,cavern_mtri_s,cavern_mpix_s,cavern_front_ms,cavern_raster_ms,cavern_resolve_ms,"
       "cavern_triangles_in,cavern_triangles_rasterized,cavern_fragments_shaded,cavern_cpu_ms_median,"
       "llvmpipe_ms_median,llvmpipe_ms_best,llvmpipe_mtri_s,llvmpipe_mpix_s,llvmpipe_cpu_ms_median,ratio_llvmpipe_over_cavern,"
       "coverage_agree,depth_agree,colour_agree,depth_rel_tol,pixels_both_covered,pixels_only_cavern,pixels_only_llvmpipe,"
       "pixels_depth_differs,max_rel_depth_diff_agreeing\n";
  for (const Result& r : results) {
    f << r.scene << "," << r.views << "," << r.width << "," << r.height << "," << r.pixels << "," << r.triangles << ","
      << o.threads << "," << o.frames << "," << mallocMode << "," << csvField(renderer) << ",";
    if (r.cavern)
      f << fixed(r.cavern->median, 3) << "," << fixed(r.cavern->best, 3) << "," << fixed(mega(r.triangles, r.cavern->median), 3)
        << "," << fixed(mega(r.pixels, r.cavern->median), 3) << "," << fixed(r.cavernStats.nsFrontEnd / 1e6, 3) << ","
        << fixed(r.cavernStats.nsRaster / 1e6, 3) << "," << fixed(r.cavernStats.nsResolve / 1e6, 3) << ","
        << r.cavernStats.trianglesIn << "," << r.cavernStats.trianglesRasterized << "," << r.cavernStats.fragmentsShaded << ","
        << fixed(r.cavern->cpuMedian, 3) << ",";
    else
      f << ",,,,,,,,,,,";
    if (r.gl)
      f << fixed(r.gl->median, 3) << "," << fixed(r.gl->best, 3) << "," << fixed(mega(r.triangles, r.gl->median), 3) << ","
        << fixed(mega(r.pixels, r.gl->median), 3) << "," << fixed(r.gl->cpuMedian, 3) << ",";
    else
      f << ",,,,,";
    f << (r.cavern && r.gl && r.cavern->median > 0 ? fixed(r.gl->median / r.cavern->median, 4) : "") << ",";
    if (r.agreement)
      f << fixed(r.agreement->coverageShare(), 6) << "," << fixed(r.agreement->depthShare(), 6) << ","
        << fixed(r.agreement->colourShare(), 6);
    else
      f << ",,";
    f << "," << DEPTH_REL_TOL << ",";
    if (r.agreement)
      f << r.agreement->bothCovered << "," << r.agreement->onlyCavern << "," << r.agreement->onlyGl << ","
        << (r.agreement->coverageAgrees - r.agreement->depthAgrees) << "," << r.agreement->maxRelDepthDiff;
    else
      f << ",,,,";
    f << "\n";
  }
}

const char* const SCENES[] = {"engine", "tori-10k", "tori-100k", "tori-1m", "fill-32", "cave-engine"};

int run(const Options& o) {
  bool any = false;
  for (const char* name : SCENES) any |= wanted(o, name);
  if (!any) {
    std::fprintf(stderr, "llvmpipe_compare: --scene matched no scene\n");
    return 2;
  }
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string mallocMode = tunables && std::strstr(tunables, "mmap_threshold") ? "tuned" : "default";

  std::unique_ptr<EglContext> context;
  std::unique_ptr<GlSceneRenderer> gl;
  std::string renderer = "-";
  if (o.runGl) {
    try {
      context = std::make_unique<EglContext>(o.threads);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "llvmpipe_compare: no OpenGL on llvmpipe: %s\n", e.what());
      return EXIT_NO_LLVMPIPE;
    }
    renderer = context->renderer();
    if (!context->isLlvmpipe()) {
      std::fprintf(stderr, "llvmpipe_compare: GL_RENDERER is '%s', not llvmpipe\n", renderer.c_str());
      return EXIT_NO_LLVMPIPE;
    }
    gl = std::make_unique<GlSceneRenderer>();
  }
  std::printf("llvmpipe_compare: GL_RENDERER %s, GL_VERSION %s; LP_NUM_THREADS %s; cavern threads %d; malloc %s%s%s\n",
              renderer.c_str(), context ? context->version().c_str() : "-",
              std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "-", o.threads, mallocMode.c_str(),
              tunables ? " (GLIBC_TUNABLES=" : "", tunables ? (std::string(tunables) + ")").c_str() : "");
  std::printf("%d warm-up + %d timed frames per scene\n", o.warmup, o.frames);
  std::fflush(stdout);

  const DisplayConfig display = loadDisplayConfig(o.display);
  const ViewSpec spec = singleView(display);
  raster::Rasterizer rasterizer(raster::RasterizerOptions{o.threads});
  const int singleTarget = gl ? gl->addTarget(SINGLE_VIEW_WIDTH, SINGLE_VIEW_HEIGHT) : -1;
  std::vector<Result> results;
  auto done = [&](Result r) {
    std::fprintf(stderr, "  %-12s cavern %s ms, llvmpipe %s ms\n", r.scene.c_str(),
                 r.cavern ? fixed(r.cavern->median, 2).c_str() : "-", r.gl ? fixed(r.gl->median, 2).c_str() : "-");
    results.push_back(std::move(r));
  };

  const bool needEngine = wanted(o, "engine") || wanted(o, "cave-engine");
  std::optional<Scene> engine;
  if (needEngine) engine = loadGltf(o.model, Placement{});
  if (wanted(o, "engine") && engine) done(runSingleView("engine", *engine, spec, o, rasterizer, gl.get(), singleTarget));
  struct Tori { const char* name; int major, minor; };  // 25 tori x major x minor x 2 triangles
  for (const Tori& t : {Tori{"tori-10k", 20, 10}, Tori{"tori-100k", 80, 25}, Tori{"tori-1m", 200, 100}})
    if (wanted(o, t.name)) done(runSingleView(t.name, torusField(spec, t.major, t.minor), spec, o, rasterizer, gl.get(), singleTarget));
  if (wanted(o, "fill-32")) done(runSingleView("fill-32", overdrawQuads(spec, 32), spec, o, rasterizer, gl.get(), singleTarget));
  if (wanted(o, "cave-engine") && engine) done(runCave(*engine, display, o, gl.get()));

  printTable(results);
  if (!o.csv.empty()) {
    writeCsv(o.csv, results, o, renderer, mallocMode);
    std::printf("wrote %s\n", o.csv.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "llvmpipe_compare: %s\n", e.what());
    usage(stderr);
    return 2;
  }
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "llvmpipe_compare: %s\n", e.what());
    return 1;
  }
}
