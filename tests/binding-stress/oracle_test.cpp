// The stress set's labels, proven without the grader's binding: each shader is driven the way its program
// (programs.tsv) would drive it, through the GL backend, on every scenario of its rubric, and compared with
// the CPU reference model. A shader labelled correct must match the reference at every vertex of every
// scenario; one labelled faulty must miss it in at least one scenario (its mistake is visible to the rubric's
// scenarios). A program names every attribute and uniform the shader declares, so that no input is left at
// GL's default 0 by accident.
//
// Program syntax (programs.tsv, one line per shader, space-separated):
//   NAME=SOURCE        give the attribute or uniform NAME (a struct member: light.position) the value SOURCE:
//     position normal ka kd ks shininess   the vertex's position and normal; the object's material (an
//                                          attribute per vertex, or a uniform per object)
//     proj view model modelView mvp        the scenario's matrices; modelView = view*model, mvp = proj*view*model
//     normalMatrix                         inverse(transpose(view*model)) as the uniform's mat3 or mat4
//     normalMatrixWorld                    inverse(transpose(model)), the same for shaders that light in world space
//     light.world light.eye                the scenario's light position in world / eye space (vec4: w = 1)
//     light.colour light.ambient           the light colour / ambient light (vec4: a = 1)
//     camera.world                         the camera position in world space
//     bool:V int:V float:V                 a constant the program sends
//   NAME=SOURCE:TYPE   the GLSL type when the declaration does not say it (a struct member): vec3 by default
//   @lab               vertex=position normal=normal matamb=ka matdiff=kd matspec=ks matshin=shininess
//                      proj=proj view=view TG=model
//   @light             posFocus=light.world colFocus=light.colour llumAmbient=light.ambient
//   out=NAME           the output colour (default fcolor)
//   holds=R,R          light values the shader holds itself (position, colour, ambient): the reference uses
//                      the rubric's base values for them in every scenario
//   unused=NAME,NAME   declared inputs or uniforms the shader never uses (the program sends nothing)
//   faults=F,F         faulty shaders: the catalogue faults (grader explain) the mistakes are; the shader must
//                      then match the reference with those faults switched on, in every scenario (a mistake
//                      outside the catalogue has no faults=)
//   A | B              alternatives: a toggle the program sets either way; each is run

#include <gtest/gtest.h>

#include <map>
#include <algorithm>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "grader/compare/compare.h"
#include "grader/gl/backend.h"
#include "grader/model/lighting_model.h"
#include "grader/rubric/load.h"
#include "grader/scene/harness_scene.h"
#include "tests/binding-stress/stress_set.h"

namespace grader::stress {
namespace {

namespace fs = std::filesystem;

/// A global `in`, `uniform` or `out` declaration of the shader: `uniform vec3 posFocus[2];` is
/// {uniform, vec3, posFocus}.
struct Declaration {
  std::string storage;
  std::string type;
  std::string name;
};

std::string withoutComments(const std::string& source) {
  static const std::regex comments(R"(//[^\n]*|/\*[\s\S]*?\*/)");
  return std::regex_replace(source, comments, " ");
}

std::vector<Declaration> declarationsOf(const std::string& source) {
  static const std::regex declaration(R"(\b(in|uniform|out)\s+(\w+)\s+([\w\s,\[\]]+);)");
  std::vector<Declaration> out;
  const std::string text = withoutComments(source);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), declaration); it != std::sregex_iterator(); ++it) {
    std::stringstream names((*it)[3].str());
    for (std::string name; std::getline(names, name, ',');) {
      const std::size_t begin = name.find_first_not_of(" \t\r\n");
      const std::size_t end = name.find_first_of(" \t\r\n[", begin);
      out.push_back({(*it)[1].str(), (*it)[2].str(), name.substr(begin, end - begin)});
    }
  }
  return out;
}

struct ProgramInput {
  std::string name;    ///< as the GL names it: "posFocus", "light.position"
  std::string source;  ///< "light.world", "bool:1", ...
  std::string type;    ///< GLSL type: from the declaration, the :TYPE suffix, or vec3
  bool attribute = false;
};

struct Program {
  std::vector<ProgramInput> inputs;
  std::string output = "fcolor";
  std::string outputType = "vec3";
  model::LightConstants heldByShader;  ///< filled with the rubric's base values
  std::optional<model::FaultSet> faults;  ///< faults=: what the mistakes are in the catalogue's terms
  std::set<std::string> unused;
};

