# A 4-shard gur certify campaign through a one-node Slurm cluster started on
# this machine (tests/slurm/slurm_campaign.sh, scripts/certify-slurm.sh):
# the merged report equals a one-process run's. Skipped (exit 77) when the
# Slurm or munge programs are not installed; label slurm.
add_test(NAME "slurm: a 4-shard campaign through Slurm merges into the one-process report"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_campaign.sh $<TARGET_FILE:gur>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties("slurm: a 4-shard campaign through Slurm merges into the one-process report"
  PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 180 RESOURCE_LOCK slurm)
