// Benchmark: how the rasterizer's cost grows with triangle count (10k to 1M triangles at
// 1280 x 1024) and with pixel count (0.3 to 8 Mpixels, 100k triangles), with the stage split
// and the fitted exponent of each series (slope of log time against log count: 1 is linear).
//
//   scaling_bench [--quick] [--out DIR | --csv DIR] [--threads N] [--runs N]
//                 [--triangles N,N,...] [--mpix X,X,...]
//
// The view: cave4.json's front wall from the default head's mono eye (off-axis); the scene: the
// height field of HeightField.h, which covers every pixel of that view. Colour only, 1 sample,
// per-pixel Phong. Every point is prepared first and warmed up with 2 renders; then the points
// are rendered round-robin --runs times (default 15; --quick: 3) and medians reported.
// --out writes scaling.csv, scaling_triangles.png, scaling_pixels.png and summary.md there.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "HeightField.h"
#include "LogLogFit.h"
#include "PlotPng.h"
#include "RunInfo.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/Projection.h"
#include "cavern/frame/SceneDraws.h"
#include "cavern/raster/Rasterizer.h"

namespace {

using namespace cavern;

// "a,b,c" -> {a, b, c}.
std::vector<double> parseList(const std::string& s) {
  std::vector<double> out;
  size_t at = 0;
  while (at <= s.size()) {
    const size_t comma = std::min(s.find(',', at), s.size());
    out.push_back(std::stod(s.substr(at, comma - at)));
    at = comma + 1;
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// One measured point: a scene at a pixel size.
struct Point {
  uint32_t triangles = 0;        // in the scene
  uint64_t rasterized = 0;       // Stats::trianglesRasterized of one render
  uint64_t fragments = 0;        // Stats::fragmentsShaded of one render
  int width = 0, height = 0;
  // Per run: wall clock, process CPU time (all threads), stage thread times; milliseconds.
  std::vector<double> ms, cpuMs, frontMs, rasterMs, resolveMs;

  double pixels() const { return double(width) * height; }
  double msMedian() const { return median(ms); }
};

// Everything one point renders from, prepared before any timing so that the points can be
// timed round-robin (a burst of load from other processes then hits every point alike).
struct Setup {
  std::shared_ptr<const Scene> scene;
  std::unique_ptr<SceneDraws> sceneDraws;
  std::vector<raster::DrawItem> draws;
  raster::View view;
  raster::Target target;
  Point point;
};

std::unique_ptr<Setup> prepare(std::shared_ptr<const Scene> scene, const ViewSpec& spec, int width, int height) {
  auto s = std::make_unique<Setup>();
  s->scene = std::move(scene);
  s->sceneDraws = std::make_unique<SceneDraws>(*s->scene);
  s->sceneDraws->build(spec, s->draws);
  s->view = rasterView(spec, width, height, s->sceneDraws->lights(spec), s->scene->background);
  s->view.writeDepth = false;
  s->view.writeIds = false;
  s->point.triangles = s->scene->primitiveCount();
  s->point.width = width;
  s->point.height = height;
  return s;
}

double cpuNowMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

void renderOnce(raster::Rasterizer& rasterizer, Setup& s, bool record) {
  raster::Stats st;
  const double cpu0 = cpuNowMs();
  const auto a = std::chrono::steady_clock::now();
  rasterizer.render(s.view, s.draws, s.target, &st);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
  const double cpu = cpuNowMs() - cpu0;
  if (!record) return;
  Point& p = s.point;
  p.ms.push_back(ms);
  p.cpuMs.push_back(cpu);
  p.frontMs.push_back(st.nsFrontEnd * 1e-6);
  p.rasterMs.push_back(st.nsRaster * 1e-6);
  p.resolveMs.push_back(st.nsResolve * 1e-6);
  p.rasterized = st.trianglesRasterized;
  p.fragments = st.fragmentsShaded;
}

std::string formatRow(const Point& p) {
  char line[320];
  const double ms = p.msMedian();
  std::snprintf(line, sizeof line, "%9u %9llu %5dx%-5d %7.3f %9.3f %9.3f %9.3f %9.2f %8.3f %9.3f %9.3f %10.3f\n",
                p.triangles, static_cast<unsigned long long>(p.rasterized), p.width, p.height, p.pixels() * 1e-6, ms,
                *std::min_element(p.ms.begin(), p.ms.end()), median(p.cpuMs), ms * 1e6 / p.triangles,
                ms * 1e6 / p.pixels(), median(p.frontMs), median(p.rasterMs), median(p.resolveMs));
  return line;
}

const char* HEADER = "triangles   drawn    width x height  Mpix  ms_median   ms_min    cpu_ms  ns/tri   ns/px "
                     " front_ms raster_ms resolve_ms\n";

// Exponents of frame time and of each stage's thread time against x (all points; last two).
std::string exponents(const std::vector<Point>& pts, bool byTriangles) {
  std::vector<double> x, ms, cpu, f, r, v;
  for (const Point& p : pts) {
    x.push_back(byTriangles ? p.triangles : p.pixels());
    ms.push_back(p.msMedian());
    cpu.push_back(median(p.cpuMs));
    f.push_back(median(p.frontMs));
    r.push_back(median(p.rasterMs));
    v.push_back(median(p.resolveMs));
  }
  auto last2 = [&](const std::vector<double>& y) {
    if (x.size() < 2) return 0.0;
    return bench::logLogSlope({x[x.size() - 2], x.back()}, {y[y.size() - 2], y.back()});
  };
  char line[480];
  std::snprintf(line, sizeof line,
                "exponent of time against %s (least squares over all points; last two points): frame %.3f (%.3f), "
                "process CPU %.3f (%.3f), front end %.3f (%.3f), raster %.3f (%.3f), resolve %.3f (%.3f)\n",
                byTriangles ? "triangles" : "pixels", bench::logLogSlope(x, ms), last2(ms), bench::logLogSlope(x, cpu),
                last2(cpu), bench::logLogSlope(x, f), last2(f), bench::logLogSlope(x, r), last2(r),
                bench::logLogSlope(x, v), last2(v));
  return line;
}

void plot(const std::filesystem::path& file, const std::vector<Point>& pts, bool byTriangles, const std::string& title) {
  bench::PlotSpec spec;
  spec.title = title;
  spec.xLabel = byTriangles ? "triangles" : "pixels per frame";
  spec.yLabel = "ms per frame";
  spec.legend = {{"frame (wall clock, median)", 0x000000},
                 {"front end (thread time)", 0xD62728},
                 {"raster + shade (thread time)", 0x1F77B4},
                 {"resolve + clear (thread time)", 0x2CA02C},
                 {"linear growth from the first point", 0xAAAAAA}};
  std::vector<bench::PlotPoint> points;
  const double x0 = byTriangles ? pts.front().triangles : pts.front().pixels(), y0 = pts.front().msMedian();
  for (const Point& p : pts) {
    const double x = byTriangles ? p.triangles : p.pixels();
    points.push_back({x, x / x0 * y0, "", 0xAAAAAA, false});
    points.push_back({x, median(p.frontMs), "", 0xD62728, false});
    points.push_back({x, median(p.rasterMs), "", 0x1F77B4, false});
    points.push_back({x, median(p.resolveMs), "", 0x2CA02C, false});
    char label[32];
    std::snprintf(label, sizeof label, "%.1f ms", p.msMedian());
    points.push_back({x, p.msMedian(), label, 0x000000, true});
  }
  bench::writeScatterPng(file, spec, points);
}

}  // namespace

int main(int argc, char** argv) {
  std::string outDir;
  int threads = 2, runs = 15;
  bool quick = false, runsGiven = false;
  std::vector<double> triangleList, mpixList;
  std::string commandLine = "scaling_bench";
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string k = argv[i];
      commandLine += " " + k;
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::runtime_error(k + " needs a value");
        commandLine += " " + std::string(argv[i + 1]);
        return argv[++i];
      };
      if (k == "--quick") quick = true;
      else if (k == "--out" || k == "--csv") outDir = value();
      else if (k == "--threads") threads = std::stoi(value());
      else if (k == "--runs") { runs = std::stoi(value()); runsGiven = true; }
      else if (k == "--triangles") triangleList = parseList(value());
      else if (k == "--mpix") mpixList = parseList(value());
      else if (k == "--help" || k == "-h") {
        std::printf("scaling_bench [--quick] [--out DIR] [--threads N] [--runs N] [--triangles N,N,..] [--mpix X,X,..]\n");
        return 0;
      } else {
        throw std::runtime_error("unknown option " + k);
      }
    }
    if (quick && !runsGiven) runs = 3;
    if (runs < 1) throw std::runtime_error("--runs must be >= 1");
    std::vector<uint32_t> triangleCounts =
        quick ? std::vector<uint32_t>{10000, 100000, 1000000} : std::vector<uint32_t>{10000, 30000, 100000, 300000, 1000000};
    std::vector<double> megapixels = quick ? std::vector<double>{0.3, 1, 4} : std::vector<double>{0.3, 0.5, 1, 2, 4, 8};
    if (!triangleList.empty()) {
      triangleCounts.clear();
      for (double t : triangleList) triangleCounts.push_back(static_cast<uint32_t>(std::max(2.0, t)));
    }
    if (!mpixList.empty()) megapixels = mpixList;
    for (double mp : megapixels)
      if (!(mp > 0 && mp <= 200)) throw std::runtime_error("--mpix values must be in (0, 200]");
    constexpr int TRI_WIDTH = 1280, TRI_HEIGHT = 1024;
    constexpr uint32_t PIXEL_SERIES_TRIANGLES = 100000;

