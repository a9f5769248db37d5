// The shared command-line options (tools/cli) in process: values reach the engine's structs in the
// engine's units, defaults are the structs' own, old spellings forward to the new option with a
// note, and the YAML config file knows the new names only.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "obscal/cli/calibration_settings.h"
#include "obscal/cli/deprecated_option.h"
#include "obscal/cli/shared_options.h"
#include "obscal/cli/yaml_config.h"
#include "obscal/core/errors.h"
#include "unique_temp_path.h"

namespace obscal::cli {
namespace {

// Parses `args` (the words after the program name) as CLI11 does a command line.
void parse(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());
  app.parse(args);
}

TEST(SharedOptionsTest, ToleranceInDegreesReachesTheEngineInRadians) {
  CLI::App app;
  ParameterTolerances tolerances;
  addToleranceOptions(app, tolerances, "Calibration");
  parse(app, {"--rotation-tolerance-deg", "2", "--time-offset-tolerance-s", "0.004"});
  EXPECT_NEAR(tolerances.rotation_rad, 2.0 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(tolerances.time_s, 0.004);
  EXPECT_EQ(tolerances.translation_m, ParameterTolerances().translation_m);  // not given: the engine's
}

TEST(SharedOptionsTest, DefaultsShownAreTheBoundStructsValues) {
  CLI::App app;
  ParameterTolerances tolerances;
  tolerances.translation_m = 0.125;  // whatever the struct holds is the default, never a restated number
  addToleranceOptions(app, tolerances, "Calibration");
  EXPECT_EQ(app.get_option("--translation-tolerance-m")->get_default_str(), "0.125");
  EXPECT_DOUBLE_EQ(std::stod(app.get_option("--rotation-tolerance-deg")->get_default_str()) * kRadiansPerDegree,
            ParameterTolerances().rotation_rad);
}

TEST(SharedOptionsTest, NoiseLevelsAreCheckedAndMarkedGiven) {
  CLI::App app;
  double rotation = 1.0, translation = 2.0;
  bool given = false;
  addGlobalNoiseOptions(app, rotation, translation, "Calibration", "estimated from the data", &given);
  EXPECT_TRUE(app.get_option("--global-rotation-noise")->get_default_str().empty());
  EXPECT_NE(app.get_option("--global-rotation-noise")->get_description().find("(1 when another noise level is given)"),
            std::string::npos);
  parse(app, {"--global-translation-noise", "0.03"});
  EXPECT_TRUE(given);
  EXPECT_EQ(translation, 0.03);
  EXPECT_EQ(rotation, 1.0);

  CLI::App negative;
  addGlobalNoiseOptions(negative, rotation, translation, "Calibration");
  EXPECT_THROW(parse(negative, {"--global-rotation-noise", "-1"}), CLI::ValidationError);
  EXPECT_THROW(parse(negative, {"--global-rotation-noise", "inf"}), CLI::ValidationError);
}

TEST(SharedOptionsTest, InitialExtrinsicTakesSevenWordsOrOneQuotedWord) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--initial-extrinsic", "1", "2", "3", "0", "0", "0", "1"},
                                               std::vector<std::string>{"--initial-extrinsic", "1 2 3 0 0 0 1"}}) {
    CLI::App app;
    std::vector<double> extrinsic;
    std::optional<double> offset;
    addPriorOptions(app, extrinsic, offset, "Calibration", "0");
    parse(app, args);
    ASSERT_EQ(extrinsic.size(), 7u) << args.size();
    const SE3 T_bc = extrinsicFromNumbers(extrinsic);
    EXPECT_EQ(T_bc.translation(), Eigen::Vector3d(1, 2, 3));
  }
  EXPECT_THROW(extrinsicFromNumbers({1, 2, 3}), InvalidArgument);
  EXPECT_THROW(extrinsicFromNumbers({0, 0, 0, 0, 0, 0, 2}), InvalidArgument);  // not a unit quaternion
}

