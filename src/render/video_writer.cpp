#include "render/video_writer.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace htamp::render {
namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool ffmpeg_available() {
  // The shell looks ffmpeg up on its search path, as it will when popen starts it.
  return std::system("command -v ffmpeg >/dev/null 2>&1") == 0;
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  if (!ffmpeg_available())
    throw std::runtime_error("--video needs ffmpeg, which is not installed (apt-get install ffmpeg)");
  if (width % 2 || height % 2) throw std::runtime_error("video frames need an even width and height");
  std::ostringstream cmd;
  cmd << "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " << width << "x" << height << " -r " << fps
      << " -i - -an -vcodec libx264 -pix_fmt yuv420p -movflags +faststart " << shell_quote(path);
  pipe_ = popen(cmd.str().c_str(), "w");
  if (!pipe_) throw std::runtime_error("could not start ffmpeg for " + path);
}

VideoWriter::~VideoWriter() {
  if (pipe_) pclose(pipe_);
}

void VideoWriter::add(const Image& frame) {
  if (!pipe_) throw std::runtime_error("video " + path_ + " is already closed");
  if (frame.width != width_ || frame.height != height_) throw std::runtime_error("video frame has the wrong size");
  if (std::fwrite(frame.rgb.data(), 1, frame.rgb.size(), pipe_) != frame.rgb.size())
    throw std::runtime_error("ffmpeg stopped accepting frames for " + path_);
  ++frames_;
}

void VideoWriter::close() {
  if (!pipe_) return;
  int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0) throw std::runtime_error("ffmpeg failed writing " + path_);
}

}  // namespace htamp::render
