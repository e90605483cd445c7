// Cross-field rules of the case file: time step against the contact duration, fill box against the
// domain and the particle count, neighbour skin against the diameter.
#include <catch2/catch.hpp>

#include "case_error_message.hpp"

using Catch::Matchers::Contains;
using freeboard::testing::case_error_message;

TEST_CASE("a time step above t_c/10 is rejected with the rule and its numbers", "[unit][casefile]") {
  // Default contact: t_c = 8.145e-5 s is the tangential period (see test_contact_time.cpp).
  CHECK(case_error_message("[run]\ntime_step = 1e-5\n") ==
        "case.toml:2: [run] time_step = 1e-05: above t_c/10 = 8.145e-06 s (t_c = 8.145e-05 s, the smaller of the "
        "normal contact duration 1.078e-04 s from contact.normal_stiffness = 1000 N/m, contact.restitution = 0.94, "
        "particles.diameter = 0.0012 m, particles.density = 2600 kg/m^3, and the tangential period 8.145e-05 s "
        "from contact.tangential_stiffness = 500 N/m); set run.force_time_step = true to allow");
}

TEST_CASE("without a tangential spring the normal contact duration sets the limit", "[unit][casefile]") {
  const std::string message = case_error_message("[run]\ntime_step = 2e-5\n[contact]\ntangential_stiffness = 0\n");
  CHECK_THAT(message, Contains("above t_c/10 = 1.078e-05 s (t_c = 1.078e-04 s") &&
                          Contains("no tangential period as contact.tangential_stiffness = 0"));
  // 1e-5 s is below t_c/10 = 1.078e-5 s of the normal contact alone.
  CHECK(case_error_message("[run]\ntime_step = 1e-5\nforce_time_step = false\n[contact]\ntangential_stiffness = 0\n") ==
        "(no error)");
}

TEST_CASE("a stiffer contact points the time-step message at the key the file sets", "[unit][casefile]") {
  // The time step is the default here, so the line is that of the stiffness that broke the rule.
  CHECK_THAT(case_error_message("[contact]\nfriction = 0.3\nnormal_stiffness = 1e6\ntangential_stiffness = 5e5\n"),
             Contains("case.toml:3: [run] time_step = 2.5e-06: above t_c/10"));
}

TEST_CASE("run.force_time_step accepts a time step above t_c/10", "[unit][casefile]") {
  const auto config =
      freeboard::casefile::read_case_text("[run]\ntime_step = 1e-5\nforce_time_step = true\n", "case.toml");
  CHECK(config.run.time_step == 1e-5);
  CHECK(config.run.force_time_step);
}

TEST_CASE("a fill box outside the domain is rejected", "[unit][casefile]") {
  CHECK(case_error_message("[particles]\nfill_box_max = [0.3, 0.5, 0.0096]\n") ==
        "case.toml:2: [particles] fill_box_min = [0.0, 0.0, 0.0], fill_box_max = [0.3, 0.5, 0.0096]: the fill box "
        "must lie inside the domain: x from 0 to 0.3 m is not inside [0, 0.2001] m (domain.size = [0.2001, 0.5328, "
        "0.0096])");
  CHECK_THAT(case_error_message("[particles]\nfill_box_min = [0, -0.1, 0]\n"),
             Contains("case.toml:2: [particles] fill_box_min = [0.0, -0.1, 0.0]") &&
                 Contains("y from -0.1 to 0.5328 m is not inside [0, 0.5328] m"));
  // A lower corner beyond the domain is outside too, not only a box of negative width.
  CHECK_THAT(case_error_message("[particles]\nfill_box_min = [0, 0.6, 0]\n"),
             Contains("the fill box must lie inside the domain: y from 0.6 to 0.5328 m is not inside [0, 0.5328] m"));
}

TEST_CASE("a fill box thinner than one diameter is rejected", "[unit][casefile]") {
  CHECK(case_error_message("[particles]\nfill_box_min = [0, 0, 0.0090]\n") ==
        "case.toml:2: [particles] fill_box_min = [0.0, 0.0, 0.009], fill_box_max = [0.2001, 0.5328, 0.0096]: the "
        "fill box must be at least particles.diameter = 0.0012 m wide along every axis: z width 6.000e-04 m");
}

TEST_CASE("too many particles for the fill box are rejected with its capacity", "[unit][casefile]") {
  // Spacing 1.2 mm * 1.1 = 1.32 mm: floor(0.2001 / 0.00132) = 151, floor(0.5328 / 0.00132) = 403,
  // floor(0.0096 / 0.00132) = 7, so the default box holds 151 * 403 * 7 = 425971.
  CHECK(case_error_message("[particles]\ncount = 425972\n") ==
        "case.toml:2: [particles] count = 425972: more than the fill box holds: 425971 (151 x 403 x 7) on a simple "
        "cubic lattice of spacing particles.diameter * (1 + particles.fill_jitter) = 1.320e-03 m between "
        "particles.fill_box_min = [0.0, 0.0, 0.0] and particles.fill_box_max = [0.2001, 0.5328, 0.0096]");
  CHECK(case_error_message("[particles]\ncount = 425971\n") == "(no error)");
}

