#include "io/file_text.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tirefit {
namespace {

// Smaller files are read: mapping, advising and unmapping a file of a few
// pages costs more than copying it (TLB shoot-downs: 0.2 ms a 15 kB file
// on the AMD VM, most of a batch's small fits), and there are no pages to
// let go early.
constexpr off_t kMinMappedBytes = off_t{1} << 20;

// read(2), again when a signal interrupts it.
ssize_t ReadSome(int fd, char* buffer, size_t size) {
  ssize_t got;
  do {
    got = read(fd, buffer, size);
  } while (got < 0 && errno == EINTR);
  return got;
}

}  // namespace

Status ReadOpenFile(int fd, const struct stat& info, const std::string& path,
                    std::string* contents) {
  if (S_ISDIR(info.st_mode)) return Status::IoError(path + ": is a directory, not a file");
  // A regular file is asked for one byte more than its size: when it has
  // not changed, one read returns it whole and, being short, says it ended
  // (no second read for the end: syscalls are dear on some VMs). A file
  // that grew, a pipe, or a read a signal cut short reads on until the end.
  const size_t expected = S_ISREG(info.st_mode) ? static_cast<size_t>(info.st_size) : 0;
  contents->resize(expected + 1);
  size_t size = 0;
  ssize_t got = 0;
  for (;;) {
    if (size == contents->size()) contents->resize(2 * size + (1 << 16));
    got = ReadSome(fd, contents->data() + size, contents->size() - size);
    if (got <= 0) break;
    size += static_cast<size_t>(got);
    if (S_ISREG(info.st_mode) && size < contents->size() && size >= expected) break;
  }
  contents->resize(size);
  if (got < 0) return Status::IoError(path + ": read error: " + std::strerror(errno));
  return Status::Ok();
}

FileText::~FileText() {
  if (map_ == nullptr) return;
  munmap(map_, map_size_);
  close(fd_);
}

Status FileText::Open(const std::string& path) {
  // One descriptor for the checks and the bytes: a pipe is read as it was
  // opened (opened twice, a FIFO's writer could be gone).
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Status::IoError(path + ": cannot open: " + std::strerror(errno));
  struct stat info;
  if (fstat(fd, &info) != 0) {
    const Status status = Status::IoError(path + ": cannot open: " + std::strerror(errno));
    close(fd);
    return status;
  }
  const bool large = S_ISREG(info.st_mode) && info.st_size >= kMinMappedBytes;
  void* map = large ? mmap(nullptr, static_cast<size_t>(info.st_size), PROT_READ, MAP_PRIVATE, fd, 0)
                    : MAP_FAILED;
  if (map == MAP_FAILED) {  // small, not a regular file, or empty: read it whole
    const Status status = ReadOpenFile(fd, info, path, &read_);
    close(fd);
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

bool FileText::Copy(size_t offset, size_t size, char* out) const {
  if (map_ == nullptr) {
    std::memcpy(out, text_.data() + offset, size);
    return true;
  }
  size_t done = 0;
  while (done < size) {
    const ssize_t got = pread(fd_, out + done, size - done, static_cast<off_t>(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    done += static_cast<size_t>(got);
  }
  return true;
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
