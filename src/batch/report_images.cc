// Thumbnails of trace images for the report: small JPEGs, embedded.
//
// Through libpng and libjpeg themselves, not OpenCV's imgcodecs: that brings
// ~140 shared libraries (GDAL, GDCM, Poppler, ...) which every roboflow
// process, batch workers included, would load and carry only for this
// (docs/batch.md "Lean workers").

#include <png.h>
#include <stdio.h>  // jpeglib.h needs FILE and size_t declared first

#include <jpeglib.h>

#include <csetjmp>
#include <cstdio>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "report_parts.h"
#include "roboflow/batch/report.h"

namespace roboflow::batch::report {
namespace {

// An 8-bit RGB image of any PNG (gray, palette, alpha and 16-bit converted
// by libpng), or an empty Mat when the file is missing or not a PNG.
cv::Mat ReadPngRgb(const std::filesystem::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) return {};
  image.format = PNG_FORMAT_RGB;
  cv::Mat rgb(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3);
  if (png_image_finish_read(&image, nullptr, rgb.data, static_cast<png_int_32>(rgb.step), nullptr) == 0) {
    png_image_free(&image);
    return {};
  }
  return rgb;
}

struct JpegError {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
};

void OnJpegError(j_common_ptr info) { std::longjmp(reinterpret_cast<JpegError*>(info->err)->jump, 1); }

// Baseline JPEG of an RGB image, libjpeg's defaults at `quality`; nullopt
// when libjpeg fails.
std::optional<std::string> EncodeJpeg(const cv::Mat& rgb, int quality) {
  jpeg_compress_struct info{};
  JpegError error{};
  info.err = jpeg_std_error(&error.manager);
  error.manager.error_exit = OnJpegError;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;  // NOLINT(runtime/int): libjpeg's type
  if (setjmp(error.jump) != 0) {
    jpeg_destroy_compress(&info);
    std::free(buffer);
    return std::nullopt;
  }
  jpeg_create_compress(&info);
  jpeg_mem_dest(&info, &buffer, &size);
  info.image_width = static_cast<JDIMENSION>(rgb.cols);
  info.image_height = static_cast<JDIMENSION>(rgb.rows);
  info.input_components = 3;
  info.in_color_space = JCS_RGB;
  jpeg_set_defaults(&info);
  jpeg_set_quality(&info, quality, TRUE);
  jpeg_start_compress(&info, TRUE);
  while (info.next_scanline < info.image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(rgb.ptr<unsigned char>(static_cast<int>(info.next_scanline)));
    jpeg_write_scanlines(&info, &row, 1);
  }
  jpeg_finish_compress(&info);
  std::string bytes(reinterpret_cast<const char*>(buffer), size);
  jpeg_destroy_compress(&info);
  std::free(buffer);
  return bytes;
}

}  // namespace

std::optional<std::string> ThumbnailDataUri(const std::filesystem::path& image, int size) {
  const cv::Mat full = ReadPngRgb(image);
  if (full.empty() || size <= 0) return std::nullopt;
  const double scale = std::min(1.0, static_cast<double>(size) / std::max(full.cols, full.rows));
  cv::Mat small;
  cv::resize(full, small, cv::Size(), scale, scale, cv::INTER_AREA);
  if (!small.isContinuous()) small = small.clone();
  const std::optional<std::string> bytes = EncodeJpeg(small, 70);
  if (!bytes) return std::nullopt;
  return "data:image/jpeg;base64," + Base64(*bytes);
}

}  // namespace roboflow::batch::report