std::string baseName(const std::string& name) { return name.substr(0, name.find_first_of(".[")); }

std::vector<std::string> splitOn(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, separator);)
    if (!part.empty()) parts.push_back(part);
  return parts;
}

/// Parses a programs.tsv line for `source` (the shader text) under `rubric`; fails the test on any mismatch
/// between the program and the shader's declarations.
Program parseProgram(const std::string& line, const std::string& source, const rubric::Rubric& rubric) {
  std::map<std::string, Declaration> declared;
  for (const Declaration& d : declarationsOf(source)) declared[d.name] = d;

  // The presets give the skeleton's names; a name the shader does not declare is left out (the shader renamed
  // it, and the program says what it sends instead). A token written out replaces a preset's.
  std::vector<std::string> tokens;
  std::set<std::string> written;
  for (const std::string& token : splitOn(line, ' '))
    if (token[0] != '@') written.insert(token.substr(0, token.find('=')));
  for (const std::string& token : splitOn(line, ' ')) {
    std::string preset;
    if (token == "@lab")
      preset = "vertex=position normal=normal matamb=ka matdiff=kd matspec=ks matshin=shininess proj=proj view=view TG=model";
    else if (token == "@light")
      preset = "posFocus=light.world colFocus=light.colour llumAmbient=light.ambient";
    else if (token[0] == '@')
      ADD_FAILURE() << "unknown preset " << token;
    else
      tokens.push_back(token);
    for (const std::string& entry : splitOn(preset, ' ')) {
      const std::string name = entry.substr(0, entry.find('='));
      if (declared.count(name) && !written.count(name)) tokens.push_back(entry);
    }
  }

  Program program;
  for (const std::string& token : tokens) {
    const std::size_t equals = token.find('=');
    if (equals == std::string::npos) {
      ADD_FAILURE() << "program token without '=': " << token;
      continue;
    }
    const std::string key = token.substr(0, equals);
    const std::string value = token.substr(equals + 1);
    if (key == "out") {
      program.output = value;
      continue;
    }
    if (key == "holds") {
      for (const std::string& role : splitOn(value, ',')) {
        if (role == "position") program.heldByShader.position = rubric.light.position;
        else if (role == "colour") program.heldByShader.colour = rubric.light.colour;
        else if (role == "ambient") program.heldByShader.ambient = rubric.light.ambient;
        else ADD_FAILURE() << "holds= takes position, colour, ambient; not " << role;
      }
      continue;
    }
    if (key == "faults") {
      program.faults.emplace();
      for (const std::string& id : splitOn(value, ',')) {
        const std::optional<model::FaultId> fault = model::parseFaultKey(id);
        if (fault) program.faults->add(*fault);
        else ADD_FAILURE() << "faults=: no catalogue fault is called " << id;
      }
      continue;
    }
    if (key == "unused") {
      for (const std::string& name : splitOn(value, ',')) program.unused.insert(name);
      continue;
    }
    ProgramInput input;
    input.name = key;
    input.source = value;
    const bool literal = value.starts_with("bool:") || value.starts_with("int:") || value.starts_with("float:");
    if (!literal && value.find(':') != std::string::npos) {
      input.source = value.substr(0, value.find(':'));
      input.type = value.substr(value.find(':') + 1);
    }
    const auto d = declared.find(baseName(key));
    if (d == declared.end() || d->second.storage == "out") {
      ADD_FAILURE() << "the program sends '" << key << "', which the shader does not declare as an input or uniform";
      continue;
    }
    input.attribute = d->second.storage == "in";
    if (input.type.empty()) input.type = key.find('.') == std::string::npos ? d->second.type : "vec3";
    program.inputs.push_back(input);
  }

  const auto output = declared.find(program.output);
  if (output == declared.end() || output->second.storage != "out")
    ADD_FAILURE() << "the shader declares no output '" << program.output << "'";
  else
    program.outputType = output->second.type;

  // Every declared input and uniform is sent, or named unused: none is left at 0 by accident.
  std::set<std::string> sent;
  for (const ProgramInput& input : program.inputs) sent.insert(baseName(input.name));
  for (const auto& [name, d] : declared) {
    if (d.storage == "out") continue;
    EXPECT_TRUE(sent.count(name) || program.unused.count(name))
        << "the program sends nothing to the shader's " << d.storage << " '" << name << "' (name it unused=)";
  }
  return program;
}

