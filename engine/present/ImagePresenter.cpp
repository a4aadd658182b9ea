// Headless presenter: composes each output's window image on the CPU and writes it as PNG.
#include "cavern/present/ImagePresenter.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "cavern/base/Error.h"
#include "cavern/present/ImageWriter.h"

namespace cavern {

namespace {

void writeRgba8Png(const std::filesystem::path& path, const Rgba8Image& image) {
  Rgb8Image rgb;
  rgb.width = image.width;
  rgb.height = image.height;
  rgb.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const uint32_t p = image.pixels[i];
    rgb.rgb[3 * i + 0] = static_cast<uint8_t>(p);
    rgb.rgb[3 * i + 1] = static_cast<uint8_t>(p >> 8);
    rgb.rgb[3 * i + 2] = static_cast<uint8_t>(p >> 16);
  }
  writePng(path, rgb);
}

std::string frameStem(const std::string& output, uint64_t frameNumber) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%06llu", static_cast<unsigned long long>(frameNumber));
  return output + "_" + digits;
}

}  // namespace

ImagePresenter::ImagePresenter(const DisplayConfig& display, ImagePresenterOptions options)
    : mOptions(std::move(options)), mOutputs(resolvedOutputs(display).windows) {
  if (mOptions.packing)
    for (WindowOutput& w : mOutputs) w.packing = *mOptions.packing;
  mLeft.resize(mOutputs.size());
  mRight.resize(mOutputs.size());
  if (!mOptions.directory.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(mOptions.directory, ec);
    if (ec) throw Error("cannot create the image directory " + mOptions.directory.string() + ": " + ec.message());
  }
}

ImagePresenter::~ImagePresenter() = default;

PresentTiming ImagePresenter::present(const Frame& frame, uint64_t frameNumber) {
  const auto t0 = std::chrono::steady_clock::now();
  mLastFiles.clear();
  for (std::size_t i = 0; i < mOutputs.size(); ++i) {
    const WindowOutput& out = mOutputs[i];
    const auto [sx, sy] = out.position.value_or(std::pair<int, int>{0, 0});
    PackingState state{out.packing, out.firstEye, out.swapEyes != mSwapEyes, frameNumber};
    const bool quad = out.packing == StereoPacking::QuadBuffer;
    if (quad) state.packing = StereoPacking::LeftOnly;
    composeOutput(out, state, frame, sx, sy, mCanvas, mLeft[i]);
    if (quad) {
      state.packing = StereoPacking::RightOnly;
      composeOutput(out, state, frame, sx, sy, mCanvas, mRight[i]);
    }
    if (mOptions.directory.empty()) continue;
    const std::string stem = frameStem(out.name, frameNumber);
    if (quad) {
      mLastFiles.push_back(mOptions.directory / (stem + "_left.png"));
      writeRgba8Png(mLastFiles.back(), mLeft[i]);
      mLastFiles.push_back(mOptions.directory / (stem + "_right.png"));
      writeRgba8Png(mLastFiles.back(), mRight[i]);
    } else {
      mLastFiles.push_back(mOptions.directory / (stem + ".png"));
      writeRgba8Png(mLastFiles.back(), mLeft[i]);
    }
  }
  PresentTiming t;
  t.presentMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

std::string ImagePresenter::describe() const {
  std::string s = "images";
  s += mOptions.directory.empty() ? " (in memory)" : " in " + mOptions.directory.string();
  s += ":";
  for (const WindowOutput& w : mOutputs)
    s += " " + w.name + " " + std::to_string(w.width) + "x" + std::to_string(w.height) + " " +
         std::string(packingName(w.packing)) + ";";
  return s;
}

std::string ImagePresenter::setPacking(StereoPacking packing, int output) {
  std::string lines;
  for (std::size_t i = 0; i < mOutputs.size(); ++i) {
    if (output >= 0 && static_cast<std::size_t>(output) != i) continue;
    mOutputs[i].packing = packing;
    lines += mOutputs[i].name + ": " + std::string(packingName(packing)) + "\n";
  }
  return lines;
}

void ImagePresenter::setSwapEyes(bool swap) { mSwapEyes = swap; }

const Rgba8Image& ImagePresenter::image(int i, Eye buffer) const {
  return buffer == Eye::Right && mOutputs.at(i).packing == StereoPacking::QuadBuffer ? mRight.at(i) : mLeft.at(i);
}

}  // namespace cavern
