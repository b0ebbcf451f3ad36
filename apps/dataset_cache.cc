#include "dataset_cache.h"

#include <glog/logging.h>

namespace tirefit::cli {

std::string DatasetCache::Key(const std::string& path, const std::string& options) {
  return path + '\0' + options;
}

void DatasetCache::AddUse(const std::string& key, const std::vector<std::string>& columns) {
  std::unique_ptr<Entry>& entry = entries_[key];
  if (entry == nullptr) entry = std::make_unique<Entry>();
  ++entry->uses;
  entry->every_column = entry->every_column || columns.empty();
  entry->columns.insert(columns.begin(), columns.end());
}

DatasetCache::Entry* DatasetCache::Find(const std::string& key) const {
  const auto it = entries_.find(key);
  CHECK(it != entries_.end()) << "DatasetCache: a key without AddUse";
  return it->second.get();
}

Status DatasetCache::Get(const std::string& key, const std::string& path,
                         const DataFileOptions& options, std::shared_ptr<const Dataset>* dataset) {
  Entry* entry = Find(key);
  std::lock_guard<std::mutex> lock(entry->mutex);
  CHECK(entry->uses > 0) << "DatasetCache::Get after the last Release";
  if (!entry->read) {
    DataFileOptions kept = options;
    kept.columns.clear();
    if (!entry->every_column) kept.columns.assign(entry->columns.begin(), entry->columns.end());
    auto read = std::make_shared<Dataset>();
    entry->status = ReadDataFile(path, kept, read.get());
    if (entry->status.ok()) entry->dataset = std::move(read);
    entry->read = true;
  }
  *dataset = entry->dataset;
  return entry->status;
}

void DatasetCache::Release(const std::string& key) {
  Entry* entry = Find(key);
  std::lock_guard<std::mutex> lock(entry->mutex);
  CHECK(entry->uses > 0) << "DatasetCache::Release without a use";
  if (--entry->uses == 0) entry->dataset.reset();
}

}  // namespace tirefit::cli
