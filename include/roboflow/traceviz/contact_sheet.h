#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "roboflow/render/camera.h"
#include "roboflow/render/image.h"
#include "roboflow/traceviz/overlay.h"
#include "roboflow/traceviz/traceviz_error.h"

// A run's frames as one picture: a grid of captioned thumbnails, in the
// order they were added (docs/trace_images.md).
namespace roboflow::traceviz {

struct ContactSheetOptions {
  int columns = 6;        // 1..64
  int thumb_width = 320;  // cell picture width, 16..2048 px
  int thumb_height = 0;   // 16..2048 px; 0: 3/4 of thumb_width (the 4:3 of the cameras)
  int gap = 4;            // px between cells and at the edges, 0..64
  // At most this many thumbnails (1..1024). When more frames are added the
  // sheet keeps every s-th frame (s = 1, 2, 4, ... doubling as needed), so a
  // long run still gives an evenly spaced overview of bounded size.
  int max_tiles = 48;
  Rgb background_rgb = {32, 32, 32};
  Rgb caption_text_rgb = {235, 235, 235};
  // Largest side of the sheet, px; options that could exceed it are refused
  // up front (8192 keeps a sheet a few MB and viewable everywhere).
  int max_side = 8192;
};

// Builds the sheet incrementally: Add() shrinks each frame to its thumbnail
// at once (integer box filter, the same bytes everywhere), so a run does not
// keep its full-size frames in memory. Throws TraceImageError for bad
// options and malformed images.
class ContactSheet {
 public:
  explicit ContactSheet(const ContactSheetOptions& options = {});

  // Adds frame number frames_added() with its caption. The thumbnail keeps the
  // frame's aspect ratio, centred in its cell; frames may have any size.
  void Add(const render::RgbImage& frame, const FrameCaption& caption);

  int frames_added() const { return added_; }
  // Thumbnails the sheet holds now (at most max_tiles).
  int tiles() const { return static_cast<int>(tiles_.size()); }
  // Every stride-th added frame is kept (1 until more than max_tiles came).
  int stride() const { return stride_; }

  // The sheet: columns x ceil(tiles / columns) cells, each the thumbnail
  // with two caption lines under it ("NNNN graph/node", "output  t = ... s",
  // NNNN being the frame's 0-based number in the order of Add). Throws when
  // no frame was added.
  render::RgbImage Compose() const;
  // Compose() written as a PNG.
  void WritePng(const std::filesystem::path& path) const;

  // Size of a sheet holding `tiles` thumbnails with these options.
  static render::ImageSize SheetSize(const ContactSheetOptions& options, int tiles);
  // Height of the caption under each thumbnail.
  static int TileCaptionHeight(const ContactSheetOptions& options);

 private:
  // Thumbnails are kept as PNG bytes (lossless, so the sheet is the same):
  // up to max_tiles of 230 KB raw each stayed resident in a run's worker for
  // the whole run (docs/batch.md "Lean workers, fourth pass").
  struct Tile {
    int index = 0;
    int width = 0;
    int height = 0;
    std::string thumb_png;
    FrameCaption caption;
  };

  ContactSheetOptions options_;
  int cell_width_ = 0;
  int cell_height_ = 0;
  int added_ = 0;
  int stride_ = 1;
  std::vector<Tile> tiles_;
};

// `image` shrunk (or enlarged) to fit inside width x height keeping its
// aspect ratio: each output pixel is the integer mean of the source pixels
// whose centres fall in it (nearest pixel when enlarging).
render::RgbImage ResizeToFit(const render::RgbImage& image, int width, int height);

}  // namespace roboflow::traceviz
