// Trace images and the observer video of a run, drawn by roboflow::traceviz.

#include "roboflow/run/media.h"

#include <utility>

#include <fmt/format.h>

#include "roboflow/core/heap.h"
#include "roboflow/render/image.h"
#include "roboflow/render/state_snapshot.h"
#include "roboflow/traceviz/contact_sheet.h"
#include "roboflow/traceviz/overlay.h"
#include "roboflow/traceviz/trace_frames.h"
#include "roboflow/traceviz/video.h"

namespace roboflow::run {
namespace {

namespace fs = std::filesystem;
namespace tv = roboflow::traceviz;

struct View {
  std::string name;  // in file names and captions
  render::CameraSpec camera;
};

}  // namespace

class TraceMedia::Impl {
 public:
  Impl(procedures::SimWorld& sim, fs::path out, MediaOptions options)
      : sim_(sim), out_(std::move(out)), options_(std::move(options)), snapshot_(*sim_.model()) {
    for (const world::CameraEntry& camera : sim_.world().index.cameras) {
      views_.push_back({camera.name, render::NamedCamera{camera.name}});
    }
    if (views_.empty()) {
      // A scenario without observer cameras still gets an overview from the
      // robot's front right, looking at what is in front of it.
      const control::Pose X_WB = sim_.robot().BasePose();
      const Eigen::Vector3d eye = X_WB * Eigen::Vector3d(2.0, -1.6, 1.9);
      const Eigen::Vector3d target = X_WB * Eigen::Vector3d(0.7, 0.0, 0.75);
      views_.push_back({"overview", render::LookAtCamera{eye, target, 45.0}});
    }
    if (options_.images) fs::create_directories(out_ / "images");
  }

  // Pictures never draw from the live data or with perception's renderer:
  // they draw the world now from a snapshot of it, with renderers of their
  // own, so that taking them changes nothing the run depends on
  // (docs/determinism.md).
  const mjData& Snapshot() { return snapshot_.Capture(*std::as_const(sim_).data()); }

  render::OffscreenRenderer& Report() {
    if (!report_)
      report_ = std::make_unique<render::OffscreenRenderer>(*sim_.model(), render::RenderPreset::kReport);
    return *report_;
  }

  render::OffscreenRenderer& Head() {
    if (!head_)
      head_ = std::make_unique<render::OffscreenRenderer>(*sim_.model(), render::RenderPreset::kPerception);
    return *head_;
  }

  // The head image of a transition: the very frame perception worked on,
  // with its boxes, when the transition perceived; else the head camera now
  // (drawn like perception's frames, but by this renderer).
  render::RgbImage HeadImage(const mjData& state, const tv::FrameCaption& caption, bool perceived) {
    const std::optional<procedures::PerceptionResult>& seen = sim_.robot().last_perception();
    if (perceived && seen) {
      const Eigen::Isometry3d X_WB = control::ToIsometry(seen->X_WB);
      const std::vector<std::string>& labels = sim_.robot().last_perception_labels();
      std::vector<tv::OverlayBox> boxes;
      for (size_t i = 0; i < seen->perception.objects.size(); ++i) {
        const perception::PerceivedObject& o = seen->perception.objects[i];
        const std::string label = i < labels.size() ? labels[i] : "";
        boxes.push_back(tv::OverlayBox::FromPose(X_WB * o.X_BL, {o.dims[1], o.dims[0], o.dims[2]},
                                                 label.empty() ? fmt::format("object {}", i) : label,
                                                 !label.empty()));
      }
      return tv::DrawHeadOverlay(seen->frame.rgb, seen->frame.camera, boxes, caption);
    }
    const render::RgbdFrame frame = Head().Render(state, render::NamedCamera{"head_camera"}, options_.size);
    return tv::DrawHeadOverlay(frame.rgb, frame.camera, {}, caption);
  }

