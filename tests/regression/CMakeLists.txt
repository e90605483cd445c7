# Command-line contract: every shipped case validates; bad input exits with 2 and writes nothing;
# a short run writes its snapshots, XDMF index, final bed and checkpoint.
file(GLOB case_files ${PROJECT_SOURCE_DIR}/cases/*/*.toml)
foreach(case_file IN LISTS case_files)
  get_filename_component(case_dir ${case_file} DIRECTORY)
  get_filename_component(case_folder ${case_dir} NAME)
  get_filename_component(case_file_name ${case_file} NAME_WLE)   # jet-5.64 and jet-5.64-long: only .toml goes
  set(case_name ${case_folder}/${case_file_name})
  # The jet cases start from the settled bed of an earlier case, which a fresh checkout lacks.
  add_test(NAME regression:check-case-${case_name} COMMAND freeboard check --bed-comes-later ${case_file})
  set_tests_properties(regression:check-case-${case_name} PROPERTIES LABELS regression)
endforeach()
add_test(NAME regression:command-line-contract
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/command_line_contract.sh $<TARGET_FILE:freeboard>)
set_tests_properties(regression:command-line-contract PROPERTIES LABELS regression)
# The output folder's lock, signals from the first instant of a run, the file-size limit.
add_test(NAME regression:output-folder-safety
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_folder_safety.sh $<TARGET_FILE:freeboard>)
set_tests_properties(regression:output-folder-safety PROPERTIES LABELS regression)
# Damaged checkpoints and snapshots are refused, naming the file and the dataset.
add_test(NAME regression:checkpoint-corruption
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_corruption.sh $<TARGET_FILE:freeboard>)
set_tests_properties(regression:checkpoint-corruption PROPERTIES LABELS regression)

# The reference bed scaled down: a slice of it through the whole coupled model.
freeboard_add_tests(test_regression_paper_bed LABEL regression
  SOURCES paper_bed_slice_test.cpp snapshot_analysis_test.cpp resume_diagnostics_test.cpp eruptions_on_the_fly_test.cpp
    run_journal_test.cpp xdmf_resume_test.cpp case_edges_run_test.cpp
  LIBS freeboard_run)

# The paper-bed validation study's run plumbing (studies/paper-bed-validation/tests): the run order of
# paper-bed-study.sh with a stand-in for the runs, and how paper-bed-runs.sh picks up a run (its own
# checkpoint, else the compact one carried in the study's carry/, else a fresh start).
set(paper_bed_study ${PROJECT_SOURCE_DIR}/studies/paper-bed-validation)
add_test(NAME regression:paper-bed-study
         COMMAND bash ${paper_bed_study}/tests/paper_bed_study_test.sh ${paper_bed_study}/paper-bed-study.sh)
add_test(NAME regression:paper-bed-runs-carry
         COMMAND bash ${paper_bed_study}/tests/paper_bed_runs_carry_test.sh ${paper_bed_study}/paper-bed-runs.sh)
set_tests_properties(regression:paper-bed-study regression:paper-bed-runs-carry PROPERTIES LABELS regression)