std::vector<float> flatten(const std::vector<glm::dvec3>& values) {
  std::vector<float> out;
  for (const glm::dvec3& v : values) out.insert(out.end(), {float(v.x), float(v.y), float(v.z)});
  return out;
}

/// The vector `v` as a uniform of `type`: a vec4 point has w = 1, a vec4 colour a = 1; a float takes x.
std::optional<gl::UniformValue> vectorAs(const glm::dvec3& v, const std::string& type) {
  if (type == "vec3") return glm::vec3(v);
  if (type == "vec4") return glm::vec4(glm::vec3(v), 1.0f);
  if (type == "float") return float(v.x);
  return std::nullopt;
}

class Driver {
 public:
  Driver(const rubric::Rubric& rubric, const scene::HarnessScene& scene) : rubric_(rubric), scene_(scene) {}

  /// The draw of object `o` in scenario `s`, or an error message.
  gl::DrawBatch batch(const Program& program, const Scenario& s, std::size_t o, std::string& error) const {
    const scene::HarnessObject& object = scene_.objects[o];
    const ObjectPose& pose = s.objects[o];
    const int count = static_cast<int>(object.mesh.positions.size());
    gl::DrawBatch batch;
    batch.vertexCount = count;
    const glm::dmat4 modelView = s.view * pose.model;
    const bool worldLight = rubric_.lightSpace == LightSpace::World;
    const glm::dvec3 lightWorld =
        worldLight ? s.light.position : glm::dvec3(glm::inverse(s.view) * glm::dvec4(s.light.position, 1.0));
    const glm::dvec3 lightEye =
        worldLight ? glm::dvec3(s.view * glm::dvec4(s.light.position, 1.0)) : s.light.position;
    const Material& m = pose.material;

    for (const ProgramInput& in : program.inputs) {
      const std::string& src = in.source;
      if (in.attribute) {
        const auto repeat = [&](std::vector<double> value) {
          std::vector<float> data;
          for (int v = 0; v < count; ++v)
            for (double x : value) data.push_back(float(x));
          return data;
        };
        if (src == "position") batch.attributes.push_back({in.name, 3, flatten(object.mesh.positions)});
        else if (src == "normal") batch.attributes.push_back({in.name, 3, flatten(object.mesh.normals)});
        else if (src == "ka") batch.attributes.push_back({in.name, 3, repeat({m.ambient.x, m.ambient.y, m.ambient.z})});
        else if (src == "kd") batch.attributes.push_back({in.name, 3, repeat({m.diffuse.x, m.diffuse.y, m.diffuse.z})});
        else if (src == "ks") batch.attributes.push_back({in.name, 3, repeat({m.specular.x, m.specular.y, m.specular.z})});
        else if (src == "shininess") batch.attributes.push_back({in.name, 1, repeat({m.shininess})});
        else error = "'" + src + "' is no attribute source (for " + in.name + ")";
        continue;
      }
      std::optional<gl::UniformValue> value;
      if (src == "proj") value = glm::mat4(s.projection);
      else if (src == "view") value = glm::mat4(s.view);
      else if (src == "model") value = glm::mat4(pose.model);
      else if (src == "modelView") value = glm::mat4(modelView);
      else if (src == "mvp") value = glm::mat4(s.projection * modelView);
      else if (src == "normalMatrix" && in.type == "mat3") value = glm::mat3(glm::inverse(glm::transpose(glm::dmat3(modelView))));
      else if (src == "normalMatrix" && in.type == "mat4") value = glm::mat4(glm::inverse(glm::transpose(modelView)));
      else if (src == "normalMatrixWorld" && in.type == "mat3") value = glm::mat3(glm::inverse(glm::transpose(glm::dmat3(pose.model))));
      else if (src == "normalMatrixWorld" && in.type == "mat4") value = glm::mat4(glm::inverse(glm::transpose(pose.model)));
      else if (src == "light.world") value = vectorAs(lightWorld, in.type);
      else if (src == "light.eye") value = vectorAs(lightEye, in.type);
      else if (src == "light.colour") value = vectorAs(s.light.colour, in.type);
      else if (src == "light.ambient") value = vectorAs(s.light.ambient, in.type);
      else if (src == "camera.world") value = vectorAs(glm::dvec3(glm::inverse(s.view)[3]), in.type);
      else if (src == "ka") value = vectorAs(m.ambient, in.type);
      else if (src == "kd") value = vectorAs(m.diffuse, in.type);
      else if (src == "ks") value = vectorAs(m.specular, in.type);
      else if (src == "shininess") value = float(m.shininess);
      else if (src.starts_with("bool:") || src.starts_with("int:")) value = std::stoi(src.substr(src.find(':') + 1));
      else if (src.starts_with("float:")) value = std::stof(src.substr(6));
      if (!value) {
        error = "cannot send '" + src + "' to the " + in.type + " uniform " + in.name;
        continue;
      }
      batch.uniforms.push_back({in.name, *value});
    }
    return batch;
  }

