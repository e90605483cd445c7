// The case-file schema of Freeboard: every section and key, declared once.
//
// Sections and keys are listed in the order the template and the echo print them (plain sections first,
// then the repeated [[boundary]] with its [[boundary.segment]]). Each key of a plain section is bound to
// the CaseConfig member it fills, and its default is that member's initializer. A module adds its
// section by appending declarations bound to its settings struct in case_schema.cpp; parsing, storing,
// validation, the template, the echo and the README key table follow.
#pragma once

#include <vector>

#include "casefile/schema.hpp"

namespace freeboard::casefile {

const std::vector<SectionDeclaration>& case_sections();
// Every key, with the defaults of the bound keys read from a default-constructed CaseConfig.
const std::vector<KeyDeclaration>& case_keys();

}  // namespace freeboard::casefile
