# casefile: TOML case files through toml++ (schema declared once, validation, template, echo).
# Depends on core, dem (contact times for the time-step rule), flow, scalar (tracer settings and injections), coupling (the gas properties,
# solver and coupling settings and boundary conditions it fills in) and diagnostics (the eruption settings); toml++ stays private.
add_library(freeboard_casefile STATIC
  boundary_checks.cpp
  case_difference.cpp
  case_notes.cpp
  boundary_entries.cpp
  build_config.cpp
  case_schema.cpp
  case_text.cpp
  contact_time.cpp
  cross_checks.cpp
  particle_checks.cpp
  default_boundaries.cpp
  probe_checks.cpp
  face_coverage.cpp
  problems.cpp
  key_table.cpp
  memory_estimate.cpp
  read_case.cpp
  resolve_document.cpp
  resolved_values.cpp
  schema.cpp
  side_patch_checks.cpp
  suggestion.cpp
  toml_text.cpp
  tracer_checks.cpp)
target_link_libraries(freeboard_casefile PUBLIC freeboard_core freeboard_dem freeboard_flow freeboard_scalar freeboard_coupling freeboard_diagnostics
                      PRIVATE tomlplusplus::tomlplusplus)
