#ifndef TIREFIT_APPS_DATASET_CACHE_H_
#define TIREFIT_APPS_DATASET_CACHE_H_

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "tirefit/io/data_file.h"
#include "tirefit/io/dataset.h"

namespace tirefit::cli {

/// The data files of a batch, each read once however many rows use it, and
/// released when the last of those rows is done. A file is known by its path
/// and the options that read it (the same path read with other units is
/// another entry), and is read keeping the columns its rows read, all of
/// them if one row needs every column. Every AddUse comes first, on one
/// thread; then Get and Release may be called from several threads, each
/// locking only its file's entry (one lock for all of them was contended
/// by every row of a batch of small fits).
class DatasetCache {
 public:
  /// The key of `path` read with `options`.
  static std::string Key(const std::string& path, const std::string& options);

  /// Counts one more row that will Get `key` and read `columns` of it
  /// (empty: every column). Call for every row before the rows run, not
  /// while any does.
  void AddUse(const std::string& key, const std::vector<std::string>& columns);

  /// The file of `key`: read (ReadDataFile with `options`, keeping the
  /// columns of every AddUse) by the first caller, while later callers wait
  /// for it; every caller gets the same dataset, or the same error.
  Status Get(const std::string& key, const std::string& path, const DataFileOptions& options,
             std::shared_ptr<const Dataset>* dataset);

  /// One row of `key` is done with it; the last frees the dataset.
  void Release(const std::string& key);

 private:
  struct Entry {
    /// Guards read, status, dataset and uses; held while the file is read,
    /// by the first caller, while later ones wait on it. (A mutex, not a
    /// std::once_flag: glibc's call_once makes a futex call every time it
    /// runs, one system call a row.)
    std::mutex mutex;
    bool read = false;
    Status status;
    std::shared_ptr<const Dataset> dataset;
    int uses = 0;
    std::set<std::string> columns;  // of every use (set by AddUse only)
    bool every_column = false;      // a use read every column
  };
  /// The entry of `key` (AddUse's): entries_ is not changed once rows run.
  Entry* Find(const std::string& key) const;

  std::map<std::string, std::unique_ptr<Entry>> entries_;
};

}  // namespace tirefit::cli

#endif  // TIREFIT_APPS_DATASET_CACHE_H_