TEST_CASE("the fill rules do not apply to a saved initial bed", "[unit][casefile]") {
  CHECK(case_error_message("[particles]\ncount = 425972\ninitial_bed = \"bed.h5\"\n") == "(no error)");
}

TEST_CASE("a neighbour skin of a diameter or more is rejected", "[unit][casefile]") {
  CHECK(case_error_message("[neighbour]\nskin = 0.0012\n") ==
        "case.toml:2: [neighbour] skin = 0.0012: must be smaller than particles.diameter = 0.0012 m");
}

TEST_CASE("cross-field problems are reported together", "[unit][casefile]") {
  const std::string message =
      case_error_message("[run]\ntime_step = 1e-5\n[particles]\ncount = 1000000\n[neighbour]\nskin = 0.002\n");
  CHECK_THAT(message, Contains("case.toml:2: [run] time_step") && Contains("\ncase.toml:4: [particles] count") &&
                          Contains("\ncase.toml:6: [neighbour] skin"));
}

TEST_CASE("cross-field rules wait until every key is individually valid", "[unit][casefile]") {
  // The time step is too large for the contact, but the broken restitution is the only report.
  CHECK(case_error_message("[run]\ntime_step = 1e-3\n[contact]\nrestitution = 2\n") ==
        "case.toml:4: [contact] restitution = 2: must be in (0, 1]");
}

TEST_CASE("with the Hertz law the time-step rule takes the Hertz contact time at contact.impact_speed",
          "[unit][casefile]") {
  // E = 1e7 Pa, ν = 0.25, 1 m/s: t_n = 1.258e-4 s for the pair (R_eff = d/4, m_eff = m/2), and Mindlin's
  // tangential period at the largest overlap, 5.4e-5 s, is the limit.
  const std::string hertz = "[contact]\nlaw = \"hertz-mindlin\"\nyoung_modulus = 1e7\npoisson_ratio = 0.25\n";
  const std::string message = case_error_message("[run]\ntime_step = 1e-5\n" + hertz);
  CHECK_THAT(message, Contains("case.toml:2: [run] time_step = 1e-05: above t_c/10") &&
                          Contains("the elastic Hertz contact duration 1.258e-04 s at contact.impact_speed = 1 m/s "
                                   "from contact.young_modulus = 1e+07 Pa, contact.poisson_ratio = 0.25") &&
                          Contains("Mindlin's tangential period at the largest overlap of that impact"));
  CHECK(case_error_message("[run]\ntime_step = 5e-6\n" + hertz) == "(no error)");
  // A faster impact shortens the Hertz contact (t_c ∝ v^(-1/5)): 5 µs is then too long.
  CHECK_THAT(case_error_message("[run]\ntime_step = 5e-6\n" + hertz + "impact_speed = 20.0\n"),
             Contains("above t_c/10") && Contains("contact.impact_speed = 20 m/s"));
}

TEST_CASE("contact.overlap_limit must leave room for the overlap of an impact at contact.impact_speed",
          "[unit][casefile]") {
  // Linear law: δ_max = v sqrt(m_eff / k_n) = 34.3 µm at 1 m/s, 2.9 % of d.
  CHECK(case_error_message("[contact]\noverlap_limit = 0.03\n") == "(no error)");
  CHECK(case_error_message("[contact]\noverlap_limit = 0.02\n") ==
        "case.toml:2: [contact] overlap_limit = 0.02: allows overlaps up to 2.400e-05 m, not above the largest "
        "overlap 3.430e-05 m of a particle-particle impact at contact.impact_speed = 1 m/s; raise it or lower the "
        "impact speed");
  CHECK_THAT(case_error_message("[contact]\noverlap_limit = 0.6\n"),
             Contains("[contact] overlap_limit = 0.6") && Contains("(0, 0.5]"));
}

TEST_CASE("the contact law, damping, moduli and rolling friction keys are range-checked", "[unit][casefile]") {
  CHECK_THAT(case_error_message("[contact]\nlaw = \"hertz\"\n"),
             Contains("[contact] law") && Contains("hertz-mindlin"));
  CHECK_THAT(case_error_message("[contact]\ndamping = \"exact\"\n"),
             Contains("[contact] damping") && Contains("calibrated"));
  CHECK_THAT(case_error_message("[contact]\npoisson_ratio = 0.5\n"), Contains("[contact] poisson_ratio = 0.5"));
  CHECK_THAT(case_error_message("[contact]\nyoung_modulus = 0.0\n"), Contains("[contact] young_modulus = 0"));
  CHECK_THAT(case_error_message("[contact]\nrolling_friction = -0.1\n"), Contains("[contact] rolling_friction"));
  const auto config = freeboard::casefile::
      read_case_text("[contact]\nlaw = \"hertz-mindlin\"\ndamping = \"continuous\"\nrolling_friction = 0.05\n",
                     "case.toml");
  CHECK(config.wall_contact.law == freeboard::dem::ContactLawKind::hertz_mindlin);
  CHECK(config.wall_contact.damping == freeboard::dem::NormalDamping::continuous);
  CHECK(config.wall_contact.rolling_friction == 0.05);
}
