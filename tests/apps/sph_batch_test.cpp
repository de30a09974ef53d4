// sph-batch end to end: failure isolation, resume after a killed batch, MPI against serial,
// the dry run and bad batch files. Each test works in its own folder under runs/.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sph/io/checkpoint.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kCases = SPH_BATCH_CASES_DIR;

fs::path workDir(const std::string& name) {
  const fs::path d = fs::path(SPH_BATCH_WORK_DIR) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Runs a command line, output into `log`; returns the exit status.
int run(const std::string& args, const fs::path& log, const std::string& prefix = "") {
  const std::string env = SPH_SANITIZER_ENV;  // sanitizer build: Open MPI's leaks suppressed
  const std::string cmd = env + prefix + "\"" + SPH_BATCH_EXE + "\" " + args + " > \"" + log.string() + "\" 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The CSV table without comment lines and without the wall_time_s column (the only column
/// that may differ between two runs of the same cases).
std::vector<std::vector<std::string>> table(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  long wallColumn = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (const char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else cell += c;
    }
    cells.push_back(cell);
    if (rows.empty()) {
      for (std::size_t k = 0; k < cells.size(); ++k) {
        if (cells[k] == "wall_time_s") wallColumn = static_cast<long>(k);
      }
    }
    if (wallColumn >= 0) cells.erase(cells.begin() + wallColumn);
    rows.push_back(cells);
  }
  return rows;
}

std::string cellOf(const std::vector<std::vector<std::string>>& t, std::size_t row, const std::string& col) {
  for (std::size_t k = 0; k < t.front().size(); ++k) {
    if (t.front()[k] == col) return t.at(row).at(k);
  }
  return "<no column " + col + ">";
}

/// The time series of the JSON table (every case, every column).
json series(const fs::path& dir) {
  const json doc = json::parse(slurp(dir / "outcomes.json"));
  json out = json::array();
  for (const json& c : doc["cases"]) out.push_back(c["time_series"]);
  return out;
}

TEST(SphBatch, BadAndDivergingCasesAreRecordedAndTheOthersFinish) {
  const fs::path d = workDir("one_bad");
  ASSERT_EQ(run((kCases / "one_bad_case.json").string() + " -o " + (d / "out").string() + " --threads 1 --snapshots",
                d / "log.txt"),
            0)
      << slurp(d / "log.txt");
  // Snapshots when asked: one per outcome frame (initial, t* = 0, 0.1, 0.2, 0.3) and the XDMF index.
  EXPECT_TRUE(fs::exists(d / "out" / "snapshots" / "first" / "particles.xdmf"));
  EXPECT_TRUE(fs::exists(d / "out" / "snapshots" / "third" / "snapshots" / "snap_000004.h5"));
  const auto t = table(d / "out" / "outcomes.csv");
  ASSERT_EQ(t.size(), 5u);  // header + 4 cases
  EXPECT_EQ(cellOf(t, 1, "case"), "first");
  EXPECT_EQ(cellOf(t, 1, "status"), "ok");
  EXPECT_EQ(cellOf(t, 2, "case"), "uncalibrated-angle");
  EXPECT_EQ(cellOf(t, 2, "status"), "invalid");
  EXPECT_NE(cellOf(t, 2, "message").find("calibrated range"), std::string::npos) << cellOf(t, 2, "message");
  EXPECT_EQ(cellOf(t, 2, "beta_max"), "nan");  // a failed case reports no outcomes
  EXPECT_EQ(cellOf(t, 3, "status"), "ok");
  EXPECT_NE(cellOf(t, 3, "regime"), "nan");
  EXPECT_EQ(cellOf(t, 4, "status"), "diverged");
  EXPECT_NE(cellOf(t, 4, "message").find("step "), std::string::npos) << cellOf(t, 4, "message");
  EXPECT_EQ(cellOf(t, 4, "beta_max"), "nan");
  const json doc = json::parse(slurp(d / "out" / "outcomes.json"));
  EXPECT_EQ(doc["cases"].size(), 4u);
  EXPECT_EQ(doc["cases"][1]["status"], "invalid");
  // The table names no writer (a rerun would rewrite it); each row names its record's build.
  EXPECT_FALSE(doc.contains("git_commit"));
  EXPECT_TRUE(doc["cases"][0]["git_commit"].is_string());
  EXPECT_TRUE(doc["cases"][0]["build_fingerprint"].is_string());
  EXPECT_EQ(doc["units"]["H_c_max"], "m");
  EXPECT_FALSE(doc["cases"][0]["time_series"]["t_star"].empty());
  EXPECT_TRUE(fs::exists(d / "out" / "outcomes_series.h5"));
  EXPECT_NE(slurp(d / "log.txt").find("2 ok, 2 failed"), std::string::npos);
}

TEST(SphBatch, ResumeAfterAKilledBatchGivesTheUninterruptedTables) {
  const fs::path d = workDir("resume");
  const std::string batch = (kCases / "small_batch.json").string();
  ASSERT_EQ(run(batch + " -o " + (d / "whole").string() + " --threads 1", d / "whole.txt"), 0) << slurp(d / "whole.txt");
  // "Killed" after one case: the tables are complete files with the others pending.
  ASSERT_EQ(run(batch + " -o " + (d / "resumed").string() + " --threads 1 --stop-after 1", d / "first.txt"), 0);
  const auto partial = table(d / "resumed" / "outcomes.csv");
  ASSERT_EQ(partial.size(), 4u);
  EXPECT_EQ(cellOf(partial, 1, "status"), "ok");
  EXPECT_EQ(cellOf(partial, 2, "status"), "pending");
  EXPECT_EQ(cellOf(partial, 3, "status"), "pending");
  const auto firstRecord = fs::last_write_time(d / "resumed" / "cases" / (cellOf(partial, 1, "hash") + ".json"));
  ASSERT_EQ(run(batch + " -o " + (d / "resumed").string() + " --threads 1", d / "second.txt"), 0);
  EXPECT_NE(slurp(d / "second.txt").find("2 to run (1 done before)"), std::string::npos) << slurp(d / "second.txt");
  EXPECT_EQ(fs::last_write_time(d / "resumed" / "cases" / (cellOf(partial, 1, "hash") + ".json")), firstRecord);
  EXPECT_EQ(table(d / "resumed" / "outcomes.csv"), table(d / "whole" / "outcomes.csv"));
  EXPECT_EQ(series(d / "resumed"), series(d / "whole"));
  // Nothing left to do: a third run runs nothing and rewrites the tables byte for byte (they
  // name the builds of their records, not the build that wrote them).
  const std::string csvBefore = slurp(d / "resumed" / "outcomes.csv");
  const std::string jsonBefore = slurp(d / "resumed" / "outcomes.json");
  ASSERT_EQ(run(batch + " -o " + (d / "resumed").string() + " --threads 1", d / "third.txt"), 0);
  EXPECT_NE(slurp(d / "third.txt").find("0 to run (3 done before)"), std::string::npos);
  EXPECT_EQ(slurp(d / "resumed" / "outcomes.csv"), csvBefore);
  EXPECT_EQ(slurp(d / "resumed" / "outcomes.json"), jsonBefore);
  EXPECT_EQ(table(d / "resumed" / "outcomes.csv"), table(d / "whole" / "outcomes.csv"));
}

// A batch killed in the middle of a case: the case resumes from its last save (an outcome
// frame) and ends as the uninterrupted run. On the whole domain bit for bit (the row, the time
// series, the steps, the snapshots); between mirror planes, whose ghosts a restart rebuilds (the
// sums then run in another order, docs/input_format.md), to round-off. The case splashes
// (droplets from t* = 0.9) and is killed before and after its first detachment, so the
// tracker's state is carried across a restart.
TEST(SphBatch, ACaseKilledMidRunResumesFromItsSaveAndEndsAsTheUninterruptedRun) {
  const fs::path d = workDir("mid_case");
  const std::string batch = (kCases / "mid_case_batch.json").string();
  ASSERT_EQ(run(batch + " -o " + (d / "whole").string() + " --threads 1 --snapshots --checkpoint-every 0", d / "whole.txt"), 0)
      << slurp(d / "whole.txt");
  const std::string out = " -o " + (d / "pieces").string() + " --threads 1 --snapshots --checkpoint-every 1e-9";
  // Saved at every frame. The whole-domain case is killed after its 6th save (t* = 0.4) and
  // after 7 more (t* = 1.1); the mirrored case after its 10th (t* = 0.8).
  EXPECT_EQ(run(batch + out + " --abort-after-checkpoints 6", d / "first.txt"), 75) << slurp(d / "first.txt");
  EXPECT_FALSE(fs::exists(d / "pieces" / "cases")) << "a killed case leaves no record";
  ASSERT_EQ(fs::exists(d / "pieces" / "partial"), true);
  EXPECT_EQ(run(batch + out + " --abort-after-checkpoints 7", d / "second.txt"), 75) << slurp(d / "second.txt");
  EXPECT_EQ(run(batch + out + " --abort-after-checkpoints 10", d / "third.txt"), 75) << slurp(d / "third.txt");
  ASSERT_EQ(run(batch + out, d / "fourth.txt"), 0) << slurp(d / "fourth.txt");
  for (const char* log : {"second.txt", "third.txt", "fourth.txt"}) {
    EXPECT_NE(slurp(d / log).find("resumed from"), std::string::npos) << slurp(d / log);
  }
  const auto whole = table(d / "whole" / "outcomes.csv"), pieces = table(d / "pieces" / "outcomes.csv");
  ASSERT_EQ(whole.size(), 3u);
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[0], whole[0]);
  EXPECT_EQ(pieces[1], whole[1]);  // the whole domain: every cell, bit for bit
  EXPECT_EQ(series(d / "pieces")[0], series(d / "whole")[0]);
  for (std::size_t k = 0; k < whole[2].size(); ++k) {  // the mirrored case: to round-off
    char* end = nullptr;
    const double a = std::strtod(whole[2][k].c_str(), &end);
    const bool number = end != whole[2][k].c_str() && *end == '\0';
    if (number && std::isfinite(a)) {
      EXPECT_NEAR(std::strtod(pieces[2][k].c_str(), nullptr), a, 1e-6 * std::abs(a)) << whole[0][k];
    } else {
      EXPECT_EQ(pieces[2][k], whole[2][k]) << whole[0][k];
    }
  }
  for (std::size_t row : {1u, 2u}) {
    EXPECT_EQ(cellOf(whole, row, "regime"), "splash");
    EXPECT_NE(cellOf(whole, row, "N_s_counted"), "0");
    EXPECT_EQ(cellOf(pieces, row, "N_s_counted"), cellOf(whole, row, "N_s_counted"));
  }
  // The records say where they were resumed; the saves are gone.
  auto resumedFrom = [&](std::size_t row) {
    const json rec = json::parse(slurp(d / "pieces" / "cases" / (cellOf(pieces, row, "hash") + ".json")));
    return rec.value("resumed_from", json::array());
  };
  ASSERT_EQ(resumedFrom(1).size(), 2u);
  EXPECT_LT(resumedFrom(1)[0]["t_star"].get<double>(), 0.9);
  EXPECT_GT(resumedFrom(1)[1]["t_star"].get<double>(), 0.9);
  ASSERT_EQ(resumedFrom(2).size(), 1u);
  EXPECT_TRUE(fs::is_empty(d / "pieces" / "partial"));
  // Every frame's snapshot, once: the save follows the frame's snapshot, and a resumed series
  // keeps those up to the restart time.
  auto snapshots = [](const fs::path& run, const std::string& name) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(run / "snapshots" / name / "snapshots")) {
      names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  };
  for (const std::string name : {"wet-splash", "wet-splash-mirror"}) {
    EXPECT_EQ(snapshots(d / "pieces", name), snapshots(d / "whole", name)) << name;
    EXPECT_EQ(snapshots(d / "whole", name).size(), 17u) << name;  // the initial frame and t* = 0, 0.1, ..., 1.5
  }
}

