// Records an execution as pictures: PNG frames at a fixed rate, an MP4 (through ffmpeg) and a contact sheet
// of key frames taken at the start, at the end of every plan step and after settling.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera_view.h"
#include "render/contact_sheet.h"
#include "render/offscreen_renderer.h"
#include "render/video_writer.h"
#include "sim/executor.h"

namespace htamp::render {

struct RecordingOptions {
  std::string frames_dir;          // "" = no PNG frames; otherwise frame_00000.png, ... (directory is created)
  std::string video_path;          // "" = no video
  std::string contact_sheet_path;  // "" = no contact sheet
  double fps = 30.0;
  int width = 640;
  int height = 480;
  CameraView camera = CameraView::Front;
  CameraTarget target;
  RenderQuality quality = RenderQuality::fast();  // frames are many: no shadows by default
  ContactSheetLayout sheet;

  bool any() const { return !frames_dir.empty() || !video_path.empty() || !contact_sheet_path.empty(); }
};

class FrameRecorder : public sim::ExecutionObserver {
 public:
  // Throws std::runtime_error when the frames directory cannot be made or ffmpeg is needed but missing.
  FrameRecorder(const mjModel* m, const RecordingOptions& options);

  void on_start(const mjModel* m, mjData* d) override;
  void on_physics_step(const mjModel* m, mjData* d, int step_index) override;
  void on_step_end(const mjModel* m, mjData* d, int step_index, const std::string& label) override;

  // Closes the video and writes the contact sheet.
  void finish();

  int frames_written() const { return frames_; }
  int key_frames() const { return static_cast<int>(keys_.size()); }

 private:
  void take_frame(mjData* d);

  RecordingOptions options_;
  OffscreenRenderer renderer_;
  std::unique_ptr<VideoWriter> video_;
  std::vector<Image> keys_;
  double next_frame_time_ = 0.0;
  int frames_ = 0;
};

}  // namespace htamp::render
