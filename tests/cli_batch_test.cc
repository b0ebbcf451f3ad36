// tirefit batch, run as a user runs it: a manifest of fits, the summary,
// threads, shards and their merge, --resume, and the manifests it refuses.

#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace tirefit::testing {
namespace {

using Json = nlohmann::json;

// The summary CSV's lines without their seconds column (the one column
// that may differ between runs).
std::vector<std::string> WithoutSeconds(const std::string& csv) {
  std::vector<std::string> lines;
  size_t begin = 0;
  while (begin < csv.size()) {
    const size_t end = csv.find('\n', begin);
    std::string line = csv.substr(begin, end - begin);
    // id,status,exit_code,chi2,rms,iterations,seconds,message: drop field 7
    // (ids and statuses here hold no comma or quote).
    size_t comma = 0;
    for (int i = 0; i < 6; ++i) comma = line.find(',', comma) + 1;
    const size_t next = line.find(',', comma);
    lines.push_back(line.substr(0, comma) + line.substr(next + 1));
    begin = end + 1;
  }
  return lines;
}

class BatchTest : public CliFixture {
 protected:
  // Five Magic Trick datasets with known (A, B, P), seeded noise; the
  // manifest fits each with its own json, and row 2 twice (two rows of one
  // file, different free sets).
  void SetUp() override {
    CliFixture::SetUp();
    const char* truths[] = {"A=9,B=30,P=2.3", "A=10,B=32,P=2.5", "A=8.5,B=29,P=2.2",
                            "A=9.5,B=31,P=2.4", "A=11,B=33,P=2.6"};
    for (int i = 0; i < 5; ++i) {
      const std::string name = "run" + std::to_string(i) + ".csv";
      Synth(name, {"--model=magic-trick", std::string("--params=") + truths[i], "--noise=20",
                   "--seed=" + std::to_string(i + 1)});
    }
    manifest_ = "id,data,model,free,json,max-iterations,seeding,start\n";
    for (int i = 0; i < 5; ++i) {
      const std::string n = std::to_string(i);
      manifest_ += "r" + n + "," + Path("run" + n + ".csv") + ",magic-trick,," +
                   Path("r" + n + ".json") + ",,,\n";
    }
    manifest_ += "r2-AB," + Path("run2.csv") + ",magic-trick,\"A,B\"," + Path("r2-AB.json") + ",,,\n";
    WriteFile(Path("m.csv"), manifest_);
  }

  Result Batch(std::vector<std::string> flags) const {
    flags.insert(flags.begin(), {"batch", "--manifest=" + Path("m.csv")});
    return Run(flags);
  }

