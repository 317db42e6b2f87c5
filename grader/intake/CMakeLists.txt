# intake: turns what an instructor downloaded (folders, archives, Moodle's "download all submissions")
# into one folder per student. libarchive unpacks; xxHash hashes submissions.
find_package(LibArchive REQUIRED GLOBAL)  # GLOBAL: tests/intake writes test archives with it
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET GLOBAL libxxhash)

grader_stage(intake
  SOURCES archive.cpp intake.cpp moodle_name.cpp submission_hash.cpp
  DEPS grader_core)
target_link_libraries(grader_intake PRIVATE LibArchive::LibArchive PkgConfig::XXHASH)