 private:
  const rubric::Rubric& rubric_;
  const scene::HarnessScene& scene_;
};

rubric::Rubric loadRubric(const std::string& id) {
  Result<rubric::Rubric> r = id.starts_with("builtin:") ? rubric::builtInRubric(id.substr(8))
                                                        : rubric::loadRubricFile((fs::path(GRADER_SOURCE_DIR) / id).string());
  if (!r.ok()) throw std::runtime_error("rubric " + id + ": " + r.diagnostics().front().message);
  return *r;
}

std::string fragmentShaderFor(const std::string& name, const std::string& type) {
  return "#version 330 core\nin " + type + " " + name + ";\nout vec4 FragColor;\nvoid main() { FragColor = vec4(" +
         name + (type == "vec4" ? ".rgb" : "") + ", 1.0); }\n";
}

/// One GL context for the whole suite, as a worker has.
class Oracle : public testing::TestWithParam<StressShader> {
 protected:
  static void SetUpTestSuite() {
    Result<std::unique_ptr<gl::GlBackend>> backend = gl::createOsMesaBackend();
    ASSERT_TRUE(backend.ok()) << backend.diagnostics().front().message;
    backend_ = std::move(backend).value();
  }
  static void TearDownTestSuite() { backend_.reset(); }

  static std::unique_ptr<gl::GlBackend> backend_;
};

std::unique_ptr<gl::GlBackend> Oracle::backend_;

/// How one program's run of a shader compares with the reference, scenario by scenario.
struct OracleRun {
  std::vector<std::string> mismatches;  ///< "scenario (colour off by ...)", one per scenario that does not match
  double worstColour = 0.0;
  /// With faults=: the scenarios where the shader is not the reference with those faults switched on.
  std::vector<std::string> faultMismatches;
};

/// Whether `actual` is the model with `faults`: the share of vertices within the rubric's tolerances, a NaN the
/// model predicts counting as a match (an unchecked pow of a negative number is NaN in both).
bool matchesFaultyModel(const VertexOutputs& actual, const VertexOutputs& faulty, const Tolerances& tolerances,
                        double& maxError) {
  std::size_t within = 0;
  maxError = 0.0;
  for (std::size_t v = 0; v < actual.size(); ++v) {
    const double colour = compare::vertexColourError(actual.colour[v], faulty.colour[v], compare::NanPolicy::EqualToNan);
    const double position =
        compare::vertexPositionError(actual.clipPosition[v], faulty.clipPosition[v], compare::NanPolicy::EqualToNan);
    maxError = std::max(maxError, colour);
    if (colour <= tolerances.colour && position <= tolerances.position) ++within;
  }
  return double(within) >= tolerances.vertexShare * double(actual.size());
}

