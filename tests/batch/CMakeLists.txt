# Tests of stage 'batch': manifest parsing, job commands and Slurm scripts, and real batches of the
# relievo binary under GNU parallel.
relievo_add_test(relievo_batch_test
  SOURCES manifest_test.cpp contact_sheet_test.cpp batch_run_test.cpp
  DEPENDS relievo_batch)
add_dependencies(relievo_batch_test relievo)
target_compile_definitions(relievo_batch_test PRIVATE RELIEVO_BINARY="$<TARGET_FILE:relievo>")
