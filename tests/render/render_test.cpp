// Offscreen rendering: a frame shows the scene (not a blank buffer), is the size asked for, rows top-down,
// PNGs round-trip, contact sheets tile key frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "render/camera_view.h"
#include "render/contact_sheet.h"
#include "render/image.h"
#include "render/offscreen_renderer.h"
#include "sim/model_loader.h"

namespace htamp::render {
namespace {

// A red box on a grey floor under a white light, seen from the side; the sky (background) stays dark.
const char* kScene = R"(
<mujoco>
  <visual><headlight ambient="0.5 0.5 0.5"/></visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom type="plane" size="2 2 0.1" rgba="0.5 0.5 0.5 1"/>
    <body pos="0 0 0.1"><geom type="box" size="0.1 0.1 0.1" rgba="1 0 0 1"/></body>
  </worldbody>
</mujoco>)";

int count_reddish(const Image& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.pixel(x, y);
      if (p[0] > p[1] + 80 && p[0] > p[2] + 80) ++n;
    }
  return n;
}

TEST(OffscreenRenderer, DrawsTheSceneAtTheAskedSizeTopDown) {
  sim::ModelPtr m = sim::compile_mjcf({"box.xml", kScene});
  sim::DataPtr d = sim::make_data(m.get());
  mj_forward(m.get(), d.get());
  OffscreenRenderer r(m.get(), 800, 600);  // larger than MuJoCo's default 640x480 offscreen buffer
  CameraTarget target;
  target.lookat[0] = 0;
  target.half_extent = 0.3;
  Image img = r.render(d.get(), make_camera(CameraView::Front, target));
  ASSERT_EQ(img.width, 800);
  ASSERT_EQ(img.height, 600);
  const int red = count_reddish(img);
  EXPECT_GT(red, 2000) << "the red box should be visible";
  // Looking down at the floor from above, the floor fills the bottom rows and the box is not in the top row.
  const uint8_t* bottom = img.pixel(400, 595);
  EXPECT_GT(bottom[0] + bottom[1] + bottom[2], 60) << "floor should be lit at the bottom of the picture";

  // A second renderer (its own OSMesa context) works alongside the first.
  OffscreenRenderer small(m.get(), 320, 240);
  Image top = small.render(d.get(), make_camera(CameraView::Top, target), "top");
  EXPECT_GT(count_reddish(top), 500);
  EXPECT_EQ(count_reddish(r.render(d.get(), make_camera(CameraView::Front, target))), red);
}

TEST(Image, PngRoundTripAndResize) {
  Image img(64, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      img.pixel(x, y)[0] = static_cast<uint8_t>(x * 4);
      img.pixel(x, y)[1] = static_cast<uint8_t>(y * 8);
    }
  const auto path = std::filesystem::temp_directory_path() / ("htamp_render_test_" + std::to_string(::getpid()) + ".png");
  write_png(img, path.string());
  Image back = read_png(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(back.width, 64);
  ASSERT_EQ(back.height, 32);
  EXPECT_EQ(back.rgb, img.rgb);
  Image half = resized(img, 32, 16);
  EXPECT_EQ(half.pixel(0, 0)[0], 2);  // mean of 0 and 4
  EXPECT_EQ(half.pixel(31, 15)[1], (240 + 248) / 2);
}

TEST(ContactSheet, TilesAndThins) {
  std::vector<Image> frames(5, Image(40, 30, 200));
  ContactSheetLayout layout;
  layout.columns = 2;
  layout.tile_width = 40;
  layout.tile_height = 30;
  layout.gap = 2;
  Image sheet = compose_contact_sheet(frames, layout);
  EXPECT_EQ(sheet.width, 2 + 2 * 42);
  EXPECT_EQ(sheet.height, 2 + 3 * 32);
  EXPECT_EQ(sheet.pixel(5, 5)[0], 200);
  EXPECT_EQ(sheet.pixel(0, 0)[0], 40);
  EXPECT_EQ(thin_evenly(10, 4), (std::vector<int>{0, 3, 6, 9}));
  EXPECT_EQ(thin_evenly(3, 4), (std::vector<int>{0, 1, 2}));
}

}  // namespace
}  // namespace htamp::render
