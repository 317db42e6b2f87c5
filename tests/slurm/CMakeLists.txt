# A real cluster run (scripts/slurm-demo.sh): a one-node Slurm on this host (munge, slurmctld, slurmd from
# Debian's packages, which scripts/install-deps.sh installs), the class of submissions-sample/ in 4 shards as a
# job array and the merge as a job after it, the merged gradebook and results held byte for byte against an
# unsharded run. Root only (it starts the daemons), as the fault-injection tests; about 15 s. Label slurm. Not in
# the sanitizer build: it shards the grader's CLI, which the dev build's run covers.
if(NOT GRADER_SANITIZE AND NOT GRADER_FUZZ)
  add_test(NAME slurm.ShardsOnAClusterMergeIntoTheUnshardedGradebook
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/slurm-demo.sh --build-dir ${PROJECT_BINARY_DIR})
  set_tests_properties(slurm.ShardsOnAClusterMergeIntoTheUnshardedGradebook PROPERTIES
                       LABELS slurm TIMEOUT 1500 RUN_SERIAL TRUE
                       ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")
endif()
