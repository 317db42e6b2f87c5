grader_test(batch_test SOURCES journal_test.cpp output_folder_test.cpp shard_test.cpp shared_jobs_test.cpp DEPS grader_batch)
