#pragma once
/// @file The one exception hierarchy of the libraries. Libraries throw, never exit or print.
#include <stdexcept>
#include <string>

namespace sph {

/// Base of every error the libraries throw.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad user input. `path()` is the JSON pointer of the offending field (e.g.
/// "/fluid/viscosity"), `what()` reads "<path>: <reason>" (just "<reason>" when the error
/// concerns the whole document and the path is empty).
class ConfigError : public Error {
 public:
  ConfigError(std::string path, const std::string& reason)
      : Error(path.empty() ? reason : path + ": " + reason), m_path(std::move(path)) {}
  const std::string& path() const { return m_path; }

 private:
  std::string m_path;
};

/// The computation broke down: NaN, a particle leaving the domain, Δt collapsing.
/// Carries the step, the particle id and the quantity so the user can find the cause.
class NumericalError : public Error {
 public:
  NumericalError(long step, long particleId, std::string quantity, const std::string& detail)
      : Error("step " + std::to_string(step) + ", particle " + std::to_string(particleId) +
              ", " + quantity + ": " + detail),
        m_step(step), m_particle(particleId), m_quantity(std::move(quantity)) {}
  long step() const { return m_step; }
  long particle() const { return m_particle; }
  const std::string& quantity() const { return m_quantity; }

 private:
  long m_step;
  long m_particle;
  std::string m_quantity;
};

/// A file could not be read or written.
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace sph

/// Internal invariant check, compiled out in Release (NDEBUG). Never used for user input.
#ifdef NDEBUG
#define SPH_ASSERT(cond) ((void)0)
#else
#include <cassert>
#define SPH_ASSERT(cond) assert(cond)
#endif
