#ifndef TIREFIT_IO_FILE_IO_H_
#define TIREFIT_IO_FILE_IO_H_

#include <string>
#include <vector>

#include "tirefit/status.h"

namespace tirefit {

/// Reads a whole regular file. Missing files, directories and read errors
/// return kIoError naming the path.
Status ReadFileToString(const std::string& path, std::string* contents);

/// Writes `contents` to `path` so that readers see either the old file or the
/// complete new one, never a part: the text goes to a temporary file in the
/// same directory (created under the process's umask, as any new file), which
/// is synced to disk and then renamed over `path`, so that a crash leaves the
/// old file or the new one. Nothing is left behind on failure.
Status WriteFileAtomically(const std::string& path, const std::string& contents);

/// One file to write: its path and its whole contents.
struct FileContents {
  std::string path;
  std::string contents;
};

/// When the files WriteFilesAtomically writes reach the disk.
enum class FileSync {
  /// Each file and its folder are synced before the call returns, so that
  /// a crash of the machine right after leaves the old file or the new one.
  kEach,
  /// The files are renamed into place unsynced (a reader, or a process
  /// killed, still sees the old file or the whole new one); the caller
  /// makes them durable later with SyncFileSystems, once for many files. An
  /// fsync costs about 1.5 ms on a VM's disk: a batch of 1000 small fits,
  /// each writing its JSON report, spent most of its time in them.
  kLater,
};

/// Writes several files all or nothing, each as WriteFileAtomically writes
/// one, but every temporary file is written (and, with FileSync::kEach,
/// synced) before any is renamed. A path that is a directory, a path given
/// twice (kInvalidInput), a folder that does not exist or a full disk
/// (kIoError) leaves every file as it was and no temporary file behind.
/// (Only a rename that fails after another succeeded, which takes a folder
/// changed under the process, can leave a part written.)
Status WriteFilesAtomically(const std::vector<FileContents>& files,
                            FileSync sync = FileSync::kEach);

/// Flushes to disk the file systems that hold `paths` (syncfs through each
/// path's folder, once per file system), making files written with
/// FileSync::kLater durable. kIoError naming the first path whose folder
/// cannot be opened or whose file system cannot be synced.
Status SyncFileSystems(const std::vector<std::string>& paths);

}  // namespace tirefit

#endif  // TIREFIT_IO_FILE_IO_H_
