# scripts/slurm/submit's refusals and dry run (no cluster needed).
add_test(NAME SlurmSubmitTest COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/submit_test.sh $<TARGET_FILE:kecra_app>)
set_tests_properties(SlurmSubmitTest PROPERTIES LABELS "slurm" TIMEOUT 120)
# The smoke suite as a job array on a real single-node Slurm started by the test itself (Debian's
# slurm-wlm and munge, as root), merged and compared with a local run, then with a cancelled and
# resubmitted shard. Skipped (exit 77) only where Slurm cannot start, with the reason.
add_test(NAME SlurmSuiteTest COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_suite_test.sh $<TARGET_FILE:kecra_app>)
set_tests_properties(SlurmSuiteTest PROPERTIES LABELS "slurm" SKIP_RETURN_CODE 77 TIMEOUT 900 RESOURCE_LOCK slurm)
