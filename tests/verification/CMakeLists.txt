freeboard_add_tests(test_verification_dem LABEL verification
  SOURCES dem_impact_test.cpp dem_restitution_step_test.cpp dem_hertz_impact_test.cpp dem_rolling_test.cpp
          dem_integrator_order_test.cpp dem_settled_bed_test.cpp dem_species_contact_test.cpp
  LIBS freeboard_dem)
freeboard_add_tests(test_verification_flow LABEL verification
  SOURCES flow_channel_test.cpp flow_cavity_test.cpp flow_taylor_green_test.cpp
  LIBS freeboard_flow)
freeboard_add_tests(test_verification_flow_balance LABEL verification
  SOURCES flow_hydrostatic_test.cpp flow_porous_drop_test.cpp flow_mass_conservation_test.cpp
          flow_case_boundaries_test.cpp
  LIBS freeboard_flow freeboard_casefile)
freeboard_add_tests(test_verification_coupling LABEL verification
  SOURCES coupling_terminal_velocity_test.cpp coupling_packed_bed_test.cpp coupled_determinism_test.cpp
          coupled_fluidisation_curve_test.cpp coupled_restart_test.cpp coupled_tracer_budget_test.cpp
          compact_resume_test.cpp probe_trace_test.cpp particle_force_balance_test.cpp coupling_one_way_test.cpp
  LIBS freeboard_coupling freeboard_run)
freeboard_add_tests(test_verification_scalar LABEL verification
  SOURCES scalar_gaussian_diffusion_test.cpp scalar_advection_order_test.cpp scalar_steady_profile_test.cpp
  LIBS freeboard_scalar)
freeboard_add_tests(test_verification_diagnostics LABEL verification
  SOURCES vortex_cavity_test.cpp
  LIBS freeboard_diagnostics freeboard_flow)

# The analysis package's checks (Debian's Python with numpy, h5py and matplotlib, which
# scripts/install-deps.sh installs), through its launcher analysis/freeboard-analysis: the self-tests
# of the PLIF-like counts (plot-eruption-plif), of the bubble window (bubble-statistics) and of the
# Welch spectrum of a probe trace against a sine of known frequency (pressure-spectrum); the
# command-line contract of every command (--help, a missing file, a wrong kind of file: exit 2, one
# line naming the file); the depth average and --layer of the field plots on a synthetic 3D snapshot.
# Then the self-tests of the paper-bed validation study's scripts, which import the package's reader:
# the Fig. 5b trend rows, the joined per-eruption rows, the jet-axis sign test and the surface layer.
set(analysis_launcher ${PROJECT_SOURCE_DIR}/analysis/freeboard-analysis)
set(analysis_path PYTHONPATH=${PROJECT_SOURCE_DIR}/analysis)
set(study_dir ${PROJECT_SOURCE_DIR}/studies/paper-bed-validation)
add_test(NAME verification:analysis-eruption-plif COMMAND ${analysis_launcher} self-test plot-eruption-plif)
add_test(NAME verification:analysis-bubble-window COMMAND ${analysis_launcher} self-test bubble-statistics)
add_test(NAME verification:analysis-pressure-spectrum COMMAND ${analysis_launcher} self-test pressure-spectrum)
add_test(NAME verification:analysis-command-line
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/analysis/tests/test_command_line.py)
add_test(NAME verification:analysis-layers COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/analysis/tests/test_layers.py)
add_test(NAME verification:analysis-validation-trend COMMAND /usr/bin/python3 ${study_dir}/validation_table.py --self-test)
add_test(NAME verification:analysis-eruption-rows COMMAND /usr/bin/python3 ${study_dir}/eruption_rows.py --self-test)
add_test(NAME verification:analysis-release-jet-axis COMMAND /usr/bin/python3 ${study_dir}/release_jet_axis.py --self-test)
add_test(NAME verification:analysis-surface-layer COMMAND /usr/bin/python3 ${study_dir}/surface_layer.py --self-test)
set_tests_properties(verification:analysis-eruption-plif verification:analysis-bubble-window
                     verification:analysis-pressure-spectrum
                     verification:analysis-command-line verification:analysis-layers
                     verification:analysis-validation-trend verification:analysis-eruption-rows
                     verification:analysis-release-jet-axis verification:analysis-surface-layer
                     PROPERTIES LABELS verification ENVIRONMENT ${analysis_path})