  std::string manifest_;
};

TEST_F(BatchTest, FitsEveryRowAndSummarisesInManifestOrder) {
  const Result result = Batch({"--summary=" + Path("s.csv")});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string csv = ReadFile(Path("s.csv"));
  const std::vector<std::string> lines = WithoutSeconds(csv);
  ASSERT_EQ(lines.size(), 7u) << csv;
  EXPECT_EQ(lines[0], "id,status,exit_code,chi2,rms,iterations,message");
  const char* ids[] = {"r0", "r1", "r2", "r3", "r4", "r2-AB"};
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(lines[i + 1].substr(0, lines[i + 1].find(',')), ids[i]);
  // The round trip: each fit recovers the (A, B, P) its data were made from
  // (noise 20 N on forces of thousands: within 2 %).
  const double truth_a[] = {9, 10, 8.5, 9.5, 11};
  for (int i = 0; i < 5; ++i) {
    const Json json = Json::parse(ReadFile(Path("r" + std::to_string(i) + ".json")));
    EXPECT_NEAR(json["params"]["A"].get<double>(), truth_a[i], 0.02 * truth_a[i]) << i;
    EXPECT_TRUE(json["converged"].get<bool>());
  }
  // Each row's numbers are those of its own json: the fit `fit` writes.
  const Json r1 = Json::parse(ReadFile(Path("r1.json")));
  EXPECT_NE(csv.find("r1,ok,0," + r1["chi2"].dump() + "," + r1["rms"].dump() + "," +
                     r1["iterations"].dump() + ","),
            std::string::npos)
      << csv;
  // The table on stdout and the count of each status.
  EXPECT_NE(result.out.find("6 fits: 6 ok, 0 failed, 0 input errors"), std::string::npos)
      << result.out;
  // Not a terminal: a progress line per tenth, the last with every fit.
  EXPECT_NE(result.err.find("tirefit: batch: [####################] 6/6 fits, 0 failed"),
            std::string::npos)
      << result.err;
}

TEST_F(BatchTest, OnATerminalTheProgressIsOneLineRedrawn) {
  // stderr on a pseudo-terminal (util-linux's script(1) records what the
  // terminal received): each drawing returns to the line's start and
  // clears what is left of it, and only the last ends the line.
  const std::string typescript = Path("typescript");
  const std::string command = ShellQuote(TIREFIT_CLI) + " batch --manifest=" +
                              ShellQuote(Path("m.csv")) + " >/dev/null";
  ASSERT_EQ(std::system(("script -qec " + ShellQuote(command) + " " + ShellQuote(typescript) +
                         " >/dev/null 2>&1").c_str()),
            0);
  const std::string screen = ReadFile(typescript);
  const std::string last = "\rtirefit: batch: [####################] 6/6 fits, 0 failed, ";
  const size_t first_draw = screen.find("\rtirefit: batch: [");
  const size_t final_draw = screen.find(last);
  ASSERT_NE(first_draw, std::string::npos) << screen;
  ASSERT_NE(final_draw, std::string::npos) << screen;
  const size_t end = screen.find('\n', final_draw);
  ASSERT_NE(end, std::string::npos) << screen;
  // The drawings, each ending in "erase to the end of the line", on one line.
  const std::string drawn = screen.substr(first_draw, end - first_draw);
  EXPECT_EQ(drawn.find('\n'), std::string::npos) << drawn;
  EXPECT_NE(drawn.find("\033[K"), std::string::npos) << drawn;
  EXPECT_EQ(drawn.find("ETA", final_draw - first_draw), std::string::npos) << drawn;  // done
}

TEST_F(BatchTest, ARowFitsAsTirefitFitFitsIt) {
  ASSERT_EQ(Batch({"--summary=" + Path("s.csv")}).exit_code, 0);
  // The same row run alone, on one thread as batch runs each fit.
  const Json alone = RunJson({"fit", "--data=" + Path("run2.csv"), "--model=magic-trick",
                              "--free=A,B", "--threads=1"});
  const Json row = Json::parse(ReadFile(Path("r2-AB.json")));
  EXPECT_EQ(row["params"], alone["params"]);
  EXPECT_EQ(row["chi2"], alone["chi2"]);
  EXPECT_EQ(row["iterations"], alone["iterations"]);
  // A row with a json estimates the standard errors fit reports (a row
  // without one skips them: its summary line has none).
  ASSERT_TRUE(alone.contains("standard_errors"));
  ASSERT_TRUE(row.contains("standard_errors")) << row.dump();
  EXPECT_EQ(row["standard_errors"], alone["standard_errors"]);
  EXPECT_EQ(row["correlation"], alone["correlation"]);
}

TEST_F(BatchTest, ResultsDoNotDependOnTheThreadCount) {
  ASSERT_EQ(Batch({"--threads=1", "--summary=" + Path("one.csv")}).exit_code, 0);
  ASSERT_EQ(Batch({"--threads=3", "--summary=" + Path("three.csv")}).exit_code, 0);
  EXPECT_EQ(WithoutSeconds(ReadFile(Path("one.csv"))), WithoutSeconds(ReadFile(Path("three.csv"))));
}

TEST_F(BatchTest, MergedShardsEqualOneProcess) {
  ASSERT_EQ(Batch({"--summary=" + Path("all.csv")}).exit_code, 0);
  for (const char* k : {"0", "1", "2", "3"}) {
    // 6 rows in 4 shards: shards 0 and 1 get two rows, 2 and 3 one each.
    const Result shard = Batch({std::string("--shard=") + k + "/4",
                                "--summary=" + Path(std::string("s") + k + ".csv")});
    ASSERT_EQ(shard.exit_code, 0) << shard.err;
  }
  EXPECT_EQ(WithoutSeconds(ReadFile(Path("s2.csv"))).size(), 2u);  // header and r2
  // The shards listed out of order: the manifest gives the order.
  const Result merge =
      Batch({"--merge=" + Path("s3.csv") + "," + Path("s1.csv") + "," + Path("s0.csv") + "," +
                 Path("s2.csv"),
             "--summary=" + Path("merged.csv")});
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  EXPECT_EQ(WithoutSeconds(ReadFile(Path("merged.csv"))), WithoutSeconds(ReadFile(Path("all.csv"))));
  // A missing shard is refused, naming a row it lacks.
  const Result partial = Batch({"--merge=" + Path("s0.csv"), "--summary=" + Path("p.csv")});
  EXPECT_EQ(partial.exit_code, 2);
  EXPECT_NE(partial.err.find("row 'r1'"), std::string::npos) << partial.err;
  ExpectOneLine(partial.err);
  EXPECT_FALSE(Exists(Path("p.csv")));
}

TEST_F(BatchTest, JsonSummariesMergeWithTheirParameters) {
  ASSERT_EQ(Batch({"--summary=" + Path("all.json")}).exit_code, 0);
  ASSERT_EQ(Batch({"--shard=0/2", "--summary=" + Path("a.json")}).exit_code, 0);
  ASSERT_EQ(Batch({"--shard=1/2", "--summary=" + Path("b.json")}).exit_code, 0);
  ASSERT_EQ(Batch({"--merge=" + Path("a.json") + "," + Path("b.json"),
                   "--summary=" + Path("merged.json")})
                .exit_code,
            0);
  Json all = Json::parse(ReadFile(Path("all.json")));
  Json merged = Json::parse(ReadFile(Path("merged.json")));
  for (Json* summary : {&all, &merged}) {
    for (Json& row : (*summary)["rows"]) row.erase("seconds");
  }
  EXPECT_EQ(all, merged);
  const Json r0 = Json::parse(ReadFile(Path("r0.json")));
  EXPECT_EQ(all["rows"][0]["params"], r0["params"]);
}

TEST_F(BatchTest, ResumeRunsOnlyTheRowsWithoutCompleteOutputs) {
  ASSERT_EQ(Batch({"--summary=" + Path("first.csv")}).exit_code, 0);
  struct stat before;
  ASSERT_EQ(stat(Path("r0.json").c_str(), &before), 0);
  std::remove(Path("r3.json").c_str());  // as if interrupted before row r3 ended
  const Result resumed = Batch({"--resume", "--summary=" + Path("second.csv")});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("5 of 6 rows resumed from their outputs"), std::string::npos)
      << resumed.err;
  EXPECT_NE(resumed.err.find("1/1 fits"), std::string::npos) << resumed.err;
  EXPECT_TRUE(Exists(Path("r3.json")));
  struct stat after;
  ASSERT_EQ(stat(Path("r0.json").c_str(), &after), 0);
  EXPECT_EQ(before.st_ino, after.st_ino);  // not rewritten: a rename would change it
  EXPECT_EQ(WithoutSeconds(ReadFile(Path("first.csv"))), WithoutSeconds(ReadFile(Path("second.csv"))));
}

