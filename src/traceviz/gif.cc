#include "roboflow/traceviz/gif.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "roboflow/traceviz/overlay.h"

namespace roboflow::traceviz {
namespace {

// 8 x 8 Bayer threshold matrix, values 0..63.
constexpr std::array<std::array<int, 8>, 8> kBayer8 = {{
    {0, 32, 8, 40, 2, 34, 10, 42},
    {48, 16, 56, 24, 50, 18, 58, 26},
    {12, 44, 4, 36, 14, 46, 6, 38},
    {60, 28, 52, 20, 62, 30, 54, 22},
    {3, 35, 11, 43, 1, 33, 9, 41},
    {51, 19, 59, 27, 49, 17, 57, 25},
    {15, 47, 7, 39, 13, 45, 5, 37},
    {63, 31, 55, 23, 61, 29, 53, 21},
}};

// floor(v (L - 1) / 255 + (2t + 1) / 128) with t the threshold (0..63), in
// integers: t = 31.5 (2t + 1 = 64) is plain rounding to the nearest level.
int Level(int value, int levels, int two_t_plus_1) {
  return (128 * value * (levels - 1) + 255 * two_t_plus_1) / (255 * 128);
}

std::uint8_t LevelValue(int level, int levels) {
  return static_cast<std::uint8_t>((level * 255 * 2 + (levels - 1)) / (2 * (levels - 1)));
}

std::array<std::uint8_t, 256 * 3> Palette() {
  std::array<std::uint8_t, 256 * 3> palette{};
  for (int r = 0; r < kGifRedLevels; ++r) {
    for (int g = 0; g < kGifGreenLevels; ++g) {
      for (int b = 0; b < kGifBlueLevels; ++b) {
        const int index = (r * kGifGreenLevels + g) * kGifBlueLevels + b;
        palette[static_cast<std::size_t>(index) * 3 + 0] = LevelValue(r, kGifRedLevels);
        palette[static_cast<std::size_t>(index) * 3 + 1] = LevelValue(g, kGifGreenLevels);
        palette[static_cast<std::size_t>(index) * 3 + 2] = LevelValue(b, kGifBlueLevels);
      }
    }
  }
  return palette;
}

// LSB-first bit packer into 255-byte GIF data sub-blocks.
class BlockWriter {
 public:
  explicit BlockWriter(std::vector<std::uint8_t>& out) : out_(out) {}

  void PutCode(int code, int bits) {
    accumulator_ |= static_cast<std::uint32_t>(code) << filled_;
    filled_ += bits;
    while (filled_ >= 8) {
      PutByte(static_cast<std::uint8_t>(accumulator_ & 0xFF));
      accumulator_ >>= 8;
      filled_ -= 8;
    }
  }

  void Finish() {
    if (filled_ > 0) PutByte(static_cast<std::uint8_t>(accumulator_ & 0xFF));
    accumulator_ = 0;
    filled_ = 0;
    FlushBlock();
    out_.push_back(0);  // block terminator
  }

 private:
  void PutByte(std::uint8_t byte) {
    block_[block_size_++] = byte;
    if (block_size_ == 255) FlushBlock();
  }
  void FlushBlock() {
    if (block_size_ == 0) return;
    out_.push_back(static_cast<std::uint8_t>(block_size_));
    out_.insert(out_.end(), block_.begin(), block_.begin() + block_size_);
    block_size_ = 0;
  }

  std::vector<std::uint8_t>& out_;
  std::uint32_t accumulator_ = 0;
  int filled_ = 0;
  std::array<std::uint8_t, 255> block_{};
  int block_size_ = 0;
};

// The LZW string table as an open-addressing hash from (prefix code, next
// index) to code; 8192 slots for at most 4096 - 258 entries keeps probes
// short, and clearing it is cheap.
class LzwTable {
 public:
  LzwTable() { Clear(); }
  void Clear() { keys_.fill(kEmpty); }
  int Find(int prefix, int index) const {
    const std::uint32_t key = Key(prefix, index);
    for (std::uint32_t slot = Hash(key);; slot = (slot + 1) & kMask) {
      if (keys_[slot] == kEmpty) return -1;
      if (keys_[slot] == key) return codes_[slot];
    }
  }
  void Insert(int prefix, int index, int code) {
    const std::uint32_t key = Key(prefix, index);
    std::uint32_t slot = Hash(key);
    while (keys_[slot] != kEmpty) slot = (slot + 1) & kMask;
    keys_[slot] = key;
    codes_[slot] = static_cast<std::uint16_t>(code);
  }