// A save that cannot be written (here DIR/partial is a file) does not stop the case: it says
// so and ends as the uninterrupted run.
TEST(SphBatch, ASaveThatCannotBeWrittenLeavesTheCaseRunning) {
  const fs::path d = workDir("unwritable_save");
  const std::string batch = (kCases / "mid_case_batch.json").string();
  ASSERT_EQ(run(batch + " -o " + (d / "whole").string() + " --threads 1", d / "whole.txt"), 0) << slurp(d / "whole.txt");
  fs::create_directories(d / "out");
  std::ofstream(d / "out" / "partial") << "a file where the saves' folder would be";
  ASSERT_EQ(run(batch + " -o " + (d / "out").string() + " --threads 1 --checkpoint-every 1e-9", d / "out.txt"), 0)
      << slurp(d / "out.txt");
  EXPECT_NE(slurp(d / "out.txt").find("could not save the case in progress (it goes on)"), std::string::npos)
      << slurp(d / "out.txt");
  EXPECT_EQ(table(d / "out" / "outcomes.csv"), table(d / "whole" / "outcomes.csv"));
}

// A save that does not belong to the case (other inputs, another build of the solver, or a
// damaged file) is not used: the case starts afresh, says why, and ends as the uninterrupted
// run.
TEST(SphBatch, ASaveOfOtherInputsAnotherBuildOrADamagedOneIsNotResumed) {
  const fs::path d = workDir("foreign_save");
  const std::string batch = (kCases / "mid_case_batch.json").string();
  ASSERT_EQ(run(batch + " -o " + (d / "whole").string() + " --threads 1", d / "whole.txt"), 0) << slurp(d / "whole.txt");
  const std::string hash = cellOf(table(d / "whole" / "outcomes.csv"), 1, "hash");
  // A save of the small batch's first case, put where this case's save would be.
  const std::string other = (kCases / "small_batch.json").string();
  EXPECT_EQ(run(other + " -o " + (d / "other").string() + " --threads 1 --checkpoint-every 1e-9 --abort-after-checkpoints 2",
                d / "other.txt"),
            75);
  ASSERT_TRUE(fs::exists(d / "other" / "partial"));
  const fs::path foreign = fs::directory_iterator(d / "other" / "partial")->path();
  fs::create_directories(d / "out" / "partial");
  fs::copy_file(foreign, d / "out" / "partial" / (hash + ".h5"));
  ASSERT_EQ(run(batch + " -o " + (d / "out").string() + " --threads 1", d / "out.txt"), 0) << slurp(d / "out.txt");
  EXPECT_NE(slurp(d / "out.txt").find("not resumed from"), std::string::npos) << slurp(d / "out.txt");
  EXPECT_NE(slurp(d / "out.txt").find("written for other inputs"), std::string::npos) << slurp(d / "out.txt");
  EXPECT_EQ(table(d / "out" / "outcomes.csv"), table(d / "whole" / "outcomes.csv"));
  // A save of this case by another build: its build fingerprint (the hash of the sources and
  // compiler settings, which a commit of docs alone leaves as it is) differs from this one's.
  const fs::path mine = d / "mine" / "partial" / (hash + ".h5");
  EXPECT_EQ(run(batch + " -o " + (d / "mine").string() + " --threads 1 --checkpoint-every 1e-9 --abort-after-checkpoints 2",
                d / "mine.txt"),
            75);
  ASSERT_TRUE(fs::exists(mine)) << slurp(d / "mine.txt");
  ASSERT_EQ(run("--version", d / "version.txt"), 0);
  sph::io::CheckpointState cp = sph::io::readCheckpoint(mine);
  json driver = json::parse(cp.driverState);
  ASSERT_TRUE(driver.contains("build_fingerprint"));
  const std::string fingerprint = driver["build_fingerprint"];
  EXPECT_NE(slurp(d / "version.txt").find("build " + fingerprint + ")"), std::string::npos) << slurp(d / "version.txt");
  driver["build_fingerprint"] = "0123456789abcdef";
  sph::io::writeCheckpoint(mine, cp.particles, cp.time, cp.step, cp.configJson, driver.dump());
  ASSERT_EQ(run(batch + " -o " + (d / "mine").string() + " --threads 1", d / "another.txt"), 0) << slurp(d / "another.txt");
  EXPECT_NE(slurp(d / "another.txt").find("written by another build"), std::string::npos) << slurp(d / "another.txt");
  EXPECT_NE(slurp(d / "another.txt").find("build 0123456789abcdef), this is"), std::string::npos)
      << slurp(d / "another.txt");
  EXPECT_EQ(table(d / "mine" / "outcomes.csv"), table(d / "whole" / "outcomes.csv"));
  // A damaged save: the same.
  fs::remove_all(d / "out" / "cases");
  std::ofstream(d / "out" / "partial" / (hash + ".h5")) << "not an HDF5 file";
  ASSERT_EQ(run(batch + " -o " + (d / "out").string() + " --threads 1", d / "damaged.txt"), 0) << slurp(d / "damaged.txt");
  EXPECT_NE(slurp(d / "damaged.txt").find("cannot be read"), std::string::npos) << slurp(d / "damaged.txt");
  EXPECT_EQ(table(d / "out" / "outcomes.csv"), table(d / "whole" / "outcomes.csv"));
}

