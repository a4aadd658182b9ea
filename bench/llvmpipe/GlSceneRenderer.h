// Draws cavern's per-view draw lists with OpenGL (the llvmpipe side of llvmpipe_compare).
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "cavern/raster/RasterTypes.h"

namespace cavern::bench {

// The same conventions as cavern's rasterizer: reversed-Z with an infinite far plane
// (glClipControl(LOWER_LEFT, ZERO_TO_ONE), depth cleared to 0, GL_GREATER), counter-clockwise
// front faces, clockwise for mirrored draws, no culling for double-sided materials, per-pixel
// Lambert + Blinn-Phong with the view's ambient, directional and point light (engine/raster/
// Shade.cpp's formula), linear shading encoded to sRGB by an SRGB8_ALPHA8 target (8-bit RGBA as
// cavern's, read back as the stored codes). Meshes are uploaded once (one VAO, VBOs and IBO per
// distinct positions + indices arrays and counts) and drawn per DrawItem with per-draw uniforms.
// Textures, alpha modes and shading-model overrides are not reproduced (the bench scenes use none).
// Needs a current GL 4.5 core context; throws std::runtime_error when a shader, a target or a
// GL call fails.
class GlSceneRenderer {
public:
  GlSceneRenderer();
  ~GlSceneRenderer();
  GlSceneRenderer(const GlSceneRenderer&) = delete;
  GlSceneRenderer& operator=(const GlSceneRenderer&) = delete;

  // A framebuffer with SRGB8_ALPHA8 colour and DEPTH_COMPONENT32F depth; returns its index.
  int addTarget(int width, int height);
  // Uploads the meshes of draws not seen yet (call before timing; draw() does it otherwise).
  void upload(std::span<const raster::DrawItem> draws);
  // Binds the target, sets the viewport, clears colour (view.clearColour) and depth (0), sets
  // the view's lights, then issues every draw. Nothing waits for the GPU (llvmpipe) here.
  void drawView(int target, const raster::View& view, std::span<const raster::DrawItem> draws);
  // glFinish: every view issued so far is rendered.
  void finish();
  // Reads colour (packed like cavern: R in the low byte) and depth (n/w, 0 = background) into
  // out, rows flipped so that row 0 is the top (GL's row 0 is the bottom).
  void readBack(int target, raster::Target& out);
  // Deletes every uploaded mesh (meshes are keyed by their array addresses: call this before the
  // arrays of a scene are freed, so a later scene's arrays at the same address upload anew).
  void releaseMeshes();

private:
  struct State;
  std::unique_ptr<State> mState;
};

}  // namespace cavern::bench
