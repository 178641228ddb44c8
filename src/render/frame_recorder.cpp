#include "render/frame_recorder.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace htamp::render {

FrameRecorder::FrameRecorder(const mjModel* m, const RecordingOptions& options)
    : options_(options), renderer_(m, options.width, options.height, options.quality) {
  if (options_.fps <= 0) throw std::runtime_error("--fps must be positive");
  if (!options_.frames_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options_.frames_dir, ec);
    if (ec) throw std::runtime_error("cannot create frames directory " + options_.frames_dir + ": " + ec.message());
  }
  if (!options_.video_path.empty())
    video_ = std::make_unique<VideoWriter>(options_.video_path, options_.width, options_.height, options_.fps);
}

void FrameRecorder::take_frame(mjData* d) {
  if (options_.frames_dir.empty() && !video_) return;
  Image frame = renderer_.render(d, make_camera(options_.camera, options_.target));
  if (!options_.frames_dir.empty()) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%05d.png", frames_);
    write_png(frame, (std::filesystem::path(options_.frames_dir) / name).string());
  }
  if (video_) video_->add(frame);
  ++frames_;
}

void FrameRecorder::on_start(const mjModel*, mjData* d) {
  next_frame_time_ = d->time + 1.0 / options_.fps;
  take_frame(d);
  if (!options_.contact_sheet_path.empty())
    keys_.push_back(renderer_.render(d, make_camera(options_.camera, options_.target), "start"));
}

void FrameRecorder::on_physics_step(const mjModel*, mjData* d, int) {
  // A frame every 1/fps of simulated time (the first physics step at or past each frame time).
  if (d->time + 1e-9 < next_frame_time_) return;
  take_frame(d);
  next_frame_time_ += 1.0 / options_.fps;
}

void FrameRecorder::on_step_end(const mjModel*, mjData* d, int step_index, const std::string& label) {
  if (options_.contact_sheet_path.empty()) return;
  char head[64];
  std::snprintf(head, sizeof(head), "%d  t=%.2fs  ", step_index, d->time);
  keys_.push_back(renderer_.render(d, make_camera(options_.camera, options_.target), head + label));
}

void FrameRecorder::finish() {
  if (video_) video_->close();
  if (!options_.contact_sheet_path.empty() && !keys_.empty())
    write_png(compose_contact_sheet(keys_, options_.sheet), options_.contact_sheet_path);
}

}  // namespace htamp::render
