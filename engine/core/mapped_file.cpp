#include "engine/core/mapped_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/core/atomic_file.hpp"

namespace sks {

MappedFile::MappedFile(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat info {};
  const bool regular = fd >= 0 && ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && info.st_size > 0;
  if (regular) {
    void* mapped = ::mmap(nullptr, static_cast<std::size_t>(info.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    if (mapped != MAP_FAILED) {
      ::madvise(mapped, static_cast<std::size_t>(info.st_size), MADV_SEQUENTIAL);
      mapping_ = mapped;
      data_ = static_cast<const std::uint8_t*>(mapped);
      size_ = static_cast<std::size_t>(info.st_size);
    }
  }
  if (fd >= 0) ::close(fd);
  if (mapping_ != nullptr) return;
  // Not mappable, or not openable: read_whole_file says why in its words.
  read_ = read_whole_file(path);
  data_ = read_.data();
  size_ = read_.size();
}

MappedFile::~MappedFile() {
  if (mapping_ != nullptr) ::munmap(mapping_, size_);
}

}  // namespace sks
