#include "tirefit/io/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <random>
#include <set>

#include "io/file_text.h"
#include "io/temporary_file.h"

namespace tirefit {
namespace {

Status IoError(const std::string& path, const std::string& what) {
  return Status::IoError(path + ": " + what);
}

std::string ErrnoText() { return std::strerror(errno); }

}  // namespace

Status ReadFileToString(const std::string& path, std::string* contents) {
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return IoError(path, "cannot open: " + ErrnoText());
  struct stat info;
  const Status status = fstat(fd, &info) != 0 ? IoError(path, "cannot open: " + ErrnoText())
                                               : ReadOpenFile(fd, info, path, contents);
  close(fd);
  return status;
}

int CreateTemporary(const std::string& path, std::string* temporary) {
  std::random_device random;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const uint64_t bits = (static_cast<uint64_t>(random()) << 32) ^ random();
    char suffix[32];
    std::snprintf(suffix, sizeof(suffix), ".tmp.%016llx", static_cast<unsigned long long>(bits));
    *temporary = path + suffix;
    const int fd = open(temporary->c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

namespace {

// The folder of `path`: "." for a bare name.
std::string FolderOf(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

// Makes a rename in the folder of `path` durable: best effort, as not every
// file system lets a folder be synced.
void SyncFolderOf(const std::string& path) {
  const int fd = open(FolderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  fsync(fd);
  close(fd);
}

// Writes `contents` to a fresh temporary file beside `path`, synced to disk
// when `sync` says so, and closed; its name goes to *temporary. Nothing is
// left behind on failure.
Status WriteTemporary(const std::string& path, const std::string& contents, FileSync sync,
                      std::string* temporary) {
  const int fd = CreateTemporary(path, temporary);
  if (fd < 0) return IoError(path, "cannot create a temporary file beside it: " + ErrnoText());
  size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string error = ErrnoText();
      close(fd);
      unlink(temporary->c_str());
      return IoError(path, "write error: " + error);
    }
    written += static_cast<size_t>(n);
  }
  // The data reach the disk before the name does: a crash leaves the old
  // file or the new one, never an empty one.
  const bool synced = sync == FileSync::kLater || fsync(fd) == 0;
  const std::string sync_error = synced ? "" : ErrnoText();
  const bool closed = close(fd) == 0;
  if (!synced || !closed) {
    const std::string error = synced ? ErrnoText() : sync_error;
    unlink(temporary->c_str());
    return IoError(path, "cannot write: " + error);
  }
  return Status::Ok();
}

// Refuses what would fail only at the rename, after other files were
// renamed: a destination that is a directory, one destination twice.
Status CheckDestinations(const std::vector<FileContents>& files) {
  for (size_t i = 0; i < files.size(); ++i) {
    struct stat info;
    if (stat(files[i].path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
      return Status::InvalidInput(files[i].path + ": is a directory, not a file");
    }
    for (size_t j = 0; j < i; ++j) {
      struct stat other;
      const bool same_file = stat(files[j].path.c_str(), &other) == 0 &&
                             stat(files[i].path.c_str(), &info) == 0 &&
                             other.st_dev == info.st_dev && other.st_ino == info.st_ino;
      if (files[i].path == files[j].path || same_file) {
        return Status::InvalidInput(files[i].path + ": named for two outputs");
      }
    }
  }
  return Status::Ok();
}

void RemoveAll(const std::vector<std::string>& temporaries, size_t from) {
  for (size_t i = from; i < temporaries.size(); ++i) unlink(temporaries[i].c_str());
}

}  // namespace

Status WriteFileAtomically(const std::string& path, const std::string& contents) {
  return WriteFilesAtomically({{path, contents}});
}

Status WriteFilesAtomically(const std::vector<FileContents>& files, FileSync sync) {
  Status status = CheckDestinations(files);
  if (!status.ok()) return status;
  std::vector<std::string> temporaries;
  for (const FileContents& file : files) {
    std::string temporary;
    status = WriteTemporary(file.path, file.contents, sync, &temporary);
    if (!status.ok()) {
      RemoveAll(temporaries, 0);
      return status;
    }
    temporaries.push_back(temporary);
  }
  for (size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), files[i].path.c_str()) != 0) {
      const std::string error = ErrnoText();
      RemoveAll(temporaries, i);
      return IoError(files[i].path, "cannot write: " + error);
    }
  }
  if (sync == FileSync::kEach) {
    for (const FileContents& file : files) SyncFolderOf(file.path);
  }
  return Status::Ok();
}

Status SyncFileSystems(const std::vector<std::string>& paths) {
  // Each folder opened once (a batch's rows mostly write into a few), each
  // file system synced once.
  std::set<std::string> folders;
  std::set<dev_t> synced;
  for (const std::string& path : paths) {
    const std::string folder = FolderOf(path);
    if (!folders.insert(folder).second) continue;
    const int fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return IoError(path, "cannot sync its folder: " + ErrnoText());
    struct stat info;
    bool ok = fstat(fd, &info) == 0;
    if (ok && synced.insert(info.st_dev).second) ok = syncfs(fd) == 0;
    const std::string error = ok ? "" : ErrnoText();
    close(fd);
    if (!ok) return IoError(path, "cannot sync its folder: " + error);
  }
  return Status::Ok();
}

}  // namespace tirefit
