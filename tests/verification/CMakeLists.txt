freeboard_add_tests(test_verification_dem LABEL verification
  SOURCES dem_impact_test.cpp dem_rolling_test.cpp dem_integrator_order_test.cpp dem_settled_bed_test.cpp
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
          compact_resume_test.cpp
  LIBS freeboard_coupling freeboard_run)
freeboard_add_tests(test_verification_scalar LABEL verification
  SOURCES scalar_gaussian_diffusion_test.cpp scalar_advection_order_test.cpp scalar_steady_profile_test.cpp
  LIBS freeboard_scalar)
freeboard_add_tests(test_verification_diagnostics LABEL verification
  SOURCES vortex_cavity_test.cpp
  LIBS freeboard_diagnostics freeboard_flow)

# The analysis scripts' own checks on synthetic frames (Debian's Python with numpy, h5py and matplotlib,
# which scripts/install-deps.sh installs): the PLIF-like counts of analysis/plot_eruption_plif.py, the
# Fig. 5b trend rows of analysis/validation_table.py, the window of analysis/bubble_statistics.py and
# the joined per-eruption rows of analysis/eruption_rows.py, the jet-axis sign test of
# analysis/release_jet_axis.py and the surface-layer measures of analysis/surface_layer.py.
add_test(NAME verification:analysis-eruption-plif
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/analysis/plot_eruption_plif.py --self-test)
add_test(NAME verification:analysis-validation-trend
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/analysis/validation_table.py --self-test)
add_test(NAME verification:analysis-bubble-window
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/analysis/bubble_statistics.py --self-test)
add_test(NAME verification:analysis-eruption-rows
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/analysis/eruption_rows.py --self-test)
add_test(NAME verification:analysis-release-jet-axis
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/analysis/release_jet_axis.py --self-test)
add_test(NAME verification:analysis-surface-layer
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/analysis/surface_layer.py --self-test)
set_tests_properties(verification:analysis-eruption-plif verification:analysis-validation-trend
                     verification:analysis-bubble-window verification:analysis-eruption-rows
                     verification:analysis-release-jet-axis verification:analysis-surface-layer
                     PROPERTIES LABELS verification)