TEST_F(BatchTest, ResumeRunsARowWhoseOutputIsEmpty) {
  // A batch syncs its rows' files once, after the last row: a machine that
  // crashed before can leave a file renamed into place but empty. Such an
  // output is not complete, and its row runs again.
  WriteFile(Path("one.csv"), "id,data,model,json,residuals\nr0," + Path("run0.csv") +
                                 ",magic-trick," + Path("one.json") + "," + Path("one-res.csv") + "\n");
  const std::vector<std::string> batch = {"batch", "--manifest=" + Path("one.csv"), "--resume"};
  ASSERT_EQ(Run(batch).exit_code, 0);
  const std::string residuals = ReadFile(Path("one-res.csv"));
  ASSERT_FALSE(residuals.empty());
  WriteFile(Path("one-res.csv"), "");
  const Result resumed = Run(batch);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(resumed.err.find("resumed from their outputs"), std::string::npos) << resumed.err;
  EXPECT_EQ(ReadFile(Path("one-res.csv")), residuals);
}

TEST_F(BatchTest, ABadRowDoesNotStopTheOthers) {
  WriteFile(Path("m.csv"),
            manifest_ + "missing," + Path("nosuch.csv") + ",magic-trick,,,,,\n" +
                "typo," + Path("run0.csv") + ",magic-trick,,,many,,\n" +
                "short," + Path("run0.csv") + ",magic-trick,,,1,none,\"A=5,B=20,P=1.8\"\n");
  const Result result = Batch({"--summary=" + Path("s.csv")});
  EXPECT_EQ(result.exit_code, 2) << result.err;  // the worst row: an input error
  const std::string csv = ReadFile(Path("s.csv"));
  EXPECT_NE(csv.find("missing,input-error,2,,,,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("nosuch.csv: cannot open"), std::string::npos) << csv;
  // A cell fit would refuse on the command line, refused as fit refuses it,
  // naming the manifest's line.
  EXPECT_NE(csv.find("m.csv:9: fit: invalid value 'many' for --max-iterations"),
            std::string::npos)
      << csv;
  // One iteration from far off cannot converge: a failed fit, exit code 1.
  EXPECT_NE(csv.find("short,failed,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("did not converge"), std::string::npos) << csv;
  EXPECT_NE(csv.find("r4,ok,0,"), std::string::npos) << csv;
  EXPECT_TRUE(Exists(Path("r4.json")));
  EXPECT_NE(result.out.find("9 fits: 6 ok, 1 failed, 2 input errors"), std::string::npos)
      << result.out;
}

TEST_F(BatchTest, EachRowsFilesAreCheckedAgainstItsInputs) {
  // Rows that differ only in their files share one parse of their other
  // cells; each row's own files are still checked as fit checks them: row
  // "self" would write the .tir it reads (an input error, as `tirefit fit`
  // refuses it), row "copy" writes another file and fits.
  const std::string tir = Path("mf61.tir");
  WriteFile(tir, ReadFile(std::string(TIREFIT_DATASETS_DIR) + "/MagicFormula61_Paramerters.tir"));
  const std::string run = std::string(TIREFIT_DATASETS_DIR) + "/mf61-rig-run.dat";
  WriteFile(Path("tir.csv"), "id,data,tir,free,where,tir-out\n"
                             "copy," + run + "," + tir + ",Fy0,\"ET:30..,SR:0..0\"," + Path("copy.tir") + "\n"
                             "self," + run + "," + tir + ",Fy0,\"ET:30..,SR:0..0\"," + tir + "\n");
  const Result result = Run({"batch", "--manifest=" + Path("tir.csv"), "--summary=" + Path("s.csv")});
  EXPECT_EQ(result.exit_code, 2) << result.err;
  const std::string csv = ReadFile(Path("s.csv"));
  EXPECT_NE(csv.find("copy,ok,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("self,input-error,2,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("tir.csv:3: fit: --tir-out=" + tir + " is the file --tir reads"), std::string::npos)
      << csv;
  EXPECT_TRUE(Exists(Path("copy.tir")));
}

TEST_F(BatchTest, AFailedFitIsExitCodeOne) {
  WriteFile(Path("m.csv"), "id,data,model,max-iterations,seeding,start\nshort," +
                               Path("run0.csv") + ",magic-trick,1,none,\"A=5,B=20,P=1.8\"\nfine," +
                               Path("run1.csv") + ",magic-trick,,,\n");
  EXPECT_EQ(Batch({}).exit_code, 1);
}

TEST_F(BatchTest, AnUnusableManifestIsRefusedBeforeAnyFit) {
  const std::string data = Path("run0.csv");
  const std::string json = Path("x.json");
  const struct {
    std::string manifest;
    std::string message;
  } cases[] = {
      {"data,model\n" + data + ",magic-trick\n", "m.csv:1: no 'id' column"},
      {"id,model\na,magic-trick\n", "m.csv:1: no 'data' column"},
      {"id,data,max-iteration\na," + data + ",3\n",
       "m.csv:1: column 'max-iteration': fit: unknown flag --max-iteration; did you mean "
       "--max-iterations?"},
      {"id,data,threads\na," + data + ",2\n", "m.csv:1: column 'threads': not a row's flag"},
      {"id,data,tir-out,tir_out\na," + data + ",a.tir,b.tir\n",
       "m.csv:1: columns 'tir-out' and 'tir_out' set the same flag"},
      {"id,data\na," + data + "\na," + data + "\n", "m.csv:3: id 'a' is also the id of line 2"},
      {"id,data\n," + data + "\n", "m.csv:2: the row has no id"},
      {"id,data,json\na," + data + "," + json + "\nb," + data + "," + json + "\n",
       "m.csv:3: json '" + json + "' is also written by "},
      {"id,data\na," + data + ",extra\n", "m.csv:2: 3 cells where the header has 2"},
      {"id,data,free\na," + data + ",\"A,B\n", "m.csv:2:"},
      {"", "m.csv: no header line"},
  };
  for (const auto& c : cases) {
    WriteFile(Path("m.csv"), c.manifest);
    const Result result = Batch({"--summary=" + Path("s.csv")});
    EXPECT_EQ(result.exit_code, 2) << c.manifest;
    EXPECT_NE(result.err.find(c.message), std::string::npos) << result.err;
    ExpectOneLine(result.err);
    EXPECT_FALSE(Exists(Path("s.csv"))) << c.manifest;
    EXPECT_FALSE(Exists(json)) << c.manifest;
    EXPECT_TRUE(result.out.empty()) << result.out;
  }
}

TEST_F(BatchTest, RefusesBadFlags) {
  const struct {
    std::vector<std::string> flags;
    std::string message;
  } cases[] = {
      {{"--shard=2/2"}, "--shard: '2/2' is not K/N with 0 <= K < N"},
      {{"--shard=1"}, "--shard: '1' is not K/N"},
      {{"--summary=" + Path("s.txt")}, "--summary: " + Path("s.txt") + ": name a .csv or a .json"},
      {{"--summary=" + Path("m.csv")}, "is the file --manifest reads"},
      {{"--merge=" + Path("s0.csv")}, "--summary: required with --merge"},
  };
  for (const auto& c : cases) {
    const Result result = Batch(c.flags);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_NE(result.err.find(c.message), std::string::npos) << result.err;
    ExpectOneLine(result.err);
  }
  const Result none = Run({"batch"});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("--manifest: required"), std::string::npos) << none.err;
}

}  // namespace
}  // namespace tirefit::testing
