#include <cmath>
#include <nlohmann/json.hpp>

#include "grader/report/report.h"

namespace grader::report {
namespace {

using nlohmann::json;

/// JSON cannot hold NaN or infinity: such errors are written as null.
json finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json faultSetJson(const model::FaultSet& faults, const pipeline::SubmissionResult& r, const ReportContext& context) {
  json out = json::array();
  for (const model::FaultId fault : faults.list()) {
    const diagnose::FaultText& text = context.catalogue.entry(fault).text(context.language);
    json item{{"id", model::faultKey(fault)},
              {"title", text.title},
              {"explanation", text.explanation},
              {"fix", text.fix},
              {"file", r.shaderPath},
              {"line", nullptr}};
    if (const auto line = r.faultLines.find(fault); line != r.faultLines.end()) {
      item["file"] = line->second.file;
      item["line"] = line->second.line;
    }
    out.push_back(std::move(item));
  }
  return out;
}

json outputDiagnosisJson(const diagnose::OutputDiagnosis& d, const pipeline::SubmissionResult& r,
                         const ReportContext& context) {
  json matches = json::array();
  for (const diagnose::FaultMatch& m : d.matches)
    matches.push_back({{"faults", faultSetJson(m.faults, r, context)}, {"residual", finite(m.residual)}});
  json out{{"correct", d.correct()}, {"explained", d.explained()}, {"ambiguous", d.ambiguous()}, {"matches", matches}};
  if (d.localisation) {
    json terms = json::array();
    for (const diagnose::TermMismatch& t : d.localisation->terms) {
      json term{{"term", t.term}, {"shareWithin", finite(t.shareWithin)}, {"strength", finite(t.strength)},
                {"isScale", t.isScale}};
      if (t.term == "specular") term["width"] = finite(t.width);
      if (t.term == "diffuse") term["falloff"] = finite(t.falloff);
      terms.push_back(std::move(term));
    }
    out["localisation"] = {{"terms", terms},
                           {"scenarios", d.localisation->scenarios},
                           {"text", diagnose::describe(*d.localisation, context.language)}};
  }
  return out;
}

json resultJson(const pipeline::SubmissionResult& r, const ReportContext& context) {
  json criteria = json::array();
  for (const score::CriterionResult& c : r.score.criteria) {
    json item{{"id", c.id},
              {"title", c.title},
              {"check", rubric::criterionCheckName(c.check)},
              {"passed", c.passed},
              {"points", c.points},
              {"maxPoints", c.maxPoints},
              {"scenariosMatched", c.scenariosMatched},
              {"scenariosChecked", c.scenariosChecked},
              {"explanation", c.explanation}};
    json deductions = json::array();
    for (const auto& [fault, points] : c.deductions)
      deductions.push_back({{"fault", model::faultKey(fault)},
                            {"title", context.catalogue.entry(fault).text(context.language).title},
                            {"points", points}});
    item["deductions"] = deductions;
    if (c.worst) {
      item["worst"] = {{"scenario", c.worst->scenarioId},
                       {"description", c.worst->scenarioDescription},
                       {"object", c.worst->object},
                       {"error", finite(c.worst->error)},
                       {"shareWithin", c.worst->shareWithin},
                       {"nonFiniteVertices", c.worst->nonFiniteVertices}};
    }
    criteria.push_back(std::move(item));
  }
  json diagnostics = json::array();
  for (const Diagnostic& d : r.diagnostics) {
    diagnostics.push_back({{"severity", severityName(d.severity)},
                           {"file", d.where.file},
                           {"line", d.where.line},
                           {"column", d.where.column},
                           {"message", d.message},
                           {"hint", d.hint}});
  }
  json scenarios = json::array();
  for (const pipeline::ScenarioSummary& s : r.scenarios) {
    scenarios.push_back({{"id", s.id},
                         {"colourMaxError", finite(s.colourMaxError)},
                         {"colourRmsError", finite(s.colourRmsError)},
                         {"colourShareWithin", s.colourShareWithin},
                         {"colourMatches", s.colourMatches},
                         {"positionMaxError", finite(s.positionMaxError)},
                         {"positionMatches", s.positionMatches}});
  }
  json diagnosis = nullptr;
  if (r.diagnosis) {
    diagnosis = {{"colour", outputDiagnosisJson(r.diagnosis->colour, r, context)},
                 {"position", outputDiagnosisJson(r.diagnosis->position, r, context)},
                 {"candidatesTried", r.diagnosis->candidatesTried},
                 {"language", diagnose::languageCode(context.language)}};
  }
  json checks = json::array();
  for (const diagnose::MetamorphicCheck& c : r.checks) {
    checks.push_back({{"id", c.id},
                      {"relation", c.relation},
                      {"applicable", c.applicable},
                      {"holds", c.holds},
                      {"scenario", c.scenario},
                      {"explanation", c.explanation}});
  }
  json terms = json::object();
  for (const diagnose::TermCheck& t : r.terms)
    terms[t.term] = {{"verdict", diagnose::termVerdictName(t.verdict)}, {"shareWithin", t.shareWithin}};
  // What plays each role, and how it was found ("name", "experiment", "hint"); null when the shader never bound.
  json binding = nullptr;
  if (r.binding) {
    binding = json::array();
    for (const bind::RoleBinding& b : r.binding->roles) {
      if (b.kind == bind::BindingKind::Absent) continue;
      json role{{"role", rubric::roleKey(b.role)}, {"kind", bind::bindingKindName(b.kind)}, {"name", b.name},
                {"type", glslTypeName(b.type)}, {"line", b.line}, {"foundBy", bind::evidenceName(b.evidence)}};
      if (b.kind == bind::BindingKind::Constant) role["value"] = b.constant;
      // On the fragment path a declaration may be the fragment shader's: its file (else the vertex shader's).
      role["file"] = b.file.empty() ? r.shaderPath : b.file;
      binding.push_back(std::move(role));
    }
    for (const bind::DerivedBinding& d : r.binding->derived)
      binding.push_back({{"role", "derived"}, {"kind", "uniform"}, {"name", d.name}, {"type", glslTypeName(d.type)},
                         {"line", d.line}, {"foundBy", "rubric"}, {"formula", d.formula.text()}});
  }
  return {{"submission", r.submission},
          {"shader", r.shaderPath},
          {"fragmentShader", r.fragmentPath.empty() ? json(nullptr) : json(r.fragmentPath)},
          {"verdict", pipeline::verdictName(r.verdict)},
          {"graded", pipeline::isGraded(r.verdict)},
          {"summary", r.summary},
          {"points", r.score.points},
          {"maxPoints", r.score.maxPoints},
          {"criteria", criteria},
          {"diagnostics", diagnostics},
          {"diagnosis", diagnosis},
          {"terms", terms},
          {"checks", checks},
          {"binding", binding},
          {"scenarios", scenarios}};
}

json rubricJson(const rubric::Rubric& rubric) {
  return {{"id", rubric.id}, {"title", rubric.title}, {"origin", rubric.origin}, {"total", rubric.totalPoints}};
}

}  // namespace

std::string jsonReport(const pipeline::SubmissionResult& result, const ReportContext& context) {
  json j = resultJson(result, context);
  j["schema"] = "grader-result/1";
  j["rubric"] = rubricJson(context.rubric);
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace grader::report
