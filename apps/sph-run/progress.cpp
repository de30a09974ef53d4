#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sph::app {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

ProgressBar::ProgressBar(double start, double end)
    : m_start(start), m_end(end), m_enabled(isatty(fileno(stderr)) != 0),
      m_wallStart(std::chrono::steady_clock::now()), m_lastDraw(m_wallStart) {}

void ProgressBar::update(double t, long step) {
  if (!m_enabled) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - m_lastDraw < std::chrono::milliseconds(100)) return;
  m_lastDraw = now;
  const double fraction = std::clamp((t - m_start) / (m_end - m_start), 0.0, 1.0);
  const double elapsed = std::chrono::duration<double>(now - m_wallStart).count();
  const double left = fraction > 0 ? elapsed * (1 - fraction) / fraction : -1.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kWidth - filled), '.');
  std::fprintf(stderr, "\r[%s] %5.1f%%  t = %.4g s  step %ld  elapsed %s  left %s   ", bar.c_str(), 100 * fraction, t,
               step, formatDuration(elapsed).c_str(), formatDuration(left).c_str());
  std::fflush(stderr);
}

void ProgressBar::clear() {
  if (!m_enabled) return;
  std::fprintf(stderr, "\r%*s\r", 100, "");
  std::fflush(stderr);
}

}  // namespace sph::app
