# The batch workflow test (tests/workflow/workflow_test.sh): skipped (exit 77) without snakemake.
add_test(NAME workflow.batch_summary_failures_resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/workflow_test.sh ${cli_bin}
          ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(workflow.batch_summary_failures_resume
  PROPERTIES SKIP_RETURN_CODE 77 LABELS workflow TIMEOUT 600)
