// Benchmark: run time against image error for anti-aliasing (1, 4, 16 samples) x texture filter
// (nearest, bilinear, trilinear) on one off-axis view, against a 256-samples-per-pixel reference.
//
//   quality_bench [--quick] [--out DIR | --csv DIR] [--threads N] [--runs N] [--size WxH]
//                 [--glb F] [--ref-grid K] [--ref-filter nearest|bilinear|trilinear] [--images]
//
// The view: cave4.json's front wall from the default head's left eye (off-axis), 640 x 480, the
// scene of QualityScene.h (grazing checker ground, textured box, thin bars). Each of the nine
// configurations is timed (median of --runs renders, default 41, interleaved round-robin so
// machine load spreads evenly), and its image is compared with the reference: the same view at
// 4x4 the resolution in 16 tiles of 16 samples each, trilinear, averaged per 4x4 block in linear
// light (SupersampledReference.h), over all pixels and per PixelClasses.h class (edges, ground,
// other). --quick: 320 x 240, 3 runs, a 2x2 (64-sample) reference. --out writes quality.csv,
// quality.png (all pixels), quality_edges.png, quality_ground.png and summary.md there
// (--images also the PNGs of every image and of the references).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ImageError.h"
#include "PixelClasses.h"
#include "PlotPng.h"
#include "QualityScene.h"
#include "RunInfo.h"
#include "SupersampledReference.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/Projection.h"
#include "cavern/present/ImageWriter.h"

