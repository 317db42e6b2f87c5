#include "grader/app/explain_command.h"

#include <fmt/format.h>

#include <iostream>

#include "grader/app/common.h"
#include "grader/app/exit_codes.h"
#include "grader/diagnose/catalogue.h"

namespace grader::app {

CLI::App* addExplainCommand(CLI::App& app, ExplainOptions& options) {
  CLI::App* explain = app.add_subcommand("explain", "Explain a fault of the catalogue, or list them all");
  explain->add_option("fault", options.fault, "a fault id, e.g. normal-matrix-no-inverse-transpose");
  explain->add_option("--lang", options.language, "en, ca or es")->check(CLI::IsMember({"en", "ca", "es"}));
  return explain;
}

int runExplain(const ExplainOptions& options) {
  Result<diagnose::Catalogue> catalogue = diagnose::Catalogue::builtIn();
  if (!catalogue) {
    printDiagnostics(std::cerr, catalogue.diagnostics());
    return toInt(ExitCode::CouldNotGrade);
  }
  const diagnose::Language language = diagnose::parseLanguage(options.language).value_or(diagnose::Language::English);
  if (options.fault.empty()) {
    std::cout << "The fault catalogue (* seen in real students' submissions). `grader explain ID` for one.\n\n";
    for (const diagnose::FaultEntry& e : catalogue->entries())
      std::cout << fmt::format("  {:<36} {} {}\n", model::faultKey(e.id), e.observed ? "*" : " ", e.text(language).title);
    return toInt(ExitCode::Passed);
  }
  const std::optional<model::FaultId> fault = model::parseFaultKey(options.fault);
  if (!fault) {
    std::string similar;
    for (const diagnose::FaultEntry& e : catalogue->entries()) {
      const std::string_view key = model::faultKey(e.id);
      if (key.find(options.fault) != std::string_view::npos) similar += (similar.empty() ? "" : ", ") + std::string(key);
    }
    std::cerr << "grader: there is no fault '" << options.fault << "' in the catalogue\n  hint: "
              << (similar.empty() ? "`grader explain` lists them all" : "did you mean one of: " + similar + "?") << "\n";
    return toInt(ExitCode::UsageError);
  }
  const diagnose::FaultEntry& e = catalogue->entry(*fault);
  const diagnose::FaultText& text = e.text(language);
  const diagnose::ReportWords& words = diagnose::reportWords(language);
  std::cout << fmt::format("{} [{}]{}\n\n{}\n\n{}: {}\n{}: {}\n", text.title, model::faultKey(e.id),
                           e.observed ? " (" + std::string(words.observed) + ")" : "", text.explanation, words.fix,
                           text.fix, words.lookFor, e.pattern);
  return toInt(ExitCode::Passed);
}

}  // namespace grader::app
