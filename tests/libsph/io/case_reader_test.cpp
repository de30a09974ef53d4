// Case-file reader: defaults, round trip, and one test per kind of input error. Every error
// must be a ConfigError whose path() is the JSON pointer of the offending field.
#include "sph/io/case_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <string>
#include <unistd.h>

#include "sph/core/error.hpp"

namespace {

using nlohmann::json;
using sph::ConfigError;

/// The smallest valid 3-D case: only the required fields.
json minimalCase() {
  return json::parse(R"({
    "format_version": 1,
    "fluid": {"sound_speed": 20},
    "numerics": {"spacing": 0.02},
    "domain": {"min": [0, 0, 0], "max": [1, 1, 1]},
    "fluid_blocks": [{"shape": "box", "min": [0, 0, 0], "max": [0.5, 0.5, 0.5]}],
    "run": {"end_time": 0.5}
  })");
}

/// A 2-D case with every field given, none at its default.
json fullCase2d() {
  return json::parse(R"({
    "format_version": 1,
    "name": "full-2d",
    "description": "every key set",
    "fluid": {"density": 998.2, "viscosity": 8.9e-4, "sound_speed": 31.5, "gamma": 7.5},
    "gravity": [0.1, -9.80665, 0],
    "numerics": {"dimension": 2, "spacing": 0.0025, "smoothing_ratio": 1.5, "kernel": "wendland-c2",
                 "wall_treatment": "dynamic-boundary", "cfl": 0.25, "viscous_eta_ratio": 0.02,
                 "skin_ratio": 0.3, "wall_layers": 4,
                 "density_diffusion": {"model": "molteni-colagrossi-2009", "delta": 0.15}},
    "domain": {"min": [-0.1, -0.1, 0], "max": [0.6, 0.7, 0], "periodic": [true, false, false],
               "open_max": [false, true, false]},
    "fluid_blocks": [
      {"shape": "box", "min": [0, 0], "max": [0.5, 0.1], "velocity": [0.5, 0], "hydrostatic": true},
      {"shape": "disc", "center": [0.25, 0.3], "radius": 0.05, "velocity": [0, -1.25]}
    ],
    "walls": [
      {"shape": "tank", "min": [0, 0], "max": [0.5, 0.6],
       "faces": {"x_min": false, "x_max": false, "y_min": true, "y_max": false}},
      {"shape": "box", "min": [0.2, 0.0], "max": [0.3, 0.05]}
    ],
    "run": {"end_time": 0.4, "output_interval": 0.01, "checkpoint_interval": 0.1, "max_steps": 100000},
    "output": {"directory": "out/full", "snapshots": false}
  })");
}

/// Runs parseCase on `doc`, expects a ConfigError at `path` whose message contains every
/// string in `parts`.
void expectError(const json& doc, const std::string& path, std::initializer_list<std::string> parts) {
  try {
    (void)sph::io::parseCase(doc);
    ADD_FAILURE() << "no ConfigError for path " << path;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), path) << e.what();
    for (const auto& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
        << "message \"" << e.what() << "\" lacks \"" << part << "\"";
  }
}

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("sph_case_reader_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(CaseReader, ParsesMinimalCaseWithDefaults) {
  const sph::CaseConfig c = sph::io::parseCase(minimalCase());
  const sph::CaseConfig defaults;
  EXPECT_EQ(c.formatVersion, 1);
  EXPECT_EQ(c.name, defaults.name);
  EXPECT_EQ(c.fluid.density, defaults.fluid.density);
  EXPECT_EQ(c.fluid.viscosity, defaults.fluid.viscosity);
  EXPECT_EQ(c.fluid.soundSpeed, 20.0);
  EXPECT_EQ(c.fluid.gamma, defaults.fluid.gamma);
  EXPECT_EQ(c.numerics.dimension, sph::Dimension::Three);
  EXPECT_EQ(c.numerics.spacing, 0.02);
  EXPECT_EQ(c.numerics.smoothingRatio, defaults.numerics.smoothingRatio);
  EXPECT_EQ(c.numerics.kernel, defaults.numerics.kernel);
  EXPECT_EQ(c.numerics.wallTreatment, defaults.numerics.wallTreatment);
  EXPECT_EQ(c.numerics.cfl, defaults.numerics.cfl);
  EXPECT_EQ(c.numerics.viscousEtaRatio, defaults.numerics.viscousEtaRatio);
  EXPECT_EQ(c.numerics.skinRatio, defaults.numerics.skinRatio);
  EXPECT_EQ(c.numerics.wallLayers, defaults.numerics.wallLayers);
  EXPECT_EQ(c.numerics.densityDiffusion.model, defaults.numerics.densityDiffusion.model);
  EXPECT_EQ(c.numerics.densityDiffusion.delta, defaults.numerics.densityDiffusion.delta);
  EXPECT_EQ(c.gravity, sph::defaultGravity(sph::Dimension::Three));
  ASSERT_EQ(c.geometry.fluid.size(), 1u);
  EXPECT_EQ(c.geometry.fluid[0].velocity, sph::Vec3::Zero());
  EXPECT_EQ(c.geometry.fluid[0].hydrostatic, sph::scenario::FluidBlock{}.hydrostatic);
  EXPECT_TRUE(c.geometry.walls.empty());
  EXPECT_EQ(c.geometry.domain.periodic, sph::scenario::DomainConfig{}.periodic);
  EXPECT_EQ(c.run.endTime, 0.5);
  EXPECT_EQ(c.run.outputInterval, defaults.run.outputInterval);
  EXPECT_EQ(c.run.checkpointInterval, defaults.run.checkpointInterval);
  EXPECT_EQ(c.run.maxSteps, defaults.run.maxSteps);
  EXPECT_EQ(c.output.directory, defaults.output.directory);
  EXPECT_EQ(c.output.snapshots, defaults.output.snapshots);
}

