// Benchmark: renders a display's frames for a head track and prints where the time goes per view
// (stage thread times, triangles, fragments, tiles) and frame-time percentiles.
//
//   frame_bench [--display F] [--scene F.glb] [--track F.csv] [--frames N] [--threads N]
//               [--samples 1|4|16] [--write-cache F] [--cache F]
// frame_bench_cached is the same program without the glTF loader (--cache only), linked without
// the image libraries, so `valgrind --tool=callgrind` can run it (instruction counts are stable
// on a noisy machine, wall-clock times are not).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <stdexcept>
#include <vector>

#include "cavern/display/DisplayConfig.h"
#include "cavern/frame/FrameRenderer.h"
#include "cavern/scene/DefaultScene.h"
#ifndef CAVERN_NO_GLTF
#include "cavern/scene/GltfLoader.h"
#endif
#include "SceneCache.h"
#include "cavern/trackers/HeadTrack.h"

int main(int argc, char** argv) {
  using namespace cavern;
  std::string displayPath = CAVERN_SOURCE_DIR "/display_configs/cave4.json";
  std::string scenePath, cachePath, writeCachePath, trackPath = CAVERN_SOURCE_DIR "/trackers/data/default_track.csv";
  int frames = 90, threads = 2, samples = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--display") displayPath = v;
    else if (k == "--scene") scenePath = v;
    else if (k == "--track") trackPath = v;
    else if (k == "--cache") cachePath = v;
    else if (k == "--write-cache") writeCachePath = v;
    else if (k == "--frames") frames = std::stoi(v);
    else if (k == "--threads") threads = std::stoi(v);
    else if (k == "--samples") samples = std::stoi(v);
    else {
      std::fprintf(stderr, "frame_bench: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  try {
    const DisplayConfig display = loadDisplayConfig(displayPath);
    Scene scene;
    if (!cachePath.empty()) {
      scene = bench::readSceneCache(cachePath);
    } else if (!scenePath.empty()) {
#ifndef CAVERN_NO_GLTF
      Placement placement;
      placement.roomUp = display.up;
      scene = loadGltf(scenePath, placement);
#else
      throw std::runtime_error("this build reads scenes with --cache only");
#endif
    } else {
      scene = makeDefaultScene(display.up);
    }
    if (!writeCachePath.empty()) bench::writeSceneCache(scene, writeCachePath);
    const HeadTrack track = loadHeadTrack(trackPath).withUp(display.up);
    FrameRendererOptions opts;
    opts.threads = threads;
    opts.samples = samples;
    opts.depth = opts.ids = false;
    FrameRenderer renderer(display, scene, opts);
    Frame frame;
    std::vector<double> ms;
    std::vector<raster::Stats> total;
    const double rate = display.viewer.rateHz > 0 ? display.viewer.rateHz : 90.0;
    for (int f = 0; f < frames; ++f) {
      renderer.render(track.poseAt(track.startTime() + f / rate), frame);
      ms.push_back(frame.renderMs);
      total.resize(frame.views.size());
      for (size_t i = 0; i < frame.views.size(); ++i) {
        const raster::Stats& s = frame.views[i].stats;
        raster::Stats& t = total[i];
        t.trianglesIn += s.trianglesIn;
        t.trianglesRasterized += s.trianglesRasterized;
        t.trianglesBackfacing += s.trianglesBackfacing;
        t.fragmentsShaded += s.fragmentsShaded;
        t.tilesCovered += s.tilesCovered;
        t.tilesEmpty += s.tilesEmpty;
        t.blocksOccluded += s.blocksOccluded;
        t.nsFrontEnd += s.nsFrontEnd;
        t.nsRaster += s.nsRaster;
        t.nsResolve += s.nsResolve;
      }
    }
    std::printf("%s, %s, %d frames, %d threads, %d samples\n", display.name.c_str(), scene.source.c_str(), frames,
                threads, samples);
    std::printf("%-12s %10s %10s %10s %10s %9s %9s %9s %9s %9s\n", "view", "tris_in", "raster", "backface",
                "fragments", "tiles", "front_ms", "raster_ms", "resolve_ms", "occluded");
    double sumF = 0, sumR = 0, sumV = 0;
    for (size_t i = 0; i < total.size(); ++i) {
      const raster::Stats& t = total[i];
      const double n = frames;
      const std::string name = display.walls[frame.views[i].wall].name + "/" + std::string(eyeName(frame.views[i].eye));
      std::printf("%-12s %10.0f %10.0f %10.0f %10.0f %9.1f %9.3f %9.3f %9.3f %9.0f\n", name.c_str(), t.trianglesIn / n,
                  t.trianglesRasterized / n, t.trianglesBackfacing / n, t.fragmentsShaded / n, t.tilesCovered / n,
                  t.nsFrontEnd / n * 1e-6, t.nsRaster / n * 1e-6, t.nsResolve / n * 1e-6, t.blocksOccluded / n);
      sumF += t.nsFrontEnd / n * 1e-6;
      sumR += t.nsRaster / n * 1e-6;
      sumV += t.nsResolve / n * 1e-6;
    }
    std::sort(ms.begin(), ms.end());
    auto pct = [&](double p) { return ms[std::min(ms.size() - 1, size_t(p * (ms.size() - 1) + 0.5))]; };
    std::printf("thread time per frame: front end %.3f ms, raster+shade %.3f ms, resolve+clear %.3f ms\n", sumF, sumR, sumV);
    std::printf("frame time: p50 %.3f ms, p99 %.3f ms, min %.3f ms, max %.3f ms\n", pct(0.5), pct(0.99), ms.front(), ms.back());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "frame_bench: %s\n", e.what());
    return 1;
  }
}
