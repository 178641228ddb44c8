// Turns frames into an MP4 by piping raw RGB into ffmpeg (when ffmpeg is installed).
#pragma once

#include <cstdio>
#include <string>

#include "render/image.h"

namespace htamp::render {

// True if an executable `ffmpeg` is on PATH.
bool ffmpeg_available();

class VideoWriter {
 public:
  // Starts ffmpeg writing `path` (H.264, yuv420p). Width and height must be even. Throws std::runtime_error
  // with a clear message when ffmpeg is missing or does not start.
  VideoWriter(const std::string& path, int width, int height, double fps);
  ~VideoWriter();  // finishes the file if close() was not called
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void add(const Image& frame);  // must be width x height
  // Waits for ffmpeg; throws std::runtime_error if it failed.
  void close();
  int frames() const { return frames_; }

 private:
  std::string path_;
  int width_, height_;
  std::FILE* pipe_ = nullptr;
  int frames_ = 0;
};

}  // namespace htamp::render