    const bench::RunInfo info = bench::readRunInfo(CAVERN_SOURCE_DIR);
    const DisplayConfig display = loadDisplayConfig(CAVERN_SOURCE_DIR "/display_configs/cave4.json");
    const WallConfig& front = display.walls.at(0);
    const Viewer viewer{display.viewer.defaultHead, display.viewer.eyes};
    const ViewSpec spec = computeViewSpec(display.screenInRoom(front, viewer.roomFromHead), viewer.eyeInRoom(Eye::Mono),
                                          Eye::Mono, display.viewer.nearCap);
    raster::Rasterizer rasterizer(raster::RasterizerOptions{threads});
    std::printf("scaling_bench: %s wall %s, mono eye, height field, colour only, 1 sample, %d threads, median of %d\n",
                display.name.c_str(), front.name.c_str(), threads, runs);
    std::printf("commit %s%s, load average %s, %s (%d CPUs)\n", info.commit.c_str(),
                info.engineDirty.empty() ? "" : " (engine/ has uncommitted changes)", info.loadAverage.c_str(),
                info.cpu.c_str(), info.cpus);

    // Every point is prepared first, warmed up with 2 renders, then timed round-robin.
    std::vector<std::unique_ptr<Setup>> byTriangleSetups, byPixelSetups;
    for (uint32_t n : triangleCounts)
      byTriangleSetups.push_back(prepare(std::make_shared<const Scene>(bench::makeHeightField(n)), spec, TRI_WIDTH, TRI_HEIGHT));
    {
      auto scene = std::make_shared<const Scene>(bench::makeHeightField(PIXEL_SERIES_TRIANGLES));
      for (double mp : megapixels) {
        const int w = std::max(1, static_cast<int>(std::lround(std::sqrt(mp * 1e6 * 4.0 / 3.0))));
        const int h = std::max(1, static_cast<int>(std::lround(mp * 1e6 / w)));
        byPixelSetups.push_back(prepare(scene, spec, w, h));
      }
    }
    std::vector<Setup*> all;
    for (auto& s : byTriangleSetups) all.push_back(s.get());
    for (auto& s : byPixelSetups) all.push_back(s.get());
    std::printf("timing %zu points x %d runs, round-robin\n", all.size(), runs);
    std::fflush(stdout);
    for (int i = 0; i < 2; ++i)
      for (Setup* s : all) renderOnce(rasterizer, *s, false);
    for (int r = 0; r < runs; ++r)
      for (Setup* s : all) renderOnce(rasterizer, *s, true);
    std::vector<Point> byTriangles, byPixels;
    for (auto& s : byTriangleSetups) byTriangles.push_back(s->point);
    for (auto& s : byPixelSetups) byPixels.push_back(s->point);

