// ReleaseClass: the five ordinal release patterns of docs/model.md §21 (classes), from the
// "nose pocket -> homogeneous -> sides" continuum. The mapping of these classes to Hartung et al.'s
// (2008) five labels is a proposal: their names and definitions could not be verified.
//
//   P1 nose pocket        R < 0.25 and the pocket test and F_c >= 0.6
//   P2 apex-biased        R < 0.4 and exactly one peak, at |xi| < 0.3
//   P4 flank              |A| >= 0.5 and R >= 0.4, whatever H
//   P3 homogeneous        0.4 <= R <= 0.6 and H >= 0.9
//   P5 side on collapse   R > 0.6 and exactly two peaks, both at |xi| >= 0.6, and the apex velocity < 0
//                         at peak release (the dome shell falling, dome_shell.hpp; NaN, no shell left,
//                         is no collapse)
// tried in this order, the first that holds wins; P4 comes before P3 because "whatever H" lets a
// one-sided release with H >= 0.9 be both, and its asymmetry is the stronger signature. What none of
// them takes (0.4 <= R <= 0.6 with H < 0.9, R > 0.6 without collapse, ...) is "unclassified-intermediate",
// reported as such rather than forced; an eruption through which no tracer crossed is "no-release".
// Every threshold comes from EruptionSettings.
#pragma once

#include <array>
#include <string_view>

#include "diagnostics/eruption_settings.hpp"
#include "diagnostics/release_features.hpp"

namespace freeboard::diagnostics {

enum class ReleaseClass { nose_pocket, apex_biased, homogeneous, flank, side_collapse, intermediate, no_release };

inline constexpr int n_release_classes = 7;
// The labels written to the tables, indexed by the enum value.
inline constexpr std::array<std::string_view, n_release_classes> release_class_labels =
    {"P1", "P2", "P3", "P4", "P5", "unclassified-intermediate", "no-release"};
inline constexpr std::array<std::string_view, n_release_classes> release_class_names =
    {"nose-pocket", "apex-biased", "homogeneous", "flank", "side-collapse", "unclassified-intermediate", "no-release"};

constexpr std::string_view label(ReleaseClass release_class) {
  return release_class_labels[static_cast<int>(release_class)];
}
constexpr std::string_view name(ReleaseClass release_class) {
  return release_class_names[static_cast<int>(release_class)];
}

ReleaseClass classify_release(const ReleaseFeatures& features, const EruptionSettings& settings);

}  // namespace freeboard::diagnostics