 private:
  static constexpr std::uint32_t kSlots = 8192;
  static constexpr std::uint32_t kMask = kSlots - 1;
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  static std::uint32_t Key(int prefix, int index) {
    return (static_cast<std::uint32_t>(prefix) << 8) | static_cast<std::uint32_t>(index);
  }
  static std::uint32_t Hash(std::uint32_t key) { return (key * 2654435761u) >> 19; }

  std::array<std::uint32_t, kSlots> keys_;
  std::array<std::uint16_t, kSlots> codes_{};
};

// GIF's variable-width LZW with 8-bit symbols: clear = 256, end = 257, codes
// up to 12 bits; a full table is cleared rather than frozen.
void LzwEncode(const std::vector<std::uint8_t>& indices, std::vector<std::uint8_t>& out) {
  constexpr int kMinCodeSize = 8;
  constexpr int kClear = 1 << kMinCodeSize;
  constexpr int kEnd = kClear + 1;
  constexpr int kMaxCodes = 4096;
  out.push_back(kMinCodeSize);
  BlockWriter writer(out);
  LzwTable table;
  int code_size = kMinCodeSize + 1;
  int next_code = kClear + 2;
  writer.PutCode(kClear, code_size);
  int prefix = indices.front();
  for (std::size_t i = 1; i < indices.size(); ++i) {
    const int index = indices[i];
    const int child = table.Find(prefix, index);
    if (child >= 0) {
      prefix = child;
      continue;
    }
    writer.PutCode(prefix, code_size);
    if (next_code < kMaxCodes) {
      // The decoder widens its codes once its table (one entry behind ours)
      // reaches 2^code_size, which is when ours is about to pass it.
      if (next_code == (1 << code_size)) ++code_size;
      table.Insert(prefix, index, next_code++);
    } else {
      writer.PutCode(kClear, code_size);
      table.Clear();
      code_size = kMinCodeSize + 1;
      next_code = kClear + 2;
    }
    prefix = index;
  }
  writer.PutCode(prefix, code_size);
  writer.PutCode(kEnd, code_size);
  writer.Finish();
}

void PutU16(std::vector<std::uint8_t>& out, int value) {
  out.push_back(static_cast<std::uint8_t>(value & 0xFF));
  out.push_back(static_cast<std::uint8_t>((value >> 8) & 0xFF));
}

}  // namespace

std::vector<std::uint8_t> QuantizeForGif(const render::RgbImage& image, bool dither) {
  CheckImage(image, "the GIF frame");
  std::vector<std::uint8_t> indices(static_cast<std::size_t>(image.width) * image.height);
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const std::size_t pixel = static_cast<std::size_t>(v) * image.width + u;
      const int t =
          dither ? 2 * kBayer8[static_cast<std::size_t>(v & 7)][static_cast<std::size_t>(u & 7)] + 1 : 64;
      const int r = Level(image.pixels[pixel * 3 + 0], kGifRedLevels, t);
      const int g = Level(image.pixels[pixel * 3 + 1], kGifGreenLevels, t);
      const int b = Level(image.pixels[pixel * 3 + 2], kGifBlueLevels, t);
      indices[pixel] = static_cast<std::uint8_t>((r * kGifGreenLevels + g) * kGifBlueLevels + b);
    }
  }
  return indices;
}

render::RgbImage GifPaletteImage(const render::RgbImage& image, bool dither) {
  const auto palette = Palette();
  const std::vector<std::uint8_t> indices = QuantizeForGif(image, dither);
  render::RgbImage out;
  out.width = image.width;
  out.height = image.height;
  out.pixels.resize(indices.size() * 3);
  for (std::size_t i = 0; i < indices.size(); ++i) {
    std::memcpy(&out.pixels[i * 3], &palette[static_cast<std::size_t>(indices[i]) * 3], 3);
  }
  return out;
}

