#include <GL/osmesa.h>
#include <furrow/sim/model.h>
#include <furrow/sim/render.h>
#include <png.h>

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace furrow::sim {

// ---------------------------------------------------------------- PNG files (libpng)

namespace {

// Measured on 8 frames of a harvesting episode at 320 x 240 (the scrubber frames), KB per frame
// and ms to encode one (zlib 1.2.13):
//   level 1, no filter        35.1 KB   1.9 ms
//   level 1, Sub / Paeth      40.8 / 43.2 KB   2.5 / 3.1 ms
//   level 3, no filter        31.8 KB   3.1 ms
//   level 4, no filter        30.9 KB   3.3 ms   <- chosen (kPngLevel)
//   level 6, all filters      37.8 KB   8.2 ms   (libpng's default)
//   level 9, all filters      36.8 KB  48.3 ms
//   (level 1, Sub, Z_RLE: 57 KB)
// The scenes' random soil texture is noise that no row filter predicts: filters only add bytes.
// At 640 x 480 the same holds (level 1: 77 KB without a filter, 83 KB with Sub, level 6 with all
// filters 66.5 KB at 14x the time).
constexpr int kPngFilter = PNG_FILTER_NONE;
constexpr int kPngStrategy = Z_DEFAULT_STRATEGY;

struct PngWriter {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::FILE* file = nullptr;
  char message[256] = {};
  ~PngWriter() {
    if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
    if (file) std::fclose(file);
  }
};

void png_error_handler(png_structp png, png_const_charp message) {
  auto* w = static_cast<PngWriter*>(png_get_error_ptr(png));
  std::snprintf(w->message, sizeof w->message, "%s", message);
  png_longjmp(png, 1);
}
void png_warning_handler(png_structp, png_const_charp) {}

/// libpng's calls, under its setjmp (no C++ object lives in this frame).
bool encode_png(PngWriter& w, const RgbImage& image) {
  if (setjmp(png_jmpbuf(w.png))) return false;
  png_init_io(w.png, w.file);
  png_set_IHDR(w.png, w.info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(w.png, kPngLevel);
  png_set_compression_strategy(w.png, kPngStrategy);
  png_set_filter(w.png, PNG_FILTER_TYPE_BASE, kPngFilter);
  png_write_info(w.png, w.info);
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y) {
    png_write_row(w.png, const_cast<png_bytep>(image.pixels.data() + static_cast<std::size_t>(y) * row));
  }
  png_write_end(w.png, nullptr);
  return true;
}

}  // namespace

void write_png(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw furrow::Error(path + ": cannot write PNG: image is " + std::to_string(image.width) +
                        " x " + std::to_string(image.height) + " with " +
                        std::to_string(image.pixels.size()) + " bytes, expected w*h*3");
  }
  PngWriter w;
  w.file = std::fopen(path.c_str(), "wb");
  if (!w.file) throw furrow::Error(path + ": cannot write PNG: " + std::strerror(errno));
  w.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &w, png_error_handler, png_warning_handler);
  if (w.png) w.info = png_create_info_struct(w.png);
  if (!w.png || !w.info) throw furrow::Error(path + ": cannot write PNG: out of memory");
  if (!encode_png(w, image)) throw furrow::Error(path + ": cannot write PNG: " + w.message);
  const int closed = std::fclose(w.file);
  w.file = nullptr;
  if (closed != 0) throw furrow::Error(path + ": cannot write PNG: " + std::strerror(errno));
}

RgbImage half_size(const RgbImage& image) {
  RgbImage out;
  out.width = std::max(1, image.width / 2);
  out.height = std::max(1, image.height / 2);
  out.pixels.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  const auto at = [&](int x, int y, int c) {
    x = std::min(x, image.width - 1);
    y = std::min(y, image.height - 1);
    return static_cast<int>(image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 3 + c]);
  };
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      for (int c = 0; c < 3; ++c) {
        const int sum = at(2 * x, 2 * y, c) + at(2 * x + 1, 2 * y, c) + at(2 * x, 2 * y + 1, c) + at(2 * x + 1, 2 * y + 1, c);
        out.pixels[(static_cast<std::size_t>(y) * out.width + x) * 3 + c] = static_cast<std::uint8_t>((sum + 2) / 4);
      }
    }
  }
  return out;
}

// ---------------------------------------------------------------- cameras

CameraView CameraView::free(const std::array<double, 3>& lookat, double distance, double azimuth, double elevation) {
  CameraView v;
  v.lookat = lookat;
  v.distance = distance;
  v.azimuth = azimuth;
  v.elevation = elevation;
  return v;
}

std::string CameraView::label() const {
  if (!is_free()) return name;
  char buf[160];
  std::snprintf(buf, sizeof buf, "free az %.0f el %.0f d %.2f at (%.2f, %.2f, %.2f)", azimuth, elevation, distance,
                lookat[0], lookat[1], lookat[2]);
  return buf;
}