TEST(SphBatch, ABadCheckpointIntervalIsRefusedWithTheOption) {
  const fs::path d = workDir("bad_interval");
  EXPECT_EQ(run((kCases / "small_batch.json").string() + " --checkpoint-every -5", d / "log.txt"), 1);
  EXPECT_NE(slurp(d / "log.txt").find("--checkpoint-every: seconds must be finite and >= 0 (0: never), got -5"),
            std::string::npos)
      << slurp(d / "log.txt");
  EXPECT_EQ(run((kCases / "small_batch.json").string() + " --checkpoint-every 10min", d / "log2.txt"), 1);
  EXPECT_NE(slurp(d / "log2.txt").find("got 10min"), std::string::npos) << slurp(d / "log2.txt");
}

// A record written under another outcome format version measured with other definitions:
// the case runs again (one table never mixes definitions); the others are kept.
// Records are keyed by the resolved inputs, not by the case's place in the batch, so
// reordering the cases reruns nothing; the tables then give each record its new position and
// sweep (a stale index once put two cases under one HDF5 group and stopped the batch).
TEST(SphBatch, AReorderedBatchReusesItsRecordsAtTheirNewPositions) {
  const fs::path d = workDir("reorder");
  const std::string batch = (kCases / "small_batch.json").string();
  ASSERT_EQ(run(batch + " -o " + (d / "out").string() + " --threads 1", d / "first.txt"), 0) << slurp(d / "first.txt");
  const auto before = table(d / "out" / "outcomes.csv");
  ASSERT_EQ(before.size(), 4u);
  ASSERT_EQ(cellOf(before, 2, "case"), "wet_U2");
  // The same three cases, the sweep's two speeds in two sweeps in the other order.
  json reordered = json::parse(slurp(kCases / "small_batch.json"));
  json sweep = reordered["sweeps"][0];
  reordered["sweeps"] = json::array();
  for (const double speed : {3.0, 2.0}) {
    sweep["vary"]["speed"] = json::array({speed});
    reordered["sweeps"].push_back(sweep);
  }
  const fs::path file = d / "reordered.json";
  std::ofstream(file) << reordered.dump(1);
  ASSERT_EQ(run(file.string() + " -o " + (d / "out").string() + " --threads 1", d / "second.txt"), 0)
      << slurp(d / "second.txt");
  EXPECT_NE(slurp(d / "second.txt").find("0 to run (3 done before)"), std::string::npos) << slurp(d / "second.txt");
  const auto after = table(d / "out" / "outcomes.csv");
  ASSERT_EQ(after.size(), 4u);
  // Row k of the new table is row perm[k] of the old one, at this batch's index and source.
  const std::size_t perm[] = {0, 1, 3, 2};
  const std::string source[] = {"", "/cases/0", "/sweeps/0", "/sweeps/1"};
  for (std::size_t k = 1; k <= 3; ++k) {
    EXPECT_EQ(cellOf(after, k, "index"), std::to_string(k - 1));
    EXPECT_EQ(cellOf(after, k, "source"), source[k]);
    for (std::size_t col = 0; col < after.front().size(); ++col) {
      const std::string& name = after.front()[col];
      if (name != "index" && name != "source") {
        EXPECT_EQ(after[k][col], before[perm[k]][col]) << "row " << k << ", column " << name;
      }
    }
  }
  const json doc = json::parse(slurp(d / "out" / "outcomes.json"));
  EXPECT_EQ(doc["cases"][1]["case"], "wet_U3");
  EXPECT_EQ(doc["cases"][1]["index"], 1);
  EXPECT_TRUE(fs::exists(d / "out" / "outcomes_series.h5"));
}

