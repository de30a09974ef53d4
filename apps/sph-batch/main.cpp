// sph-batch: runs a batch of drop impacts and writes their outcome tables.
//
//   sph-batch data/cases/batches/default_impacts.json -o runs/default_impacts   # run (or resume)
//   sph-batch data/cases/batches/default_impacts.json --dry-run                 # list the cases, We, Re, Oh, K, δ
//   mpirun -np 4 sph-batch data/cases/batches/default_impacts.json -o runs/b   # cases spread over ranks
//
// Writes into the output folder outcomes.csv, outcomes.json (one row per case) and
// outcomes_series.h5 (every case's time series), rewritten atomically after every case, and
// cases/<hash>.json, one record per finished case: running the same command again skips
// the cases whose record says "ok" (resume) and reruns the others, and those whose record
// has another outcome format version (other definitions). A case that fails (bad
// input found when it is built, divergence) is recorded with its status and message and the
// batch goes on. A case in progress is saved every --checkpoint-every seconds of wall time
// (at an outcome frame, <dir>/partial/<hash>.h5), so a killed batch resumes it from there,
// as the uninterrupted run (bit for bit; to round-off with mirror planes). docs/batch.md describes the batch file and the outputs.
// Exit codes: 0 the batch ran (failed cases are in the tables), 1 usage, 2 bad batch file,
// 4 a file could not be read or written.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>
#ifdef _OPENMP
#include <omp.h>
#endif
#ifdef SPH_BATCH_WITH_MPI
#include <mpi.h>
#endif

#include "../sph-run/progress.hpp"
#include "../sph-run/threads.hpp"
#include "case_checkpoint.hpp"
#include "records.hpp"
#include "sph/core/error.hpp"
#include "sph/core/version.hpp"
#include "sph/io/case_reader.hpp"
#include "sph/io/impact_reader.hpp"
#include "sph/io/snapshot_writer.hpp"
#include "sph/simulation/impact_case.hpp"
#include "sph/simulation/simulation.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Options {
  fs::path batchFile;
  fs::path output;
  bool dryRun = false;
  bool snapshots = false;
  int threads = 0;
  long stopAfter = -1;  // test hook: stop after running this many cases (simulates a kill)
  double checkpointSeconds = 600;      // wall time between saves of a case in progress; 0: never
  long abortAfterCheckpoints = -1;     // test hook: exit at once after this many saves (a kill mid-case)
};

void usage(std::FILE* to) {
  std::fprintf(to,
               "usage: sph-batch BATCH.json [-o DIR] [--dry-run] [--snapshots] [--threads N]\n"
               "  -o, --output DIR   output folder (default: runs/<batch name>)\n"
               "  --dry-run          print the expanded cases with We, Re, Oh, K, delta and exit\n"
               "  --snapshots        write particle snapshots of every case (DIR/snapshots/<case>/)\n"
               "  --threads N        OpenMP threads per case (default: OMP_NUM_THREADS, else one per\n"
               "                     20000 particles of the case, at most all cores)\n"
               "  --checkpoint-every S  save a case in progress every S seconds of wall time (default\n"
               "                     600; 0: never), at an outcome frame, in DIR/partial/: a killed\n"
               "                     batch resumes the case there and ends it as an uninterrupted run\n"
               "  --stop-after N     stop after running N cases (a test hook: simulates a killed batch)\n"
               "  --abort-after-checkpoints N  exit after N saves (a test hook: a kill mid-case)\n"
               "  --version          print the version and exit\n"
               "Under MPI (mpirun -np N sph-batch ...) the ranks take cases one at a time.\n");
}

