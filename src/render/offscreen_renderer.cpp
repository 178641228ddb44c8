#include "render/offscreen_renderer.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "core/error.h"
#include "core/sanitizer.h"

#if defined(HTAMP_UNDER_ASAN)
// Mesa's gallium OSMesa (Debian 12: 22.3) keeps the framebuffer that OSMesaMakeCurrent creates for each
// buffer size and never frees it, not even in OSMesaDestroyContext; LeakSanitizer reports those few hundred
// bytes at exit of every process that rendered. They are Mesa's own allocations (the stack ends in
// libOSMesa), not ones this code could free: LeakSanitizer is told to ignore leaks allocated inside that
// library. Every binary that renders links this file, so no LSAN_OPTIONS are needed.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

namespace htamp::render {

RenderQuality parse_render_quality(const std::string& name) {
  if (name == "fast") return RenderQuality::fast();
  if (name == "full") return RenderQuality::full();
  throw InputError("unknown render quality '" + name + "' (fast or full)");
}

OffscreenRenderer::OffscreenRenderer(const mjModel* m, int width, int height, const RenderQuality& quality)
    : m_(m), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw std::runtime_error("render size must be between 1x1 and 8192x8192");
  gl_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!gl_) throw std::runtime_error("OSMesa could not create a GL context");
  gl_buffer_.resize(static_cast<std::size_t>(width) * height * 4);
  make_current();

  mjv_defaultScene(&scene_);
  mjr_defaultContext(&con_);
  mjv_defaultOption(&opt_);
  mjv_makeScene(m, &scene_, 10000);
  scene_.flags[mjRND_SHADOW] = quality.shadows;
  scene_.flags[mjRND_REFLECTION] = quality.reflections;
  // MuJoCo sizes its offscreen framebuffer (and its multisampling and shadow map) from the model's <visual>
  // settings. Rather than require every scene file to declare them, hand mjr_makeContext a shallow copy of
  // the model header with the values wanted; it only reads from it.
  mjModel sized = *m;
  sized.vis.global.offwidth = width;
  sized.vis.global.offheight = height;
  sized.vis.quality.offsamples = quality.multisamples;
  sized.vis.quality.shadowsize = quality.shadow_size;
  mjr_makeContext(&sized, &con_, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&con_);
    mjv_freeScene(&scene_);
    OSMesaDestroyContext(gl_);
    throw std::runtime_error("MuJoCo could not use its offscreen buffer under OSMesa");
  }
  rgb_.resize(static_cast<std::size_t>(width) * height * 3);
}

OffscreenRenderer::~OffscreenRenderer() {
  make_current();
  mjr_freeContext(&con_);
  mjv_freeScene(&scene_);
  OSMesaDestroyContext(gl_);
}

void OffscreenRenderer::make_current() {
  if (!OSMesaMakeCurrent(gl_, gl_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa could not make its context current");
}

Image OffscreenRenderer::render(mjData* d, mjvCamera camera, const std::string& label) {
  make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  mjrRect viewport = {0, 0, width_, height_};
  mjv_updateScene(m_, d, &opt_, nullptr, &camera, mjCAT_ALL, &scene_);
  mjr_render(viewport, &scene_, &con_);
  if (!label.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, label.c_str(), nullptr, &con_);
  mjr_readPixels(rgb_.data(), nullptr, viewport, &con_);
  // GL rows come bottom-up; images are top-down.
  Image out(width_, height_);
  const std::size_t row = static_cast<std::size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y)
    std::memcpy(out.rgb.data() + y * row, rgb_.data() + (height_ - 1 - y) * row, row);
  return out;
}

}  // namespace htamp::render
