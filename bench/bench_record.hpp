#pragma once
// What the benchmark programs share: the process's CPU time, the machine's name and CPU for
// their JSON records, and writing a record to stdout and a file.
#include <sys/resource.h>
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <string>

namespace bench {

// CPU time of the process (all threads, user + system) [s]: on a shared machine the wall
// time includes the minutes other processes held the cores; the CPU time does not.
inline double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

inline std::string hostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "?";
  return buf;
}

// The "model name" of /proc/cpuinfo ("?" where there is none).
inline std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return "?";
}

// Prints `json` and, when `out` is not empty, writes it there; the exit status (1: the file
// could not be written).
inline int emitRecord(const std::string& json, const std::string& out) {
  std::cout << json;
  if (out.empty()) return 0;
  std::ofstream f(out);
  f << json;
  if (!f) {
    std::cerr << "cannot write " << out << "\n";
    return 1;
  }
  return 0;
}

}  // namespace bench