    std::ostringstream text;
    text << "(a) frame time against triangle count, " << TRI_WIDTH << "x" << TRI_HEIGHT << "\n" << HEADER;
    for (const Point& p : byTriangles) text << formatRow(p);
    text << exponents(byTriangles, true);
    text << "\n(b) frame time against pixel count, " << PIXEL_SERIES_TRIANGLES
         << "-triangle height field, 4:3 viewports\n" << HEADER;
    for (const Point& p : byPixels) text << formatRow(p);
    text << exponents(byPixels, false);
    std::fputs(text.str().c_str(), stdout);
    const std::string loadAfter = bench::loadAverageNow();
    std::printf("load average before %s, after %s\n", info.loadAverage.c_str(), loadAfter.c_str());
    std::printf("ns/tri and ns/px: median frame time divided by the scene's triangles / the viewport's pixels; "
                "cpu_ms: process CPU time per frame (all threads); stage times are thread times summed over threads "
                "(median per frame)\n");

    if (!outDir.empty()) {
      std::filesystem::create_directories(outDir);
      const std::filesystem::path dir(outDir);
      std::ofstream csv(dir / "scaling.csv");
      csv << "commit,series,threads,runs,triangles,triangles_rasterized,fragments_shaded,width,height,pixels,"
             "ms_median,ms_min,ms_max,cpu_ms_median,ns_per_triangle,ns_per_pixel,front_end_ms,raster_ms,resolve_ms\n";
      auto write = [&](const char* series, const Point& p) {
        char line[512];
        const double ms = p.msMedian();
        std::snprintf(line, sizeof line,
                      "%s,%s,%d,%d,%u,%llu,%llu,%d,%d,%.0f,%.4f,%.4f,%.4f,%.4f,%.3f,%.4f,%.4f,%.4f,%.4f\n",
                      info.commitLabel().c_str(), series, threads, runs, p.triangles,
                      static_cast<unsigned long long>(p.rasterized), static_cast<unsigned long long>(p.fragments),
                      p.width, p.height, p.pixels(), ms, *std::min_element(p.ms.begin(), p.ms.end()),
                      *std::max_element(p.ms.begin(), p.ms.end()), median(p.cpuMs), ms * 1e6 / p.triangles,
                      ms * 1e6 / p.pixels(),
                      median(p.frontMs), median(p.rasterMs), median(p.resolveMs));
        csv << line;
      };
      for (const Point& p : byTriangles) write("triangles", p);
      for (const Point& p : byPixels) write("pixels", p);
      if (!csv) throw std::runtime_error("cannot write " + (dir / "scaling.csv").string());
      const std::string tag = std::to_string(threads) + " threads, commit " + info.commitLabel().substr(0, 12);
      plot(dir / "scaling_triangles.png", byTriangles, true,
           "scaling_bench: time against triangles, " + std::to_string(TRI_WIDTH) + "x" + std::to_string(TRI_HEIGHT) + ", " + tag);
      plot(dir / "scaling_pixels.png", byPixels, false,
           "scaling_bench: time against pixels, " + std::to_string(PIXEL_SERIES_TRIANGLES / 1000) + "k triangles, " + tag);
      std::ofstream md(dir / "summary.md");
      md << "# scaling_bench results\n\n"
         << "Command: `" << commandLine << "`\n\n"
         << "- commit: " << info.commit << (info.engineDirty.empty() ? " (engine/ clean)" : " (engine/ dirty: " + info.engineDirty + ")") << "\n"
         << "- date: " << info.dateUtc << "\n"
         << "- machine: " << info.cpu << ", " << info.cpus << " CPUs, shared; load average (1/5/15 min) before "
         << info.loadAverage << ", after " << loadAfter << "\n"
         << "- view: " << display.name << " wall `" << front.name << "`, mono eye of the default head; scene: a "
            "height field covering the whole view (bench/scaling/HeightField.h); colour only, 1 sample, Phong, "
         << threads << " rasterizer threads\n"
         << "- times: every point prepared first, 2 warm-up renders each, then " << runs
         << " renders of each point round-robin; medians of the wall clock around Rasterizer::render (ms) and of "
            "the process CPU time (cpu_ms, all threads); stage columns are Stats thread times summed over threads\n"
         << "- ns/tri, ns/px: median frame time over the scene's triangles, over the viewport's pixels\n\n"
         << "```\n" << text.str() << "```\n";
      if (!md) throw std::runtime_error("cannot write " + (dir / "summary.md").string());
      std::printf("wrote %s/{scaling.csv,scaling_triangles.png,scaling_pixels.png,summary.md}\n", outDir.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scaling_bench: %s\n", e.what());
    return 1;
  }
}
