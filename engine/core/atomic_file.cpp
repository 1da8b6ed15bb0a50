#include "engine/core/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "engine/core/temporary_files.hpp"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

namespace sks {

namespace {
std::runtime_error file_error(const std::filesystem::path& path, const std::string& what, int error_number) {
  return std::runtime_error(path.string() + ": " + what + ": " + std::strerror(error_number));
}
}  // namespace

std::filesystem::path temporary_sibling(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path temp = target;
  temp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return temp;
}

void check_folder_writable(const std::filesystem::path& folder) {
  const std::filesystem::path probe = temporary_sibling(folder / ".sketchstage-write-check");
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw file_error(folder, "cannot write files in this folder", errno);
  ::close(fd);
  ::unlink(probe.c_str());
}

void check_can_save(const std::filesystem::path& target) {
  const std::string name = target.string();
  std::error_code error;
  if (std::filesystem::is_directory(target, error)) throw std::runtime_error(name + ": is a folder");
  const std::filesystem::path folder = std::filesystem::absolute(target).parent_path();
  if (!std::filesystem::exists(folder, error)) throw std::runtime_error(name + ": no such folder " + folder.string());
  if (!std::filesystem::is_directory(folder, error)) throw std::runtime_error(name + ": " + folder.string() + " is not a folder");
  try {
    check_folder_writable(folder);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(name + ": cannot save there: " + e.what());
  }
}

namespace {
std::string megabytes(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, bytes < 10'000'000 ? "%.1f MB" : "%.0f MB", static_cast<double>(bytes) / 1e6);
  return text;
}
}  // namespace

void check_free_space(const std::filesystem::path& target, std::uint64_t bytes) {
  const std::filesystem::path folder = std::filesystem::absolute(target).parent_path();
  struct statvfs fs {};
  if (::statvfs(folder.c_str(), &fs) != 0) return;  // a file system that will not say: the write itself will
  const std::uint64_t free_bytes = static_cast<std::uint64_t>(fs.f_bavail) * fs.f_frsize;
  if (free_bytes < bytes)
    throw std::runtime_error(target.string() + ": needs about " + megabytes(bytes) + " and its folder has " +
                             megabytes(free_bytes) + " free; nothing was written");
}

void write_file_atomically(const std::filesystem::path& target, std::span<const std::uint8_t> bytes) {
  const std::string kept = ", " + what_is_kept(target);
  const std::filesystem::path temp = temporary_sibling(target);
  const RegisteredTemporary registered(temp);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw file_error(target, "cannot create a temporary file beside it", errno);
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int saved = n < 0 ? errno : ENOSPC;
      ::close(fd);
      ::unlink(temp.c_str());
      throw file_error(target, "write failed" + kept, saved);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int saved = errno;
    ::unlink(temp.c_str());
    throw file_error(target, "flush failed" + kept, saved);
  }
  if (::rename(temp.c_str(), target.c_str()) != 0) {
    const int saved = errno;
    ::unlink(temp.c_str());
    throw file_error(target, "rename failed" + kept, saved);
  }
}

std::vector<std::uint8_t> read_whole_file(const std::filesystem::path& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw std::runtime_error(path.string() + ": is a folder, not a file");
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw file_error(path, "cannot open", errno);
  std::vector<std::uint8_t> bytes;
  const std::uintmax_t size = std::filesystem::file_size(path, ignored);
  if (size != static_cast<std::uintmax_t>(-1) && size < (std::uintmax_t{1} << 32)) bytes.reserve(static_cast<std::size_t>(size));
  std::uint8_t buffer[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, file);
    bytes.insert(bytes.end(), buffer, buffer + n);
    if (n < sizeof buffer) break;
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) throw std::runtime_error(path.string() + ": read error");
  return bytes;
}

}  // namespace sks
