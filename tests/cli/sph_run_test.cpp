// sph-run as a user meets it: the real binary, run on the small cases of tests/cli/cases/,
// checked through its exit code, its messages, run.json and the HDF5 files it leaves.
//
//   ctest -L integration -R SphRun           # from the build folder
//   tests/cli/cli_test --gtest_filter='SphRunRestart.*'
//
// Each test works in its own folder <build>/tests/cli/runs/<Suite>.<Test>/ (emptied first,
// kept afterwards to look at); the program's stdout and stderr of every call are kept there
// as call<N>.stdout / call<N>.stderr. Runs use one thread so `ctest -j2` does not
// oversubscribe two cores.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "sph/core/version.hpp"
#include "sph/io/hdf5_file.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kCases = SPH_CLI_CASES_DIR;
const fs::path kDamBreak = kCases / "dam_break_small_2d.json";
const fs::path kFallingBlock = kCases / "falling_block_2d.json";

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << "cannot write " << file;
}

/// Single-quotes a word for /bin/sh.
std::string shellQuote(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Result {
  int exitCode = -1;  ///< exit status, or 128 + signal if the program was killed
  std::string out;
  std::string err;
  /// For failure messages: everything the program said.
  std::string transcript() const { return "--- stdout:\n" + out + "--- stderr:\n" + err; }
};

/// The test's own folder, emptied; and a runner for sph-run that keeps its output there.
class SphRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    m_dir = fs::path(SPH_CLI_WORK_DIR) / name;
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }

  const fs::path& dir() const { return m_dir; }

  /// Runs `sph-run args...` with the test folder as working directory.
  Result sphRun(const std::vector<std::string>& args) {
    ++m_calls;
    const std::string call = "call" + std::to_string(m_calls);
    const fs::path out = m_dir / (call + ".stdout");
    const fs::path err = m_dir / (call + ".stderr");
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    std::string cmd = "cd ";
    cmd += shellQuote(m_dir.string());
    cmd += " && exec ";
    cmd += shellQuote(SPH_RUN_EXE);
    for (const auto& a : args) {
      cmd += ' ';
      cmd += shellQuote(a);
    }
    cmd += " >";
    cmd += shellQuote(out.string());
    cmd += " 2>";
    cmd += shellQuote(err.string());
    const int status = std::system(cmd.c_str());
    Result r;
    if (status != -1 && WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
    else if (status != -1 && WIFSIGNALED(status)) r.exitCode = 128 + WTERMSIG(status);
    r.out = readText(out);
    r.err = readText(err);
    return r;
  }

 private:
  fs::path m_dir;
  int m_calls = 0;
};

json readRunJson(const fs::path& runDir) { return json::parse(readText(runDir / "run.json")); }