TEST(SphBatch, ARecordOfAnotherOutcomeFormatIsRunAgain) {
  const fs::path d = workDir("format");
  const std::string batch = (kCases / "small_batch.json").string();
  ASSERT_EQ(run(batch + " -o " + (d / "out").string() + " --threads 1", d / "first.txt"), 0) << slurp(d / "first.txt");
  const auto t = table(d / "out" / "outcomes.csv");
  const fs::path record = d / "out" / "cases" / (cellOf(t, 2, "hash") + ".json");
  json rec = json::parse(slurp(record));
  ASSERT_TRUE(rec.contains("format_version"));
  rec["format_version"] = "1.0";
  std::ofstream(record) << rec.dump(1);
  ASSERT_EQ(run(batch + " -o " + (d / "out").string() + " --threads 1", d / "second.txt"), 0);
  EXPECT_NE(slurp(d / "second.txt").find("1 to run (2 done before)"), std::string::npos) << slurp(d / "second.txt");
  EXPECT_NE(json::parse(slurp(record))["format_version"], "1.0");
  EXPECT_EQ(table(d / "out" / "outcomes.csv"), t);
}

TEST(SphBatch, ARecordCountsItsWallGuardCorrectionsAndOneFromBeforeTheGuardReadsEmpty) {
  const fs::path d = workDir("guard");
  const std::string batch = (kCases / "small_batch.json").string();
  ASSERT_EQ(run(batch + " -o " + (d / "out").string() + " --threads 1", d / "first.txt"), 0) << slurp(d / "first.txt");
  const auto t = table(d / "out" / "outcomes.csv");
  for (std::size_t k = 1; k < t.size(); ++k) {
    const std::string cell = cellOf(t, k, "wall_guard_corrections");
    ASSERT_FALSE(cell.empty()) << "row " << k;
    EXPECT_EQ(cell.find_first_not_of("0123456789"), std::string::npos) << "row " << k << ": " << cell;
  }
  // A record written before the guard existed has no count: it is reused (same inputs, same
  // outcome format) and its cell says that nobody counted.
  const fs::path record = d / "out" / "cases" / (cellOf(t, 2, "hash") + ".json");
  json rec = json::parse(slurp(record));
  ASSERT_TRUE(rec["row"].contains("wall_guard_corrections"));
  rec["row"].erase("wall_guard_corrections");
  std::ofstream(record) << rec.dump(1);
  ASSERT_EQ(run(batch + " -o " + (d / "out").string() + " --threads 1", d / "second.txt"), 0);
  EXPECT_NE(slurp(d / "second.txt").find("0 to run (3 done before)"), std::string::npos) << slurp(d / "second.txt");
  EXPECT_EQ(cellOf(table(d / "out" / "outcomes.csv"), 2, "wall_guard_corrections"), "nan");
  const json doc = json::parse(slurp(d / "out" / "outcomes.json"));
  EXPECT_TRUE(doc["cases"][1]["wall_guard_corrections"].is_null());
  EXPECT_TRUE(doc["cases"][0]["wall_guard_corrections"].is_number_integer());
}