namespace {

using namespace cavern;
using raster::TextureFilter;

const char* filterName(TextureFilter f) {
  return f == TextureFilter::Nearest ? "nearest" : f == TextureFilter::Bilinear ? "bilinear" : "trilinear";
}

TextureFilter parseFilter(const std::string& s) {
  if (s == "nearest") return TextureFilter::Nearest;
  if (s == "bilinear") return TextureFilter::Bilinear;
  if (s == "trilinear") return TextureFilter::Trilinear;
  throw std::runtime_error("unknown filter " + s);
}

struct Config {
  int samples = 1;
  TextureFilter filter = TextureFilter::Trilinear;
  std::vector<double> ms, cpuMs;  // per timed render: wall clock, process CPU time (all threads)
  raster::Target image;
  bool deterministic = true;  // every timed render gave the first render's bytes
  bench::ImageError error;                     // all pixels
  bench::ImageError edgeError, groundError, otherError;  // per PixelClass
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double cpuNowMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

raster::Target encodeImage(const bench::LinearImage& img) {
  raster::Target t;
  t.resize(img.width, img.height);
  for (size_t i = 0; i < t.colour.size(); ++i) {
    uint32_t c = 0xFF000000u;
    for (int k = 0; k < 3; ++k)
      c |= static_cast<uint32_t>(std::lround(255.0 * bench::linearToSrgb(img.rgb[i * 3 + k]))) << (8 * k);
    t.colour[i] = c;
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::string outDir, glb = "/usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb";
  int threads = 2, runs = 41, width = 640, height = 480, refGrid = 4;
  bool quick = false, images = false, runsGiven = false, sizeGiven = false, gridGiven = false;
  TextureFilter refFilter = TextureFilter::Trilinear;
  std::string commandLine = "quality_bench";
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
      else if (k == "--images") images = true;
      else if (k == "--out" || k == "--csv") outDir = value();
      else if (k == "--threads") threads = std::stoi(value());
      else if (k == "--runs") { runs = std::stoi(value()); runsGiven = true; }
      else if (k == "--glb") glb = value();
      else if (k == "--ref-grid") { refGrid = std::stoi(value()); gridGiven = true; }
      else if (k == "--ref-filter") refFilter = parseFilter(value());
      else if (k == "--size") {
        const std::string v = value();
        if (std::sscanf(v.c_str(), "%dx%d", &width, &height) != 2) throw std::runtime_error("--size WxH");
        sizeGiven = true;
      } else if (k == "--help" || k == "-h") {
        std::printf("quality_bench [--quick] [--out DIR] [--threads N] [--runs N] [--size WxH] [--glb F]\n"
                    "              [--ref-grid K] [--ref-filter nearest|bilinear|trilinear] [--images]\n");
        return 0;
      } else {
        throw std::runtime_error("unknown option " + k);
      }
    }
    if (quick) {
      if (!runsGiven) runs = 3;
      if (!sizeGiven) width = 320, height = 240;
      if (!gridGiven) refGrid = 2;
    }
    if (runs < 1 || refGrid < 1 || width < 1 || height < 1) throw std::runtime_error("bad option value");

    const bench::RunInfo info = bench::readRunInfo(CAVERN_SOURCE_DIR);
    const DisplayConfig display = loadDisplayConfig(CAVERN_SOURCE_DIR "/display_configs/cave4.json");
    const WallConfig& front = display.walls.at(0);
    const Viewer viewer{display.viewer.defaultHead, display.viewer.eyes};
    const Vec3d eye = viewer.eyeInRoom(Eye::Left);
    const Scene scene = bench::makeQualityScene(glb);
    for (const std::string& n : scene.notes) std::printf("note: %s\n", n.c_str());
    const SceneDraws sceneDraws(scene);
    bench::BenchView view;
    view.scene = &sceneDraws;
    view.spec = computeViewSpec(display.screenInRoom(front, viewer.roomFromHead), eye, Eye::Left, display.viewer.nearCap);
    view.width = width;
    view.height = height;
    raster::Rasterizer rasterizer(raster::RasterizerOptions{threads});

    std::printf("quality_bench: %s, wall %s, left eye (%.4f, %.4f, %.4f), %dx%d, %d threads, %d runs\n",
                scene.source.c_str(), front.name.c_str(), eye.x, eye.y, eye.z, width, height, threads, runs);
    std::printf("commit %s%s, load average %s, %s (%d CPUs)\n", info.commit.c_str(),
                info.engineDirty.empty() ? "" : " (engine/ has uncommitted changes)", info.loadAverage.c_str(),
                info.cpu.c_str(), info.cpus);

    const auto t0 = std::chrono::steady_clock::now();
    const bench::LinearImage reference = bench::renderTiledReference(rasterizer, view, refGrid, refFilter);
    const double refSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("reference: %dx%d tiles x 16 samples = %d samples per pixel, %s, box filter over the pixel, "
                "%.1f s\n", refGrid, refGrid, 16 * refGrid * refGrid, filterName(refFilter), refSeconds);

    std::vector<Config> configs;
    for (int s : {1, 4, 16})
      for (TextureFilter f : {TextureFilter::Nearest, TextureFilter::Bilinear, TextureFilter::Trilinear}) {
        Config c;
        c.samples = s;
        c.filter = f;
        configs.push_back(c);
      }
    std::vector<raster::DrawItem> draws;
    raster::Target scratch;
    const Mat4d identity(1.0);
    for (Config& c : configs) bench::renderAdjusted(rasterizer, view, identity, c.samples, c.filter, c.image, draws);
    for (int r = 0; r < runs; ++r)
      for (Config& c : configs) {
        const double cpu0 = cpuNowMs();
        const auto a = std::chrono::steady_clock::now();
        bench::renderAdjusted(rasterizer, view, identity, c.samples, c.filter, scratch, draws);
        c.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
        c.cpuMs.push_back(cpuNowMs() - cpu0);
        c.deterministic = c.deterministic && scratch.colour == c.image.colour;
      }
    const std::string loadAfter = bench::loadAverageNow();
    // Pixel classes from a one-sample id buffer of the view (edges between objects; ground).
    raster::Target idTarget;
    {
      sceneDraws.build(view.spec, draws);
      raster::View v = rasterView(view.spec, width, height, sceneDraws.lights(view.spec), scene.background);
      rasterizer.render(v, draws, idTarget);
    }
    const std::vector<bench::PixelClass> classes = bench::classifyPixels(idTarget, scene);
    const std::vector<uint8_t> edgeMask = bench::maskOf(classes, bench::PixelClass::Edge);
    const std::vector<uint8_t> groundMask = bench::maskOf(classes, bench::PixelClass::Ground);
    const std::vector<uint8_t> otherMask = bench::maskOf(classes, bench::PixelClass::Other);
    auto share = [&](const std::vector<uint8_t>& m) {
      return 100.0 * static_cast<double>(std::count(m.begin(), m.end(), uint8_t(1))) / static_cast<double>(m.size());
    };
    for (Config& c : configs) {
      c.error = bench::imageError(c.image, reference);
      c.edgeError = bench::imageError(c.image, reference, &edgeMask);
      c.groundError = bench::imageError(c.image, reference, &groundMask);
      c.otherError = bench::imageError(c.image, reference, &otherMask);
    }

    // The shifted reference of the first plan, measured against the tiled one.
    const bench::LinearImage shifted = bench::renderShiftedReference(rasterizer, view, refGrid, refFilter);
    const bench::ImageError shiftVsTiled = bench::imageError(shifted, reference);
    const bench::ImageError best16VsShifted = bench::imageError(configs.back().image, shifted);

    std::ostringstream table;
    char line[512];
    std::snprintf(line, sizeof line, "%7s %-9s %9s %9s %9s %8s %11s %10s %11s %9s %10s %11s %10s\n", "samples",
                  "filter", "ms_median", "ms_min", "ms_max", "cpu_ms", "rmse_srgb8", "max_srgb8", "rmse_lin255", "bad_px_%", "rmse_edge",
                  "rmse_ground", "rmse_other");
    table << line;
    for (const Config& c : configs) {
      std::snprintf(line, sizeof line,
                    "%7d %-9s %9.3f %9.3f %9.3f %8.3f %11.3f %10.1f %11.3f %9.3f %10.3f %11.3f %10.3f%s\n", c.samples,
                    filterName(c.filter), median(c.ms), *std::min_element(c.ms.begin(), c.ms.end()),
                    *std::max_element(c.ms.begin(), c.ms.end()), median(c.cpuMs), c.error.rmseSrgb8, c.error.maxSrgb8,
                    c.error.rmseLinear8, 100.0 * c.error.badPixels, c.edgeError.rmseSrgb8, c.groundError.rmseSrgb8,
                    c.otherError.rmseSrgb8, c.deterministic ? "" : "  NOT DETERMINISTIC");
      table << line;
    }
    std::ostringstream notes;
    std::snprintf(line, sizeof line,
                  "pixel classes (from a 1-sample id buffer): edge %.1f %% (an 8-neighbour is another object or the "
                  "background), ground %.1f %% (inside the checker ground), other %.1f %% (inside the box and bars, "
                  "sky)\n",
                  share(edgeMask), share(groundMask), share(otherMask));
    notes << line;
    std::snprintf(line, sizeof line,
                  "shift reference (%dx%d sub-pixel shifts x 16 samples) against the tiled one: RMSE %.3f, max %.1f "
                  "sRGB 8-bit units; 16x %s against the shift reference: RMSE %.3f (against the tiled one: %.3f)\n",
                  refGrid, refGrid, shiftVsTiled.rmseSrgb8, shiftVsTiled.maxSrgb8, filterName(configs.back().filter),
                  best16VsShifted.rmseSrgb8, configs.back().error.rmseSrgb8);
    notes << line;
    std::snprintf(line, sizeof line, "load average before %s, after %s\n", info.loadAverage.c_str(), loadAfter.c_str());
    notes << line;
    std::fputs(table.str().c_str(), stdout);
    std::fputs(notes.str().c_str(), stdout);
    std::printf("errors: sRGB 8-bit units (0..255) against the unrounded reference encoded to sRGB; rmse_lin255: "
                "linear light x 255; bad_px: some channel off by > 8 sRGB units\n");

    if (!outDir.empty()) {
      std::filesystem::create_directories(outDir);
      const std::filesystem::path dir(outDir);
      std::ofstream csv(dir / "quality.csv");
      csv << "commit,width,height,threads,samples,filter,runs,ms_median,ms_min,ms_max,cpu_ms_median,rmse_srgb8,max_srgb8,"
             "rmse_linear255,bad_pixel_share,rmse_edge_srgb8,rmse_ground_srgb8,rmse_other_srgb8,reference_spp,"
             "reference_filter,deterministic\n";
      for (const Config& c : configs) {
        std::snprintf(line, sizeof line,
                      "%s,%d,%d,%d,%d,%s,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.4f,%.6f,%.4f,%.4f,%.4f,%d,%s,%d\n",
                      info.commitLabel().c_str(), width, height, threads, c.samples, filterName(c.filter), runs,
                      median(c.ms), *std::min_element(c.ms.begin(), c.ms.end()),
                      *std::max_element(c.ms.begin(), c.ms.end()), median(c.cpuMs), c.error.rmseSrgb8, c.error.maxSrgb8,
                      c.error.rmseLinear8, c.error.badPixels, c.edgeError.rmseSrgb8, c.groundError.rmseSrgb8,
                      c.otherError.rmseSrgb8, 16 * refGrid * refGrid, filterName(refFilter), c.deterministic ? 1 : 0);
        csv << line;
      }
      if (!csv) throw std::runtime_error("cannot write " + (dir / "quality.csv").string());

      // One plot per pixel set: ms on x, RMSE on y, colour = filter, label = samples.
      auto plot = [&](const std::string& file, const std::string& what, bench::ImageError Config::*error) {
        bench::PlotSpec spec;
        spec.title = "quality_bench" + what + ": " + std::to_string(width) + "x" + std::to_string(height) + ", " +
                     std::to_string(threads) + " threads, commit " + info.commitLabel().substr(0, 12);
        spec.xLabel = "ms per frame (median)";
        spec.yLabel = "RMSE, sRGB 8-bit units";
        const unsigned colours[3] = {0xD62728, 0x1F77B4, 0x2CA02C};
        std::vector<bench::PlotPoint> points;
        for (int f = 0; f < 3; ++f) spec.legend.push_back({filterName(TextureFilter(f)), colours[f]});
        for (const Config& c : configs)
          points.push_back({median(c.ms), (c.*error).rmseSrgb8, std::to_string(c.samples) + "x",
                            colours[static_cast<int>(c.filter)],
                            c.samples == 1 && c.filter == TextureFilter::Trilinear});
        bench::writeScatterPng(dir / file, spec, points);
      };
      plot("quality.png", "", &Config::error);
      plot("quality_edges.png", " (edge pixels)", &Config::edgeError);
      plot("quality_ground.png", " (ground pixels)", &Config::groundError);

      std::ofstream md(dir / "summary.md");
      md << "# quality_bench results\n\n"
         << "Command: `" << commandLine << "`\n\n"
         << "- commit: " << info.commit << (info.engineDirty.empty() ? " (engine/ clean)" : " (engine/ dirty: " + info.engineDirty + ")") << "\n"
         << "- date: " << info.dateUtc << "\n"
         << "- machine: " << info.cpu << ", " << info.cpus << " CPUs, shared; load average (1/5/15 min) before "
         << info.loadAverage << ", after " << loadAfter << "\n"
         << "- view: " << display.name << " wall `" << front.name << "`, left eye of the default head, "
         << width << "x" << height << ", rasterizer threads " << threads << ", colour only\n"
         << "- scene: " << scene.source << "\n"
         << "- times: median of " << runs << " renders per configuration (round-robin over configurations), wall "
            "clock around Rasterizer::render (ms) and process CPU time (cpu_ms, all threads)\n"
         << "- reference: the view at " << refGrid << "x" << refGrid << " its resolution (rendered as "
         << refGrid * refGrid << " zoomed tiles of " << width << "x" << height << "), 16 samples, "
         << filterName(refFilter) << ", each " << refGrid << "x" << refGrid
         << " block averaged in linear light: " << 16 * refGrid * refGrid
         << " samples per pixel, box filter over the pixel\n"
         << "- errors: sRGB 8-bit units against the unrounded reference (rmse_lin255: linear light x 255; "
            "bad_px: share of pixels with a channel off by more than 8); rmse_edge / rmse_ground / rmse_other: the "
            "same over the pixel classes below (PixelClasses.h)\n\n"
         << "```\n" << table.str() << "```\n\n" << notes.str() << "\n";
      if (!md) throw std::runtime_error("cannot write " + (dir / "summary.md").string());
      if (images) {
        writeColourPng(dir / "reference.png", encodeImage(reference));
        writeColourPng(dir / "reference_shifted.png", encodeImage(shifted));
        for (const Config& c : configs)
          writeColourPng(dir / ("image_" + std::to_string(c.samples) + "x_" + filterName(c.filter) + ".png"), c.image);
      }
      std::printf("wrote %s/{quality.csv,quality.png,quality_edges.png,quality_ground.png,summary.md}\n",
                  outDir.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quality_bench: %s\n", e.what());
    return 1;
  }
}
