# Unit tests of the case-file schema, validation, template and echo. toml++ is linked for the one test
# that drives resolve_document() with a made-up schema.
freeboard_add_tests(test_unit_casefile LABEL unit
  SOURCES test_key_rules.cpp test_cross_checks.cpp test_case_text.cpp test_read_case_file.cpp
          test_contact_time.cpp test_suggestion.cpp test_schema_extension.cpp
          test_gas_flow_sections.cpp test_boundary_entries.cpp test_tracer_entries.cpp test_paper_bed_cases.cpp
          test_eruption_keys.cpp test_parameter_path.cpp test_probe_entries.cpp test_particle_entries.cpp test_case_difference.cpp
          test_case_edges.cpp
  LIBS freeboard_casefile tomlplusplus::tomlplusplus)
