// Headless rendering of a MuJoCo scene with OSMesa (no display, no GPU). Each renderer owns its own OSMesa
// context, its GL buffer, MuJoCo's visual scene and its GPU-side context; nothing is global, so several
// renderers may exist, each made current when it draws.
#pragma once

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "render/image.h"

namespace htamp::render {

// Software rendering (llvmpipe) pays for every effect per pixel; these trade looks for frames per second.
struct RenderQuality {
  int multisamples = 4;      // anti-aliasing samples (0 = off)
  int shadow_size = 2048;    // shadow map texture size
  bool shadows = true;
  bool reflections = true;   // the floor's reflection (a second pass over the scene)

  static RenderQuality full() { return {}; }
  static RenderQuality fast() { return {0, 1024, false, false}; }
};

// "fast" or "full"; throws htamp::InputError otherwise.
RenderQuality parse_render_quality(const std::string& name);

class OffscreenRenderer {
 public:
  // The model must outlive the renderer. Throws std::runtime_error when OSMesa or MuJoCo cannot set up.
  OffscreenRenderer(const mjModel* m, int width, int height, const RenderQuality& quality = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Draws the state in d from the camera; `label` (if any) is written in the top-left corner.
  Image render(mjData* d, mjvCamera camera, const std::string& label = "");

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void make_current();

  const mjModel* m_;
  int width_, height_;
  OSMesaContext gl_ = nullptr;
  std::vector<unsigned char> gl_buffer_;  // OSMesa's window buffer (RGBA)
  mjvScene scene_;
  mjrContext con_;
  mjvOption opt_;
  std::vector<unsigned char> rgb_;        // read-back, rows bottom-up as GL gives them
};

}  // namespace htamp::render
