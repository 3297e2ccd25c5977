#pragma once
/// \file render.h
/// Offscreen rendering with OSMesa (software GL, no display) and PNG files.
///
/// One OffscreenRenderer owns one OSMesa context and one mjrContext for one model. GL contexts
/// are per thread: create, use and destroy a renderer on the same thread; use one renderer per
/// worker thread (two renderers on two threads share no GL state). The image size is limited
/// by the model's <visual><global offwidth offheight> (640 x 480 for furrow's models).
///
/// Quality presets (RenderQuality):
///   fast     no shadows, no reflections, no multisampling (offsamples = 0)
///   quality  shadows (shadow map at most 1024 px) and reflections, 4x MSAA (offsamples = 4)
/// The multisample count and shadow map size are read by mjr_makeContext from
/// mjModel::vis.quality: the renderer sets them on a private copy of the model made for that
/// call; the shared model is never changed.
///
/// With no usable GL (OSMesa cannot make a context, or FURROW_GL=none in the environment, which
/// tests and users can set to switch rendering off), the constructor throws furrow::Error whose
/// message starts with "offscreen rendering unavailable".

#include <furrow/sim/engine.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace furrow::sim {

/// 8-bit RGB image, rows top to bottom, pixels left to right.
struct RgbImage {
  int width = 0;                     ///< [px]
  int height = 0;                    ///< [px]
  std::vector<std::uint8_t> pixels;  ///< (height x width x 3) row-major, R G B
};

/// Write `image` as an 8-bit RGB PNG. Deterministic: the same image gives the same bytes.
/// Encoding: zlib level kPngLevel, no row filter: measured on the scenes' frames, smaller than
/// libpng's default (level 6, adaptive filters) and 2.5x faster; the numbers are in render.cc.
/// \throws furrow::Error naming `path` on failure.
void write_png(const std::string& path, const RgbImage& image);

/// zlib level of write_png (1 fastest .. 9 smallest).
inline constexpr int kPngLevel = 4;

/// `image` scaled down by 2 in each direction (each pixel the mean of a 2 x 2 block, odd last
/// row/column dropped; at least 1 x 1). Deterministic.
RgbImage half_size(const RgbImage& image);

/// Read a PNG (any colour type) into 8-bit RGB. \throws furrow::Error naming `path`.
RgbImage read_png(const std::string& path);

/// Rendering presets (see the file comment).
enum class RenderQuality { kFast, kQuality };

/// "fast" | "quality". \throws furrow::Error naming the bad value.
RenderQuality parse_render_quality(const std::string& name);
/// "fast" | "quality".
std::string to_string(RenderQuality quality);

/// A decoration drawn into the 3-D scene after the model's own geoms (mjvGeom, category
/// decor): a sphere at `a`, a capsule from `a` to `b`, or a GL line from `a` to `b` (`radius`
/// is then its width in pixels; lines cost a fraction of a capsule in software GL, so long
/// polylines use them). Positions in the world frame (= base_footprint in furrow's scenes) [m].
struct OverlayGeom {
  enum class Shape { kSphere, kSegment, kLine };
  Shape shape = Shape::kSphere;
  std::array<double, 3> a{};          ///< centre (sphere) or first end (segment) [m]
  std::array<double, 3> b{};          ///< second end (segment) [m]
  double radius = 0.01;               ///< [m]; kLine: width [px]
  std::array<float, 4> rgba{1, 0, 0, 1};
};

/// Text drawn over the image with mjr_overlay (each corner: two tab-free columns, lines
/// separated by '\n'; the second column is right of the first). Empty strings draw nothing.
struct OverlayText {
  std::string top_left, top_left2;
  std::string top_right, top_right2;
  std::string bottom_left, bottom_left2;
  std::string bottom_right, bottom_right2;
};

/// What a render draws on top of the simulated state.
struct Overlay {
  std::vector<OverlayGeom> geoms;
  OverlayText text;
};

