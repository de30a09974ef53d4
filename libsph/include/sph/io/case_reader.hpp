#pragma once
/// @file Case files (JSON, format_version 1) → validated CaseConfig, and back.
///
/// The layout, every key, its unit, default and allowed range are documented in
/// docs/input_format.md. Defaults are never written here: a key that is left out keeps the
/// value of the default-constructed CaseConfig member (sph/simulation/case_config.hpp).
#include <filesystem>

#include <nlohmann/json.hpp>

#include "sph/simulation/case_config.hpp"

namespace sph::io {

/// The one case-file format version this build reads and writes.
inline constexpr int kCaseFormatVersion = 1;

/// Reads and validates a case file.
/// @throws IoError if the file cannot be opened or read.
/// @throws ConfigError with path "" if the text is not valid JSON (the message gives the file,
///         the line, the column and the byte offset), or with the JSON pointer of the offending
///         field (e.g. "/fluid_blocks/1/radius") if the content is invalid.
CaseConfig readCaseFile(const std::filesystem::path& file);

/// Validates a parsed case document. Every key is checked: unknown keys, wrong types,
/// non-finite numbers, values outside their range and unknown model names are errors.
/// @throws ConfigError whose path() is the JSON pointer of the offending field.
CaseConfig parseCase(const nlohmann::json& document);

/// The fully resolved case: every key present, defaults filled in. parseCase(caseToJson(c))
/// gives back `c` exactly (doubles are written with round-trip precision). This is the
/// "config" every output file records.
nlohmann::json caseToJson(const CaseConfig& config);

}  // namespace sph::io