  nlohmann::json Frames(const interpreter::TraceRecord* record) {
    const std::string& program = options_.program;
    const mjData& state = Snapshot();
    nlohmann::json files = nlohmann::json::array();
    const int step = record != nullptr ? record->step : 0;
    const std::string graph = record != nullptr ? record->graph : "";
    const std::string node = record != nullptr ? record->node : "start";
    const double now = sim_.SimTime().value_or(0.0);
    auto caption_for = [&](const std::string& camera) {
      if (record != nullptr) return tv::CaptionFromTrace(program, *record, now, camera);
      tv::FrameCaption caption;
      caption.program = program;
      caption.node = "start";
      caption.camera = camera;
      return caption;
    };
    for (const View& view : views_) {
      const tv::FrameCaption caption = caption_for(view.name);
      const render::RgbImage image =
          tv::DrawObserverOverlay(Report().RenderRgb(state, view.camera, options_.size), caption);
      const std::string name =
          "images/" + tv::TraceImageFileName(step, graph.empty() ? "run" : graph, node, view.name);
      tv::WriteTracePng(image, out_ / name);
      sheet_.Add(image, caption);
      files.push_back(name);
    }
    const bool perceived = sim_.robot().perception_count() != perceptions_seen_;
    perceptions_seen_ = sim_.robot().perception_count();
    tv::FrameCaption caption = caption_for("head");
    // A perceived frame shows the world when the procedure began.
    if (perceived && record != nullptr && record->sim_start) caption.sim_time = *record->sim_start;
    const render::RgbImage head = HeadImage(state, caption, perceived);
    const std::string name =
        "images/" + tv::TraceImageFileName(step, graph.empty() ? "run" : graph, node, "head");
    tv::WriteTracePng(head, out_ / name);
    sheet_.Add(head, caption);
    files.push_back(name);
    // The pictures' read-back, overlay and PNG buffers are free now
    // (core/heap.h).
    core::ReturnFreeHeapPages();
    return files;
  }

  void AttachVideo() {
    tv::VideoOptions options;
    options.sample_period_s = options_.video_interval;
    video_ = std::make_unique<tv::TraceVideoWriter>(out_ / "video", options);
    VideoFrame();
    sim_.robot().SetFrameHook(options_.video_interval, [this] { VideoFrame(); });
  }

  void VideoFrame() {
    const mjData& state = Snapshot();
    tv::FrameCaption caption;
    caption.program = options_.program;
    const auto [graph, node] = sim_.current_operation();
    caption.graph = graph;
    caption.node = node;
    caption.sim_time = sim_.SimTime().value_or(0.0);
    caption.camera = views_.front().name;
    const render::RgbImage image = tv::DrawObserverOverlay(
        Report().RenderRgb(state, views_.front().camera, options_.video_size), caption);
    video_->Push(image, caption.sim_time);
  }

  void Finish() {
    sim_.robot().SetFrameHook(0.0, {});
    if (video_) {
      VideoFrame();
      summary_ = video_->Close();
      video_.reset();
    }
    if (options_.images && sheet_.frames_added() > 0) sheet_.WritePng(out_ / "images" / "contact_sheet.png");
  }

  procedures::SimWorld& sim_;
  fs::path out_;
  MediaOptions options_;
  std::vector<View> views_;
  render::StateSnapshot snapshot_;
  std::unique_ptr<render::OffscreenRenderer> report_;
  std::unique_ptr<render::OffscreenRenderer> head_;
  tv::ContactSheet sheet_;
  int perceptions_seen_ = 0;
  std::unique_ptr<tv::TraceVideoWriter> video_;
  std::optional<tv::VideoSummary> summary_;
};

TraceMedia::TraceMedia(procedures::SimWorld& sim, std::filesystem::path out, MediaOptions options)
    : impl_(std::make_unique<Impl>(sim, std::move(out), std::move(options))) {}
TraceMedia::~TraceMedia() {
  if (impl_) impl_->sim_.robot().SetFrameHook(0.0, {});
}

void TraceMedia::Start() {
  if (impl_->options_.images) impl_->Frames(nullptr);
}
nlohmann::json TraceMedia::Transition(const interpreter::TraceRecord& record) {
  return impl_->Frames(&record);
}
void TraceMedia::AttachVideo() { impl_->AttachVideo(); }
void TraceMedia::Finish() { impl_->Finish(); }
std::optional<std::string> TraceMedia::video_file() const {
  if (!impl_->summary_) return std::nullopt;
  return impl_->summary_->path.filename().string();
}

}  // namespace roboflow::run
