#include <GL/osmesa.h>
#include <furrow/sim/model.h>
#include <furrow/sim/render.h>
#include <png.h>

#include <cstring>

namespace furrow::sim {

// ---------------------------------------------------------------- PNG files (libpng)

void write_png(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw furrow::Error(path + ": cannot write PNG: image is " + std::to_string(image.width) +
                        " x " + std::to_string(image.height) + " with " +
                        std::to_string(image.pixels.size()) + " bytes, expected w*h*3");
  }
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.pixels.data(), 0, nullptr)) {
    throw furrow::Error(path + ": cannot write PNG: " + png.message);
  }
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

struct OffscreenRenderer::Impl {
  const ModelPtr& model;
  int width;
  int height;
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> gl_buffer;  // OSMesa's colour buffer (RGBA), unused by mjr
  mjvScene scene;
  mjvOption option;
  mjrContext context;
  bool context_made = false;

  Impl(const ModelPtr& m, int w, int h) : model(m), width(w), height(h) {
    mjv_defaultScene(&scene);
    mjv_defaultOption(&option);
    mjr_defaultContext(&context);
  }
  ~Impl() {
    if (context_made) {
      OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, buffer_width(), buffer_height());
      mjr_freeContext(&context);
    }
    mjv_freeScene(&scene);
    if (gl) OSMesaDestroyContext(gl);
  }
  int buffer_width() const { return model->vis.global.offwidth; }
  int buffer_height() const { return model->vis.global.offheight; }
  void make_current() {
    if (!OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, buffer_width(),
                           buffer_height())) {
      throw furrow::Error(model_source(model) + ": OSMesaMakeCurrent failed");
    }
  }
};

OffscreenRenderer::OffscreenRenderer(const ModelPtr& model, int width, int height)
    : impl_(std::make_unique<Impl>(model, width, height)) {
  install_mujoco_handlers();
  const int max_w = model->vis.global.offwidth;
  const int max_h = model->vis.global.offheight;
  if (width < 1 || height < 1 || width > max_w || height > max_h) {
    throw furrow::Error(model_source(model) + ": render size " + std::to_string(width) + " x " +
                        std::to_string(height) + " outside 1 x 1 .. " + std::to_string(max_w) +
                        " x " + std::to_string(max_h) + " (<visual><global offwidth offheight>)");
  }

  // software GL context: RGBA, 24-bit depth, 8-bit stencil, 8-bit accumulation
  impl_->gl = OSMesaCreateContextExt(GL_RGBA, 24, 8, 8, nullptr);
  if (!impl_->gl) throw furrow::Error(model_source(model) + ": OSMesaCreateContextExt failed");
  impl_->gl_buffer.resize(static_cast<std::size_t>(max_w) * max_h * 4);
  impl_->make_current();

  // MuJoCo rendering context and scene
  mjv_makeScene(model.get(), &impl_->scene, 2000);
  mjr_makeContext(model.get(), &impl_->context, mjFONTSCALE_100);
  impl_->context_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  if (impl_->context.currentBuffer != mjFB_OFFSCREEN) {
    throw furrow::Error(model_source(model) + ": offscreen framebuffer not available");
  }
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  gl_renderer_ = renderer ? renderer : "";
}

OffscreenRenderer::~OffscreenRenderer() = default;

RgbImage OffscreenRenderer::render(const mjData* d, const std::string& camera) {
  const mjModel* m = impl_->model.get();
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = camera_id(impl_->model, camera);

  // draw the scene into the offscreen buffer
  impl_->make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &impl_->context);
  mjv_updateScene(m, const_cast<mjData*>(d), &impl_->option, nullptr, &cam, mjCAT_ALL,
                  &impl_->scene);
  const mjrRect viewport = {0, 0, impl_->width, impl_->height};
  mjr_render(viewport, &impl_->scene, &impl_->context);

  // read back: mjr_readPixels is bottom-up, images are top-down
  RgbImage image;
  image.width = impl_->width;
  image.height = impl_->height;
  std::vector<unsigned char> bottom_up(static_cast<std::size_t>(image.width) * image.height * 3);
  mjr_readPixels(bottom_up.data(), nullptr, viewport, &impl_->context);
  image.pixels.resize(bottom_up.size());
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y) {
    std::memcpy(image.pixels.data() + static_cast<std::size_t>(y) * row,
                bottom_up.data() + static_cast<std::size_t>(image.height - 1 - y) * row, row);
  }
  return image;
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
