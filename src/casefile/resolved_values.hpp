// ResolvedValues: every declared key with its value, taken from the case file or from its default.
//
// The meeting point between the untyped TOML document and the typed CaseConfig: resolve_document.cpp
// fills it, build_config.cpp reads it into CaseConfig, case_text.cpp prints it as the template or the
// echo, cross_checks.cpp asks it where a key was written. Keys are looked up by section and name; asking
// for an undeclared key or for the wrong type is a programming error (std::logic_error).
//
// An entry of a repeated section ([[boundary]], and the [[boundary.segment]] inside it) is itself a
// ResolvedValues holding that section's keys, with its place in the file and the label that starts
// every message about it ("[[boundary]] 2"). A key that does not apply to an entry (a wall's pressure)
// stays unresolved there.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "casefile/schema.hpp"

namespace freeboard::casefile {

struct ResolvedKey {
  const KeyDeclaration* declaration;
  Value value;   // monostate when the value written in the file was rejected
  int line = 0;  // 1-based line where the file sets the key; 0 when the default was used
};

struct ResolvedValues {
  std::string section;                  // of an entry: its repeated section ("boundary"); empty for the whole document
  std::string label;                    // of an entry: "[[boundary]] 2", "[[boundary]] 2 [[boundary.segment]] 1"
  int header_line = 0;                  // of an entry: the line of its header; 0 for an entry made from defaults
  std::vector<ResolvedKey> keys;        // declaration order
  std::vector<ResolvedValues> entries;  // entries of the repeated sections directly inside, in file order

  // The entries of repeated section `section` ("boundary", "boundary.segment"), in file order.
  std::vector<const ResolvedValues*> entries_of(std::string_view section) const;

  const ResolvedKey& find(std::string_view section, std::string_view name) const;
  // "section.name", the form used by KeyDeclaration::default_from.
  const ResolvedKey& find(std::string_view dotted_name) const;

  double real(std::string_view section, std::string_view name) const;
  std::int64_t integer(std::string_view section, std::string_view name) const;
  bool boolean(std::string_view section, std::string_view name) const;
  const std::string& text(std::string_view section, std::string_view name) const;  // string or choice
  Vec3 vector(std::string_view section, std::string_view name) const;
  Index3 integer_vector(std::string_view section, std::string_view name) const;
  const std::vector<double>& real_list(std::string_view section, std::string_view name) const;
  // False for a key whose written value was rejected or that does not apply to this entry.
  bool has_value(std::string_view section, std::string_view name) const;
  int line(std::string_view section, std::string_view name) const;
};

}  // namespace freeboard::casefile
