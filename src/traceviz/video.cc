#include "roboflow/traceviz/video.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <dlfcn.h>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <opencv2/imgproc.hpp>

#include "mp4_module.h"
#include "roboflow/traceviz/overlay.h"

namespace roboflow::traceviz {
namespace {

constexpr double kTimeTolerance_s = 1e-6;

// The MP4 writer module (mp4_module.h), loaded on the first MP4 a process
// asks for: beside the running executable, else where the build put it.
struct Mp4Module {
  decltype(&roboflow_mp4_open) open = nullptr;
  decltype(&roboflow_mp4_write_bgr) write = nullptr;
  decltype(&roboflow_mp4_close) close = nullptr;
  std::string error;  // why it could not be loaded, when it could not
};

const Mp4Module& LoadMp4Module() {
  static const Mp4Module module = [] {
    Mp4Module loaded;
    std::vector<std::filesystem::path> candidates;
    std::error_code error;
    const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) candidates.push_back(executable.parent_path() / "libroboflow_mp4.so");
    candidates.emplace_back(ROBOFLOW_MP4_MODULE);
    for (const std::filesystem::path& path : candidates) {
      void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle == nullptr) {
        const char* reason = ::dlerror();
        loaded.error +=
            fmt::format("{}{}", loaded.error.empty() ? "" : "; ", reason ? reason : path.string());
        continue;
      }
      loaded.open = reinterpret_cast<decltype(&roboflow_mp4_open)>(::dlsym(handle, "roboflow_mp4_open"));
      loaded.write =
          reinterpret_cast<decltype(&roboflow_mp4_write_bgr)>(::dlsym(handle, "roboflow_mp4_write_bgr"));
      loaded.close = reinterpret_cast<decltype(&roboflow_mp4_close)>(::dlsym(handle, "roboflow_mp4_close"));
      if (loaded.open != nullptr && loaded.write != nullptr && loaded.close != nullptr) {
        loaded.error.clear();
        return loaded;
      }
      loaded.error += fmt::format("{}{} lacks the roboflow_mp4_* functions", loaded.error.empty() ? "" : "; ",
                                  path.string());
      loaded.open = nullptr;
    }
    return loaded;
  }();
  return module;
}

// An FFmpeg MP4 writer through the module, or null when it cannot open one.
void* OpenMp4(const std::filesystem::path& path, const std::string& fourcc, double fps, int width,
              int height) {
  const Mp4Module& module = LoadMp4Module();
  if (module.open == nullptr) return nullptr;
  return module.open(path.c_str(), fourcc.c_str(), fps, width, height);
}

void CloseMp4(void* writer) {
  if (writer != nullptr) LoadMp4Module().close(writer);
}

}  // namespace

const char* ToString(VideoFormat format) {
  switch (format) {
    case VideoFormat::kAuto:
      return "auto";
    case VideoFormat::kMp4:
      return "mp4";
    case VideoFormat::kGif:
      return "gif";
  }
  return "?";
}

class TraceVideoWriter::Impl {
 public:
  Impl(std::filesystem::path path, VideoOptions options)
      : stem_(std::move(path)), options_(std::move(options)) {
    if (!(options_.sample_period_s > 0.0) || !std::isfinite(options_.sample_period_s)) {
      throw TraceImageError(fmt::format("video sample period must be a positive number of seconds, got {}",
                                        options_.sample_period_s));
    }
    if (!(options_.playback_fps >= 0.0) || !std::isfinite(options_.playback_fps)) {
      throw TraceImageError(fmt::format("video playback fps must be positive (or 0 for real time), got {}",
                                        options_.playback_fps));
    }
    fps_ = options_.playback_fps > 0.0 ? options_.playback_fps : 1.0 / options_.sample_period_s;
    if (fps_ > 1000.0 || fps_ < 1e-3) {
      throw TraceImageError(
          fmt::format("video playback rate {} fps is outside 0.001..1000; set playback_fps or a sample "
                      "period in 1 ms..1000 s",
                      fps_));
    }
    if (options_.max_frames < 1) {
      throw TraceImageError(fmt::format("video max_frames must be at least 1, got {}", options_.max_frames));
    }
    if (options_.format != VideoFormat::kGif) {
      if (options_.mp4_fourccs.empty()) {
        throw TraceImageError("no MP4 codec to try: mp4_fourccs is empty (use format gif for GIF only)");
      }
      for (const std::string& code : options_.mp4_fourccs) {
        if (code.size() != 4) {
          throw TraceImageError(fmt::format("MP4 fourcc must have 4 characters, got \"{}\"", code));
        }
      }
    }
    if (stem_.empty() || !stem_.has_filename()) {
      throw TraceImageError(fmt::format("video path \"{}\" names no file", stem_.string()));
    }
    const std::filesystem::path folder = stem_.parent_path();
    std::error_code error;
    if (!folder.empty() && !std::filesystem::is_directory(folder, error)) {
      throw TraceImageError(
          fmt::format("cannot write video {}: folder {} does not exist", stem_.string(), folder.string()));
    }
  }