TEST(CaseReader, UsesVerticalYGravityByDefaultIn2D) {
  json doc = minimalCase();
  doc["numerics"]["dimension"] = 2;
  const sph::CaseConfig c = sph::io::parseCase(doc);
  EXPECT_EQ(c.gravity, sph::defaultGravity(sph::Dimension::Two));
}

TEST(CaseReader, DefaultsTankFacesFromWallBlock) {
  json doc = minimalCase();
  doc["walls"] = json::parse(R"([{"shape": "tank", "min": [0, 0, 0], "max": [1, 1, 1],
                                  "faces": {"z_max": true}}])");
  const sph::CaseConfig c = sph::io::parseCase(doc);
  auto expected = sph::scenario::WallBlock{}.faces;
  expected[5] = true;
  EXPECT_EQ(c.geometry.walls.at(0).faces, expected);
}

TEST(CaseReader, RoundTripsFullCaseThroughCaseToJson) {
  const sph::CaseConfig c = sph::io::parseCase(fullCase2d());
  const json resolved = sph::io::caseToJson(c);
  // Through text, as the config attribute of every output file stores it.
  const sph::CaseConfig back = sph::io::parseCase(json::parse(resolved.dump()));
  EXPECT_EQ(sph::io::caseToJson(back), resolved);

  EXPECT_EQ(back.name, "full-2d");
  EXPECT_EQ(back.description, "every key set");
  EXPECT_EQ(back.fluid.density, 998.2);
  EXPECT_EQ(back.fluid.viscosity, 8.9e-4);
  EXPECT_EQ(back.fluid.soundSpeed, 31.5);
  EXPECT_EQ(back.fluid.gamma, 7.5);
  EXPECT_EQ(back.gravity, sph::Vec3(0.1, -9.80665, 0));
  EXPECT_EQ(back.numerics.dimension, sph::Dimension::Two);
  EXPECT_EQ(back.numerics.spacing, 0.0025);
  EXPECT_EQ(back.numerics.smoothingRatio, 1.5);
  EXPECT_EQ(back.numerics.kernel, "wendland-c2");
  EXPECT_EQ(back.numerics.wallTreatment, "dynamic-boundary");
  EXPECT_EQ(back.numerics.cfl, 0.25);
  EXPECT_EQ(back.numerics.viscousEtaRatio, 0.02);
  EXPECT_EQ(back.numerics.skinRatio, 0.3);
  EXPECT_EQ(back.numerics.wallLayers, 4);
  EXPECT_EQ(back.numerics.densityDiffusion.model, "molteni-colagrossi-2009");
  EXPECT_EQ(back.numerics.densityDiffusion.delta, 0.15);
  EXPECT_EQ(back.geometry.domain.min, sph::Vec3(-0.1, -0.1, 0));
  EXPECT_EQ(back.geometry.domain.max, sph::Vec3(0.6, 0.7, 0));
  EXPECT_EQ(back.geometry.domain.periodic, (std::array<bool, 3>{true, false, false}));
  EXPECT_EQ(back.geometry.domain.openMax, (std::array<bool, 3>{false, true, false}));
  ASSERT_EQ(back.geometry.fluid.size(), 2u);
  EXPECT_EQ(back.geometry.fluid[0].shape, sph::scenario::FluidShape::Box);
  EXPECT_EQ(back.geometry.fluid[0].max, sph::Vec3(0.5, 0.1, 0));
  EXPECT_EQ(back.geometry.fluid[0].velocity, sph::Vec3(0.5, 0, 0));
  EXPECT_TRUE(back.geometry.fluid[0].hydrostatic);
  EXPECT_EQ(back.geometry.fluid[1].shape, sph::scenario::FluidShape::Disc);
  EXPECT_EQ(back.geometry.fluid[1].center, sph::Vec3(0.25, 0.3, 0));
  EXPECT_EQ(back.geometry.fluid[1].radius, 0.05);
  EXPECT_EQ(back.geometry.fluid[1].velocity, sph::Vec3(0, -1.25, 0));
  EXPECT_FALSE(back.geometry.fluid[1].hydrostatic);
  ASSERT_EQ(back.geometry.walls.size(), 2u);
  EXPECT_EQ(back.geometry.walls[0].shape, sph::scenario::WallShape::Tank);
  EXPECT_EQ(back.geometry.walls[0].faces, (std::array<bool, 6>{false, false, true, false, true, false}));
  EXPECT_EQ(back.geometry.walls[1].shape, sph::scenario::WallShape::Box);
  EXPECT_EQ(back.geometry.walls[1].min, sph::Vec3(0.2, 0.0, 0));
  EXPECT_EQ(back.run.endTime, 0.4);
  EXPECT_EQ(back.run.outputInterval, 0.01);
  EXPECT_EQ(back.run.checkpointInterval, 0.1);
  EXPECT_EQ(back.run.maxSteps, 100000);
  EXPECT_EQ(back.output.directory, "out/full");
  EXPECT_FALSE(back.output.snapshots);
}

