#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include <Eigen/Geometry>

#include "roboflow/render/camera.h"
#include "roboflow/render/image.h"
#include "roboflow/traceviz/traceviz_error.h"

// Overlays for trace images (docs/trace_images.md): a caption band that says
// where in the program a picture was taken, and, on head-camera pictures, the
// boxes perception found, projected through the camera they were seen with.
// Everything is drawn with OpenCV's integer rasteriser (cv::line, Hershey
// fonts), so the same inputs give the same pixels on every machine.
namespace roboflow::traceviz {

using Rgb = std::array<std::uint8_t, 3>;

// What the caption band says. Plain values, so that the run engine fills it
// from a TraceRecord (see trace_frames.h) or anything else.
struct FrameCaption {
  std::string program;  // the program's name or file stem
  std::string graph;    // qualified graph name of the node
  std::string node;
  std::string output;     // the output taken; empty: none (a call, an aborted step)
  double sim_time = 0.0;  // s
  int step = 0;           // the trace record's step; 0: not shown
  std::string camera;     // e.g. "head", "observer"; empty: not shown
};

// The caption's two lines, as drawn (before any shortening to fit):
//   "<program>  <graph>/<node>"
//   "step <step>  output: <output>  t = <sim_time> s  [<camera>]"
// with "output: -" when there is none and sim_time to two decimals.
std::array<std::string, 2> CaptionLines(const FrameCaption& caption);

// One box to draw as a wireframe: its eight corners in the world frame.
// Corner i has bit 0 of i for +x, bit 1 for +y and bit 2 for +z of the
// box's own frame (0 = (-,-,-), 7 = (+,+,+)); the 12 edges join corners that
// differ in one bit. Matched boxes are drawn in OverlayStyle::matched_rgb
// with their label (the landmark's name), unmatched ones in unmatched_rgb.
struct OverlayBox {
  std::array<Eigen::Vector3d, 8> corners_W;
  std::string label;  // empty: no label
  bool matched = false;

  // The box with pose X_WBox (its centre and axes in the world) and full side
  // lengths `size` along its own x, y, z. For a perceived object (landmark
  // frame L in the robot base B, dims sorted [short, long, height] with x
  // along the long side): FromPose(X_WB * X_BL, {dims[1], dims[0], dims[2]}).
  static OverlayBox FromPose(const Eigen::Isometry3d& X_WBox, const Eigen::Vector3d& size, std::string label,
                             bool matched);
};

struct OverlayStyle {
  // Hershey simplex font scale of the caption; 0: from the image height
  // (height / 800, at least 0.35), so text keeps its share of the picture.
  double caption_font_scale = 0.0;
  Rgb caption_text_rgb = {255, 255, 255};
  // The band's pixels are the picture's darkened to this fraction (in 1/256),
  // so the scene stays faintly visible behind the text; 0 is black.
  int band_keep_256 = 64;
  Rgb matched_rgb = {40, 230, 60};
  Rgb unmatched_rgb = {255, 70, 40};
  int box_thickness = 2;          // pixels
  double label_font_scale = 0.0;  // 0: 0.8 x the caption's
};

// Height in pixels of the caption band drawn on an image of this height.
int CaptionBandHeight(int image_height, const OverlayStyle& style = {});

// A copy of `image` with the caption band along its bottom edge (inside the
// picture, whose size does not change). Lines too wide for the picture are
// shortened with "...". Throws TraceImageError for an empty or malformed
// image (pixels not width * height * 3 bytes).
render::RgbImage DrawCaption(const render::RgbImage& image, const FrameCaption& caption,
                             const OverlayStyle& style = {});

// Draws the boxes onto `image` in place, projected through `camera` (the
// CameraView the image was rendered with; its size must be the image's).
// Edges are clipped at 1 mm in front of the camera, so boxes partly behind it
// still draw their visible part. Unmatched boxes are drawn first, so matched
// ones stay on top. Throws TraceImageError on a malformed image or a camera
// of another size.
void DrawBoxes(render::RgbImage& image, const render::CameraView& camera, std::span<const OverlayBox> boxes,
               const OverlayStyle& style = {});

// An observer-camera trace image: the picture with its caption.
render::RgbImage DrawObserverOverlay(const render::RgbImage& image, const FrameCaption& caption,
                                     const OverlayStyle& style = {});
// A head-camera trace image: the perceived boxes, then the caption band.
render::RgbImage DrawHeadOverlay(const render::RgbImage& image, const render::CameraView& camera,
                                 std::span<const OverlayBox> boxes, const FrameCaption& caption,
                                 const OverlayStyle& style = {});

// Checks that an image is non-empty and its pixel buffer matches its size;
// throws TraceImageError naming `what` otherwise. Used by every entry point.
void CheckImage(const render::RgbImage& image, const char* what);

}  // namespace roboflow::traceviz
