// Presents frames headless: each output's window image composed on the CPU and written as PNG (or
// kept in memory), for replay and tests.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cavern/present/Presenter.h"
#include "cavern/present/StereoPacking.h"

namespace cavern {

struct ImagePresenterOptions {
  std::filesystem::path directory;       // where images go; empty: keep the last frame in memory only
  std::optional<StereoPacking> packing;  // every output's packing (overrides the config)
  // Files are <directory>/<output>_<frame, 6 digits>.png; quad_buffer writes
  // <output>_<frame>_left.png and _right.png (both back buffers).
};

class ImagePresenter final : public Presenter {
public:
  ImagePresenter(const DisplayConfig& display, ImagePresenterOptions options = {});
  ~ImagePresenter() override;

  PresentTiming present(const Frame& frame, uint64_t frameNumber) override;
  std::string describe() const override;
  std::string setPacking(StereoPacking packing, int output = -1) override;
  void setSwapEyes(bool swap) override;

  int outputCount() const noexcept { return static_cast<int>(mOutputs.size()); }
  const WindowOutput& output(int i) const { return mOutputs.at(i); }
  // The last frame's image of output i (Eye::Right: the right buffer of a quad_buffer output).
  const Rgba8Image& image(int i, Eye buffer = Eye::Left) const;
  // The files the last present wrote, in output order.
  const std::vector<std::filesystem::path>& lastFiles() const noexcept { return mLastFiles; }

private:
  ImagePresenterOptions mOptions;
  std::vector<WindowOutput> mOutputs;
  std::vector<Rgba8Image> mLeft, mRight;
  Rgba8Image mCanvas;
  bool mSwapEyes = false;
  std::vector<std::filesystem::path> mLastFiles;
};

}  // namespace cavern
