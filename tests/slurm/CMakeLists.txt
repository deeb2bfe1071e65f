# A 4-shard gur certify campaign through a one-node Slurm cluster started on
# this machine (tests/slurm/slurm_campaign.sh, scripts/certify-slurm.sh):
# the merged report equals a one-process run's. Skipped (exit 77) when the
# Slurm or munge programs are not installed; label slurm.
add_test(NAME "slurm: a 4-shard campaign through Slurm merges into the one-process report"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_campaign.sh $<TARGET_FILE:gur>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties("slurm: a 4-shard campaign through Slurm merges into the one-process report"
  PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 180 RESOURCE_LOCK slurm)

# The script's own options, without a cluster (label cli).
set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
set(script ${PROJECT_SOURCE_DIR}/scripts/certify-slurm.sh)
add_test(NAME "certify-slurm.sh --help lists its options"
         COMMAND ${CMAKE_COMMAND} "-DCMD=bash|${script}|--help" -DEXIT=0
                 "-DSTDOUT_MATCH=--cases.*--seed.*--shards.*--jobs.*--partition.*--out.*--wait"
                 -P ${expect})
add_test(NAME "certify-slurm.sh --dry-run writes the batch scripts and prints an array job and a merge job after it"
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=bash|${script}|--dry-run|--cases|40|--shards|3|--jobs|2|--partition|debug|--gur|$<TARGET_FILE:gur>|--out|${CMAKE_CURRENT_BINARY_DIR}/dry|--|--slices|0"
                 -DEXIT=0
                 "-DSTDOUT_MATCH=sbatch --parsable --partition=debug --job-name=gur-certify --array=0-2 --cpus-per-task=2 .*certify-shard\\.sh.*sbatch .*--dependency=afterok:ARRAY_JOB_ID --kill-on-invalid-dep=yes .*certify-merge\\.sh"
                 -P ${expect})
add_test(NAME "certify-slurm.sh refuses a bad --shards"
         COMMAND ${CMAKE_COMMAND} "-DCMD=bash|${script}|--shards|0|--gur|$<TARGET_FILE:gur>|--dry-run"
                 -DEXIT=2 "-DSTDERR_MATCH=--shards must be in .1, 1048576., got 0" -P ${expect})
set_tests_properties("certify-slurm.sh --help lists its options"
  "certify-slurm.sh --dry-run writes the batch scripts and prints an array job and a merge job after it"
  "certify-slurm.sh refuses a bad --shards"
  PROPERTIES LABELS cli)
