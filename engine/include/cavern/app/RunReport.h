// The figures of a live run written to its output folder: frames.csv, summary.json, frame_times.png.
#pragma once

#include <filesystem>
#include <string>

#include "cavern/cluster/ClusterStatsLog.h"
#include "cavern/frame/FrameScheduler.h"

namespace cavern {

struct RunReportInfo {
  std::string title = "cavern run";
  double rateHz = 90.0;
  double wallSeconds = 0.0;
  int threads = 0;
  int samples = 1;
  bool degradationEnabled = true;
  std::string presenter, poseSource;
  // A cluster run (rank 0): every rank's figures, added as per-rank columns of frames.csv and
  // the "cluster" object of summary.json (the display given is what rank 0 rendered).
  const ClusterStatsLog* clusterLog = nullptr;
  const ClusterNode* clusterNode = nullptr;
};

// frames.csv: per frame display time, pose status and age, prediction, render ms per wall and
// eye, render / present / total ms, missed, dropped vsyncs, reuse, quality level, samples, scale,
// views rasterized / cleared / copied. summary.json: p50/p95/p99/max of frame, render, present
// and pose age; misses, reuse, pose holds, skipped views, degradation (frames and seconds at
// each level); a cluster run adds every rank's figures. frame_times.png: frame time against the budget line, and their histogram.
// Prints the headline figures to stdout. Throws Error when a file cannot be written.
void writeRunReport(const std::filesystem::path& out, const DisplayConfig& display, const Scene& scene,
                    const FrameScheduler& scheduler, const RunReportInfo& info);

}  // namespace cavern
