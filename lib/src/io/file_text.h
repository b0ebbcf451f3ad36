#ifndef TIREFIT_SRC_IO_FILE_TEXT_H_
#define TIREFIT_SRC_IO_FILE_TEXT_H_

#include <cstddef>
#include <string>
#include <string_view>

#include <sys/stat.h>

#include "tirefit/status.h"

namespace tirefit {

/// The bytes of the open file `fd` (whose fstat is `info`) to its end, for
/// ReadFileToString and FileText: a regular file straight into a buffer of
/// its size, then anything more (a pipe, or a file that grew) in pieces. A
/// directory or a read error give kIoError naming `path`.
Status ReadOpenFile(int fd, const struct stat& info, const std::string& path,
                    std::string* contents);

/// The bytes of a file for one pass of reading: a regular file of 1 MiB or
/// more is mapped read-only (no copy, and pages already read can be let
/// go), anything else (a small file, a pipe, /dev/stdin) is read whole into
/// memory.
class FileText {
 public:
  FileText() = default;
  FileText(const FileText&) = delete;
  FileText& operator=(const FileText&) = delete;
  ~FileText();

  /// Opens `path`: a missing file, a directory or a read error give
  /// kIoError naming it, as ReadFileToString.
  Status Open(const std::string& path);

  std::string_view text() const { return text_; }

  /// Whether text() is the file mapped (else it was read into memory).
  bool mapped() const { return map_ != nullptr; }

  /// Copies text()[offset, offset + size) to `out` by reading the file
  /// (pread), not its mapping: no page of the mapping is touched (mapping
  /// pages is the dearest part of reading a mapped file: 24 ms for 39 MB on
  /// the AMD VM, against 7 ms to read it 256 kB at a time). For text read
  /// into memory, a copy. False when the file no longer has those bytes
  /// (another process shortened it) or cannot be read: the mapping is not
  /// touched then, as its pages past the file's new end would raise SIGBUS.
  bool Copy(size_t offset, size_t size, char* out) const;

  /// Lets the pages that lie wholly inside text()[begin, end) go from the
  /// process's memory (a mapped file: they are read again from the page
  /// cache if touched); nothing for text read into memory.
  void Release(size_t begin, size_t end) const;

 private:
  int fd_ = -1;  // open while the file is mapped, for Copy
  void* map_ = nullptr;
  size_t map_size_ = 0;
  std::string read_;
  std::string_view text_;
};

}  // namespace tirefit

#endif  // TIREFIT_SRC_IO_FILE_TEXT_H_