/// snap_000000.h5, snap_000001.h5, ... of a run, in order.
std::vector<fs::path> snapshotFiles(const fs::path& runDir) {
  std::vector<fs::path> files;
  if (!fs::exists(runDir / "snapshots")) return files;
  for (const auto& e : fs::directory_iterator(runDir / "snapshots"))
    if (e.path().extension() == ".h5") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

/// Bitwise comparison of two doubles (NaN == NaN, -0 != +0): "the same run" means the
/// same bits, not merely close values.
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Expects two snapshot files to hold bit-identical position, velocity, density and
/// pressure, and the same time and step.
void expectSameSnapshot(const fs::path& a, const fs::path& b) {
  SCOPED_TRACE(a.string() + " vs " + b.string());
  using sph::io::hdf5::File;
  File fa = File::openReadOnly(a);
  File fb = File::openReadOnly(b);
  EXPECT_TRUE(sameBits(fa.realAttribute("time"), fb.realAttribute("time")))
      << fa.realAttribute("time") << " vs " << fb.realAttribute("time");
  EXPECT_EQ(fa.intAttribute("step"), fb.intAttribute("step"));
  for (const char* name : {"position", "velocity"}) {
    const auto va = fa.readVec3s(name);
    const auto vb = fb.readVec3s(name);
    ASSERT_EQ(va.size(), vb.size()) << name;
    for (std::size_t i = 0; i < va.size(); ++i)
      for (int k = 0; k < 3; ++k)
        ASSERT_TRUE(sameBits(va[i][k], vb[i][k]))
            << name << "[" << i << "][" << k << "]: " << va[i][k] << " vs " << vb[i][k];
  }
  for (const char* name : {"density", "pressure"}) {
    const auto va = fa.readReals(name);
    const auto vb = fb.readReals(name);
    ASSERT_EQ(va.size(), vb.size()) << name;
    for (std::size_t i = 0; i < va.size(); ++i)
      ASSERT_TRUE(sameBits(va[i], vb[i])) << name << "[" << i << "]: " << va[i] << " vs " << vb[i];
  }
}

// ---------------------------------------------------------------------------------------
// a. A run stopped midway and resumed from its checkpoint ends exactly where an
//    uninterrupted run of the same case ends.

using SphRunRestart = SphRunTest;

TEST_F(SphRunRestart, ResumedRunEndsBitIdenticalToTheUninterruptedRun) {
  const fs::path a = dir() / "A";
  const fs::path b = dir() / "B";
  // Uninterrupted run; same case file, so the same output and checkpoint schedule (the step
  // that lands on a scheduled time is shortened, so the schedule is part of the run).
  const Result ra = sphRun({kDamBreak.string(), "-o", a.string(), "--threads", "1"});
  ASSERT_EQ(ra.exitCode, 0) << ra.transcript();
  const json runA = readRunJson(a);
  ASSERT_EQ(runA.at("status"), "completed");
  const long totalSteps = runA.at("steps").get<long>();
  const double checkpointInterval = runA.at("config").at("run").at("checkpoint_interval").get<double>();
  ASSERT_GT(checkpointInterval, 0.0) << "the case must write checkpoints";

  // Killed run: stop 60 % of the way, past at least one checkpoint.
  const long stopAt = totalSteps * 6 / 10;
  const Result rb1 = sphRun({kDamBreak.string(), "-o", b.string(), "--threads", "1", "--max-steps",
                             std::to_string(stopAt)});
  ASSERT_EQ(rb1.exitCode, 0) << rb1.transcript();
  const json stopped = readRunJson(b);
  ASSERT_EQ(stopped.at("status"), "stopped") << stopped.dump(2);
  EXPECT_EQ(stopped.at("steps").get<long>(), stopAt);
  ASSERT_TRUE(fs::exists(b / "checkpoint.h5")) << "no checkpoint before step " << stopAt;
  {
    auto cp = sph::io::hdf5::File::openReadOnly(b / "checkpoint.h5");
    EXPECT_GT(cp.intAttribute("step"), 0);
    EXPECT_LT(cp.intAttribute("step"), stopAt) << "the restart must redo steps after the checkpoint";
  }

  // Resume (max_steps is run control: the original case without a limit is accepted).
  const Result rb2 = sphRun({kDamBreak.string(), "-o", b.string(), "--threads", "1", "--restart"});
  ASSERT_EQ(rb2.exitCode, 0) << rb2.transcript();
  EXPECT_NE(rb2.out.find("resumed"), std::string::npos) << rb2.transcript();
  const json runB = readRunJson(b);
  EXPECT_EQ(runB.at("status"), "completed");
  EXPECT_EQ(runB.at("steps").get<long>(), totalSteps);
  EXPECT_TRUE(sameBits(runB.at("time").get<double>(), runA.at("time").get<double>()));

  // Same snapshot series, every snapshot (the final one included) bit for bit.
  const auto snapsA = snapshotFiles(a);
  const auto snapsB = snapshotFiles(b);
  ASSERT_GE(snapsA.size(), 2u);
  ASSERT_EQ(snapsA.size(), snapsB.size());
  for (std::size_t i = 0; i < snapsA.size(); ++i) {
    ASSERT_EQ(snapsA[i].filename(), snapsB[i].filename());
    expectSameSnapshot(snapsA[i], snapsB[i]);
  }
  auto last = sph::io::hdf5::File::openReadOnly(snapsA.back());
  EXPECT_TRUE(sameBits(last.realAttribute("time"), runA.at("config").at("run").at("end_time").get<double>()));
  EXPECT_TRUE(fs::exists(b / "particles.xdmf"));
}

TEST_F(SphRunRestart, RestartWithADifferentCaseIsRefusedWithExitCode2) {
  const fs::path out = dir() / "out";
  const Result first = sphRun({kDamBreak.string(), "-o", out.string(), "--threads", "1", "--max-steps", "200"});
  ASSERT_EQ(first.exitCode, 0) << first.transcript();
  ASSERT_TRUE(fs::exists(out / "checkpoint.h5"));

  // Same case with another viscosity: physics changed, the checkpoint does not belong to it.
  std::string text = readText(kDamBreak);
  const std::string from = "\"viscosity\": 1.0e-3";
  ASSERT_NE(text.find(from), std::string::npos) << "tests/cli/cases changed: update this test";
  text.replace(text.find(from), from.size(), "\"viscosity\": 2.0e-3");
  const fs::path changed = dir() / "changed.json";
  writeText(changed, text);

  const Result r = sphRun({changed.string(), "-o", out.string(), "--threads", "1", "--restart"});
  EXPECT_EQ(r.exitCode, 2) << r.transcript();
  EXPECT_NE(r.err.find("--restart"), std::string::npos) << r.transcript();
  EXPECT_NE(r.err.find("differs"), std::string::npos) << r.transcript();
  // The refused restart touched nothing: the record still says where the first run stopped.
  EXPECT_EQ(readRunJson(out).at("status"), "stopped");
}

TEST_F(SphRunRestart, RestartWithoutACheckpointExitsWith4) {
  const fs::path out = dir() / "out";
  const Result r = sphRun({kDamBreak.string(), "-o", out.string(), "--threads", "1", "--restart"});
  EXPECT_EQ(r.exitCode, 4) << r.transcript();
  EXPECT_NE(r.err.find("no checkpoint"), std::string::npos) << r.transcript();
  EXPECT_FALSE(fs::exists(out / "run.json"));
}

// ---------------------------------------------------------------------------------------
// b. Bad input: exit code 2, a message that names the JSON pointer, and nothing written.

struct BadInput {
  std::string label;    ///< test name suffix
  std::string from;     ///< text of the valid case to replace (must occur exactly once)
  std::string to;       ///< its replacement
  std::string pointer;  ///< JSON pointer the message must name
  std::string reason;   ///< words the message must contain
};

/// Names the parameter in test listings (gtest otherwise prints the raw bytes).
void PrintTo(const BadInput& bad, std::ostream* os) { *os << bad.label; }

class SphRunBadInput : public SphRunTest, public ::testing::WithParamInterface<BadInput> {};

TEST_P(SphRunBadInput, ExitsWith2NamesTheJsonPointerAndWritesNothing) {
  const BadInput& bad = GetParam();
  std::string text = readText(kDamBreak);
  const auto at = text.find(bad.from);
  ASSERT_NE(at, std::string::npos) << "'" << bad.from << "' not in " << kDamBreak << ": update this test";
  ASSERT_EQ(text.find(bad.from, at + 1), std::string::npos) << "'" << bad.from << "' occurs twice";
  text.replace(at, bad.from.size(), bad.to);
  const fs::path caseFile = dir() / "bad.json";
  writeText(caseFile, text);

  const fs::path out = dir() / "out";
  const Result r = sphRun({caseFile.string(), "-o", out.string(), "--threads", "1"});
  EXPECT_EQ(r.exitCode, 2) << r.transcript();
  EXPECT_NE(r.err.find(bad.pointer + ": "), std::string::npos) << "expected " << bad.pointer << "\n" << r.transcript();
  EXPECT_NE(r.err.find(bad.reason), std::string::npos) << "expected '" << bad.reason << "'\n" << r.transcript();
  EXPECT_FALSE(fs::exists(out)) << "a rejected case must not create its output folder";
  // Nor the case's own output.directory, relative to the working directory.
  EXPECT_FALSE(fs::exists(dir() / "output"));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SphRunBadInput,
    ::testing::Values(
        BadInput{"NegativeSpacing", "\"spacing\": 0.0075", "\"spacing\": -0.0075", "/numerics/spacing", "must be > 0"},
        BadInput{"OverflowingNumber", "\"spacing\": 0.0075", "\"spacing\": 1e400", "/numerics/spacing", "must be a finite number"},
        BadInput{"MissingRequiredField", "\"sound_speed\": 12.0, ", "", "/fluid/sound_speed", "required field missing"},
        BadInput{"NumberGivenAsString", "\"end_time\": 0.08", "\"end_time\": \"0.08\"", "/run/end_time", "got string"},
        BadInput{"BooleanGivenAsNumber", "\"hydrostatic\": true", "\"hydrostatic\": 1", "/fluid_blocks/0/hydrostatic",
                 "must be true or false"},
        BadInput{"UnknownKey", "\"checkpoint_interval\"", "\"checkpoint_intervall\"", "/run/checkpoint_intervall",
                 "unknown key; allowed"},
        BadInput{"InvalidJson", "\"dimension\": 2,", "\"dimension\": 2,,", "", "invalid JSON"}),
    [](const auto& paramInfo) { return paramInfo.param.label; });

// ---------------------------------------------------------------------------------------
// c. A diverging run exits 3, says where it broke, and keeps what it wrote before.

using SphRunDivergence = SphRunTest;

TEST_F(SphRunDivergence, ExitsWith3RecordsStepParticleQuantityAndKeepsTheSnapshots) {
  const fs::path out = dir() / "out";
  const Result r = sphRun({kFallingBlock.string(), "-o", out.string(), "--threads", "1"});
  ASSERT_EQ(r.exitCode, 3) << r.transcript();
  EXPECT_NE(r.err.find("diverged"), std::string::npos) << r.transcript();
  EXPECT_NE(r.err.find("left the domain"), std::string::npos) << r.transcript();

  const json run = readRunJson(out);
  EXPECT_EQ(run.at("status"), "failed");
  EXPECT_GT(run.at("failed_step").get<long>(), 0);
  EXPECT_GE(run.at("failed_particle").get<long>(), 0);
  EXPECT_LT(run.at("failed_particle").get<long>(), 400);
  EXPECT_EQ(run.at("failed_quantity"), "position");
  EXPECT_NE(run.at("message").get<std::string>().find("left the domain"), std::string::npos) << run.dump(2);

  // The snapshots before the failure are complete, readable and in time order, and
  // last_good_snapshot points at the last of them.
  const auto snaps = snapshotFiles(out);
  ASSERT_GE(snaps.size(), 2u);
  double previous = -1;
  for (const auto& s : snaps) {
    auto f = sph::io::hdf5::File::openReadOnly(s);
    EXPECT_GT(f.realAttribute("time"), previous) << s;
    EXPECT_LT(f.intAttribute("step"), run.at("failed_step").get<long>()) << s;
    EXPECT_EQ(f.readVec3s("position").size(), 400u) << s;
    previous = f.realAttribute("time");
  }
  EXPECT_EQ(fs::path(run.at("last_good_snapshot").get<std::string>()).filename(), snaps.back().filename());
  EXPECT_TRUE(fs::exists(out / "particles.xdmf"));
  EXPECT_FALSE(fs::exists(out / "snapshots" / "snap_000000.h5.tmp"));
}

// ---------------------------------------------------------------------------------------
// e. Command line.

using SphRunCommandLine = SphRunTest;

TEST_F(SphRunCommandLine, VersionPrintsTheVersionAndExits0) {
  const Result r = sphRun({"--version"});
  EXPECT_EQ(r.exitCode, 0) << r.transcript();
  EXPECT_EQ(r.out.rfind(std::string("sph-run ") + sph::kVersion, 0), 0u) << r.transcript();
}

TEST_F(SphRunCommandLine, NoArgumentsPrintsUsageAndExits1) {
  const Result r = sphRun({});
  EXPECT_EQ(r.exitCode, 1) << r.transcript();
  EXPECT_NE(r.err.find("usage: sph-run"), std::string::npos) << r.transcript();
}

TEST_F(SphRunCommandLine, AnUnknownOptionExits1) {
  const Result r = sphRun({kDamBreak.string(), "--frobnicate"});
  EXPECT_EQ(r.exitCode, 1) << r.transcript();
  EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << r.transcript();
  EXPECT_FALSE(fs::exists(dir() / "output"));
}

TEST_F(SphRunCommandLine, AMissingCaseFileExitsWith4) {
  const Result r = sphRun({(dir() / "no_such_case.json").string(), "-o", (dir() / "out").string()});
  EXPECT_EQ(r.exitCode, 4) << r.transcript();
  EXPECT_NE(r.err.find("no_such_case.json"), std::string::npos) << r.transcript();
  EXPECT_FALSE(fs::exists(dir() / "out"));
}

}  // namespace
