#pragma once
/// Moodle's names for downloaded submissions: "Full Name_12345_assignsubmission_file_" (a student's folder)
/// or "Full Name_12345_assignsubmission_file_lab3.zip" (a file, when not downloaded in folders).

#include <optional>
#include <string>
#include <string_view>

namespace grader::intake {

struct MoodleName {
  std::string fullName;           ///< "Anna Puig"; "Participant 12345" under blind marking
  std::string participantNumber;  ///< "12345": what the grading worksheet calls "Participant 12345"
  std::string plugin;             ///< "file", "onlinetext", ...
  std::string fileName;           ///< what follows the pattern: "" for a folder, "lab3.zip" for a file
};

/// Parses a folder or file name that follows Moodle's pattern; nullopt for any other name.
std::optional<MoodleName> parseMoodleName(std::string_view name);

}  // namespace grader::intake