// A campaign's table gathers records made by many builds over weeks: each row names the build
// of its record, not the build that wrote the table, and a record from before the build
// fingerprint existed reads empty there.
TEST(SphBatch, EachRowNamesTheBuildThatMadeItsRecord) {
  const fs::path d = workDir("provenance");
  const std::string batch = (kCases / "small_batch.json").string();
  ASSERT_EQ(run(batch + " -o " + (d / "out").string() + " --threads 1 --stop-after 2", d / "first.txt"), 0)
      << slurp(d / "first.txt");
  ASSERT_EQ(run("--version", d / "version.txt"), 0);
  const std::string version = slurp(d / "version.txt");
  const auto t = table(d / "out" / "outcomes.csv");
  ASSERT_EQ(t.size(), 4u);
  // How --version names a build: "(<commit>, build <fingerprint>)".
  const auto buildOf = [](const std::vector<std::vector<std::string>>& tab, std::size_t row) {
    std::ostringstream s;
    s << "(" << cellOf(tab, row, "git_commit") << ", build " << cellOf(tab, row, "build_fingerprint") << ")";
    return s.str();
  };
  for (std::size_t k = 1; k <= 2; ++k) {
    EXPECT_NE(version.find(buildOf(t, k)), std::string::npos) << "row " << k << " against " << version;
    EXPECT_NE(version.find(cellOf(t, k, "sph_version")), std::string::npos) << "row " << k;
  }
  EXPECT_EQ(cellOf(t, 3, "status"), "pending");
  EXPECT_EQ(cellOf(t, 3, "git_commit"), "nan");  // made by no build yet
  // One record "made" by another build, one by a build before the fingerprint.
  const fs::path other = d / "out" / "cases" / (cellOf(t, 1, "hash") + ".json");
  json rec = json::parse(slurp(other));
  rec["git_commit"] = "0123abcd4567";
  rec["build_fingerprint"] = "fedcba9876543210";
  std::ofstream(other) << rec.dump(1);
  const fs::path older = d / "out" / "cases" / (cellOf(t, 2, "hash") + ".json");
  rec = json::parse(slurp(older));
  rec.erase("build_fingerprint");
  std::ofstream(older) << rec.dump(1);
  ASSERT_EQ(run(batch + " -o " + (d / "out").string() + " --threads 1", d / "second.txt"), 0) << slurp(d / "second.txt");
  EXPECT_NE(slurp(d / "second.txt").find("1 to run (2 done before)"), std::string::npos) << slurp(d / "second.txt");
  const auto after = table(d / "out" / "outcomes.csv");
  EXPECT_EQ(cellOf(after, 1, "git_commit"), "0123abcd4567");
  EXPECT_EQ(cellOf(after, 1, "build_fingerprint"), "fedcba9876543210");
  EXPECT_EQ(cellOf(after, 2, "git_commit"), cellOf(t, 2, "git_commit"));
  EXPECT_EQ(cellOf(after, 2, "build_fingerprint"), "nan");
  EXPECT_NE(version.find(buildOf(after, 3)), std::string::npos) << buildOf(after, 3);
  const json doc = json::parse(slurp(d / "out" / "outcomes.json"));
  EXPECT_EQ(doc["cases"][0]["build_fingerprint"], "fedcba9876543210");
  EXPECT_TRUE(doc["cases"][1]["build_fingerprint"].is_null());
  EXPECT_EQ(doc["format_version"], "1.3");
  EXPECT_EQ(doc["outcome_format_version"], "1.2");
  EXPECT_EQ(json::parse(slurp(older))["format_version"], "1.2");  // the record's own format is unchanged
}

