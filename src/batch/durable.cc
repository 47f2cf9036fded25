#include "durable.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

namespace roboflow::batch::durable {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& what, const fs::path& path) {
  throw std::system_error(errno, std::generic_category(), what + " " + path.string());
}

}  // namespace

void Sync(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) Fail("cannot open", path);
  if (::fsync(fd) != 0) {
    const int saved = errno;
    ::close(fd);
    errno = saved;
    Fail("cannot fsync", path);
  }
  ::close(fd);
}

void SyncTree(const fs::path& dir) {
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() || entry.is_directory()) Sync(entry.path());
  }
  Sync(dir);
}

void WriteFile(const fs::path& file, std::string_view text) {
  const fs::path temporary = file.parent_path() / ("." + file.filename().string() + ".tmp");
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) Fail("cannot create", temporary);
  size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      ::close(fd);
      errno = saved;
      Fail("cannot write", temporary);
    }
    written += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) Fail("cannot fsync", temporary);
  if (::rename(temporary.c_str(), file.c_str()) != 0) Fail("cannot rename onto", file);
  Sync(file.parent_path().empty() ? fs::path(".") : file.parent_path());
}

std::string ReadFile(const fs::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) Fail("cannot read", file);
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

}  // namespace roboflow::batch::durable

namespace roboflow::batch::durable {

std::string ReadTail(const std::filesystem::path& file, int max_lines, std::size_t max_bytes) {
  std::ifstream stream(file, std::ios::binary | std::ios::ate);
  if (!stream) return "";
  const std::streamoff size = stream.tellg();
  const std::streamoff start =
      size > static_cast<std::streamoff>(max_bytes) ? size - static_cast<std::streamoff>(max_bytes) : 0;
  stream.seekg(start);
  std::string text(static_cast<size_t>(size - start), '\0');
  stream.read(text.data(), static_cast<std::streamsize>(text.size()));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  size_t begin = text.size();
  for (int lines = 0; lines < max_lines && begin > 0; ++lines) {
    const size_t newline = text.rfind('\n', begin - 1);
    begin = newline == std::string::npos ? 0 : newline;
    if (newline == std::string::npos) break;
  }
  if (begin > 0 && text[begin] == '\n') ++begin;
  return text.substr(begin);
}

}  // namespace roboflow::batch::durable
