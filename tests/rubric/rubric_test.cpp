#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "grader/rubric/load.h"
#include "grader/scene/scenarios.h"

namespace grader::rubric {
namespace {

using testing::HasSubstr;

/// A minimal valid rubric; tests change one line of it.
std::string validRubric() {
  return R"(
[assignment]
id = "t"
title = "Test"
model = "phong"
total = 3

[files]
vertex = ["**/*.vert"]

[interface]
position = ["vertex"]
normal = ["normal"]
material_ambient = ["matamb"]
material_diffuse = ["matdiff"]
material_specular = ["matspec"]
material_shininess = ["matshin"]
projection = ["proj"]
view = ["view"]
model = ["TG"]
light_position = ["posFocus"]
light_colour = ["colFocus"]
ambient_light = ["llumAmbient"]
output_colour = ["fcolor"]

[light]
space = "world"
position = [1.0, 2.0, 3.0]
colour = [0.8, 0.8, 0.8]
ambient = [0.2, 0.2, 0.2]

[[criteria]]
id = "compiles"
title = "Compiles"
check = "compiles"
points = 1

[[criteria]]
id = "colour"
title = "Colour"
check = "colour"
points = 2
)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

/// The single error of parsing `text`, as "line: message".
std::string onlyError(const std::string& text) {
  Result<Rubric> r = parseRubric(text, "exam.toml");
  if (r.ok()) return "(parsed)";
  EXPECT_EQ(r.diagnostics().size(), 1u);
  const Diagnostic& d = r.diagnostics().front();
  EXPECT_EQ(d.where.file, "exam.toml");
  return std::to_string(d.where.line) + ": " + d.message;
}

TEST(Rubric, ParsesAValidRubric) {
  Result<Rubric> r = parseRubric(validRubric(), "exam.toml");
  ASSERT_TRUE(r.ok()) << formatDiagnostic(r.diagnostics().front());
  EXPECT_EQ(r->id, "t");
  EXPECT_EQ(r->lightingModel, model::LightingModel::Phong);
  EXPECT_EQ(r->spec(Role::LightPosition).names, std::vector<std::string>{"posFocus"});
  EXPECT_EQ(r->light.position, glm::dvec3(1, 2, 3));
  ASSERT_EQ(r->criteria.size(), 2u);
  EXPECT_EQ(r->criteria[1].check, CriterionCheck::Colour);
  EXPECT_EQ(r->tolerances.colour, kColourTolerance);  // the grader's default when the rubric says nothing
}

TEST(Rubric, BuiltInRubricsAreValidAndAddUp) {
  for (const std::string& id : builtInRubricIds()) {
    Result<Rubric> r = builtInRubric(id);
    ASSERT_TRUE(r.ok()) << id << ": " << formatDiagnostic(r.diagnostics().front());
    double sum = 0.0;
    for (const Criterion& c : r->criteria) sum += c.points;
    EXPECT_EQ(sum, r->totalPoints) << id;
    EXPECT_EQ(r->origin, "built-in:" + id);
  }
  EXPECT_EQ(builtInRubricIds().front(), kDefaultRubricId);
  EXPECT_EQ(builtInRubric(kDefaultRubricId)->lightingModel, model::LightingModel::Phong);
  EXPECT_EQ(builtInRubric("lab-3.1-lambert")->lightingModel, model::LightingModel::Lambert);
}

TEST(Rubric, BuiltInRubricsAreTheFilesInRubricsFolder) {
  Result<Rubric> fromFile = loadRubricFile(std::string(GRADER_SOURCE_DIR) + "/rubrics/lab-3.1-phong.toml");
  ASSERT_TRUE(fromFile.ok());
  EXPECT_EQ(fromFile->title, builtInRubric("lab-3.1-phong")->title);
}

TEST(Rubric, UnknownKeyIsNamedWithItsLine) {
  EXPECT_EQ(onlyError(replaced(validRubric(), "total = 3", "total = 3\ncolour = \"red\"")),
            "7: unknown key 'assignment.colour'");
}

TEST(Rubric, WrongTypeIsNamed) {
  EXPECT_EQ(onlyError(replaced(validRubric(), "total = 3", "total = \"three\"")),
            "6: 'assignment.total' must be a number");
}

TEST(Rubric, ImpossibleValuesAreRefused) {
  EXPECT_EQ(onlyError(replaced(validRubric(), "colour = [0.8, 0.8, 0.8]", "colour = [0.8, 1.8, 0.8]")),
            "29: 'light.colour' must hold three numbers in 0 .. 1");
  EXPECT_EQ(onlyError(replaced(validRubric(), "space = \"world\"", "space = \"sco\"")), "27: 'light.space' is \"sco\"");
  EXPECT_EQ(onlyError(replaced(validRubric(), "check = \"colour\"", "check = \"color\"")),
            "41: criterion 'colour' has check \"color\"");
}

TEST(Rubric, AWorkerMemoryLimitTooLowForTheWorkerItselfIsRefused) {
  // The worker takes about 233 MiB (vertex path) and 292 MiB (fragment path) of address space on its own: a
  // lower limit would make correct shaders crash.
  const std::string low = validRubric() + "\n[limits]\nmemory_mib = 256\n";
  EXPECT_THAT(onlyError(low), testing::HasSubstr("'limits.memory_mib' is 256, outside 512 .. 16384"));
  Result<Rubric> lowest = parseRubric(validRubric() + "\n[limits]\nmemory_mib = 512\n", "exam.toml");
  ASSERT_TRUE(lowest.ok());
  EXPECT_EQ(lowest->limits.memoryMiB, kMinWorkerMemoryMiB);
}

TEST(Rubric, GradescopeVisibilityIsOneOfGradescopesAndNamesRealCriteria) {
  EXPECT_EQ(parseRubric(validRubric(), "exam.toml")->gradescope.visibility, "visible");
  const Result<Rubric> hidden = parseRubric(
      validRubric() + "\n[gradescope]\nvisibility = \"after_due_date\"\nvisible_criteria = [\"compiles\"]\n", "exam.toml");
  ASSERT_TRUE(hidden.ok()) << hidden.diagnostics().front().message;
  EXPECT_EQ(hidden->gradescope.visibility, "after_due_date");
  EXPECT_EQ(hidden->gradescope.visibleCriteria, std::vector<std::string>{"compiles"});
  EXPECT_EQ(onlyError(validRubric() + "\n[gradescope]\nvisibility = \"later\"\n"),
            "45: 'gradescope.visibility' is \"later\"");
  EXPECT_EQ(onlyError(validRubric() + "\n[gradescope]\nvisible_criteria = [\"compile\"]\n"),
            "45: 'gradescope.visible_criteria' names \"compile\", which is no criterion");
  EXPECT_EQ(onlyError(validRubric() + "\n[gradescope]\nshow = true\n"), "45: unknown key 'gradescope.show'");
}

TEST(Rubric, PointsMustAddUpToTheTotal) {
  Result<Rubric> r = parseRubric(replaced(validRubric(), "total = 3", "total = 4"), "exam.toml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics().front().message, "the criteria's points add up to 3, but assignment.total is 4");
}

TEST(Rubric, MissingRoleIsNamed) {
  Result<Rubric> r = parseRubric(replaced(validRubric(), "normal = [\"normal\"]\n", ""), "exam.toml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics().front().message, "missing key 'interface.normal' (a list of strings)");
}

TEST(Rubric, InvalidTomlPointsAtTheLine) {
  Result<Rubric> r = parseRubric("[assignment]\nid = \n", "bad.toml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics().front().where.line, 2);
  EXPECT_THAT(r.diagnostics().front().hint, HasSubstr("not valid TOML"));
}

TEST(Rubric, OptionalRolesAreNotRequired) {
  Result<Rubric> r = parseRubric(
      replaced(validRubric(), "output_colour = [\"fcolor\"]", "output_colour = [\"fcolor\"]\noptional = [\"material_specular\"]"),
      "exam.toml");
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->spec(Role::MaterialSpecular).required);
  EXPECT_TRUE(r->spec(Role::MaterialShininess).required);
}

TEST(Rubric, ReadsTermFaultAndDeductionCriteria) {
  const std::string text = replaced(validRubric(), "check = \"colour\"\npoints = 2",
                                    "check = \"colour\"\npoints = 2\ndeductions = { l-not-normalised = 1, no-ambient = 0.5 }");
  Result<Rubric> r = parseRubric(text, "exam.toml");
  ASSERT_TRUE(r.ok()) << formatDiagnostic(r.diagnostics().front());
  ASSERT_EQ(r->criteria[1].deductions.size(), 2u);
  EXPECT_EQ(r->criteria[1].deductions[1].first, model::FaultId::NoAmbient);
  EXPECT_EQ(r->criteria[1].deductions[1].second, 0.5);
}

TEST(Rubric, DeductionsNameRealFaultsAndStayWithinThePoints) {
  EXPECT_EQ(onlyError(replaced(validRubric(), "check = \"colour\"\npoints = 2",
                               "check = \"colour\"\npoints = 2\ndeductions = { l-not-normalized = 1 }")),
            "43: criterion 'colour' deducts for \"l-not-normalized\", which is not a fault of the catalogue");
  EXPECT_EQ(onlyError(replaced(validRubric(), "check = \"colour\"\npoints = 2",
                               "check = \"colour\"\npoints = 2\ndeductions = { l-not-normalised = 5 }")),
            "43: criterion 'colour': the deduction for l-not-normalised must be a number from 0 to the criterion's "
            "points (2)");
  EXPECT_EQ(onlyError(replaced(validRubric(), "check = \"colour\"", "check = \"term\"\nterm = \"glossy\"")),
            "42: criterion 'colour' has term \"glossy\"");
  EXPECT_EQ(onlyError(replaced(validRubric(), "check = \"colour\"", "check = \"fault-absent\"")),
            "38: missing key 'criteria.fault' (a string)");
}

TEST(Rubric, AddsAndSelectsScenarios) {
  const std::string text = validRubric() + R"(
[scenarios]
exclude = ["projection"]

[[scenarios.extra]]
id = "low-sun"
description = "a light low over the floor"
light_position = [10.0, 0.5, 0.0]
camera = { azimuth = 200.0, elevation = 10.0 }
scale = [1.0, 2.0, 1.0]
tags = ["light-position", "model"]
)";
  Result<Rubric> r = parseRubric(text, "exam.toml");
  ASSERT_TRUE(r.ok()) << formatDiagnostic(r.diagnostics().front());
  const std::vector<Scenario> scenarios = rubricScenarios(*r, scene::makeHarnessScene());
  EXPECT_EQ(findScenario(scenarios, "projection-ortho"), std::nullopt);
  const std::optional<std::size_t> sun = findScenario(scenarios, "low-sun");
  ASSERT_TRUE(sun);
  EXPECT_EQ(scenarios[*sun].light.position, glm::dvec3(10.0, 0.5, 0.0));
  EXPECT_EQ(scenarios[*sun].light.colour, glm::dvec3(0.8));  // from base, as the rubric's light
  EXPECT_NE(scenarios[*sun].view, scenarios[0].view);
  EXPECT_TRUE(scenarios[*sun].hasTag("model"));
  for (const Scenario& s : scenarios) {
    if (s.cameraInvariantTo) {
      EXPECT_EQ(scenarios[*s.cameraInvariantTo].id, "lambert-base") << s.id;
    }
  }
}

TEST(Rubric, AnExtraScenarioStartsFromAScenarioThatExists) {
  EXPECT_THAT(parseRubric(validRubric() + "\n[[scenarios.extra]]\nid = \"x\"\nfrom = \"nowhere\"\n", "exam.toml")
                  .diagnostics()
                  .front()
                  .message,
              HasSubstr("'scenarios.extra.from' names 'nowhere', which is no scenario"));
  EXPECT_THAT(parseRubric(validRubric() + "\n[[scenarios.extra]]\nid = \"base\"\n", "exam.toml").diagnostics().front().message,
              HasSubstr("scenario id 'base' is taken"));
}

TEST(Rubric, MissingFileSaysSo) {
  Result<Rubric> r = loadRubricFile("/nonexistent/rubric.toml");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics().front().message, "cannot read the rubric file /nonexistent/rubric.toml");
}

TEST(Rubric, UnknownBuiltInListsTheKnownOnes) {
  Result<Rubric> r = builtInRubric("lab-9");
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.diagnostics().front().hint, HasSubstr("lab-3.1-phong"));
}

}  // namespace
}  // namespace grader::rubric

