// The MP4 writer as a module of its own (libroboflow_mp4.so), loaded with
// dlopen only when a run asks for an MP4 video (mp4_module.h): OpenCV's
// videoio brings ~240 shared libraries (FFmpeg, GStreamer, GDAL, ...), which
// every process that links it loads and relocates at start and every batch
// worker then carries (docs/batch.md "Lean workers").

#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/videoio.hpp>

#include "mp4_module.h"

namespace {

int FourCc(const char* code) { return cv::VideoWriter::fourcc(code[0], code[1], code[2], code[3]); }

}  // namespace

extern "C" {

// Opens an FFmpeg MP4 writer, hardware acceleration off: a VA-API device
// would load GPU drivers into a process that renders with OSMesa.
void* roboflow_mp4_open(const char* path, const char* fourcc, double fps, int width, int height) {
  try {
    auto writer = std::make_unique<cv::VideoWriter>();
    const std::vector<int> params = {cv::VIDEOWRITER_PROP_HW_ACCELERATION, cv::VIDEO_ACCELERATION_NONE,
                                     cv::VIDEOWRITER_PROP_IS_COLOR, 1};
    if (!writer->open(path, cv::CAP_FFMPEG, FourCc(fourcc), fps, cv::Size(width, height), params)) {
      return nullptr;
    }
    return writer.release();
  } catch (const std::exception&) {
    return nullptr;
  }
}

int roboflow_mp4_write_bgr(void* writer, const unsigned char* bgr, int width, int height) {
  try {
    const cv::Mat frame(height, width, CV_8UC3, const_cast<unsigned char*>(bgr));
    static_cast<cv::VideoWriter*>(writer)->write(frame);
    return 1;
  } catch (const std::exception&) {
    return 0;
  }
}

void roboflow_mp4_close(void* writer) {
  auto* video = static_cast<cv::VideoWriter*>(writer);
  try {
    video->release();
  } catch (const std::exception&) {
    // The caller checks the file it left.
  }
  delete video;
}

}  // extern "C"
