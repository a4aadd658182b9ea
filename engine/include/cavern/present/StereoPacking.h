// Stereo packing as pure CPU functions: two eye images of a wall into one output rectangle, and a
// whole output (walls, packing, flip, rotation) into the image its window shows.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "cavern/display/OutputConfig.h"
#include "cavern/frame/FrameRenderer.h"

namespace cavern {

// An RGBA8 image in memory: sRGB-encoded, R in the low byte, row 0 = top (as raster::Target::colour).
struct Rgba8Image {
  int width = 0, height = 0;
  std::vector<uint32_t> pixels;  // width * height

  void resize(int w, int h) { width = w; height = h; pixels.assign(static_cast<std::size_t>(w) * h, 0u); }
  uint32_t at(int x, int y) const noexcept { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

// A read-only view of one eye's image (a raster::Target's colour, or an Rgba8Image).
struct Rgba8View {
  const uint32_t* pixels = nullptr;  // width * height, row 0 = top; nullptr: black
  int width = 0, height = 0;
};

// Which screen row and column a canvas pixel (x, y) lands on, modulo 2: flips and rotations make
// screen rows and columns affine in (x, y) with coefficients 0 or +-1, so the parity is
// (x * xCoef + y * yCoef + offset) & 1 (negative coefficients have the parity of their magnitude).
struct ScreenParity {
  int rowX = 0, rowY = 1, rowOffset = 0;  // screen row    = rowX * x + rowY * y + rowOffset (mod 2)
  int colX = 1, colY = 0, colOffset = 0;  // screen column = colX * x + colY * y + colOffset (mod 2)

  int rowParity(int x, int y) const noexcept { return (rowX * x + rowY * y + rowOffset) & 1; }
  int colParity(int x, int y) const noexcept { return (colX * x + colY * y + colOffset) & 1; }
};

// The run-time state a packing reads besides the images.
struct PackingState {
  StereoPacking packing = StereoPacking::Mono;
  Eye firstEye = Eye::Left;   // eye on even screen rows / columns / checker squares / frames
  bool swapEyes = false;      // exchange left and right before packing
  uint64_t frameNumber = 0;   // frame_sequential: even frames show firstEye
};

// Packs one wall's eyes into the rectangle (x0, y0, width, height) of `canvas` (which it must fit
// in). Each eye is resampled to its part of the rectangle by nearest pixel: source column
// floor((x + 0.5) * eyeWidth / partWidth), likewise rows. Mono and LeftOnly show `left` as given
// (composeOutput passes the wall's mono view as `left` for Mono where the frame has one; Mono
// ignores swapEyes). QuadBuffer packs as LeftOnly here (the presenter packs each back buffer with
// LeftOnly and RightOnly). Interleaved packings choose the eye per pixel from the screen parity:
// firstEye on even rows (row_interleaved), even columns (column_interleaved), even row + column
// (checkerboard); each eye keeps its own pixel there. Anaglyph red-cyan takes red from the left
// eye, green and blue from the right (byte for byte: channel selection commutes with the sRGB
// encoding). Anaglyph Dubois decodes sRGB, applies the least-squares red-cyan matrices in linear
// light, clamps to [0, 1] and re-encodes (rounded to nearest). Alpha is set to 255.
void packWall(const PackingState& state, const Rgba8View& left, const Rgba8View& right, Rgba8Image& canvas,
              int x0, int y0, int width, int height, const ScreenParity& parity);

// sRGB-encoded byte of a linear value in [0, 1] (rounded to nearest) and the decoded value.
uint8_t packingEncodeSrgb8(double linear) noexcept;
double packingDecodeSrgb8(uint8_t encoded) noexcept;

// The least-squares red-cyan anaglyph matrices (rows: output R, G, B; columns: input R, G, B;
// linear RGB), as published by E. Dubois, "Conversion of a Stereo Pair to Anaglyph with the
// Least-Squares Projection Method" (March 2009, site.uottawa.ca/~edubois/anaglyph/), the method of
// his "A projection method to generate anaglyph stereo images" (ICASSP 2001): the projection onto
// the colours red-cyan glasses pass, fitted to typical display primaries and filter spectra.
extern const double DUBOIS_RED_CYAN_LEFT[3][3];
extern const double DUBOIS_RED_CYAN_RIGHT[3][3];

// Window pixel (column, row) where canvas pixel (x, y) of `out` lands after its flips and rotation.
std::pair<int, int> windowFromCanvas(const WindowOutput& out, int x, int y) noexcept;

// The parity mapping of `out`'s canvas for a window whose top-left is at (screenX, screenY).
ScreenParity screenParity(const WindowOutput& out, int screenX, int screenY) noexcept;

// The eyes of one wall in a frame: left = the Left view (or Mono), right = the Right view (or the
// left one). A wall the frame lacks gives empty (black) views.
struct WallEyes {
  Rgba8View left, right, mono;
};
WallEyes wallEyes(const Frame& frame, int wall) noexcept;

// The image `out`'s window shows for `frame` under `packing` (the window's run-time packing;
// QuadBuffer is not accepted: pass LeftOnly and RightOnly per back buffer), its top-left at
// (screenX, screenY) on the screen. `canvas` is scratch (reused between calls). `window` becomes
// out.width x out.height; pixels outside every viewport are black.
void composeOutput(const WindowOutput& out, const PackingState& state, const Frame& frame, int screenX, int screenY,
                   Rgba8Image& canvas, Rgba8Image& window);

}  // namespace cavern