namespace grader::rubric {
namespace {

TEST(Formula, ComputesWhatTheProgramWouldSend) {
  Result<Formula> nm = Formula::parse("inverse(transpose(mat3(view * TG)))");
  ASSERT_TRUE(nm.ok()) << nm.diagnostics().front().message;
  FormulaInputs in;
  in.view = glm::dmat4(2.0);
  in.model = glm::dmat4(1.0);
  const FormulaValue value = nm->evaluate(in);
  ASSERT_TRUE(std::holds_alternative<glm::dmat3>(value));
  EXPECT_DOUBLE_EQ(std::get<glm::dmat3>(value)[0][0], 0.5);
  Result<Formula> light = Formula::parse("vec3(view * vec4(light_world, 1.0))");
  ASSERT_TRUE(light.ok());
  in.view = glm::dmat4(1.0);
  in.view[3] = glm::dvec4(0.0, 0.0, -10.0, 1.0);
  in.lightWorld = glm::dvec3(1.0, 0.0, 1.0);
  EXPECT_EQ(std::get<glm::dvec3>(light->evaluate(in)), glm::dvec3(1.0, 0.0, -9.0));
  EXPECT_EQ(formulaTypeName(Formula::parse("-2 * ka + 0.5")->evaluate(in)), std::string("vec3"));
}

TEST(Formula, AMistakeIsNamedWithItsColumn) {
  const auto error = [](const std::string& text) {
    Result<Formula> f = Formula::parse(text);
    return f.ok() ? std::string("(parsed)") : f.diagnostics().front().message;
  };
  EXPECT_EQ(error("inverse(veiw * TG)"), "unknown name 'veiw' (known: proj, view, TG, light_world, light_eye, "
                                          "light_colour, ambient, camera_world, ka, kd, ks, shininess) at column 9");
  EXPECT_EQ(error("view * light_world"), "a mat4 cannot be multiplied by a vec3 at column 6");
  EXPECT_EQ(error("mat3(view"), "a ')' is missing after the arguments of mat3 at column 10");
  EXPECT_EQ(error("invert(view)"), "unknown function 'invert' (known: inverse, transpose, mat3, mat4, vec3, vec4, "
                                   "normalize, length) at column 1");
}

TEST(Rubric, ReadsDerivedUniformsAndRefusesABadFormula) {
  const std::string derived = "output_colour = [\"fcolor\"]\nderived = { NM = \"inverse(transpose(mat3(view * TG)))\" }\n";
  Result<Rubric> r = parseRubric(replaced(validRubric(), "output_colour = [\"fcolor\"]\n", derived), "exam.toml");
  ASSERT_TRUE(r.ok()) << r.diagnostics().front().message;
  ASSERT_EQ(r->derived.size(), 1u);
  EXPECT_EQ(r->derived[0].name, "NM");
  EXPECT_EQ(r->derived[0].formula.text(), "inverse(transpose(mat3(view * TG)))");
  EXPECT_EQ(onlyError(replaced(validRubric(), "output_colour = [\"fcolor\"]\n",
                               "output_colour = [\"fcolor\"]\nderived = { NM = \"view * posFocus\" }\n")),
            "25: 'interface.derived.NM': unknown name 'posFocus' (known: proj, view, TG, light_world, light_eye, "
            "light_colour, ambient, camera_world, ka, kd, ks, shininess) at column 8");
}

TEST(Rubric, ReadsFixedLightValuesAndTheEyeSpaceAllowance) {
  Result<Rubric> r = parseRubric(replaced(validRubric(), "space = \"world\"\n",
                                          "space = \"world\"\nfixed = [\"position\"]\nsent_in_eye_space = false\n"),
                                 "exam.toml");
  ASSERT_TRUE(r.ok()) << r.diagnostics().front().message;
  EXPECT_TRUE(r->fixedLight.position);
  EXPECT_FALSE(r->fixedLight.colour);
  EXPECT_FALSE(r->lightMayBeSentInEyeSpace);
  const std::vector<Scenario> scenarios = rubricScenarios(*r, scene::makeHarnessScene());
  for (const Scenario& s : scenarios) EXPECT_FALSE(s.hasTag("light-position")) << s.id;
  EXPECT_EQ(onlyError(replaced(validRubric(), "space = \"world\"\n", "space = \"world\"\nfixed = [\"direction\"]\n")),
            "28: 'light.fixed' names 'direction'");
}

TEST(Rubric, AnExtraScenarioSetsTheShadersOwnUniforms) {
  const std::string extra = "\n[scenarios]\n[[scenarios.extra]]\nid = \"toggle-on\"\nuniforms = { llumGroga = true }\n"
                            "light_colour = [1.0, 1.0, 0.0]\n";
  Result<Rubric> r = parseRubric(validRubric() + extra, "exam.toml");
  ASSERT_TRUE(r.ok()) << r.diagnostics().front().message;
  const std::vector<Scenario> scenarios = rubricScenarios(*r, scene::makeHarnessScene());
  const std::optional<std::size_t> on = findScenario(scenarios, "toggle-on");
  ASSERT_TRUE(on);
  ASSERT_EQ(scenarios[*on].uniforms.size(), 1u);
  EXPECT_EQ(scenarios[*on].uniforms[0].name, "llumGroga");
  EXPECT_EQ(scenarios[*on].uniforms[0].value, std::vector<double>{1.0});
}

}  // namespace
}  // namespace grader::rubric