TEST(DeprecatedOptionTest, OldSpellingSetsTheNewOptionConvertedAndPrintsANote) {
  CLI::App app;
  ParameterTolerances tolerances;
  addToleranceOptions(app, tolerances, "Calibration");
  std::ostringstream note;
  addDeprecatedOption(app, "tool", "--tol-time-ms", "--time-offset-tolerance-s", "(in s)", scaleBy(1e-3), note);
  parse(app, {"--tol-time-ms", "5"});
  EXPECT_DOUBLE_EQ(tolerances.time_s, 0.005);
  EXPECT_EQ(note.str(), "tool: note: --tol-time-ms is deprecated; use --time-offset-tolerance-s (in s)\n");

  // The new option's check applies to the forwarded value.
  CLI::App checked;
  addToleranceOptions(checked, tolerances, "Calibration");
  addDeprecatedOption(checked, "tool", "--tol-time-ms", "--time-offset-tolerance-s", "", scaleBy(1e-3), note);
  EXPECT_THROW(parse(checked, {"--tol-time-ms", "-5"}), CLI::ValidationError);
}

TEST(DeprecatedOptionTest, HiddenFromHelpAndFromConfigKeys) {
  CLI::App app;
  ParameterTolerances tolerances;
  addToleranceOptions(app, tolerances, "Calibration");
  std::ostringstream note;
  addDeprecatedOption(app, "tool", "--tol-rotation-deg", "--rotation-tolerance-deg", "", {}, note);
  addConfigFileOption(app);
  EXPECT_EQ(app.help().find("--tol-rotation-deg"), std::string::npos);
  EXPECT_NE(app.help().find("--rotation-tolerance-deg"), std::string::npos);

  const std::string path = test::uniqueTempPath("shared_options_test.yaml");
  std::ofstream(path) << "rotation-tolerance-deg: 1.5\n";
  parse(app, {"--config", path});
  EXPECT_NEAR(tolerances.rotation_rad, 1.5 * kRadiansPerDegree, 1e-15);

  CLI::App old_key;
  addToleranceOptions(old_key, tolerances, "Calibration");
  addDeprecatedOption(old_key, "tool", "--tol-rotation-deg", "--rotation-tolerance-deg", "", {}, note);
  addConfigFileOption(old_key);
  std::ofstream(path) << "tol-rotation-deg: 1.5\n";
  try {
    parse(old_key, {"--config", path});
    FAIL() << "a deprecated spelling was accepted as a config key";
  } catch (const CLI::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'rotation-tolerance-deg'"), std::string::npos) << e.what();
  }
}

TEST(CalibrationSettingsTest, DefaultsAreTheCalibratorsAndNoiseIsEstimatedUnlessGiven) {
  const CalibratorOptions engine;
  CalibrationSettings settings;
  CalibratorOptions options = toCalibratorOptions(settings, GlobalSensorKind::kPose);
  EXPECT_EQ(options.time_offset_search_min_s, engine.time_offset_search_min_s);
  EXPECT_EQ(options.time_offset_search_max_s, engine.time_offset_search_max_s);
  EXPECT_EQ(options.window_keyframes, engine.window_keyframes);
  EXPECT_EQ(options.tolerances.rotation_rad, engine.tolerances.rotation_rad);
  EXPECT_TRUE(options.estimate_noise_from_data);

  CLI::App app;
  addCalibrationOptions(app, settings);
  parse(app, {"--local-rotation-noise", "0.03", "--wide-time-offset-search"});
  options = toCalibratorOptions(settings, GlobalSensorKind::kPosition);
  EXPECT_FALSE(options.estimate_noise_from_data);
  EXPECT_EQ(options.local_rotation_noise_rad_per_sqrt_s, 0.03);
  EXPECT_EQ(options.global_translation_noise_m, engine.global_translation_noise_m);
  EXPECT_EQ(options.time_offset_search_max_s, kWideTimeOffsetSearchS);
  EXPECT_EQ(options.global_kind, GlobalSensorKind::kPosition);
}

}  // namespace
}  // namespace obscal::cli
