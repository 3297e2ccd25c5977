#pragma once
/// \file render.h
/// Offscreen rendering with OSMesa (software GL, no display) and PNG files.
///
/// One OffscreenRenderer owns one OSMesa context and one mjrContext for one model. GL contexts
/// are per thread: create, use and destroy a renderer on the same thread; use one renderer per
/// worker thread. The image size is limited by the model's <visual><global offwidth
/// offheight> (640 x 480 for furrow's models).

#include <furrow/sim/engine.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace furrow::sim {

/// 8-bit RGB image, rows top to bottom, pixels left to right.
struct RgbImage {
  int width = 0;                     ///< [px]
  int height = 0;                    ///< [px]
  std::vector<std::uint8_t> pixels;  ///< (height x width x 3) row-major, R G B
};

/// Write `image` as an 8-bit RGB PNG. \throws furrow::Error naming `path` on failure.
void write_png(const std::string& path, const RgbImage& image);

/// Read a PNG (any colour type) into 8-bit RGB. \throws furrow::Error naming `path`.
RgbImage read_png(const std::string& path);

/// OSMesa + MuJoCo offscreen renderer bound to one model (not owned; must outlive it).
class OffscreenRenderer {
 public:
  /// \param model   the model to render (kept by reference).
  /// \param width   image width [px], 1 .. offwidth of the model.
  /// \param height  image height [px], 1 .. offheight of the model.
  /// \throws furrow::Error if the size exceeds the model's offscreen buffer, or if OSMesa
  ///   cannot create a context.
  OffscreenRenderer(const ModelPtr& model, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Render `d` from the named fixed camera of the model.
  /// \throws furrow::Error naming the model file and the camera if there is no such camera.
  RgbImage render(const mjData* d, const std::string& camera);

  /// glGetString(GL_RENDERER) of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string gl_renderer() const { return gl_renderer_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string gl_renderer_;
};

/// Load `scene_xml`, reset to its "home" keyframe (qpos0 if it has none), render `camera` and
/// write `out_png`. Smoke test of the whole rendering path.
/// \throws furrow::Error on a bad model, camera or size, or a PNG write failure.
void render_scene_png(const std::string& scene_xml, const std::string& camera,
                      const std::string& out_png, int width, int height);

}  // namespace furrow::sim