TEST(CaseReader, CaseToJsonFillsInEveryDefault) {
  const json resolved = sph::io::caseToJson(sph::io::parseCase(minimalCase()));
  for (const char* key : {"format_version", "name", "description", "fluid", "gravity", "numerics", "domain",
                          "fluid_blocks", "walls", "run", "output"}) {
    EXPECT_TRUE(resolved.contains(key)) << key;
  }
  const sph::NumericsConfig defaults;  // a named object: GCC 12 warns on the temporary's members
  EXPECT_EQ(resolved["numerics"]["kernel"], defaults.kernel);
  EXPECT_EQ(resolved["numerics"]["density_diffusion"]["delta"], defaults.densityDiffusion.delta);
  EXPECT_EQ(resolved["fluid_blocks"][0]["velocity"], json::array({0.0, 0.0, 0.0}));
}

TEST(CaseReader, ReadsSymmetryPlanesAndRoundTripsThem) {
  json doc = minimalCase();
  doc["symmetry_planes"] = json::parse(R"([{"axis": "x", "position": 0.1}, {"axis": "y", "position": 0.9, "side": -1}])");
  const sph::CaseConfig c = sph::io::parseCase(doc);
  ASSERT_EQ(c.geometry.symmetryPlanes.size(), 2u);
  EXPECT_EQ(c.geometry.symmetryPlanes[0].axis, 0);
  EXPECT_DOUBLE_EQ(c.geometry.symmetryPlanes[0].position, 0.1);
  EXPECT_EQ(c.geometry.symmetryPlanes[0].side, 1);
  EXPECT_EQ(c.geometry.symmetryPlanes[1].axis, 1);
  EXPECT_EQ(c.geometry.symmetryPlanes[1].side, -1);
  const json again = sph::io::caseToJson(sph::io::parseCase(sph::io::caseToJson(c)));
  EXPECT_EQ(again, sph::io::caseToJson(c));
  EXPECT_EQ(again["symmetry_planes"][1]["axis"], "y");
}

