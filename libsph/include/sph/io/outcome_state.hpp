#pragma once
/// @file The state of an impact's outcome accumulator as JSON, for a checkpoint of a case in
/// progress (sph-batch writes it beside the particles, sph/io/checkpoint.hpp): frames, tracked
/// droplets, contact and rebound times. Every double is written so that it reads back bit for
/// bit (17 significant digits; NaN and infinities as the strings "nan", "inf", "-inf"): the
/// outcomes of a resumed case differ from the uninterrupted run's only as much as its particles do.
#include <nlohmann/json.hpp>

#include "sph/diagnostics/impact_outcome.hpp"

namespace sph::io {

/// Version of the layout below (key "format_version").
inline constexpr int kOutcomeStateFormatVersion = 1;

nlohmann::json outcomeStateToJson(const diagnostics::ImpactOutcomeAccumulator::State& state);

/// @throws IoError naming the key when one is missing or has the wrong type, or when the
///   format version is not kOutcomeStateFormatVersion.
diagnostics::ImpactOutcomeAccumulator::State outcomeStateFromJson(const nlohmann::json& j);

}  // namespace sph::io