  ~Impl() {
    if (!closed_) {
      try {
        Close();
      } catch (const TraceImageError&) {
        // Nothing to report to from a destructor; Close() is the checked path.
      }
    }
    CloseMp4(mp4_);
  }

  void Push(const render::RgbImage& frame, double sim_time) {
    if (closed_) throw TraceImageError("the video is already closed; no frame can be pushed");
    CheckImage(frame, fmt::format("video frame {}", pushed_).c_str());
    if (!std::isfinite(sim_time)) {
      throw TraceImageError(
          fmt::format("video frame {} has sim time {}; it must be finite", pushed_, sim_time));
    }
    if (pushed_ == 0) {
      width_ = frame.width;
      height_ = frame.height;
      t0_ = sim_time;
      Open();
    } else {
      if (frame.width != width_ || frame.height != height_) {
        throw TraceImageError(
            fmt::format("video frame {} is {}x{} but the video is {}x{}; every frame must have "
                        "the size of the first",
                        pushed_, frame.width, frame.height, width_, height_));
      }
      if (sim_time < last_time_) {
        throw TraceImageError(
            fmt::format("video frame {} has sim time {:.6f} s, before the previous frame's "
                        "{:.6f} s; push frames in sim-time order",
                        pushed_, sim_time, last_time_));
      }
      // Every sample strictly before this frame's time shows the previous frame.
      while (sim_time > SampleTime(next_sample_) + kTimeTolerance_s) EmitHeld();
    }
    held_ = frame;
    last_time_ = sim_time;
    ++pushed_;
  }

  VideoSummary Close() {
    if (closed_) throw TraceImageError("the video is already closed");
    closed_ = true;
    if (pushed_ == 0) {
      throw TraceImageError(
          fmt::format("no frames were pushed to video {}; nothing to write", stem_.string()));
    }
    // Samples continue until one is at or after the last pushed time, so the
    // last frame (the run's end state) is always in the video.
    while (next_sample_ == 0 || SampleTime(next_sample_ - 1) < last_time_ - kTimeTolerance_s) EmitHeld();
    VideoSummary summary;
    summary.path = path_;
    summary.format = gif_ ? VideoFormat::kGif : VideoFormat::kMp4;
    summary.codec = codec_;
    summary.frames = written_;
    summary.width = stored_width_;
    summary.height = stored_height_;
    summary.fps = gif_ ? 100.0 / gif_delay_cs_ : fps_;
    summary.first_sample_time = t0_;
    summary.last_sample_time = SampleTime(next_sample_ - 1);
    if (gif_) {
      gif_->Close();
    } else {
      CloseMp4(mp4_);
      mp4_ = nullptr;
      std::error_code error;
      const auto bytes = std::filesystem::file_size(path_, error);
      if (error || bytes == 0) {
        throw TraceImageError(fmt::format("the MP4 writer left {} {}; the disk may be full", path_.string(),
                                          error ? "missing" : "empty"));
      }
    }
    return summary;
  }

  int frames_written() const { return written_; }

 private:
  double SampleTime(long long k) const { return t0_ + static_cast<double>(k) * options_.sample_period_s; }