TEST(CaseReader, RejectsBadSymmetryPlanesWithPath) {
  json doc = minimalCase();
  doc["symmetry_planes"] = json::parse(R"([{"axis": "w", "position": 0}])");
  expectError(doc, "/symmetry_planes/0/axis", {"x, y, z"});
  doc["symmetry_planes"] = json::parse(R"([{"axis": "x", "position": 0, "side": 0}])");
  expectError(doc, "/symmetry_planes/0/side", {"must be 1", "got 0"});
  doc["symmetry_planes"] = json::parse(R"([{"axis": "x"}])");
  expectError(doc, "/symmetry_planes/0/position", {"required"});
  doc["symmetry_planes"] = json::parse(R"({"axis": "x"})");
  expectError(doc, "/symmetry_planes", {"must be an array"});
}

TEST(CaseReader, RejectsNegativeSpacingWithPath) {
  json doc = minimalCase();
  doc["numerics"]["spacing"] = -0.02;
  expectError(doc, "/numerics/spacing", {"must be > 0 [m]", "got -0.02"});
}

TEST(CaseReader, RejectsDensityOutsideRangeNamingRangeAndValue) {
  json doc = minimalCase();
  doc["fluid"]["density"] = -3;
  expectError(doc, "/fluid/density", {"/fluid/density: must be in (0, 1e5] [kg/m^3], got -3"});
}

TEST(CaseReader, RejectsRangeViolationsOfOtherNumbers) {
  const std::vector<std::tuple<std::string, std::string, double, std::string>> cases{
      {"numerics", "smoothing_ratio", 3.5, "in [1, 3]"}, {"numerics", "cfl", 0.0, "in (0, 1]"},
      {"numerics", "skin_ratio", 1.5, "in [0, 1]"},      {"fluid", "gamma", 0.5, ">= 1"},
      {"fluid", "viscosity", -1e-3, ">= 0 [Pa s]"},       {"fluid", "sound_speed", 0.0, "> 0 [m/s]"},
      {"run", "end_time", -1.0, "> 0 [s]"},              {"run", "output_interval", -0.1, ">= 0 [s]"}};
  for (const auto& [section, key, value, text] : cases) {
    json doc = minimalCase();
    doc[section][key] = value;
    expectError(doc, "/" + section + "/" + key, {text});
  }
  json doc = minimalCase();
  doc["numerics"]["wall_layers"] = 21;
  expectError(doc, "/numerics/wall_layers", {"integer in [0, 20]", "got 21"});
  doc["numerics"]["wall_layers"] = 2.5;
  expectError(doc, "/numerics/wall_layers", {"integer", "got 2.5"});
  doc = minimalCase();
  doc["numerics"]["density_diffusion"] = {{"delta", 1.5}};
  expectError(doc, "/numerics/density_diffusion/delta", {"in [0, 1]", "got 1.5"});
  doc = minimalCase();
  doc["fluid_blocks"][0] = json::parse(R"({"shape": "sphere", "center": [0.5, 0.5, 0.5], "radius": 0})");
  expectError(doc, "/fluid_blocks/0/radius", {"> 0 [m]", "got 0"});
}

TEST(CaseReader, RejectsInfiniteNumberWithPath) {
  json doc = minimalCase();
  doc["numerics"]["spacing"] = std::numeric_limits<double>::infinity();
  expectError(doc, "/numerics/spacing", {"finite", "got inf"});
  doc = minimalCase();
  doc["fluid"]["viscosity"] = std::numeric_limits<double>::quiet_NaN();
  expectError(doc, "/fluid/viscosity", {"finite", "got nan"});
}

