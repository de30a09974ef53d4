#pragma once
// Progress bar with an estimated time left, drawn on stderr only when it is a terminal.
#include <chrono>
#include <string>

namespace sph::app {

/// Formats seconds as "1h02m", "3m07s" or "12s".
std::string formatDuration(double seconds);

/// Redraws one status line in place ("\r") on a terminal; silent otherwise (logs and CI get
/// only the per-interval lines the app prints itself).
class ProgressBar {
 public:
  /// @param start, end simulated time range [s] this run covers
  ProgressBar(double start, double end);
  /// Redraws the bar for simulated time t [s], at most ~10 times a second.
  void update(double t, long step);
  /// Clears the line so the next printed line starts clean.
  void clear();
  bool enabled() const { return m_enabled; }

 private:
  double m_start, m_end;
  bool m_enabled;
  std::chrono::steady_clock::time_point m_wallStart;
  std::chrono::steady_clock::time_point m_lastDraw;
};

}  // namespace sph::app
