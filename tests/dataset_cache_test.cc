// The batch's DatasetCache (apps/dataset_cache.h): each file read once for
// all the rows that use it, the same dataset or error for every caller, and
// freed after the last row.

#include "dataset_cache.h"

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.h"

namespace tirefit::cli {
namespace {

class DatasetCacheTest : public testing::CliFixture {
 protected:
  std::string WriteData() {
    const std::string path = Path("d.csv");
    testing::WriteFile(path, "slip_ratio,fz,fx\n0.1,1000,800\n0.2,1000,900\n");
    return path;
  }
};

TEST_F(DatasetCacheTest, ReadsAFileOnceForEveryRowThatUsesIt) {
  const std::string path = WriteData();
  DatasetCache cache;
  const std::string key = DatasetCache::Key(path, "csv");
  for (int row = 0; row < 3; ++row) cache.AddUse(key, {});
  std::shared_ptr<const Dataset> first, second, third;
  ASSERT_TRUE(cache.Get(key, path, DataFileOptions(), &first).ok());
  EXPECT_EQ(first->num_rows(), 2);
  // Gone from the disk: the later rows still get it, so it was not read again.
  ASSERT_EQ(std::remove(path.c_str()), 0);
  ASSERT_TRUE(cache.Get(key, path, DataFileOptions(), &second).ok());
  EXPECT_EQ(second.get(), first.get());
  // Freed after the last of its three rows.
  std::weak_ptr<const Dataset> kept = first;
  first.reset();
  second.reset();
  cache.Release(key);
  cache.Release(key);
  ASSERT_TRUE(cache.Get(key, path, DataFileOptions(), &third).ok());
  third.reset();
  EXPECT_FALSE(kept.expired());
  cache.Release(key);
  EXPECT_TRUE(kept.expired());
}

TEST_F(DatasetCacheTest, EveryThreadGetsTheSameDataset) {
  const std::string path = WriteData();
  DatasetCache cache;
  const std::string key = DatasetCache::Key(path, "");
  constexpr int kThreads = 8;
  for (int t = 0; t < kThreads; ++t) cache.AddUse(key, {});
  std::vector<std::shared_ptr<const Dataset>> got(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] { EXPECT_TRUE(cache.Get(key, path, DataFileOptions(), &got[t]).ok()); });
  }
  for (std::thread& thread : threads) thread.join();
  for (int t = 1; t < kThreads; ++t) EXPECT_EQ(got[t].get(), got[0].get());
}

TEST_F(DatasetCacheTest, AnErrorIsEveryRowsError) {
  const std::string path = Path("nosuch.csv");
  DatasetCache cache;
  const std::string key = DatasetCache::Key(path, "");
  cache.AddUse(key, {});
  cache.AddUse(key, {});
  std::shared_ptr<const Dataset> dataset;
  const Status first = cache.Get(key, path, DataFileOptions(), &dataset);
  EXPECT_FALSE(first.ok());
  EXPECT_NE(first.message().find("nosuch.csv"), std::string::npos) << first.message();
  testing::WriteFile(path, "slip_ratio,fz,fx\n0.1,1000,800\n");  // too late: read once
  EXPECT_EQ(cache.Get(key, path, DataFileOptions(), &dataset).message(), first.message());
}

TEST_F(DatasetCacheTest, KeepsTheColumnsOfAllItsRowsOrEveryColumn) {
  const std::string path = Path("wide.csv");
  testing::WriteFile(path, "a,b,c,d\n1,2,3,4\n5,6,7,8\n");
  auto read = [&](const std::vector<std::vector<std::string>>& uses) {
    DatasetCache cache;
    const std::string key = DatasetCache::Key(path, "");
    for (const std::vector<std::string>& columns : uses) cache.AddUse(key, columns);
    std::shared_ptr<const Dataset> dataset;
    EXPECT_TRUE(cache.Get(key, path, DataFileOptions(), &dataset).ok());
    return dataset->column_names();
  };
  // The union of the rows' columns, in the file's order.
  EXPECT_EQ(read({{"c"}, {"a", "c"}}), (std::vector<std::string>{"a", "c"}));
  // A row that reads every column (an empty list) gets them all.
  EXPECT_EQ(read({{"b"}, {}}), (std::vector<std::string>{"a", "b", "c", "d"}));
}

TEST_F(DatasetCacheTest, OtherOptionsAreAnotherEntry) {
  EXPECT_NE(DatasetCache::Key("a.csv", "units=FZ:kN"), DatasetCache::Key("a.csv", ""));
  EXPECT_NE(DatasetCache::Key("a.csv", ""), DatasetCache::Key("b.csv", ""));
}

}  // namespace
}  // namespace tirefit::cli