TEST(CaseReader, RejectsOverflowingNumberInFileWithPath) {
  // 1e400 overflows a double; the reader reports it at its place in the file.
  const auto file = writeTemp("overflow.json", R"({"format_version": 1, "fluid": {"sound_speed": 20},
    "numerics": {"spacing": 1e400}, "domain": {"min": [0,0,0], "max": [1,1,1]},
    "fluid_blocks": [{"min": [0,0,0], "max": [1,1,1]}], "run": {"end_time": 1}})");
  try {
    (void)sph::io::readCaseFile(file);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/numerics/spacing");
    EXPECT_NE(std::string(e.what()).find("1e400"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("finite"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

TEST(CaseReader, RejectsMissingRequiredFieldWithPath) {
  json doc = minimalCase();
  doc["fluid"].erase("sound_speed");
  expectError(doc, "/fluid/sound_speed", {"required field missing"});
  doc = minimalCase();
  doc.erase("run");
  expectError(doc, "/run/end_time", {"required field missing"});
  doc = minimalCase();
  doc.erase("format_version");
  expectError(doc, "/format_version", {"required field missing"});
  doc = minimalCase();
  doc["domain"].erase("max");
  expectError(doc, "/domain/max", {"required field missing"});
  doc = minimalCase();
  doc.erase("fluid_blocks");
  expectError(doc, "/fluid_blocks", {"required field missing"});
  doc = minimalCase();
  doc["fluid_blocks"] = json::array();
  expectError(doc, "/fluid_blocks", {"at least one"});
  doc = minimalCase();
  doc["fluid_blocks"][0].erase("min");
  expectError(doc, "/fluid_blocks/0/min", {"required field missing"});
}

TEST(CaseReader, RejectsWrongTypeWithPath) {
  json doc = minimalCase();
  doc["numerics"]["spacing"] = "0.02";
  expectError(doc, "/numerics/spacing", {"must be a number", "string \"0.02\""});
  doc = minimalCase();
  doc["output"] = {{"snapshots", "yes"}};
  expectError(doc, "/output/snapshots", {"true or false"});
  doc = minimalCase();
  doc["fluid"]["density"] = true;
  expectError(doc, "/fluid/density", {"must be a number", "boolean"});
  doc = minimalCase();
  doc["domain"]["min"] = json::array({0, 0});
  expectError(doc, "/domain/min", {"3 numbers"});
  doc = minimalCase();
  doc["domain"]["min"][1] = "zero";
  expectError(doc, "/domain/min/1", {"must be a number"});
  doc = minimalCase();
  doc["fluid"] = json::array();
  expectError(doc, "/fluid", {"must be an object"});
  expectError(json::array(), "", {"must be an object"});
}

TEST(CaseReader, RejectsUnknownTopLevelKey) {
  json doc = minimalCase();
  doc["gravity_vector"] = json::array({0, 0, -9.81});
  expectError(doc, "/gravity_vector", {"unknown key", "gravity"});
}

TEST(CaseReader, RejectsUnknownNestedKey) {
  json doc = minimalCase();
  doc["fluid"]["soundspeed"] = 20;  // misspelt: reported as unknown, not as sound_speed missing
  expectError(doc, "/fluid/soundspeed", {"unknown key", "sound_speed"});
  doc = minimalCase();
  doc["numerics"]["density_diffusion"] = {{"modle", "none"}};
  expectError(doc, "/numerics/density_diffusion/modle", {"unknown key"});
  doc = minimalCase();
  doc["fluid_blocks"][0]["radius"] = 0.1;  // a box has no radius
  expectError(doc, "/fluid_blocks/0/radius", {"unknown key", "\"box\""});
  doc = minimalCase();
  doc["walls"] = json::parse(R"([{"shape": "box", "min": [0,0,0], "max": [1,1,0.1], "faces": {}}])");
  expectError(doc, "/walls/0/faces", {"unknown key"});
}

TEST(CaseReader, RejectsUnknownNamesListingTheAllowedOnes) {
  json doc = minimalCase();
  doc["numerics"]["kernel"] = "gaussian";
  expectError(doc, "/numerics/kernel", {"unknown kernel \"gaussian\"", "cubic-spline", "wendland-c2"});
  doc = minimalCase();
  doc["numerics"]["wall_treatment"] = "mirror";
  expectError(doc, "/numerics/wall_treatment", {"\"mirror\"", "adami-2012", "dynamic-boundary"});
  doc = minimalCase();
  doc["numerics"]["density_diffusion"] = {{"model", "delta-sph"}};
  expectError(doc, "/numerics/density_diffusion/model",
              {"\"delta-sph\"", "none", "molteni-colagrossi-2009", "fourtakas-2019", "antuono-2010"});
  doc = minimalCase();
  doc["fluid_blocks"][0]["shape"] = "cylinder";
  expectError(doc, "/fluid_blocks/0/shape", {"\"cylinder\"", "box", "sphere", "disc"});
  doc = minimalCase();
  doc["walls"] = json::parse(R"([{"shape": "plane", "min": [0,0,0], "max": [1,1,1]}])");
  expectError(doc, "/walls/0/shape", {"\"plane\"", "tank", "box"});
}

TEST(CaseReader, RejectsUnsupportedFormatVersionNamingTheSupportedOne) {
  json doc = minimalCase();
  doc["format_version"] = 2;
  expectError(doc, "/format_version", {"unsupported format_version 2", "format_version 1"});
  doc["format_version"] = "1";
  expectError(doc, "/format_version", {"must be an integer"});
}

TEST(CaseReader, RejectsDimensionOtherThanTwoOrThree) {
  json doc = minimalCase();
  doc["numerics"]["dimension"] = 1;
  expectError(doc, "/numerics/dimension", {"must be 2 or 3", "got 1"});
}

TEST(CaseReader, RejectsSphereIn2DAndDiscIn3D) {
  json doc = minimalCase();
  doc["numerics"]["dimension"] = 2;
  doc["fluid_blocks"][0] = json::parse(R"({"shape": "sphere", "center": [0.5, 0.5], "radius": 0.1})");
  expectError(doc, "/fluid_blocks/0/shape", {"\"sphere\"", "disc"});
  doc = minimalCase();
  doc["fluid_blocks"][1] = json::parse(R"({"shape": "disc", "center": [0.5, 0.5, 0.5], "radius": 0.1})");
  expectError(doc, "/fluid_blocks/1/shape", {"\"disc\"", "sphere"});
}

TEST(CaseReader, RejectsDomainMaxNotAboveMin) {
  json doc = minimalCase();
  doc["domain"]["max"] = json::array({1, 0, 1});
  expectError(doc, "/domain/max/1", {"must be >", "along y", "got 0"});
  // In 2-D the z extent of the domain is not used.
  doc = minimalCase();
  doc["numerics"]["dimension"] = 2;
  doc["domain"] = json::parse(R"({"min": [0, 0], "max": [1, 1]})");
  EXPECT_NO_THROW((void)sph::io::parseCase(doc));
}

TEST(CaseReader, RejectsAnOpenSideOnAPeriodicAxisNamingTheAxis) {
  json doc = minimalCase();
  doc["domain"]["periodic"] = json::array({true, false, false});
  doc["domain"]["open_max"] = json::array({true, false, false});
  expectError(doc, "/domain/open_max/0", {"must be false on a periodic axis", "x is periodic", "got true"});
  doc["domain"]["open_max"] = json::array({false, false, true});
  EXPECT_EQ(sph::io::parseCase(doc).geometry.domain.openMax, (std::array<bool, 3>{false, false, true}));
  doc["domain"]["open_max"] = json::array({false, true});
  expectError(doc, "/domain/open_max", {"must be an array of 3 booleans"});
}

TEST(CaseReader, RejectsEmptyBoxAndBlocksOutsideTheDomain) {
  json doc = minimalCase();
  doc["fluid_blocks"][0]["max"] = json::array({0.5, 0.5, 0.0});
  expectError(doc, "/fluid_blocks/0/max/2", {"along z"});
  doc = minimalCase();
  doc["fluid_blocks"][0]["max"] = json::array({1.5, 0.5, 0.5});
  expectError(doc, "/fluid_blocks/0", {"outside the domain along x"});
  // Periodic axes are not checked.
  doc["domain"]["periodic"] = json::array({true, false, false});
  EXPECT_NO_THROW((void)sph::io::parseCase(doc));
  doc = minimalCase();
  doc["walls"] = json::parse(R"([{"shape": "tank", "min": [0,0,0], "max": [1,1,2]}])");
  expectError(doc, "/walls/0", {"outside the domain along z"});
}

TEST(CaseReader, ReportsMalformedJsonWithLineAndByte) {
  const auto file = writeTemp("malformed.json", "{\n  \"format_version\": 1,\n  \"name\": \"x\",\n}\n");
  try {
    (void)sph::io::readCaseFile(file);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.path(), "");
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("line 4"), std::string::npos) << what;
    EXPECT_NE(what.find("byte"), std::string::npos) << what;
  }
  std::filesystem::remove(file);
}

TEST(CaseReader, RejectsDuplicateKeyInFile) {
  const auto file = writeTemp("duplicate.json", R"({"format_version": 1, "fluid": {"sound_speed": 20,
    "sound_speed": 30}})");
  try {
    (void)sph::io::readCaseFile(file);
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.path(), "/fluid/sound_speed");
  }
  std::filesystem::remove(file);
}