#if defined(SPH_CROWN_REMEASURE)
// sph_crown_remeasure (bench/validation/crown_remeasure.cpp) measures the crown again on the
// snapshots a batch left: with the definitions sph-batch measured with, it gives the record's
// crown frame by frame, on the whole domain and between mirror planes (unfolded as sph-batch
// unfolds them). The case's crown has a lamella's edge (D_lamella) in some frames.
TEST(SphBatch, TheCrownMeasuredAgainOnSnapshotsAndSavesIsTheRecordsFrameByFrame) {
  const fs::path d = workDir("crown_remeasure");
  const std::string batch = (kCases / "mid_case_batch.json").string();
  ASSERT_EQ(run(batch + " -o " + (d / "run").string() + " --threads 1 --snapshots --checkpoint-every 0", d / "run.txt"), 0)
      << slurp(d / "run.txt");
  const auto rows = table(d / "run" / "outcomes.csv");
  ASSERT_EQ(rows.size(), 3u);
  for (std::size_t row : {1u, 2u}) {
    const std::string name = cellOf(rows, row, "case");
    const fs::path record = d / "run" / "cases" / (cellOf(rows, row, "hash") + ".json");
    std::string files;
    for (const auto& e : fs::directory_iterator(d / "run" / "snapshots" / name / "snapshots")) {
      files.append(" \"").append(e.path().string()).append("\"");
    }
    const fs::path csv = d / (name + ".csv");
    const std::string cmd = std::string(SPH_SANITIZER_ENV) + "\"" + SPH_CROWN_REMEASURE + "\" \"" + record.string() +
                            "\"" + files + " -o \"" + csv.string() + "\" > \"" + (d / "tool.txt").string() + "\" 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(d / "tool.txt");
    const json ts = json::parse(slurp(record))["time_series"];
    const auto measured = table(csv);
    ASSERT_EQ(measured.size(), 18u) << name;  // the header and 17 snapshots
    auto value = [](const json& v) { return v.is_null() ? std::nan("") : v.get<double>(); };
    auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::abs(a - b) <= 1e-9 * std::abs(b); };
    std::size_t withEdge = 0;
    for (std::size_t r = 1; r < measured.size(); ++r) {
      const double t = std::stod(cellOf(measured, r, "t"));
      std::size_t k = 0;
      while (k < ts["t"].size() && std::abs(value(ts["t"][k]) - t) > 1e-12) ++k;
      ASSERT_LT(k, ts["t"].size()) << name << ": no frame at t = " << t;
      for (const char* col : {"H_c", "D_base", "D_lamella"}) {
        const double a = std::stod(cellOf(measured, r, col)), b = value(ts[col][k]);
        EXPECT_TRUE(same(a, b)) << name << ", t = " << t << ", " << col << ": measured again " << a << ", record " << b;
      }
      if (!ts["D_lamella"][k].is_null()) ++withEdge;
    }
    EXPECT_GE(withEdge, 3u) << name << ": the comparison needs frames with a lamella's edge";
  }
  // A save holds the region between the mirror planes (a snapshot the unfolded whole flow): the
  // tool unfolds it, and its crown is the record's at the save's frame and the snapshot's of
  // that frame, particle for particle. The mirrored case alone, killed after its 9th save
  // (t* = 0.7, a crown with a lamella's edge), then finished.
  json mirrored = json::parse(slurp(batch));
  mirrored["cases"] = json::array({mirrored["cases"][1]});
  std::ofstream(d / "mirrored.json") << mirrored.dump();
  const std::string saved = (d / "mirrored.json").string() + " -o " + (d / "saved").string() + " --threads 1 --snapshots";
  ASSERT_EQ(run(saved + " --checkpoint-every 1e-9 --abort-after-checkpoints 9", d / "saved1.txt"), 75) << slurp(d / "saved1.txt");
  const fs::path save = d / "save.h5";
  fs::copy_file(fs::directory_iterator(d / "saved" / "partial")->path(), save);
  ASSERT_EQ(run(saved, d / "saved2.txt"), 0) << slurp(d / "saved2.txt");
  const auto savedRows = table(d / "saved" / "outcomes.csv");
  const fs::path record = d / "saved" / "cases" / (cellOf(savedRows, 1, "hash") + ".json");
  const fs::path csv = d / "save.csv";
  std::string snapshotsOfRun;
  for (const auto& e : fs::directory_iterator(d / "saved" / "snapshots" / "wet-splash-mirror" / "snapshots")) {
    snapshotsOfRun.append(" \"").append(e.path().string()).append("\"");
  }
  const std::string cmd = std::string(SPH_SANITIZER_ENV) + "\"" + SPH_CROWN_REMEASURE + "\" \"" + record.string() + "\" \"" +
                          save.string() + "\"" + snapshotsOfRun + " -o \"" + csv.string() + "\" > \"" +
                          (d / "tool.txt").string() + "\" 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(d / "tool.txt");
  const auto measured = table(csv);
  ASSERT_EQ(measured.size(), 19u);  // the header, the save and 17 snapshots
  std::size_t sameFrame = 0;
  for (std::size_t r = 2; r < measured.size(); ++r) {
    if (cellOf(measured, r, "t") != cellOf(measured, 1, "t")) continue;
    ++sameFrame;
    EXPECT_EQ(cellOf(measured, r, "crown_particles"), cellOf(measured, 1, "crown_particles")) << "the save unfolded";
    for (const char* col : {"H_c", "D_top", "D_base", "D_lamella"}) {
      const double a = std::stod(cellOf(measured, 1, col)), b = std::stod(cellOf(measured, r, col));
      EXPECT_NEAR(a, b, 1e-9 * std::abs(b)) << col << ": the save against the snapshot of its frame";
    }
  }
  EXPECT_EQ(sameFrame, 1u) << "one snapshot at the save's frame";
  const json ts = json::parse(slurp(record))["time_series"];
  const double t = std::stod(cellOf(measured, 1, "t"));
  std::size_t k = 0;
  while (k < ts["t"].size() && std::abs(ts["t"][k].get<double>() - t) > 1e-12) ++k;
  ASSERT_LT(k, ts["t"].size()) << "no frame at the save's t = " << t;
  for (const char* col : {"H_c", "D_base", "D_lamella"}) {
    ASSERT_FALSE(ts[col][k].is_null()) << col << " at t* = " << ts["t_star"][k];
    EXPECT_NEAR(std::stod(cellOf(measured, 1, col)), ts[col][k].get<double>(), 1e-9 * ts[col][k].get<double>()) << col;
  }
}
#endif