TEST_P(Oracle, TheLabelIsTrue) {
  ASSERT_TRUE(backend_);
  const StressShader& shader = GetParam();
  const std::string source = readFile(stressFolder() / shader.path);
  const rubric::Rubric rubric = loadRubric(shader.rubric);
  const scene::HarnessScene scene = scene::makeHarnessScene();
  const std::vector<Scenario> scenarios = rubric::rubricScenarios(rubric, scene);
  const Driver driver(rubric, scene);

  // Programs with alternatives ("A | B": a toggle the program sets either way) run each.
  std::vector<std::string> variants;
  for (std::size_t start = 0;;) {
    const std::size_t bar = shader.program.find(" | ", start);
    variants.push_back(shader.program.substr(start, bar == std::string::npos ? std::string::npos : bar - start));
    if (bar == std::string::npos) break;
    start = bar + 3;
  }

  // A correct shader: every vertex of every scenario within the rubric's tolerances. A faulty one: some scenario
  // misses by the rubric's own measure.
  Tolerances strict = rubric.tolerances;
  strict.vertexShare = 1.0;
  std::vector<OracleRun> runs;
  for (const std::string& variant : variants) {
    const Program program = parseProgram(variant, source, rubric);
    if (HasFailure()) return;
    const gl::ProgramBuild build = backend_->buildProgram(
        {source, fragmentShaderFor(program.output, program.outputType), {program.output, "gl_Position"}});
    ASSERT_TRUE(build.program) << build.vertexLog << build.linkLog;
    const model::ReferenceSettings reference = rubric::referenceSettings(rubric, program.heldByShader);
    OracleRun run;
    for (const Scenario& s : scenarios) {
      VertexOutputs actual;
      for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        std::string error;
        const gl::DrawBatch batch = driver.batch(program, s, o, error);
        ASSERT_TRUE(error.empty()) << error;
        Result<gl::Capture> capture = backend_->capture(*build.program, batch);
        ASSERT_TRUE(capture.ok()) << capture.diagnostics().front().message;
        const gl::CapturedVarying& colour = capture->varyings[0];
        const gl::CapturedVarying& position = capture->varyings[1];
        for (int v = 0; v < capture->vertexCount; ++v) {
          const float* c = &colour.values[std::size_t(v * colour.components)];
          const float* p = &position.values[std::size_t(v * position.components)];
          actual.colour.emplace_back(c[0], c[1], c[2]);
          actual.clipPosition.emplace_back(p[0], p[1], p[2], p[3]);
        }
      }
      const VertexOutputs expected = model::evaluateScenario(scene, s, reference);
      const compare::ScenarioComparison c =
          compare::compareOutputs(actual, expected, shader.correct ? strict : rubric.tolerances);
      run.worstColour = std::max(run.worstColour, c.colour.maxError);
      if (!c.colour.matches || !c.position.matches) {
        std::ostringstream what;
        what << s.id << " (colour off by " << c.colour.maxError << ", " << 100.0 * c.colour.shareWithin
             << "% of vertices within; position off by " << c.position.maxError << ")";
        run.mismatches.push_back(what.str());
      }
      if (program.faults) {
        model::ReferenceSettings faulty = reference;
        faulty.faults = *program.faults;
        double maxError = 0.0;
        const std::vector<VertexOutputs> simulated = model::simulateShader(scene, {s}, faulty);
        if (!matchesFaultyModel(actual, simulated.front(), rubric.tolerances, maxError))
          run.faultMismatches.push_back(s.id + " (colour off by " + std::to_string(maxError) + ")");
      }
    }
    backend_->releaseProgram(*build.program);
    runs.push_back(run);
  }

  double worstColour = 0.0;
  bool anyMismatch = false;
  for (std::size_t v = 0; v < runs.size(); ++v) {
    worstColour = std::max(worstColour, runs[v].worstColour);
    anyMismatch = anyMismatch || !runs[v].mismatches.empty();
    if (shader.correct) {
      std::string listed;
      for (const std::string& m : runs[v].mismatches) listed += "\n  " + m;
      EXPECT_TRUE(runs[v].mismatches.empty())
          << shader.path << " (" << shader.style << ") is labelled correct, but driven by the program '" << variants[v]
          << "' it differs from the reference in " << runs[v].mismatches.size() << " scenarios:" << listed;
    }
  }
  for (std::size_t v = 0; v < runs.size(); ++v) {
    std::string listed;
    for (const std::string& m : runs[v].faultMismatches) listed += "\n  " + m;
    EXPECT_TRUE(runs[v].faultMismatches.empty())
        << shader.path << " is labelled with " << shader.mistakes << ", but driven by the program '" << variants[v]
        << "' it is not the reference with those catalogue faults in " << runs[v].faultMismatches.size()
        << " scenarios:" << listed;
  }
  if (!shader.correct) {
    EXPECT_TRUE(anyMismatch) << shader.path << " is labelled faulty (" << shader.mistakes
                             << "), but matches the reference in every scenario (colour off by at most " << worstColour
                             << ")";
  }
  RecordProperty("worst_colour_error", std::to_string(worstColour));
}

std::string nameOfParam(const testing::TestParamInfo<StressShader>& param) { return testNameOf(param.param); }

INSTANTIATE_TEST_SUITE_P(StressSet, Oracle, testing::ValuesIn(stressShaders()),
                         nameOfParam);

}  // namespace
}  // namespace grader::stress
