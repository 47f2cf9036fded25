// Trace images and the observer video of a run.

#include "roboflow/procedures/media.h"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "roboflow/render/image.h"

namespace roboflow::procedures {
namespace {

namespace fs = std::filesystem;

struct View {
  std::string name;  // in file names
  render::CameraSpec camera;
};

}  // namespace

class TraceMedia::Impl {
 public:
  Impl(SimWorld& sim, fs::path out, MediaOptions options)
      : sim_(sim), out_(std::move(out)), options_(options) {
    for (const world::CameraEntry& camera : sim_.world().index.cameras) {
      views_.push_back({camera.name, render::NamedCamera{camera.name}});
    }
    if (views_.empty()) {
      // A scenario without observer cameras still gets an overview from the
      // robot's front right, looking at what is in front of it.
      const control::Pose X_WB = sim_.BasePose();
      const Eigen::Vector3d eye = X_WB * Eigen::Vector3d(2.0, -1.6, 1.9);
      const Eigen::Vector3d target = X_WB * Eigen::Vector3d(0.7, 0.0, 0.75);
      views_.push_back({"overview", render::LookAtCamera{eye, target, 45.0}});
    }
    if (options_.images) fs::create_directories(out_ / "images");
  }

  render::OffscreenRenderer& Report() {
    if (!report_)
      report_ = std::make_unique<render::OffscreenRenderer>(*sim_.model(), render::RenderPreset::kReport);
    return *report_;
  }

  nlohmann::json Frames(int step) {
    mj_forward(sim_.model(), sim_.data());
    nlohmann::json files = nlohmann::json::array();
    for (const View& view : views_) {
      const std::string name = fmt::format("images/step_{:04d}_{}.png", step, view.name);
      render::WritePng(Report().RenderRgb(*sim_.data(), view.camera, options_.size), out_ / name);
      files.push_back(name);
    }
    const std::string head = fmt::format("images/step_{:04d}_head_camera.png", step);
    render::WritePng(
        sim_.perception_renderer().RenderRgb(*sim_.data(), render::NamedCamera{"head_camera"}, options_.size),
        out_ / head);
    files.push_back(head);
    return files;
  }

  void AttachVideo() {
    const fs::path file = out_ / "video.mp4";
    const double fps = 1.0 / options_.video_interval;
    writer_.open(file.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps,
                 cv::Size(options_.video_size.width, options_.video_size.height));
    if (!writer_.isOpened()) {
      throw std::runtime_error(
          fmt::format("cannot write {}: OpenCV has no MPEG-4 encoder here", file.string()));
    }
    VideoFrame();
    sim_.SetFrameHook(options_.video_interval, [this] { VideoFrame(); });
  }

  void VideoFrame() {
    mj_forward(sim_.model(), sim_.data());
    render::RgbImage image = Report().RenderRgb(*sim_.data(), views_.front().camera, options_.video_size);
    cv::Mat bgr;
    cv::cvtColor(image.AsMat(), bgr, cv::COLOR_RGB2BGR);
    writer_.write(bgr);
    ++video_frames_;
  }

  void Finish() {
    sim_.SetFrameHook(0.0, {});
    if (writer_.isOpened()) {
      VideoFrame();
      writer_.release();
      video_written_ = video_frames_ > 0;
    }
  }

  SimWorld& sim_;
  fs::path out_;
  MediaOptions options_;
  std::vector<View> views_;
  std::unique_ptr<render::OffscreenRenderer> report_;
  cv::VideoWriter writer_;
  int video_frames_ = 0;
  bool video_written_ = false;
};

TraceMedia::TraceMedia(SimWorld& sim, std::filesystem::path out, MediaOptions options)
    : impl_(std::make_unique<Impl>(sim, std::move(out), options)) {}
TraceMedia::~TraceMedia() {
  if (impl_) impl_->sim_.SetFrameHook(0.0, {});
}

void TraceMedia::Start() {
  if (impl_->options_.images) impl_->Frames(0);
}
nlohmann::json TraceMedia::Transition(int step) { return impl_->Frames(step); }
void TraceMedia::AttachVideo() { impl_->AttachVideo(); }
void TraceMedia::Finish() { impl_->Finish(); }
bool TraceMedia::video_written() const { return impl_->video_written_; }

}  // namespace roboflow::procedures
