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

class OffscreenRenderer {
 public:
  // The model must outlive the renderer. Throws std::runtime_error when OSMesa or MuJoCo cannot set up.
  OffscreenRenderer(const mjModel* m, int width, int height);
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