TEST(CaseReader, ThrowsIoErrorForMissingFile) {
  EXPECT_THROW((void)sph::io::readCaseFile("/nonexistent/dir/case.json"), sph::IoError);
  EXPECT_THROW((void)sph::io::readCaseFile(std::filesystem::temp_directory_path()), sph::IoError);
}

TEST(CaseReader, ReadsValidFileFromDisk) {
  const auto file = writeTemp("valid.json", minimalCase().dump(2));
  const sph::CaseConfig c = sph::io::readCaseFile(file);
  EXPECT_EQ(c.numerics.spacing, 0.02);
  std::filesystem::remove(file);
}

}  // namespace

// Surface tension and wetting inputs (issue 3): σ, the model block, per-wall contact angles.
TEST(CaseReader, ReadsSurfaceTensionAndPerWallContactAngles) {
  json doc = fullCase2d();
  doc["fluid"]["surface_tension"] = 0.0728;
  doc["numerics"]["surface_tension"] = {{"model", "tartakovsky-meakin-2005"}, {"range_ratio", 5},
                                        {"wetting_radius", 0.04}};
  doc["walls"][0]["contact_angle_deg"] = 60;
  doc["walls"][1]["contact_angle_deg"] = 120.5;
  doc["fluid_blocks"][1]["cut_below"] = 0.27;
  const sph::CaseConfig c = sph::io::parseCase(doc);
  EXPECT_EQ(c.fluid.surfaceTension, 0.0728);
  EXPECT_EQ(c.numerics.surfaceTension.rangeRatio, 5.0);
  EXPECT_EQ(c.numerics.surfaceTension.wettingRadius.value_or(-1.0), 0.04);
  ASSERT_TRUE(c.geometry.walls[0].contactAngle.has_value());
  EXPECT_NEAR(*c.geometry.walls[0].contactAngle, sph::kPi / 3, 1e-15);
  EXPECT_NEAR(*c.geometry.walls[1].contactAngle * 180 / sph::kPi, 120.5, 1e-12);
  EXPECT_EQ(c.geometry.fluid[1].cutBelow.value_or(-1.0), 0.27);
  const json resolved = sph::io::caseToJson(c);
  EXPECT_EQ(sph::io::caseToJson(sph::io::parseCase(json::parse(resolved.dump()))), resolved);
}