  void Open() {
    if (options_.format != VideoFormat::kGif) {
      path_ = std::filesystem::path(stem_).replace_extension(".mp4");
      // H.264 in yuv420p needs even sides; FFmpeg would crop the odd row.
      stored_width_ = width_ + (width_ % 2);
      stored_height_ = height_ + (height_ % 2);
      for (const std::string& code : options_.mp4_fourccs) {
        mp4_ = OpenMp4(path_, code, fps_, stored_width_, stored_height_);
        if (mp4_ != nullptr) {
          codec_ = code;
          return;
        }
      }
      std::error_code ignored;
      std::filesystem::remove(path_, ignored);
      if (options_.format == VideoFormat::kMp4) {
        throw TraceImageError(fmt::format(
            "cannot open an MP4 writer for {} with codecs {} (OpenCV's FFmpeg "
            "backend{}); use format gif or auto",
            path_.string(), fmt::join(options_.mp4_fourccs, ", "),
            LoadMp4Module().error.empty() ? "" : ", which could not be loaded: " + LoadMp4Module().error));
      }
    }
    path_ = std::filesystem::path(stem_).replace_extension(".gif");
    stored_width_ = width_;
    stored_height_ = height_;
    gif_delay_cs_ = std::max(2, static_cast<int>(std::lround(100.0 / fps_)));
    GifOptions gif_options;
    gif_options.delay_cs = gif_delay_cs_;
    gif_options.dither = options_.gif_dither;
    gif_.emplace(path_, width_, height_, gif_options);
    codec_ = "gif";
  }

  void EmitHeld() {
    if (written_ >= options_.max_frames) {
      throw TraceImageError(fmt::format(
          "video {} would exceed {} frames (sample {} at sim time {:.3f} s); raise max_frames or the sample "
          "period",
          path_.string(), options_.max_frames, next_sample_, SampleTime(next_sample_)));
    }
    if (gif_) {
      gif_->Add(held_);
    } else {
      cv::Mat bgr(stored_height_, stored_width_, CV_8UC3, cv::Scalar(0, 0, 0));
      cv::cvtColor(held_.AsMat(), bgr(cv::Rect(0, 0, width_, height_)), cv::COLOR_RGB2BGR);
      if (LoadMp4Module().write(mp4_, bgr.data, stored_width_, stored_height_) == 0) {
        throw TraceImageError(
            fmt::format("the MP4 writer failed on frame {} of {}", written_, path_.string()));
      }
    }
    ++written_;
    ++next_sample_;
  }

  std::filesystem::path stem_;
  VideoOptions options_;
  double fps_ = 0.0;
  std::filesystem::path path_;
  std::string codec_;
  void* mp4_ = nullptr;  // an MP4 writer of the module, or null
  std::optional<GifWriter> gif_;
  int gif_delay_cs_ = 0;
  int width_ = 0;
  int height_ = 0;
  int stored_width_ = 0;
  int stored_height_ = 0;
  double t0_ = 0.0;
  double last_time_ = 0.0;
  long long next_sample_ = 0;
  int pushed_ = 0;
  int written_ = 0;
  bool closed_ = false;
  render::RgbImage held_;
};

TraceVideoWriter::TraceVideoWriter(std::filesystem::path path, VideoOptions options)
    : impl_(std::make_unique<Impl>(std::move(path), std::move(options))) {}
TraceVideoWriter::~TraceVideoWriter() = default;
TraceVideoWriter::TraceVideoWriter(TraceVideoWriter&&) noexcept = default;
TraceVideoWriter& TraceVideoWriter::operator=(TraceVideoWriter&&) noexcept = default;

void TraceVideoWriter::Push(const render::RgbImage& frame, double sim_time) {
  if (!impl_) throw TraceImageError("the video writer was moved from");
  impl_->Push(frame, sim_time);
}

VideoSummary TraceVideoWriter::Close() {
  if (!impl_) throw TraceImageError("the video writer was moved from");
  return impl_->Close();
}

int TraceVideoWriter::frames_written() const { return impl_ ? impl_->frames_written() : 0; }

bool Mp4Available(const std::string& fourcc, const std::filesystem::path& scratch_dir) {
  if (fourcc.size() != 4) return false;
  const std::filesystem::path probe = scratch_dir / fmt::format("mp4_probe_{}.mp4", fourcc);
  void* writer = OpenMp4(probe, fourcc, 10.0, 16, 16);
  const bool ok = writer != nullptr;
  if (ok) {
    const std::vector<unsigned char> black(16 * 16 * 3, 0);
    LoadMp4Module().write(writer, black.data(), 16, 16);
    CloseMp4(writer);
  }
  std::error_code ignored;
  std::filesystem::remove(probe, ignored);
  return ok;
}

}  // namespace roboflow::traceviz