#if defined(SPH_MPIEXEC)
TEST(SphBatch, TwoMpiRanksGiveTheSerialTables) {
  const std::string mpiexec = SPH_MPIEXEC;
  if (mpiexec.empty()) GTEST_SKIP() << "built without MPI";
  const fs::path d = workDir("mpi");
  const std::string batch = (kCases / "small_batch.json").string();
  ASSERT_EQ(run(batch + " -o " + (d / "serial").string() + " --threads 1", d / "serial.txt"), 0);
  // OpenMPI refuses root unless told; oversubscribe lets 2 ranks run on fewer cores.
  const std::string prefix = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \"" + mpiexec +
                             "\" --oversubscribe -np 2 ";
  ASSERT_EQ(run(batch + " -o " + (d / "mpi").string() + " --threads 1", d / "mpi.txt", prefix), 0) << slurp(d / "mpi.txt");
  const std::string log = slurp(d / "mpi.txt");
  EXPECT_NE(log.find("2 rank(s)"), std::string::npos) << log;
  EXPECT_NE(log.find("rank 1:"), std::string::npos) << log;  // rank 1 ran a case
  EXPECT_EQ(table(d / "mpi" / "outcomes.csv"), table(d / "serial" / "outcomes.csv"));
  EXPECT_EQ(series(d / "mpi"), series(d / "serial"));
}
#endif

