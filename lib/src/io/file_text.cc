#include "io/file_text.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tirefit/io/file_io.h"

namespace tirefit {
namespace {

// Smaller files are read: mapping, advising and unmapping a file of a few
// pages costs more than copying it (TLB shoot-downs: 0.2 ms a 15 kB file
// on the AMD VM, most of a batch's small fits), and there are no pages to
// let go early.
constexpr off_t kMinMappedBytes = off_t{1} << 20;

}  // namespace

FileText::~FileText() {
  if (map_ == nullptr) return;
  munmap(map_, map_size_);
  close(fd_);
}

Status FileText::Open(const std::string& path) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat info;
  const bool regular = fd >= 0 && fstat(fd, &info) == 0 && S_ISREG(info.st_mode) &&
                       info.st_size >= kMinMappedBytes;
  void* map = regular ? mmap(nullptr, static_cast<size_t>(info.st_size), PROT_READ, MAP_PRIVATE, fd, 0)
                      : MAP_FAILED;
  if (map == MAP_FAILED) {  // small, not a regular file, or empty: read it whole
    if (fd >= 0) close(fd);
    Status status = ReadFileToString(path, &read_);
    text_ = read_;
    return status;
  }
  fd_ = fd;
  map_ = map;
  map_size_ = static_cast<size_t>(info.st_size);
  madvise(map_, map_size_, MADV_SEQUENTIAL);
  text_ = std::string_view(static_cast<const char*>(map_), map_size_);
  return Status::Ok();
}

void FileText::Copy(size_t offset, size_t size, char* out) const {
  size_t done = 0;
  while (map_ != nullptr && done < size) {
    const ssize_t got = pread(fd_, out + done, size - done, static_cast<off_t>(offset + done));
    if (got <= 0) break;
    done += static_cast<size_t>(got);
  }
  if (done < size) std::memcpy(out + done, text_.data() + offset + done, size - done);
}

void FileText::Release(size_t begin, size_t end) const {
  if (map_ == nullptr) return;
  const size_t page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  const size_t first = (begin + page - 1) / page * page;
  const size_t last = end >= map_size_ ? map_size_ : end / page * page;
  if (last <= first) return;
  madvise(static_cast<char*>(map_) + first, last - first, MADV_DONTNEED);
}

}  // namespace tirefit