/// A view of the scene: a fixed camera of the model by name, or a free camera (mjCAMERA_FREE)
/// looking at `lookat` from `distance` at `azimuth` / `elevation` (MuJoCo's convention:
/// degrees; the camera sits at lookat - distance * (cos el cos az, cos el sin az, sin el), so a
/// negative elevation looks down). Converts from a camera name, so render(d, "front") works.
struct CameraView {
  std::string name;                     ///< fixed camera; "" = free camera
  std::array<double, 3> lookat{};       ///< [m] (free)
  double distance = 1.5;                ///< [m] (free)
  double azimuth = 0.0;                 ///< [deg] (free)
  double elevation = -30.0;             ///< [deg] (free)

  CameraView() = default;
  CameraView(std::string camera_name) : name(std::move(camera_name)) {}  // NOLINT: implicit on purpose
  CameraView(const char* camera_name) : name(camera_name) {}              // NOLINT
  static CameraView free(const std::array<double, 3>& lookat, double distance, double azimuth, double elevation);
  bool is_free() const { return name.empty(); }
  /// "front", or "free az 135 el -30 d 1.8 at (0.52, -0.31, 0.74)".
  std::string label() const;
};

/// Where the camera of `view` is in the world [m]: cam_xpos of a fixed camera (d's positions
/// must be computed), or the free camera's position. \throws furrow::Error for an unknown name.
std::array<double, 3> camera_position(const ModelPtr& model, const mjData* d, const CameraView& view);

/// OSMesa + MuJoCo offscreen renderer bound to one model (not owned; must outlive it).
class OffscreenRenderer {
 public:
  /// Most geoms a scene holds: the model's own plus the overlay's (extra ones are dropped).
  static constexpr int kMaxGeoms = 6000;

  /// \param model   the model to render (kept by reference).
  /// \param width   image width [px], 1 .. offwidth of the model.
  /// \param height  image height [px], 1 .. offheight of the model.
  /// \param quality rendering preset.
  /// \throws furrow::Error if the size exceeds the model's offscreen buffer, or if no GL is
  ///   available ("offscreen rendering unavailable: ...").
  OffscreenRenderer(const ModelPtr& model, int width, int height,
                    RenderQuality quality = RenderQuality::kFast);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Render `d` (positions computed: mj_forward or mj_kinematics + mj_camlight) from a named
  /// fixed camera of the model or a free camera, with an optional overlay. The image is width x
  /// height. \throws furrow::Error naming the model file and the camera if there is no such camera.
  RgbImage render(const mjData* d, const CameraView& camera, const Overlay& overlay = {});

  /// Render the same into a smaller viewport (w x h, at most the renderer's size): the text
  /// keeps its size in pixels, so it stays readable on contact-sheet tiles.
  RgbImage render(const mjData* d, const CameraView& camera, const Overlay& overlay, int w, int h);

  /// An image of only text on a dark background (a title strip), w x h at most the renderer's.
  RgbImage render_text(const OverlayText& text, int w, int h);

  int width() const;
  int height() const;
  /// Height of a line of overlay text, and the mean width of a lower-case letter [px].
  int text_line_height() const;
  int text_char_width() const;
  RenderQuality quality() const;

  /// glGetString(GL_RENDERER) of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string gl_renderer() const { return gl_renderer_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string gl_renderer_;
};

/// The environment variables furrow set for its own rendering, in static initialisation, where
/// the user had not set them (LP_NUM_THREADS=0: see sim/src/render.cc). The programs it starts
/// do not inherit them (io::run_process).
std::vector<std::string> variables_set_for_rendering();

/// GL_RENDERER of a throwaway OSMesa context (for manifests), e.g. "llvmpipe (LLVM 15.0.6,
/// 256 bits)". \throws furrow::Error "offscreen rendering unavailable: ..." without GL.
std::string probe_gl_renderer();

/// Load `scene_xml`, reset to its "home" keyframe (qpos0 if it has none), render `camera` and
/// write `out_png`. Smoke test of the whole rendering path.
/// \throws furrow::Error on a bad model, camera or size, or a PNG write failure.
void render_scene_png(const std::string& scene_xml, const std::string& camera,
                      const std::string& out_png, int width, int height);

}  // namespace furrow::sim