std::optional<Options> parseArgs(int argc, char** argv) {
  Options o;
  bool haveOutput = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "-h" || a == "--help") {
      usage(stdout);
      std::exit(0);
    }
    if (a == "--version") {
      std::printf("sph-batch %s (%s, build %s)\n", sph::kVersion, sph::kGitCommit, sph::app::kBuildFingerprint);
      std::exit(0);
    }
    if (a == "-o" || a == "--output") {
      o.output = value();
      haveOutput = true;
    } else if (a == "--dry-run") {
      o.dryRun = true;
    } else if (a == "--snapshots") {
      o.snapshots = true;
    } else if (a == "--threads") {
      o.threads = std::stoi(value());
    } else if (a == "--stop-after") {
      o.stopAfter = std::stol(value());
    } else if (a == "--checkpoint-every") {
      const std::string v = value();
      std::size_t used = 0;
      try {
        o.checkpointSeconds = std::stod(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || !(o.checkpointSeconds >= 0) || !std::isfinite(o.checkpointSeconds)) {
        throw std::invalid_argument("--checkpoint-every: seconds must be finite and >= 0 (0: never), got " + v);
      }
    } else if (a == "--abort-after-checkpoints") {
      o.abortAfterCheckpoints = std::stol(value());
    } else if (!a.empty() && a[0] == '-') {
      throw std::invalid_argument("unknown option " + a);
    } else if (o.batchFile.empty()) {
      o.batchFile = a;
    } else {
      throw std::invalid_argument("only one batch file, got a second: " + a);
    }
  }
  if (o.batchFile.empty()) return std::nullopt;
  if (!haveOutput) o.output.clear();
  return o;
}

/// Ranks and the shared case counter (MPI), or a single process.
class Scheduler {
 public:
  Scheduler(int* argc, char*** argv) {
#ifdef SPH_BATCH_WITH_MPI
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) MPI_Init(argc, argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_size);
    // Dynamic scheduling: a counter on rank 0 that every rank fetch-and-adds (passive target).
    MPI_Win_allocate(m_rank == 0 ? static_cast<MPI_Aint>(sizeof(long)) : 0, sizeof(long), MPI_INFO_NULL,
                     MPI_COMM_WORLD, &m_base, &m_window);
    if (m_rank == 0) *m_base = 0;
    MPI_Barrier(MPI_COMM_WORLD);
#else
    (void)argc;
    (void)argv;
#endif
  }
  ~Scheduler() {
#ifdef SPH_BATCH_WITH_MPI
    MPI_Win_free(&m_window);
    MPI_Finalize();
#endif
  }
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  int rank() const { return m_rank; }
  int size() const { return m_size; }
  /// The next position in the run list (each position handed out once over all ranks).
  long next() {
#ifdef SPH_BATCH_WITH_MPI
    const long one = 1;
    long got = 0;
    MPI_Win_lock(MPI_LOCK_SHARED, 0, 0, m_window);
    MPI_Fetch_and_op(&one, &got, MPI_LONG, 0, 0, MPI_SUM, m_window);
    MPI_Win_unlock(0, m_window);
    return got;
#else
    return m_counter++;
#endif
  }
  void barrier() {
#ifdef SPH_BATCH_WITH_MPI
    MPI_Barrier(MPI_COMM_WORLD);
#endif
  }
  /// Ends all ranks after an error found by one of them before any case ran.
  [[noreturn]] void abort(int code) {
#ifdef SPH_BATCH_WITH_MPI
    if (m_size > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
    std::exit(code);
  }

 private:
  int m_rank = 0;
  int m_size = 1;
#ifdef SPH_BATCH_WITH_MPI
  long* m_base = nullptr;
  MPI_Win m_window{};
#else
  long m_counter = 0;
#endif
};