std::array<double, 3> camera_position(const ModelPtr& model, const mjData* d, const CameraView& view) {
  if (!view.is_free()) {
    const int id = camera_id(model, view.name);
    return {d->cam_xpos[3 * id], d->cam_xpos[3 * id + 1], d->cam_xpos[3 * id + 2]};
  }
  const double az = view.azimuth * mjPI / 180.0, el = view.elevation * mjPI / 180.0;
  const double forward[3] = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  return {view.lookat[0] - view.distance * forward[0], view.lookat[1] - view.distance * forward[1],
          view.lookat[2] - view.distance * forward[2]};
}

RgbImage read_png(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw furrow::Error(path + ": cannot read PNG: " + png.message);
  }
  png.format = PNG_FORMAT_RGB;
  RgbImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.pixels.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
    png_image_free(&png);
    throw furrow::Error(path + ": cannot decode PNG: " + png.message);
  }
  return image;
}

// ---------------------------------------------------------------- OSMesa renderer

RenderQuality parse_render_quality(const std::string& name) {
  if (name == "fast") return RenderQuality::kFast;
  if (name == "quality") return RenderQuality::kQuality;
  throw furrow::Error("render quality '" + name + "': expected fast or quality");
}

std::string to_string(RenderQuality quality) {
  return quality == RenderQuality::kQuality ? "quality" : "fast";
}

namespace {

constexpr int kQualitySamples = 4;  // MSAA samples of the quality preset
// shadow map side [px]: the scenes ask for 2048, whose depth pass per light costs software GL
// 4x the pixels of 1024 (and 27x those of a 640 x 480 image) for edges a 640 x 480 frame
// cannot show
constexpr int kQualityShadowSize = 1024;

// Debian 12's OSMesa (Mesa 22.3, llvmpipe) signals a frame's fence from its rasterizer threads
// while the thread that waited on it may already have freed it: ThreadSanitizer reports the race
// in libOSMesa, with one drawing thread as with two (LP_NUM_THREADS=2, furrow run --render all
// --jobs 1 and 2). So the thread that draws rasterizes its frames itself (LP_NUM_THREADS=0,
// unless it is set), set in static initialisation: before main starts any thread or Mesa reads
// it. A suite rendered on 2 threads then takes about 1.25x as long as with llvmpipe's threads
// (README, Rendering). The programs furrow starts do not inherit it (variables_set_for_rendering).
const bool kSetOneRasterizerThread = std::getenv("LP_NUM_THREADS") == nullptr && ::setenv("LP_NUM_THREADS", "0", 1) == 0;

// MuJoCo loads its GL entry points (GLAD) in the first mjr_makeContext of the process, and
// Mesa's context creation is not documented as reentrant: creating and destroying contexts is
// serialised. So is drawing: two threads drawing at once, each on its own context, crash in
// libOSMesa inside mjr_overlay's text (under ThreadSanitizer at the first frames of
// `furrow run --render sample --jobs 2`, with LP_NUM_THREADS=0 as well; with --jobs 1 it renders
// on). The episodes' simulation between frames still runs in parallel.
std::mutex& gl_mutex() {
  static std::mutex m;
  return m;
}

void check_gl_enabled() {
  const char* env = std::getenv("FURROW_GL");
  if (env && (std::string(env) == "none" || std::string(env) == "disable")) {
    throw furrow::Error(std::string("offscreen rendering unavailable: FURROW_GL=") + env +
                        " switches rendering off");
  }
}

void flip_rows(const std::vector<unsigned char>& bottom_up, RgbImage& image) {
  image.pixels.resize(bottom_up.size());
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(image.pixels.data() + static_cast<std::size_t>(y) * row,
                bottom_up.data() + static_cast<std::size_t>(image.height - 1 - y) * row, row);
  }
}

}  // namespace

std::vector<std::string> variables_set_for_rendering() {
  if (kSetOneRasterizerThread) return {"LP_NUM_THREADS"};
  return {};
}

struct OffscreenRenderer::Impl {
  const ModelPtr& model;
  int width;
  int height;
  RenderQuality quality;
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> gl_buffer;  // OSMesa's colour buffer (RGBA), unused by mjr
  std::vector<unsigned char> bottom_up;  // mjr_readPixels scratch
  mjvScene scene;
  mjvOption option;
  mjrContext context;
  bool context_made = false;