TEST(SphBatch, DryRunListsTheCasesWithTheirGroups) {
  const fs::path d = workDir("dry_run");
  ASSERT_EQ(run((kCases / "small_batch.json").string() + " --dry-run -o " + (d / "out").string(), d / "log.txt"), 0);
  const std::string log = slurp(d / "log.txt");
  for (const char* s : {"3 cases", "We", "Re", "Oh", "K", "delta", "dry-slow", "wet_U2", "wet_U3"}) {
    EXPECT_NE(log.find(s), std::string::npos) << s << " in\n" << log;
  }
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(SphBatch, BadBatchFileStopsBeforeAnyCaseWithItsPointer) {
  const fs::path d = workDir("bad_file");
  std::ofstream(d / "bad.json") << R"({"format_version": 1, "base": {"dimension": 2},
    "sweeps": [{"vary": {"film_thickness": [0.0002, -0.0002]}}]})";
  ASSERT_EQ(run((d / "bad.json").string() + " -o " + (d / "out").string(), d / "log.txt"), 2);
  EXPECT_NE(slurp(d / "log.txt").find("/sweeps/0/vary/film_thickness/1: must be >= 0 [m], got -0.0002"), std::string::npos)
      << slurp(d / "log.txt");
  EXPECT_FALSE(fs::exists(d / "out"));
}

}  // namespace