std::string fmt(double v, const char* f = "%.4g") {
  if (!std::isfinite(v)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// A row's number, NaN when missing or null.
double valueOf(const json& row, const char* key) {
  return row.contains(key) && row[key].is_number() ? row[key].get<double>() : std::numeric_limits<double>::quiet_NaN();
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// Rough cost of a case for the time-left estimate: particles × acoustic steps.
double costOf(const sph::ImpactCase& c) {
  const double particles = static_cast<double>(c.simulatedDropParticles + c.filmParticles + c.wallParticles);
  const double h = c.config.numerics.smoothingRatio * c.spacing;
  const double dt = c.config.numerics.cfl * h / c.soundSpeed;
  return particles * c.config.run.endTime / dt;
}

void dryRun(const sph::io::BatchSpec& batch) {
  std::printf("batch '%s': %zu cases\n", batch.name.c_str(), batch.cases.size());
  std::printf("%4s %-34s %2s %-11s %8s %7s %7s %6s %7s %9s %9s %9s %7s %6s %8s %9s\n", "#", "case", "d", "liquid", "D0[mm]",
              "U[m/s]", "h_f[mm]", "theta", "D/dx", "We", "Re", "Oh", "K", "delta", "particles", "hash");
  for (const auto& c : batch.cases) {
    try {
      const sph::ImpactCase b = sph::buildImpactCase(c.spec);
      std::printf("%4zu %-34s %2d %-11s %8.4f %7.3g %7.3g %6.1f %7.3g %9.4g %9.4g %9.3g %7.4g %6.3g %8zu %9s\n", c.index,
                  c.name.c_str(), sph::toInt(c.spec.dimension), c.spec.liquid.name.c_str(), 1e3 * b.effectiveDiameter,
                  b.normalSpeed, 1e3 * b.filmThickness, c.spec.contactAngle * 180 / sph::kPi, c.spec.resolution,
                  b.groups.we, b.groups.re, b.groups.oh, b.groups.k, b.groups.delta,
                  b.simulatedDropParticles + b.filmParticles + b.wallParticles, c.hash.substr(0, 8).c_str());
    } catch (const sph::Error& e) {
      std::printf("%4zu %-34s cannot be built: %s\n", c.index, c.name.c_str(), e.what());
    }
  }
}

/// Runs one case; never throws for the case's own failures (they become the record).
/// OpenMP threads for a case when neither --threads nor OMP_NUM_THREADS chose: one per
/// 20 000 particles, at most all cores. A coarse case of a few thousand particles gains
/// nothing from threads, and on a shared, oversubscribed node their barriers cost more than
/// the work (the default 2-D batch: 53 s on one thread, 3m09s on two, at load 10).
int autoThreads(std::size_t particles, int maxThreads) {
  const int wanted = static_cast<int>(particles / 20000) + 1;
  return std::clamp(wanted, 1, std::max(1, maxThreads));
}

json runCase(const sph::io::BatchCase& c, const fs::path& dir, bool snapshots, int rank, std::size_t position,
             std::size_t total, bool chooseThreads, int maxThreads, const Options& opt) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<sph::ImpactCase> built;
  std::optional<sph::diagnostics::ImpactOutcomeAccumulator> outcome;
  long steps = 0;
  std::string status = "ok", message;
  double wallBefore = 0;  // wall time of the pieces before a resume [s]
  long guardBefore = 0, guardCorrections = 0;  // wall-guard corrections: before a resume, in all
  json resumedFrom = json::array();
  const fs::path partial = sph::app::partialPath(dir, c);
  try {
    built.emplace(sph::buildImpactCase(c.spec));
    const std::string config = sph::io::caseToJson(built->config).dump();
    std::string why;
    std::optional<sph::app::PartialCase> saved = sph::app::loadPartial(partial, config, why);
    if (saved) {
      outcome.emplace(sph::diagnostics::ImpactOutcomeAccumulator::restore(built->geometry, built->settings,
                                                                          std::move(saved->outcome)));
      wallBefore = saved->wallSeconds;
      guardBefore = guardCorrections = saved->wallGuardCorrections;
      resumedFrom = saved->resumedFrom;
    } else {
      outcome.emplace(built->geometry, built->settings);
    }
    const std::size_t particles = built->simulatedDropParticles + built->filmParticles + built->wallParticles;
    int threads = maxThreads;
    if (chooseThreads) threads = autoThreads(particles, maxThreads);
#ifdef _OPENMP
    omp_set_num_threads(threads);
#endif
    std::printf("[%zu/%zu] rank %d: case %zu '%s': %zu particles, %d thread(s), We %s, Re %s, K %s, delta %s\n",
                position, total, rank, c.index, c.name.c_str(), particles, threads,
                fmt(built->groups.we).c_str(), fmt(built->groups.re).c_str(), fmt(built->groups.k).c_str(),
                fmt(built->groups.delta).c_str());
    if (!why.empty()) std::printf("    case %zu: not resumed from %s: %s; starting afresh\n", c.index, partial.string().c_str(), why.c_str());
    std::optional<sph::InitialState> resume;
    if (saved) {
      const auto& f = outcome->series().back();
      std::printf("    case %zu: resumed from %s at t* = %.2f, step %ld (%s of wall time before)\n", c.index,
                  partial.string().c_str(), f.timeStar, saved->state.step, sph::app::formatDuration(wallBefore).c_str());
      resumedFrom.push_back({{"t_star", f.timeStar}, {"step", saved->state.step}, {"wall_time_s", wallBefore}});
      resume = std::move(saved->state);
    }
    std::fflush(stdout);
    std::optional<sph::io::SnapshotSeries> series;
    if (snapshots) {
      const sph::io::RunMetadata meta{config};
      if (resume) series.emplace(sph::io::SnapshotSeries::resume(dir / "snapshots" / c.name, meta, c.spec.dimension, resume->time));
      else series.emplace(dir / "snapshots" / c.name, meta, c.spec.dimension);
    }
    sph::app::ProgressBar bar(resume ? resume->time : 0.0, built->config.run.endTime);
    const double endStar = c.spec.endTimeStar;
    double nextReport = 0.25 * endStar;
    while (resume && nextReport <= outcome->series().back().timeStar + 1e-9) nextReport += 0.25 * endStar;
    auto lastSave = std::chrono::steady_clock::now();
    long saves = 0;
    steps = sph::runImpact(*built, *outcome, [&](const sph::Simulation& sim, const sph::diagnostics::FrameOutcome& f) {
      steps = sim.stepCount();
      guardCorrections = guardBefore + sim.wallGuardCorrections();
      // With mirror planes the snapshot is the unfolded whole flow (its liquid; walls are left
      // out), what the outcomes were computed on.
      if (series) {
        if (sim.symmetry().empty()) series->write(sim.particles(), sim.time(), sim.stepCount());
        else series->write(sim.unfoldedParticles(), sim.time(), sim.stepCount());
      }
      bar.update(sim.time(), sim.stepCount());
      if (f.timeStar >= nextReport - 1e-9 && f.timeStar < endStar - 1e-9) {
        bar.clear();
        std::printf("    case %zu: t* = %.2f (%.0f%%), step %ld, beta %.3f, elapsed %s\n", c.index, f.timeStar,
                    100.0 * f.timeStar / endStar, sim.stepCount(), f.beta, sph::app::formatDuration(seconds(start)).c_str());
        std::fflush(stdout);
        nextReport += 0.25 * endStar;
      }
      // Saved last, after the frame's snapshot: a resumed run has every frame up to its time.
      if (opt.checkpointSeconds > 0 && f.timeStar < endStar - 1e-9 && seconds(lastSave) >= opt.checkpointSeconds) {
        // A save that cannot be written costs the case nothing but its resumability.
        try {
          sph::app::writePartial(partial, sim, *outcome, wallBefore + seconds(start), guardCorrections, config,
                                 resumedFrom);
        } catch (const sph::IoError& e) {
          std::printf("    case %zu: could not save the case in progress (it goes on): %s\n", c.index, e.what());
        }
        lastSave = std::chrono::steady_clock::now();
        if (opt.abortAfterCheckpoints >= 0 && ++saves >= opt.abortAfterCheckpoints) {
          std::printf("    case %zu: saved at t* = %.2f; exiting (--abort-after-checkpoints %ld)\n", c.index,
                      f.timeStar, opt.abortAfterCheckpoints);
          std::fflush(stdout);
          std::_Exit(75);  // as a kill: no record, no tables
        }
      }
    }, std::move(resume));
    bar.clear();
  } catch (const sph::ConfigError& e) {
    status = "invalid";
    message = e.what();
  } catch (const sph::NumericalError& e) {
    status = "diverged";
    message = e.what();
    steps = e.step();
  } catch (const sph::IoError& e) {
    status = "error";
    message = e.what();
  } catch (const std::exception& e) {
    status = "error";
    message = e.what();
  }
  const double wall = wallBefore + seconds(start);
  json rec = sph::app::finishedRecord(c, built ? &*built : nullptr, outcome ? &*outcome : nullptr, status, message,
                                      wall, steps, guardCorrections);
  if (!resumedFrom.empty()) rec["resumed_from"] = resumedFrom;
  // The case has ended (ok or failed): its saved state is no use any more.
  std::error_code ec;
  fs::remove(partial, ec);
  const json& row = rec["row"];
  if (status == "ok") {
    std::printf("    case %zu '%s' done: %s in %s, %ld steps: beta_max %s (Laan %s), H_c_max/D0 %s, N_s %s\n", c.index,
                c.name.c_str(), row["regime"].get<std::string>().c_str(), sph::app::formatDuration(wall).c_str(), steps,
                fmt(valueOf(row, "beta_max")).c_str(), fmt(valueOf(row, "beta_laan")).c_str(),
                fmt(valueOf(row, "H_c_max") / valueOf(row, "D0")).c_str(), fmt(valueOf(row, "N_s")).c_str());
  } else {
    std::printf("    case %zu '%s' %s after %s: %s\n", c.index, c.name.c_str(), status.c_str(),
                sph::app::formatDuration(wall).c_str(), message.c_str());
  }
  std::fflush(stdout);
  return rec;
}

/// Every case's record: the stored one when there is one, otherwise pending. "ok" records
/// are final (never rerun) and kept in `cache`, so a batch of many cases does not reread
/// every record after every case.
std::vector<json> collect(const sph::io::BatchSpec& batch, const fs::path& dir, std::vector<std::optional<json>>& cache) {
  cache.resize(batch.cases.size());
  std::vector<json> out;
  for (const auto& c : batch.cases) {
    std::optional<json>& cached = cache[c.index];
    if (!cached || (*cached)["row"].value("status", "") != "ok") {  // a failed case may be rerun now
      if (auto rec = sph::app::loadRecord(dir, c)) {
        cached = std::move(rec);
      } else {
        std::optional<sph::ImpactCase> built;
        try {
          built.emplace(sph::buildImpactCase(c.spec));
        } catch (const sph::Error&) {
        }
        cached = sph::app::pendingRecord(c, built ? &*built : nullptr);
      }
    }
    out.push_back(*cached);
  }
  return out;
}

void printTable(const std::vector<json>& records) {
  std::printf("\n%-30s %-8s %-10s %8s %8s %8s %7s %7s %8s %8s %4s %9s %7s\n", "case", "status", "regime", "U[m/s]",
              "h_f[mm]", "We", "Re", "K", "beta_max", "Laan", "N_s", "Hc_max/D0", "wall");
  const auto num = valueOf;
  for (const json& rec : records) {
    const json& r = rec["row"];
    std::printf("%-30s %-8s %-10s %8.3g %8.3g %8s %7s %7s %8s %8s %4s %9s %7s\n", r["case"].get<std::string>().c_str(),
                r["status"].get<std::string>().c_str(), r["regime"].is_string() ? r["regime"].get<std::string>().c_str() : "-",
                num(r, "U"), 1e3 * num(r, "h_f"), fmt(num(r, "We")).c_str(), fmt(num(r, "Re")).c_str(),
                fmt(num(r, "K")).c_str(), fmt(num(r, "beta_max"), "%.3f").c_str(), fmt(num(r, "beta_laan"), "%.3f").c_str(),
                fmt(num(r, "N_s"), "%.0f").c_str(), fmt(num(r, "H_c_max") / num(r, "D0"), "%.3f").c_str(),
                r["wall_time_s"].is_number() ? sph::app::formatDuration(r["wall_time_s"].get<double>()).c_str() : "-");
  }
}

int run(const Options& opt, Scheduler& sched) {
  const sph::io::BatchSpec batch = sph::io::readBatchFile(opt.batchFile);
  if (opt.dryRun) {
    if (sched.rank() == 0) dryRun(batch);
    return 0;
  }
  const fs::path dir = opt.output.empty() ? fs::path("runs") / batch.name : opt.output;
  const bool snapshots = opt.snapshots || batch.snapshots;
  const bool root = sched.rank() == 0;
  const int threads = sph::app::applyThreadOption(opt.threads);
  // Threads per case: --threads or OMP_NUM_THREADS when given, else chosen per case.
  const bool chooseThreads = opt.threads <= 0 && std::getenv("OMP_NUM_THREADS") == nullptr;

  // What is left to run: cases without an "ok" record (resume), in batch order.
  std::vector<std::size_t> todo;
  // A case that cannot be built costs nothing: it is recorded invalid in milliseconds.
  std::vector<double> cost(batch.cases.size(), 0.0);
  for (const auto& c : batch.cases) {
    try {
      cost[c.index] = costOf(sph::buildImpactCase(c.spec));
    } catch (const sph::Error&) {
    }
    const auto rec = sph::app::loadRecord(dir, c);
    if (rec && (*rec)["row"].value("status", "") == "ok") continue;
    todo.push_back(c.index);
  }
  std::vector<std::optional<json>> cache;  // rank 0's records
  if (root) {
    std::printf("sph-batch %s (%s, build %s): batch '%s', %zu cases, %zu to run (%zu done before), %d rank(s) x %s thread(s), output in %s\n",
                sph::kVersion, sph::kGitCommit, sph::app::kBuildFingerprint, batch.name.c_str(), batch.cases.size(),
                todo.size(),
                batch.cases.size() - todo.size(), sched.size(),
                chooseThreads ? ("1 per 20000 particles, at most " + std::to_string(threads)).c_str()
                              : std::to_string(threads).c_str(),
                dir.string().c_str());
    std::fflush(stdout);
    sph::app::writeTables(dir, batch, collect(batch, dir, cache));
  }
  sched.barrier();

  const auto start = std::chrono::steady_clock::now();
  double doneCost = 0;
  long ran = 0;
  for (;;) {
    if (opt.stopAfter >= 0 && ran >= opt.stopAfter) break;
    const long k = sched.next();
    if (k < 0 || static_cast<std::size_t>(k) >= todo.size()) break;
    const sph::io::BatchCase& c = batch.cases[todo[static_cast<std::size_t>(k)]];
    json rec = runCase(c, dir, snapshots, sched.rank(), static_cast<std::size_t>(k) + 1, todo.size(), chooseThreads,
                       threads, opt);
    sph::app::storeRecord(dir, c, rec);
    ++ran;
    doneCost += cost[c.index];
    // Time left: this rank's throughput (cost per second) applied to what no rank has taken;
    // unknown until this rank has run a case that could be built (invalid ones cost nothing).
    const double elapsed = seconds(start);
    double leftCost = 0;
    for (std::size_t j = static_cast<std::size_t>(k) + 1; j < todo.size(); ++j) leftCost += cost[todo[j]];
    const std::string left = leftCost == 0   ? "nothing"
                             : doneCost > 0 ? "about " + sph::app::formatDuration(leftCost * elapsed / (doneCost * sched.size()))
                                             : "time unknown";
    std::printf("    batch: %ld/%zu taken, elapsed %s, %s left\n", k + 1, todo.size(),
                sph::app::formatDuration(elapsed).c_str(), left.c_str());
    std::fflush(stdout);
    if (root) sph::app::writeTables(dir, batch, collect(batch, dir, cache));
  }
  sched.barrier();
  if (root) {
    const std::vector<json> records = collect(batch, dir, cache);
    sph::app::writeTables(dir, batch, records);
    std::size_t failed = 0, pending = 0;
    for (const json& r : records) {
      const std::string s = r["row"]["status"].get<std::string>();
      failed += s != "ok" && s != "pending";
      pending += s == "pending";
    }
    printTable(records);
    std::printf("\n%zu cases: %zu ok, %zu failed, %zu not run; %s wall. Tables: %s/outcomes.{csv,json}, series: %s/outcomes_series.h5\n",
                records.size(), records.size() - failed - pending, failed, pending,
                sph::app::formatDuration(seconds(start)).c_str(), dir.string().c_str(), dir.string().c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Scheduler sched(&argc, &argv);
  std::optional<Options> opt;
  try {
    opt = parseArgs(argc, argv);
  } catch (const std::exception& e) {
    if (sched.rank() == 0) {
      std::fprintf(stderr, "sph-batch: %s\n", e.what());
      usage(stderr);
    }
    return 1;
  }
  if (!opt) {
    if (sched.rank() == 0) usage(stderr);
    return 1;
  }
  try {
    return run(*opt, sched);
  } catch (const sph::ConfigError& e) {
    if (sched.rank() == 0) std::fprintf(stderr, "sph-batch: invalid batch %s: %s\n", opt->batchFile.string().c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sph-batch: %s\n", e.what());
    sched.abort(4);
  }
}