  Impl(const ModelPtr& m, int w, int h, RenderQuality q) : model(m), width(w), height(h), quality(q) {
    mjv_defaultScene(&scene);
    mjv_defaultOption(&option);
    mjr_defaultContext(&context);
  }
  ~Impl() {
    std::lock_guard<std::mutex> lock(gl_mutex());
    if (context_made) {
      OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, buffer_width(), buffer_height());
      mjr_freeContext(&context);
    }
    mjv_freeScene(&scene);
    if (gl) {
      if (OSMesaGetCurrentContext() == gl) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
      OSMesaDestroyContext(gl);
    }
  }
  int buffer_width() const { return model->vis.global.offwidth; }
  int buffer_height() const { return model->vis.global.offheight; }
  void make_current() {
    if (!OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, buffer_width(),
                           buffer_height())) {
      throw furrow::Error(model_source(model) + ": OSMesaMakeCurrent failed");
    }
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
  }
  void check_viewport(int w, int h) const {
    if (w < 1 || h < 1 || w > width || h > height) {
      throw furrow::Error(model_source(model) + ": viewport " + std::to_string(w) + " x " +
                          std::to_string(h) + " outside 1 x 1 .. " + std::to_string(width) + " x " +
                          std::to_string(height) + " (the renderer's size)");
    }
  }
  void draw_text(const OverlayText& t, const mjrRect& viewport) {
    const auto put = [&](int grid, const std::string& a, const std::string& b) {
      if (!a.empty() || !b.empty()) {
        mjr_overlay(mjFONT_NORMAL, grid, viewport, a.c_str(), b.empty() ? nullptr : b.c_str(), &context);
      }
    };
    put(mjGRID_TOPLEFT, t.top_left, t.top_left2);
    put(mjGRID_TOPRIGHT, t.top_right, t.top_right2);
    put(mjGRID_BOTTOMLEFT, t.bottom_left, t.bottom_left2);
    put(mjGRID_BOTTOMRIGHT, t.bottom_right, t.bottom_right2);
  }
  RgbImage read(const mjrRect& viewport) {
    RgbImage image;
    image.width = viewport.width;
    image.height = viewport.height;
    bottom_up.resize(static_cast<std::size_t>(image.width) * image.height * 3);
    // mjr_readPixels is bottom-up (OpenGL), images are top-down
    mjr_readPixels(bottom_up.data(), nullptr, viewport, &context);
    flip_rows(bottom_up, image);
    return image;
  }
};

OffscreenRenderer::OffscreenRenderer(const ModelPtr& model, int width, int height, RenderQuality quality)
    : impl_(std::make_unique<Impl>(model, width, height, quality)) {
  install_mujoco_handlers();
  const int max_w = model->vis.global.offwidth;
  const int max_h = model->vis.global.offheight;
  if (width < 1 || height < 1 || width > max_w || height > max_h) {
    throw furrow::Error(model_source(model) + ": render size " + std::to_string(width) + " x " +
                        std::to_string(height) + " outside 1 x 1 .. " + std::to_string(max_w) +
                        " x " + std::to_string(max_h) + " (<visual><global offwidth offheight>)");
  }
  check_gl_enabled();

  std::lock_guard<std::mutex> lock(gl_mutex());
  // software GL context: RGBA, 24-bit depth, 8-bit stencil, 8-bit accumulation
  impl_->gl = OSMesaCreateContextExt(GL_RGBA, 24, 8, 8, nullptr);
  if (!impl_->gl) {
    throw furrow::Error(model_source(model) +
                        ": offscreen rendering unavailable: OSMesaCreateContextExt failed (libosmesa6)");
  }
  impl_->gl_buffer.resize(static_cast<std::size_t>(max_w) * max_h * 4);
  if (!OSMesaMakeCurrent(impl_->gl, impl_->gl_buffer.data(), GL_UNSIGNED_BYTE, max_w, max_h)) {
    throw furrow::Error(model_source(model) + ": offscreen rendering unavailable: OSMesaMakeCurrent failed");
  }

  // MuJoCo rendering context (multisampling from a private copy of the model) and scene
  mjv_makeScene(model.get(), &impl_->scene, kMaxGeoms);
  impl_->scene.flags[mjRND_SHADOW] = quality == RenderQuality::kQuality;
  impl_->scene.flags[mjRND_REFLECTION] = quality == RenderQuality::kQuality;
  ModelPtr copy(mj_copyModel(nullptr, model.get()), ModelDeleter{model_source(model)});
  if (!copy) throw furrow::Error(model_source(model) + ": cannot copy the model for rendering");
  copy->vis.quality.offsamples = quality == RenderQuality::kQuality ? kQualitySamples : 0;
  copy->vis.quality.shadowsize = std::min(copy->vis.quality.shadowsize, kQualityShadowSize);
  const int font_scale = mjFONTSCALE_100;
  mjr_makeContext(copy.get(), &impl_->context, font_scale);
  impl_->context_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  if (impl_->context.currentBuffer != mjFB_OFFSCREEN) {
    throw furrow::Error(model_source(model) + ": offscreen rendering unavailable: no offscreen framebuffer");
  }
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  gl_renderer_ = renderer ? renderer : "";
}

