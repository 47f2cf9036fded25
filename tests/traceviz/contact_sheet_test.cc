#include "roboflow/traceviz/contact_sheet.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "scratch.h"

namespace roboflow::traceviz {
namespace {

using ::testing::HasSubstr;
using testing::ScratchDir;
using testing::SolidImage;

ContactSheetOptions SmallSheet() {
  ContactSheetOptions options;
  options.columns = 4;
  options.thumb_width = 64;
  options.thumb_height = 48;
  options.gap = 2;
  return options;
}

// A distinct colour per frame number.
Rgb FrameColour(int i) {
  return {static_cast<std::uint8_t>(40 + 20 * i), static_cast<std::uint8_t>(200 - 15 * i),
          static_cast<std::uint8_t>(100 + 7 * i)};
}

FrameCaption Caption(int i) {
  FrameCaption caption;
  caption.graph = "main";
  caption.node = "step" + std::to_string(i);
  caption.output = "success";
  caption.sim_time = 0.5 * i;
  return caption;
}

// Colour at the centre of cell `cell` (row-major) of a sheet made with `options`.
Rgb CellCentre(const render::RgbImage& sheet, const ContactSheetOptions& options, int cell) {
  const int column = cell % options.columns;
  const int row = cell / options.columns;
  const int cell_h = options.thumb_height + ContactSheet::TileCaptionHeight(options);
  const int x = options.gap + column * (options.thumb_width + options.gap) + options.thumb_width / 2;
  const int y = options.gap + row * (cell_h + options.gap) + options.thumb_height / 2;
  return sheet.At(x, y);
}

TEST(ContactSheetTest, SheetSizeForNFrames) {
  const ContactSheetOptions options = SmallSheet();
  const int caption_h = ContactSheet::TileCaptionHeight(options);
  ASSERT_GT(caption_h, 10);
  ContactSheet sheet(options);
  for (int i = 0; i < 10; ++i) sheet.Add(SolidImage(320, 240, FrameColour(i)), Caption(i));
  const render::RgbImage image = sheet.Compose();
  // 4 columns, 3 rows.
  EXPECT_EQ(image.width, 4 * 64 + 5 * 2);
  EXPECT_EQ(image.height, 3 * (48 + caption_h) + 4 * 2);
  const render::ImageSize expected = ContactSheet::SheetSize(options, 10);
  EXPECT_EQ(image.width, expected.width);
  EXPECT_EQ(image.height, expected.height);
  // Fewer frames than columns: one row, only as wide as needed.
  const render::ImageSize two = ContactSheet::SheetSize(options, 2);
  EXPECT_EQ(two.width, 2 * 64 + 3 * 2);
  EXPECT_EQ(two.height, 48 + caption_h + 2 * 2);
}

TEST(ContactSheetTest, ThumbnailsAreTheFramesInOrder) {
  const ContactSheetOptions options = SmallSheet();
  ContactSheet sheet(options);
  for (int i = 0; i < 6; ++i) sheet.Add(SolidImage(320, 240, FrameColour(i)), Caption(i));
  const render::RgbImage image = sheet.Compose();
  for (int i = 0; i < 6; ++i) EXPECT_EQ(CellCentre(image, options, i), FrameColour(i)) << "cell " << i;
  // Captions are drawn under the thumbnails, in the caption colour's range.
  int caption_pixels = 0;
  const int caption_top = options.gap + options.thumb_height;
  for (int v = caption_top; v < caption_top + ContactSheet::TileCaptionHeight(options); ++v) {
    for (int u = 0; u < image.width; ++u) caption_pixels += image.At(u, v)[0] > 150 ? 1 : 0;
  }
  EXPECT_GT(caption_pixels, 50);
}

TEST(ContactSheetTest, LongRunsKeepAnEvenlySpacedSubset) {
  ContactSheetOptions options = SmallSheet();
  options.max_tiles = 4;
  ContactSheet sheet(options);
  for (int i = 0; i < 10; ++i) sheet.Add(SolidImage(32, 24, FrameColour(i)), Caption(i));
  EXPECT_EQ(sheet.frames_added(), 10);
  EXPECT_EQ(sheet.stride(), 4);
  ASSERT_EQ(sheet.tiles(), 3);  // frames 0, 4, 8
  const render::RgbImage image = sheet.Compose();
  EXPECT_EQ(CellCentre(image, options, 0), FrameColour(0));
  EXPECT_EQ(CellCentre(image, options, 1), FrameColour(4));
  EXPECT_EQ(CellCentre(image, options, 2), FrameColour(8));
}

TEST(ContactSheetTest, OtherAspectRatiosAreLetterboxed) {
  ContactSheetOptions options = SmallSheet();
  options.columns = 1;
  ContactSheet sheet(options);
  sheet.Add(SolidImage(100, 200, {250, 0, 0}), Caption(0));  // tall: 24 x 48 in a 64 x 48 cell
  const render::RgbImage image = sheet.Compose();
  const int x0 = options.gap;
  const int y_mid = options.gap + 24;
  EXPECT_EQ(image.At(x0 + 32, y_mid), (Rgb{250, 0, 0}));
  EXPECT_EQ(image.At(x0 + 20, y_mid), (Rgb{250, 0, 0}));
  EXPECT_EQ(image.At(x0 + 43, y_mid), (Rgb{250, 0, 0}));
  EXPECT_EQ(image.At(x0 + 19, y_mid), options.background_rgb);
  EXPECT_EQ(image.At(x0 + 44, y_mid), options.background_rgb);
}

TEST(ContactSheetTest, ResizeAveragesSourcePixels) {
  render::RgbImage image = SolidImage(4, 4, {0, 0, 0});
  // Top-left 2x2 block white, the rest black; one pixel of the bottom-right
  // block at 100.
  for (int v = 0; v < 2; ++v) {
    for (int u = 0; u < 2; ++u) {
      for (int c = 0; c < 3; ++c) image.pixels[(static_cast<std::size_t>(v) * 4 + u) * 3 + c] = 255;
    }
  }
  image.pixels[(3 * 4 + 3) * 3] = 100;
  const render::RgbImage small = ResizeToFit(image, 2, 2);
  ASSERT_EQ(small.width, 2);
  ASSERT_EQ(small.height, 2);
  EXPECT_EQ(small.At(0, 0), (Rgb{255, 255, 255}));
  EXPECT_EQ(small.At(1, 0), (Rgb{0, 0, 0}));
  EXPECT_EQ(small.At(1, 1), (Rgb{25, 0, 0}));
  const render::RgbImage wide = ResizeToFit(SolidImage(400, 100, {1, 2, 3}), 64, 48);
  EXPECT_EQ(wide.width, 64);
  EXPECT_EQ(wide.height, 16);
}

TEST(ContactSheetTest, WritesAPngOfTheComposedSheet) {
  const ScratchDir scratch;
  ContactSheet sheet(SmallSheet());
  for (int i = 0; i < 5; ++i) sheet.Add(SolidImage(64, 48, FrameColour(i)), Caption(i));
  const auto path = scratch / "contact_sheet.png";
  sheet.WritePng(path);
  const cv::Mat read = cv::imread(path.string(), cv::IMREAD_COLOR);
  const render::ImageSize size = ContactSheet::SheetSize(SmallSheet(), 5);
  EXPECT_EQ(read.cols, size.width);
  EXPECT_EQ(read.rows, size.height);
}

TEST(ContactSheetTest, BadInputsAreRefusedWithTheReason) {
  ContactSheet sheet(SmallSheet());
  try {
    sheet.Compose();
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("the contact sheet has no frames"));
  }
  try {
    sheet.Add(render::RgbImage{}, Caption(0));
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("contact sheet frame 0 is empty"));
  }
  ContactSheetOptions zero = SmallSheet();
  zero.columns = 0;
  try {
    ContactSheet bad(zero);
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("contact sheet columns must be 1..64, got 0"));
  }
  ContactSheetOptions huge;
  huge.columns = 1;
  huge.max_tiles = 1024;
  try {
    ContactSheet bad(huge);
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("a contact sheet of 1024 thumbnails in 1 columns would be"));
    EXPECT_THAT(error.what(), HasSubstr("above max_side 8192"));
  }
  const ScratchDir scratch;
  sheet.Add(SolidImage(8, 8, {1, 1, 1}), Caption(0));
  try {
    sheet.WritePng(scratch / "missing" / "sheet.png");
    FAIL();
  } catch (const TraceImageError& error) {
    EXPECT_THAT(error.what(), HasSubstr("cannot write contact sheet"));
  }
}

}  // namespace
}  // namespace roboflow::traceviz
