#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "roboflow/render/image.h"
#include "roboflow/traceviz/gif.h"
#include "roboflow/traceviz/traceviz_error.h"

// A run's video, sampled at a fixed rate of SIM time: frames are pushed with
// the sim time they show, and the writer holds or drops them so that the
// video has exactly one frame per sample period (docs/trace_images.md).
namespace roboflow::traceviz {

enum class VideoFormat {
  kAuto,  // MP4 when OpenCV's FFmpeg writer opens, else GIF
  kMp4,   // MP4 only (an error when it cannot be opened)
  kGif,   // our own GIF encoder (gif.h): the same bytes on every machine
};

// "auto", "mp4", "gif".
const char* ToString(VideoFormat format);

struct VideoOptions {
  // Sim time between video frames, s. The frame shown at sample time
  // t0 + k * period is the last one pushed at or before it (t0: the first
  // push), with a tolerance of 1 us for times that are multiples of the step.
  // Samples run until the first one at or after the last pushed time t1, so
  // the video has ceil((t1 - t0) / period) + 1 frames and ends on the last
  // frame pushed.
  double sample_period_s = 0.5;
  // Frames per second of the file; 0: real time (1 / sample_period_s). A GIF
  // stores its delay in 1/100 s, so its rate is 100 / round(100 / fps).
  double playback_fps = 0.0;
  VideoFormat format = VideoFormat::kAuto;
  // MP4 codecs tried in order: 'avc1' is H.264 (libx264), which browsers
  // play; 'mp4v' is MPEG-4 part 2.
  std::vector<std::string> mp4_fourccs = {"avc1", "mp4v"};
  bool gif_dither = true;
  // Upper bound on frames written, against a sim-time jump that would make
  // the writer hold one frame for hours of samples.
  int max_frames = 20000;
};

// What was written.
struct VideoSummary {
  std::filesystem::path path;  // with the extension of `format`
  VideoFormat format = VideoFormat::kGif;
  std::string codec;  // "avc1", "mp4v" or "gif"
  int frames = 0;
  int width = 0;  // as stored; MP4 pads odd sizes to even with black
  int height = 0;
  double fps = 0.0;
  // Sim times of the first and last samples.
  double first_sample_time = 0.0;
  double last_sample_time = 0.0;
};

// Usage: TraceVideoWriter writer("run/video", options); writer.Push(frame,
// t) per captured frame (sim times non-decreasing); VideoSummary s =
// writer.Close(). The file's extension is set from the format written
// (".mp4" or ".gif"), replacing any the path had. The file is opened at the
// first Push, when the frame size is known. Every method throws
// TraceImageError with a message that says what to fix: bad options, a
// folder that does not exist, no frame pushed, frames of different sizes, a
// time that is not finite or goes backwards, a file that cannot be opened or
// written. Not copyable; Close() is also done (errors swallowed) by the
// destructor.
class TraceVideoWriter {
 public:
  TraceVideoWriter(std::filesystem::path path, VideoOptions options = {});
  ~TraceVideoWriter();
  TraceVideoWriter(TraceVideoWriter&&) noexcept;
  TraceVideoWriter& operator=(TraceVideoWriter&&) noexcept;
  TraceVideoWriter(const TraceVideoWriter&) = delete;
  TraceVideoWriter& operator=(const TraceVideoWriter&) = delete;

  void Push(const render::RgbImage& frame, double sim_time);
  // Writes the samples still owed up to the last pushed time and finishes the
  // file. Throws when nothing was pushed (and leaves no file).
  VideoSummary Close();

  // Frames written so far (the samples before the last pushed time).
  int frames_written() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// Whether OpenCV's FFmpeg backend can open an MP4 writer with `fourcc` here
// (tries a tiny file in `scratch_dir` and removes it). For reports and tests.
bool Mp4Available(const std::string& fourcc, const std::filesystem::path& scratch_dir);

}  // namespace roboflow::traceviz
