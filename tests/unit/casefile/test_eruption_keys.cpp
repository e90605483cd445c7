// The [eruptions] section: every threshold of the release-pattern analysis is a key with the
// analysis's own default, a range and a place in the template; bad values, unknown keys, thresholds
// out of order and an unknown tracer are rejected with messages naming the key.
#include <catch2/catch.hpp>

#include "case_error_message.hpp"
#include "casefile/case_config.hpp"

using Catch::Matchers::Contains;
using freeboard::testing::case_error_message;
using namespace freeboard;

TEST_CASE("eruptions: the defaults are the analysis's own and the template lists them", "[unit][casefile]") {
  const casefile::CaseConfig config = casefile::read_case_text("", "case.toml");
  CHECK(config.eruptions.settings == diagnostics::EruptionSettings{});
  CHECK(config.eruptions.settings.void_threshold == 0.8);
  CHECK(config.eruptions.settings.tracer_threshold == 0.2);
  CHECK(config.eruptions.settings.sampling_height == 2);
  CHECK(config.eruptions.tracer.empty());
  const std::string text = casefile::defaults_template();
  CHECK_THAT(text, Contains("[eruptions]"));
  CHECK_THAT(text, Contains("side_band_outer = 1.5"));
  CHECK_THAT(text, Contains("peak_threshold = 1.5"));
  CHECK(casefile::read_case_text(text, "defaults.toml").eruptions == config.eruptions);
}

TEST_CASE("eruptions: keys set in the file reach the settings", "[unit][casefile]") {
  const casefile::CaseConfig config = casefile::read_case_text(
      "[eruptions]\nvoid_threshold = 0.7\ntracer_threshold = 0.3\nentropy_bins = 6\nsmoothing_width = 0.05\n"
      "flank_asymmetry = 0.4\ninterstitial_minimum_fluidisation_velocity = 1.86\nsampling_height = 3\n",
      "case.toml");
  const diagnostics::EruptionSettings& settings = config.eruptions.settings;
  CHECK(settings.void_threshold == 0.7);
  CHECK(settings.tracer_threshold == 0.3);
  CHECK(settings.entropy_bins == 6);
  CHECK(settings.smoothing_width == 0.05);
  CHECK(settings.flank_asymmetry == 0.4);
  CHECK(settings.interstitial_minimum_fluidisation_velocity == 1.86);
  CHECK(settings.sampling_height == 3);
}

TEST_CASE("eruptions: values out of range and unknown keys are rejected by name", "[unit][casefile]") {
  CHECK(case_error_message("[eruptions]\nvoid_threshold = 1.0\n") ==
        "case.toml:2: [eruptions] void_threshold = 1.0: must be in (0, 1)");
  CHECK(case_error_message("[eruptions]\ntracer_threshold = 0\n") ==
        "case.toml:2: [eruptions] tracer_threshold = 0: must be in (0, 1]");
  CHECK(case_error_message("[eruptions]\nentropy_bins = 1\n") ==
        "case.toml:2: [eruptions] entropy_bins = 1: must be in [2, 1000]");
  CHECK(case_error_message("[eruptions]\nvoid_treshold = 0.7\n") ==
        "case.toml:2: [eruptions] void_treshold: unknown key; did you mean 'void_threshold'?");
}

TEST_CASE("eruptions: thresholds that bound each other must be in order", "[unit][casefile]") {
  CHECK(case_error_message("[eruptions]\npocket_aspect_min = 3.0\n") ==
        "case.toml:2: [eruptions] pocket_aspect_min = 3.0: must not exceed eruptions.pocket_aspect_max = 2");
  CHECK(case_error_message("[eruptions]\ncentral_centroid = 0.7\n") ==
        "case.toml:2: [eruptions] central_centroid = 0.7: must not exceed eruptions.lateral_centroid = 0.6");
  CHECK_THAT(case_error_message("[eruptions]\nside_band_outer = 0.5\n"),
             Contains("[eruptions] side_band_inner = 0.67: must not exceed eruptions.side_band_outer = 0.5"));
}

TEST_CASE("eruptions: a named tracer must be one of the case's", "[unit][casefile]") {
  CHECK(case_error_message("[eruptions]\ntracer = \"acetone\"\n") ==
        "case.toml:2: [eruptions] tracer = \"acetone\": names no [[tracer]] entry of the case");
  const casefile::CaseConfig config =
      casefile::read_case_text("[eruptions]\ntracer = \"acetone\"\n[[tracer]]\nname = \"acetone\"\n", "case.toml");
  CHECK(config.eruptions.tracer == "acetone");
}

TEST_CASE("eruptions: the on-the-fly analysis needs gas frames and a tracer", "[unit][casefile]") {
  CHECK_FALSE(casefile::read_case_text("", "case.toml").eruptions.on_the_fly);
  CHECK(case_error_message("[eruptions]\non_the_fly = true\n[[tracer]]\nname = \"acetone\"\n") ==
        "case.toml:2: [eruptions] on_the_fly = true: needs output.gas_frame_interval > 0 (the frames it analyses)");
  CHECK(case_error_message("[eruptions]\non_the_fly = true\n[output]\ngas_frame_interval = 0.005\n") ==
        "case.toml:2: [eruptions] on_the_fly = true: needs a [[tracer]] (the gas whose release it classifies)");
  CHECK_THAT(case_error_message("[run]\nmodel = \"dem\"\n[eruptions]\non_the_fly = true\n"),
             Contains("[eruptions] on_the_fly = true: needs run.model = \"cfd-dem\""));
  const casefile::CaseConfig config = casefile::read_case_text(
      "[eruptions]\non_the_fly = true\n[output]\ngas_frame_interval = 0.005\n[[tracer]]\nname = \"acetone\"\n",
      "case.toml");
  CHECK(config.eruptions.on_the_fly);
}

TEST_CASE("eruptions: stop_after counts eruptions of the on-the-fly analysis only", "[unit][casefile]") {
  CHECK(casefile::read_case_text("", "case.toml").eruptions.stop_after == 0);
  CHECK(case_error_message("[eruptions]\nstop_after = 20\n") ==
        "case.toml:2: [eruptions] stop_after = 20: needs eruptions.on_the_fly = true (the analysis that counts the "
        "eruptions)");
  CHECK_THAT(case_error_message("[eruptions]\nstop_after = -1\n"), Contains("stop_after"));
  const casefile::CaseConfig config = casefile::read_case_text(
      "[eruptions]\non_the_fly = true\nstop_after = 20\n[output]\ngas_frame_interval = 0.005\n[[tracer]]\nname = "
      "\"acetone\"\n",
      "case.toml");
  CHECK(config.eruptions.stop_after == 20);
}