GifWriter::GifWriter(const std::filesystem::path& path, int width, int height, const GifOptions& options)
    : path_(path), width_(width), height_(height), options_(options) {
  if (width <= 0 || height <= 0 || width > 65535 || height > 65535) {
    throw TraceImageError(fmt::format("GIF size must be 1..65535 pixels per side, got {}x{} for {}", width,
                                      height, path.string()));
  }
  if (options.delay_cs < 2 || options.delay_cs > 65535) {
    throw TraceImageError(
        fmt::format("GIF frame delay must be 2..65535 hundredths of a second (viewers show shorter delays as "
                    "0.1 s), got {}",
                    options.delay_cs));
  }
  file_.open(path, std::ios::binary | std::ios::trunc);
  if (!file_) {
    throw TraceImageError(fmt::format("cannot write GIF {}: {}", path.string(), std::strerror(errno)));
  }
  std::vector<std::uint8_t> header = {'G', 'I', 'F', '8', '9', 'a'};
  PutU16(header, width);
  PutU16(header, height);
  header.push_back(0xF7);  // global colour table of 256 entries, 8-bit colour resolution
  header.push_back(0);     // background colour index
  header.push_back(0);     // square pixels
  const auto palette = Palette();
  header.insert(header.end(), palette.begin(), palette.end());
  if (options.loop) {
    const char* app = "NETSCAPE2.0";
    header.insert(header.end(), {0x21, 0xFF, 0x0B});
    header.insert(header.end(), app, app + 11);
    header.insert(header.end(), {0x03, 0x01, 0x00, 0x00, 0x00});  // loop count 0: forever
  }
  file_.write(reinterpret_cast<const char*>(header.data()), static_cast<std::streamsize>(header.size()));
  Check();
}

GifWriter::~GifWriter() {
  if (!closed_ && file_.is_open()) {
    // A writer dropped without Close() still leaves a well-formed file.
    file_.put(0x3B);
    file_.close();
  }
}

void GifWriter::Check() const {
  if (!file_)
    throw TraceImageError(fmt::format("writing GIF {} failed: {}", path_.string(), std::strerror(errno)));
}

void GifWriter::Add(const render::RgbImage& frame) {
  if (closed_)
    throw TraceImageError(fmt::format("GIF {} is already closed; no frame can be added", path_.string()));
  CheckImage(frame, "the GIF frame");
  if (frame.width != width_ || frame.height != height_) {
    throw TraceImageError(
        fmt::format("GIF frame {} is {}x{} but {} is {}x{}; every frame must have the same size", frames_,
                    frame.width, frame.height, path_.string(), width_, height_));
  }
  current_ = QuantizeForGif(frame, options_.dither);
  int left = 0, top = 0, right = width_ - 1, bottom = height_ - 1;
  if (!previous_.empty()) {
    // Bounding rectangle of the pixels that changed.
    left = width_;
    top = height_;
    right = -1;
    bottom = -1;
    for (int v = 0; v < height_; ++v) {
      const std::size_t row = static_cast<std::size_t>(v) * width_;
      for (int u = 0; u < width_; ++u) {
        if (current_[row + u] == previous_[row + u]) continue;
        left = std::min(left, u);
        right = std::max(right, u);
        top = std::min(top, v);
        bottom = std::max(bottom, v);
      }
    }
    if (right < 0) left = top = right = bottom = 0;  // unchanged: one pixel, the same colour
  }
  WriteFrame(left, top, right - left + 1, bottom - top + 1);
  previous_.swap(current_);
  ++frames_;
}

void GifWriter::WriteFrame(int left, int top, int width, int height) {
  std::vector<std::uint8_t> out;
  // Graphic control extension: disposal 1 (leave the frame in place), the
  // delay, no transparency.
  out.insert(out.end(), {0x21, 0xF9, 0x04, 0x04});
  PutU16(out, options_.delay_cs);
  out.insert(out.end(), {0x00, 0x00});
  // Image descriptor, no local colour table, not interlaced.
  out.push_back(0x2C);
  PutU16(out, left);
  PutU16(out, top);
  PutU16(out, width);
  PutU16(out, height);
  out.push_back(0x00);
  std::vector<std::uint8_t> indices(static_cast<std::size_t>(width) * height);
  for (int v = 0; v < height; ++v) {
    const auto* row = &current_[static_cast<std::size_t>(top + v) * width_ + left];
    std::copy(row, row + width, indices.begin() + static_cast<std::ptrdiff_t>(v) * width);
  }
  LzwEncode(indices, out);
  file_.write(reinterpret_cast<const char*>(out.data()), static_cast<std::streamsize>(out.size()));
  Check();
}

void GifWriter::Close() {
  if (closed_) return;
  closed_ = true;
  file_.put(0x3B);
  file_.close();
  if (file_.fail())
    throw TraceImageError(fmt::format("closing GIF {} failed: {}", path_.string(), std::strerror(errno)));
}

}  // namespace roboflow::traceviz
