// Writes a live run's figures: frames.csv, summary.json and frame_times.png.
#include "cavern/app/RunReport.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include "cavern/base/Error.h"
#include "cavern/base/Format.h"
#include "cavern/base/Json.h"
#include "cavern/base/Percentile.h"
#include "cavern/frame/FrameTimePlot.h"
#include "cavern/present/ImageWriter.h"

namespace cavern {
namespace {

std::string stats4(const std::vector<double>& v) {
  const double maxV = v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  return "{\"p50\": " + jsonNumber(percentile(v, 50)) + ", \"p95\": " + jsonNumber(percentile(v, 95)) +
         ", \"p99\": " + jsonNumber(percentile(v, 99)) + ", \"max\": " + jsonNumber(maxV) + "}";
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

void writeRunReport(const std::filesystem::path& out, const DisplayConfig& display, const Scene& scene,
                    const FrameScheduler& scheduler, const RunReportInfo& info) {
  const std::vector<Eye> eyes = display.viewer.eyes.eyes();
  // frames.csv
  const std::vector<FrameRecord>& recs = scheduler.records();
  const double t0 = recs.empty() ? 0.0 : recs.front().displayTime;
  std::ofstream csv(out / "frames.csv");
  if (!csv) throw Error("cannot write " + (out / "frames.csv").string());
  csv << "frame,display_s,interval_ms,pose,pose_age_ms,prediction_ms";
  for (const WallConfig& w : display.walls)
    for (Eye e : eyes) csv << "," << w.output << "_" << eyeName(e) << "_ms";
  csv << ",render_ms,present_ms,total_ms,missed,vsyncs_dropped,reused,level,samples,scale,views_rasterized,"
         "views_cleared,views_copied";
  const bool cluster = info.clusterLog && info.clusterNode;
  if (cluster) ClusterStatsLog::csvHeader(csv, info.clusterNode->size());
  csv << "\n";
  std::vector<double> totalMs, renderMs, presentMs, ageMs;
  for (const FrameRecord& r : recs) {
    csv << r.index << "," << formatFixed(r.displayTime - t0, 6) << "," << formatFixed(r.intervalMs, 4) << ","
        << poseStatusName(r.pose) << "," << formatFixed(r.poseAgeMs, 4) << "," << formatFixed(r.predictionMs, 4);
    for (double v : r.viewMs) csv << "," << formatFixed(v, 4);
    csv << "," << formatFixed(r.renderMs, 4) << "," << formatFixed(r.presentMs, 4) << "," << formatFixed(r.totalMs, 4)
        << "," << (r.missed ? 1 : 0) << "," << r.vsyncsDropped << "," << (r.reused ? 1 : 0) << "," << r.level << ","
        << r.samples << "," << jsonNumber(r.scale) << "," << r.viewsRasterized << "," << r.viewsCleared << ","
        << r.viewsCopied;
    const std::size_t i = static_cast<std::size_t>(&r - recs.data());
    if (cluster && i < info.clusterLog->frames()) info.clusterLog->csvCells(csv, i);
    csv << "\n";
    totalMs.push_back(r.totalMs);
    if (!r.reused) renderMs.push_back(r.renderMs);
    presentMs.push_back(r.presentMs);
    ageMs.push_back(r.poseAgeMs);
  }
  csv.close();

  // frame_times.png
  const double budgetMs = 1000.0 / info.rateHz;
  char title[200];
  std::snprintf(title, sizeof title, "%s  %s  %zu FRAMES AT %g HZ", upper(info.title).c_str(), display.name.c_str(), recs.size(), info.rateHz);
  writeColourPng(out / "frame_times.png", plotFrameTimes(totalMs, budgetMs, title));

  // summary.json
  const FrameLoopStats& st = scheduler.stats();
  const DegradationController& dg = scheduler.degradation();
  const size_t n = recs.size();
  std::ofstream js(out / "summary.json");
  js << "{\n  \"frames\": " << n << ",\n  \"walls\": " << display.walls.size() << ",\n  \"eyes\": " << eyes.size()
     << ",\n  \"rate_hz\": " << jsonNumber(info.rateHz) << ",\n  \"budget_ms\": " << jsonNumber(budgetMs)
     << ",\n  \"wall_seconds\": " << jsonNumber(info.wallSeconds) << ",\n  \"frame_ms\": " << stats4(totalMs)
     << ",\n  \"render_ms\": " << stats4(renderMs) << ",\n  \"present_ms\": " << stats4(presentMs)
     << ",\n  \"pose_age_ms\": " << stats4(ageMs) << ",\n  \"frames_missed\": " << st.missed
     << ",\n  \"share_missed\": " << jsonNumber(n ? double(st.missed) / double(n) : 0.0)
     << ",\n  \"vsyncs_dropped\": " << st.vsyncsDropped << ",\n  \"frames_reused\": " << st.reused
     << ",\n  \"poses\": {\"fresh\": " << st.posesHeld[0] << ", \"held_missing\": " << st.posesHeld[1]
     << ", \"held_invalid\": " << st.posesHeld[2] << ", \"held_stale\": " << st.posesHeld[3] << "}"
     << ",\n  \"views\": {\"rasterized\": " << st.viewsRasterized << ", \"cleared_empty\": " << st.viewsCleared
     << ", \"copied_identical\": " << st.viewsCopied << "}"
     << ",\n  \"degradation\": {\"enabled\": " << (info.degradationEnabled ? "true" : "false")
     << ", \"steps_down\": " << dg.stats().stepsDown << ", \"steps_up\": " << dg.stats().stepsUp << ", \"levels\": [";
  uint64_t degradedFrames = 0;
  double degradedSeconds = 0.0;
  for (size_t i = 0; i < dg.levels().size(); ++i) {
    const QualityLevel& q = dg.levels()[i];
    js << (i ? ", " : "") << "{\"samples\": " << q.samples << ", \"scale\": " << jsonNumber(q.scale)
       << ", \"what\": " << jsonQuote(describeLevel(q, dg.levels()[0])) << ", \"frames\": " << dg.stats().framesAtLevel[i]
       << ", \"seconds\": " << jsonNumber(dg.stats().secondsAtLevel[i]) << "}";
    if (i > 0) {
      degradedFrames += dg.stats().framesAtLevel[i];
      degradedSeconds += dg.stats().secondsAtLevel[i];
    }
  }
  js << "], \"frames_degraded\": " << degradedFrames << ", \"seconds_degraded\": " << jsonNumber(degradedSeconds)
     << "},\n  \"threads\": " << info.threads << ",\n  \"samples\": " << info.samples
     << ",\n  \"presenter\": " << jsonQuote(info.presenter) << ",\n  \"pose_source\": " << jsonQuote(info.poseSource)
     << ",\n  \"display\": " << jsonQuote(display.file) << ",\n  \"scene\": " << jsonQuote(scene.source);
  if (cluster) {
    js << ",\n  ";
    info.clusterLog->writeJson(js, *info.clusterNode);
  }
  js << "\n}\n";
  js.close();

  std::printf("%zu frames at %g Hz in %.2f s: frame time p50 %.2f ms, p99 %.2f ms; %llu missed the %.2f ms budget, "
              "%llu re-presented unchanged\n",
              n, info.rateHz, info.wallSeconds, percentile(totalMs, 50), percentile(totalMs, 99),
              static_cast<unsigned long long>(st.missed), budgetMs, static_cast<unsigned long long>(st.reused));
  std::printf("pose age p50 %.2f ms; poses held: %llu missing, %llu invalid, %llu stale; degraded %llu frames\n",
              percentile(ageMs, 50), static_cast<unsigned long long>(st.posesHeld[1]),
              static_cast<unsigned long long>(st.posesHeld[2]), static_cast<unsigned long long>(st.posesHeld[3]),
              static_cast<unsigned long long>(degradedFrames));
  std::printf("wrote frames.csv, summary.json, frame_times.png to %s\n", out.string().c_str());
}

}  // namespace cavern