OffscreenRenderer::~OffscreenRenderer() = default;

int OffscreenRenderer::width() const { return impl_->width; }
int OffscreenRenderer::height() const { return impl_->height; }
RenderQuality OffscreenRenderer::quality() const { return impl_->quality; }
int OffscreenRenderer::text_line_height() const { return impl_->context.charHeight; }
int OffscreenRenderer::text_char_width() const {
  int sum = 0;
  for (int c = 'a'; c <= 'z'; ++c) sum += impl_->context.charWidth[c];
  return std::max(1, sum / 26);
}

RgbImage OffscreenRenderer::render(const mjData* d, const CameraView& camera, const Overlay& overlay) {
  return render(d, camera, overlay, impl_->width, impl_->height);
}

RgbImage OffscreenRenderer::render(const mjData* d, const CameraView& camera, const Overlay& overlay,
                                   int w, int h) {
  impl_->check_viewport(w, h);
  const mjModel* m = impl_->model.get();
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  if (camera.is_free()) {
    cam.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) cam.lookat[i] = camera.lookat[static_cast<std::size_t>(i)];
    cam.distance = camera.distance;
    cam.azimuth = camera.azimuth;
    cam.elevation = camera.elevation;
  } else {
    cam.type = mjCAMERA_FIXED;
    cam.fixedcamid = camera_id(impl_->model, camera.name);
  }

  std::lock_guard<std::mutex> lock(gl_mutex());
  impl_->make_current();
  mjvScene& scn = impl_->scene;
  mjv_updateScene(m, const_cast<mjData*>(d), &impl_->option, nullptr, &cam, mjCAT_ALL, &scn);
  for (const OverlayGeom& g : overlay.geoms) {
    if (scn.ngeom >= scn.maxgeom) break;
    mjvGeom* geom = scn.geoms + scn.ngeom;
    const mjtNum size[3] = {g.radius, g.radius, g.radius};
    const mjtNum pos[3] = {g.a[0], g.a[1], g.a[2]};
    mjv_initGeom(geom, mjGEOM_SPHERE, size, pos, nullptr, g.rgba.data());
    if (g.shape == OverlayGeom::Shape::kSegment) {
      mjv_makeConnector(geom, mjGEOM_CAPSULE, g.radius, g.a[0], g.a[1], g.a[2], g.b[0], g.b[1], g.b[2]);
    } else if (g.shape == OverlayGeom::Shape::kLine) {
      mjv_makeConnector(geom, mjGEOM_LINE, g.radius, g.a[0], g.a[1], g.a[2], g.b[0], g.b[1], g.b[2]);
    }
    geom->category = mjCAT_DECOR;
    geom->objtype = mjOBJ_UNKNOWN;
    geom->objid = -1;
    geom->emission = 0.3f;
    geom->specular = 0.2f;
    ++scn.ngeom;
  }
  const mjrRect viewport = {0, 0, w, h};
  mjr_render(viewport, &scn, &impl_->context);
  impl_->draw_text(overlay.text, viewport);
  return impl_->read(viewport);
}

RgbImage OffscreenRenderer::render_text(const OverlayText& text, int w, int h) {
  impl_->check_viewport(w, h);
  std::lock_guard<std::mutex> lock(gl_mutex());
  impl_->make_current();
  const mjrRect viewport = {0, 0, w, h};
  mjr_rectangle(viewport, 0.12f, 0.12f, 0.14f, 1.0f);
  impl_->draw_text(text, viewport);
  return impl_->read(viewport);
}

std::string probe_gl_renderer() {
  check_gl_enabled();
  std::lock_guard<std::mutex> lock(gl_mutex());
  OSMesaContext gl = OSMesaCreateContextExt(GL_RGBA, 24, 8, 8, nullptr);
  if (!gl) throw furrow::Error("offscreen rendering unavailable: OSMesaCreateContextExt failed (libosmesa6)");
  std::vector<unsigned char> buffer(16 * 16 * 4);
  std::string name;
  if (OSMesaMakeCurrent(gl, buffer.data(), GL_UNSIGNED_BYTE, 16, 16)) {
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    name = r ? r : "";
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  }
  OSMesaDestroyContext(gl);
  if (name.empty()) throw furrow::Error("offscreen rendering unavailable: OSMesaMakeCurrent failed");
  return name;
}

void render_scene_png(const std::string& scene_xml, const std::string& camera,
                      const std::string& out_png, int width, int height) {
  ModelPtr model = load_model(scene_xml);
  DataPtr data = make_data(model);
  if (mj_name2id(model.get(), mjOBJ_KEY, "home") >= 0) reset_to_keyframe(model, data.get(), "home");
  OffscreenRenderer renderer(model, width, height);
  write_png(out_png, renderer.render(data.get(), camera));
}

}  // namespace furrow::sim