TEST(CaseReader, RejectsBadSurfaceTensionInputsNamingFieldValueAndRange) {
  json doc = fullCase2d();
  doc["fluid"]["surface_tension"] = -0.07;
  expectError(doc, "/fluid/surface_tension", {"-0.07", "[0, 10]", "N/m"});
  doc = fullCase2d();
  doc["walls"][0]["contact_angle_deg"] = 190;
  expectError(doc, "/walls/0/contact_angle_deg", {"190", "(0, 180)", "deg"});
  doc = fullCase2d();
  doc["walls"][1]["contact_angle_deg"] = 0;
  expectError(doc, "/walls/1/contact_angle_deg", {"(0, 180)"});
  doc = fullCase2d();
  doc["numerics"]["surface_tension"] = {{"model", "csf"}};
  expectError(doc, "/numerics/surface_tension/model", {"csf", "tartakovsky-meakin-2005"});
  doc = fullCase2d();
  doc["numerics"]["surface_tension"] = {{"range_ratio", 0.5}};
  expectError(doc, "/numerics/surface_tension/range_ratio", {"0.5", "[1, 10]"});
  doc = fullCase2d();
  doc["numerics"]["surface_tension"] = {{"wetting_radius", 0}};
  expectError(doc, "/numerics/surface_tension/wetting_radius", {"0", "m"});
  doc = fullCase2d();
  doc["fluid_blocks"][1]["cut_below"] = 0.4;  // above the disc (centre 0.3, radius 0.05)
  expectError(doc, "/fluid_blocks/1/cut_below", {"0.4"});
}
