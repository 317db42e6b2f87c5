#include "grader/raster/atlas_run.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <regex>

#include <fmt/format.h>

#include <glm/gtc/type_ptr.hpp>

#include "grader/glsl/info_log.h"
#include "grader/scene/fragment_samples.h"

namespace grader::raster {
namespace {

/// A triangle's legs in the atlas: scene::kSampleLeg pixels, so that a sample's weights (a / leg, b / leg) are
/// a pixel centre (scene::SampleSlot); half that for a triangle whose samples all fall on the coarser grid (the
/// small triangles' halfway points), which then costs the fragment shader a quarter of the pixels.
constexpr int kLeg = scene::kSampleLeg;

/// The leg of every triangle of `samples`' object, from the weights of its samples.
std::vector<int> triangleLegs(const scene::Mesh& samples, std::size_t triangles) {
  std::vector<int> legs(triangles, kLeg / 2);
  for (const scene::Interpolated& s : samples.interpolated) {
    const auto coarse = [](double w) { return std::abs(w * (kLeg / 2) - std::round(w * (kLeg / 2))) < 1e-9; };
    if (!coarse(s.weights[1]) || !coarse(s.weights[2])) legs[s.triangle] = kLeg;
  }
  return legs;
}

std::size_t triangleCount(const scene::Mesh& mesh) { return mesh.triangles.size() / 3; }

/// The lower-left pixel of cell `cell`, in GL's window coordinates (y up).
std::array<int, 2> cellOrigin(std::size_t cell) {
  return {static_cast<int>(cell % kCellsPerRow) * kCellPixels, static_cast<int>(cell / kCellsPerRow) * kCellPixels};
}

/// The batch of one object unrolled to one vertex per triangle corner (each corner of a cell is another
/// vertex), with the atlas position of each corner as the harness's own attribute.
gl::DrawBatch unrolled(const gl::DrawBatch& indexed, std::size_t firstCell, const std::vector<int>& legs,
                       AtlasSize atlas) {
  gl::DrawBatch out;
  out.uniforms = indexed.uniforms;
  const std::size_t corners = indexed.triangles.size();
  out.vertexCount = static_cast<int>(corners);
  for (const gl::VertexAttribute& attribute : indexed.attributes) {
    gl::VertexAttribute flat{attribute.name, attribute.components, {}};
    const auto n = static_cast<std::size_t>(attribute.components);
    flat.data.reserve(corners * n);
    for (const std::uint32_t vertex : indexed.triangles)
      flat.data.insert(flat.data.end(), attribute.data.begin() + static_cast<std::ptrdiff_t>(vertex * n),
                       attribute.data.begin() + static_cast<std::ptrdiff_t>((vertex + 1) * n));
    out.attributes.push_back(std::move(flat));
  }
  gl::VertexAttribute atlasPosition{"grader_atlas", 2, {}};
  atlasPosition.data.reserve(corners * 2);
  for (std::size_t t = 0; t * 3 < corners; ++t) {
    const std::array<int, 2> origin = cellOrigin(firstCell + t);
    const double x0 = origin[0] + 0.5, y0 = origin[1] + 0.5;
    const int leg = legs[t];
    for (const auto [dx, dy] : {std::array<int, 2>{0, 0}, {leg, 0}, {0, leg}}) {
      atlasPosition.data.push_back(static_cast<float>((x0 + dx) / atlas.width * 2.0 - 1.0));
      atlasPosition.data.push_back(static_cast<float>((y0 + dy) / atlas.height * 2.0 - 1.0));
    }
  }
  out.attributes.push_back(std::move(atlasPosition));
  return out;
}

}  // namespace

AtlasSize atlasSize(const scene::HarnessScene& scene) {
  std::size_t cells = 0;
  for (const scene::HarnessObject& object : scene.objects) cells += triangleCount(object.mesh);
  const std::size_t rows = (cells + kCellsPerRow - 1) / kCellsPerRow;
  return {kCellsPerRow * kCellPixels, static_cast<int>(std::max<std::size_t>(rows, 1)) * kCellPixels};
}

namespace {

/// `source` with `insertion` after its #version line and the #extension lines that follow it (after a
/// "#version 330 core" of the harness's when it has none), and a #line that keeps the lines after it numbered
/// as the student's. Declarations may not come before an #extension directive.
std::string afterVersion(const std::string& source, const std::string& insertion) {
  std::string text = source;
  const int version = run::versionDirectiveLine(text);
  if (version == 0) return "#version 330 core\n" + insertion + "#line 1\n" + text;
  // The lines up to the version's, then every blank line, comment line or #extension after it up to the last
  // #extension.
  std::size_t at = 0, after = 0;
  int line = 0, afterLine = version;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::size_t next = end == std::string::npos ? text.size() : end + 1;
    ++line;
    const std::string content = text.substr(at, next - at);
    const std::size_t first = content.find_first_not_of(" \t\r\n");
    if (line <= version) {
      after = next;
    } else if (first != std::string::npos && content.compare(first, 10, "#extension") == 0) {
      after = next, afterLine = line;
    } else if (first != std::string::npos && content.compare(first, 2, "//") != 0) {
      break;
    }
    at = next;
  }
  if (after == text.size() && (text.empty() || text.back() != '\n')) text += '\n', after = text.size();
  text.insert(after, insertion + "#line " + std::to_string(afterLine + 1) + "\n");
  return text;
}

/// `source` without its comments (each replaced by a space), for looking at its declarations.
std::string withoutComments(const std::string& source) {
  std::string out;
  for (std::size_t i = 0; i < source.size(); ++i) {
    if (source.compare(i, 2, "//") == 0) {
      while (i < source.size() && source[i] != '\n') ++i;
      out += i < source.size() ? "\n" : " ";
    } else if (source.compare(i, 2, "/*") == 0) {
      const std::size_t end = source.find("*/", i + 2);
      i = end == std::string::npos ? source.size() : end + 1;
      out += ' ';
    } else {
      out += source[i];
    }
  }
  return out;
}

bool identifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

std::string atlasFragmentShader(const std::string& studentSource) {
  static const std::string kBuiltIn = "gl_FragCoord";
  // A redeclaration (layout(origin_upper_left) in vec4 gl_FragCoord;) is left as it is.
  static const std::regex kRedeclared(R"(vec4\s+gl_FragCoord\s*;)");
  if (std::regex_search(withoutComments(studentSource), kRedeclared)) return run::withVersionDirective(studentSource);
  std::string text;
  bool reads = false;
  for (std::size_t at = 0; at < studentSource.size();) {
    const std::size_t found = studentSource.find(kBuiltIn, at);
    if (found == std::string::npos) {
      text.append(studentSource, at, std::string::npos);
      break;
    }
    const std::size_t end = found + kBuiltIn.size();
    const bool word = (found == 0 || !identifierChar(studentSource[found - 1])) &&
                      (end == studentSource.size() || !identifierChar(studentSource[end]));
    text.append(studentSource, at, found - at);
    text += word ? "grader_FragCoord()" : kBuiltIn;
    reads = reads || word;
    at = end;
  }
  if (!reads) return run::withVersionDirective(studentSource);
  return afterVersion(text, fmt::format("// The grader's gl_FragCoord: the pixel of a {} x {} window showing the scene.\n"
                                        "in vec4 grader_clip;\n"
                                        "vec4 grader_FragCoord()\n"
                                        "{{\n"
                                        "    vec3 ndc = grader_clip.xyz / grader_clip.w;\n"
                                        "    return vec4((ndc.xy * 0.5 + 0.5) * vec2({}.0, {}.0), ndc.z * 0.5 + 0.5, "
                                        "1.0 / grader_clip.w);\n"
                                        "}}\n",
                                        kFragCoordWindow, kFragCoordWindow, kFragCoordWindow, kFragCoordWindow));
}

std::string atlasVertexShader(const std::string& studentSource) {
  std::string text = afterVersion(studentSource, "#define main grader_student_main\n");
  if (!text.empty() && text.back() != '\n') text += '\n';
  text +=
      "#undef main\n"
      "// The grader's harness: runs your main(), keeps your gl_Position and draws each triangle in its own cell.\n"
      "in vec2 grader_atlas;\n"
      "out vec4 grader_clip;\n"
      "void main()\n"
      "{\n"
      "    grader_student_main();\n"
      "    grader_clip = gl_Position;\n"
      "    gl_Position = vec4(grader_atlas, 0.0, 1.0);\n"
      "}\n";
  return text;
}

std::vector<InterfaceVariable> fragmentOutputs(const bind::Binding& binding) {
  std::vector<InterfaceVariable> outputs = run::capturedOutputs(binding);
  if (outputs.size() > 1) outputs.resize(1);  // the atlas reads the colour at location 0
  return outputs;
}

std::vector<InterfaceVariable> meantVaryings(const ShaderInterface& vertex) {
  std::vector<InterfaceVariable> varyings;
  for (const InterfaceVariable& out : vertex.outputs)
    if (out.live && (out.type == GlslType::Vec3 || out.type == GlslType::Vec4) && varyings.size() < kMaxMeantVaryings)
      varyings.push_back(out);
  return varyings;
}

run::ProgramBuildOutcome buildAtlasProgram(gl::GlBackend& backend, const std::string& vertexSource,
                                           const std::string& vertexFile, const std::string& fragmentSource,
                                           const std::string& fragmentFile, const bind::Binding& binding,
                                           const std::vector<InterfaceVariable>& varyings, bool harnessFragCoord) {
  run::ProgramBuildOutcome outcome;
  gl::ProgramSource source{atlasVertexShader(vertexSource),
                           harnessFragCoord ? atlasFragmentShader(fragmentSource) : run::withVersionDirective(fragmentSource),
                           {"grader_clip"}};
  for (const InterfaceVariable& v : varyings) source.capturedVaryings.push_back(v.name);
  const gl::ProgramBuild build = backend.buildProgram(source);
  if (build.program) outcome.program = run::BuiltProgram{*build.program, fragmentOutputs(binding)};
  else outcome.diagnostics = pairRejected(build, vertexFile, fragmentFile);
  return outcome;
}

Diagnostics pairRejected(const gl::ProgramBuild& build, const std::string& vertexFile, const std::string& fragmentFile) {
  Diagnostics diagnostics = glsl::parseMesaLog(build.vertexLog, vertexFile);
  const Diagnostics fragment = glsl::parseMesaLog(build.fragmentLog, fragmentFile);
  diagnostics.insert(diagnostics.end(), fragment.begin(), fragment.end());
  // Link errors are between the stages (a varying one reads and the other never writes): the fragment
  // shader's side, where the value is missing.
  const Diagnostics link = glsl::parseMesaLog(build.linkLog, fragmentFile);
  diagnostics.insert(diagnostics.end(), link.begin(), link.end());
  if (diagnostics.empty())
    diagnostics.push_back({Severity::Error, {fragmentFile, 0, 0}, "the GL rejected the shader pair", ""});
  return diagnostics;
}

Result<std::vector<run::CapturedScenario>> captureScenarios(gl::GlBackend& backend, const run::BuiltProgram& program,
                                                            const bind::Binding& binding,
                                                            const scene::HarnessScene& scene,
                                                            const scene::HarnessScene& samples,
                                                            const std::vector<Scenario>& scenarios,
                                                            LightSpace lightSpace) {
  const AtlasSize atlas = atlasSize(scene);
  const gl::RenderTarget target{atlas.width, atlas.height, {0.0f, 0.0f, 0.0f, 1.0f}, true};
  std::vector<std::vector<int>> legs;
  for (std::size_t o = 0; o < scene.objects.size(); ++o)
    legs.push_back(triangleLegs(samples.objects[o].mesh, triangleCount(scene.objects[o].mesh)));
  const std::vector<std::vector<gl::DrawBatch>> indexed = run::harnessDrawBatches(binding, scene, scenarios, lightSpace);
  std::vector<run::CapturedScenario> captured;
  captured.reserve(scenarios.size());
  for (const std::vector<gl::DrawBatch>& scenarioBatches : indexed) {
    std::vector<gl::DrawBatch> batches;
    std::size_t firstCell = 0;
    for (std::size_t o = 0; o < scenarioBatches.size(); ++o) {
      batches.push_back(unrolled(scenarioBatches[o], firstCell, legs[o], atlas));
      firstCell += triangleCount(scene.objects[o].mesh);
    }
    Result<gl::Image> image = backend.render(program.id, batches, target);
    if (!image) return image.failure();

    run::CapturedScenario scenario;
    scenario.colours.resize(program.outputs.empty() ? 0 : 1);
    firstCell = 0;
    for (std::size_t o = 0; o < batches.size(); ++o) {
      Result<gl::Capture> clip = backend.capture(program.id, batches[o]);
      if (!clip) return clip.failure();
      const std::vector<float>& corners = clip->varyings.front().values;  // vec4 per unrolled corner
      const scene::Mesh& mesh = samples.objects[o].mesh;
      for (const scene::Interpolated& sample : mesh.interpolated) {
        glm::dvec4 position(0.0);
        for (int c = 0; c < 3; ++c)
          position += sample.weights[c] * glm::dvec4(glm::make_vec4(&corners[(3 * sample.triangle + c) * 4]));
        scenario.clipPositions.push_back(position);
        if (scenario.colours.empty()) continue;
        const std::array<int, 2> origin = cellOrigin(firstCell + sample.triangle);
        const int leg = legs[o][sample.triangle];
        const int a = static_cast<int>(std::lround(sample.weights[1] * leg));
        const int b = static_cast<int>(std::lround(sample.weights[2] * leg));
        const int x = origin[0] + a;
        const int row = atlas.height - 1 - (origin[1] + b);  // Image rows go top-down
        const float* rgba = &image->rgba[4 * (static_cast<std::size_t>(row) * atlas.width + x)];
        scenario.colours[0].emplace_back(rgba[0], rgba[1], rgba[2]);
      }
      firstCell += triangleCount(scene.objects[o].mesh);
    }
    captured.push_back(std::move(scenario));
  }
  return captured;
}

namespace {

/// The meanings a varying may have, as a set of bits.
using Meanings = unsigned;
constexpr std::size_t kModelScenarios = 3;
constexpr Meanings bit(VaryingMeaning m) { return 1u << static_cast<unsigned>(m); }
constexpr Meanings kPositions = bit(VaryingMeaning::EyePosition) | bit(VaryingMeaning::WorldPosition) |
                                bit(VaryingMeaning::ObjectPosition);
constexpr Meanings kNormals = bit(VaryingMeaning::EyeNormal) | bit(VaryingMeaning::EyeNormalNoInverseTranspose) |
                              bit(VaryingMeaning::WorldNormal) | bit(VaryingMeaning::ObjectNormal);

bool samePoint(const glm::dvec3& a, const glm::dvec3& b) {
  for (int c = 0; c < 3; ++c)
    if (!(std::abs(a[c] - b[c]) <= 1e-4 * std::max(1.0, std::abs(b[c])))) return false;
  return true;
}

/// Same direction as `b` (a normal, never of length 0 where it is a normal at all).
bool sameDirection(const glm::dvec3& a, const glm::dvec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (lb < 1e-6) return true;
  if (!std::isfinite(la) || la < 1e-6) return false;
  return glm::dot(a, b) / (la * lb) >= 1.0 - 1e-5;
}

/// The scenarios that tell the meanings apart, a few of them (each costs a capture per object): the first (its
/// view is not the identity, nor are the objects' TG), the model scenarios (an uneven scale tells the normal with
/// and without the inverse transpose apart), and two more spread over the rest (other cameras).
std::vector<Scenario> tellingScenarios(const std::vector<Scenario>& scenarios) {
  std::vector<Scenario> telling;
  std::size_t models = 0;
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    const std::vector<std::string>& tags = scenarios[s].tags;
    const bool model = std::find(tags.begin(), tags.end(), "model") != tags.end() && models < kModelScenarios;
    models += model ? 1 : 0;
    if (model || s == 0 || s == scenarios.size() / 3 || s == 2 * scenarios.size() / 3) telling.push_back(scenarios[s]);
  }
  return telling;
}

}  // namespace

Result<std::vector<VaryingFact>> varyingMeanings(gl::GlBackend& backend, const run::BuiltProgram& program,
                                                 const bind::Binding& binding, const scene::HarnessScene& scene,
                                                 const std::vector<Scenario>& scenarios, LightSpace lightSpace,
                                                 const std::vector<InterfaceVariable>& varyings,
                                                 const ShaderInterface& fragment) {
  std::vector<Meanings> left(varyings.size(), kPositions | kNormals);
  std::vector<std::size_t> tested(varyings.size(), 0);  // corners each was held against: none means nothing is known
  for (std::size_t k = 0; k < varyings.size(); ++k)
    if (varyings[k].type == GlslType::Vec3) left[k] &= kPositions | kNormals;
  const AtlasSize atlas = atlasSize(scene);
  const std::vector<Scenario> telling = tellingScenarios(scenarios);
  const std::vector<std::vector<gl::DrawBatch>> indexed = run::harnessDrawBatches(binding, scene, telling, lightSpace);
  for (std::size_t s = 0; s < telling.size(); ++s) {
    std::size_t firstCell = 0;
    for (std::size_t o = 0; o < indexed[s].size(); ++o) {
      const scene::Mesh& mesh = scene.objects[o].mesh;
      const std::vector<int> legs(triangleCount(mesh), kLeg);
      Result<gl::Capture> captured = backend.capture(program.id, unrolled(indexed[s][o], firstCell, legs, atlas));
      firstCell += triangleCount(mesh);
      if (!captured) return captured.failure();
      const glm::dmat4 model = telling[s].objects[o].model;
      const glm::dmat4 modelView = telling[s].view * model;
      const glm::dmat3 eyeNormal = glm::inverse(glm::transpose(glm::dmat3(modelView)));
      const glm::dmat3 worldNormal = glm::inverse(glm::transpose(glm::dmat3(model)));
      if (captured->varyings.size() != varyings.size() + 1)
        return fail("the capture of the vertex shader's varyings has " + std::to_string(captured->varyings.size()) +
                    " varyings, not " + std::to_string(varyings.size() + 1));
      for (std::size_t k = 0; k < varyings.size(); ++k) {
        const gl::CapturedVarying& values = captured->varyings[k + 1];
        const auto n = static_cast<std::size_t>(values.components);
        if (n < 3 || values.values.size() < mesh.triangles.size() * n)
          return fail("the capture of " + varyings[k].name + " is short");
        for (std::size_t corner = 0; corner < mesh.triangles.size() && left[k] != 0; ++corner) {
          ++tested[k];
          const glm::dvec3 p = mesh.positions[mesh.triangles[corner]], normal = mesh.normals[mesh.triangles[corner]];
          const float* at = &values.values[corner * n];
          const glm::dvec3 v(at[0], at[1], at[2]);
          const double w = n == 4 ? at[3] : 1.0;
          const auto test = [&](VaryingMeaning m, bool holds) {
            if (!holds) left[k] &= ~bit(m);
          };
          const bool point = std::abs(w - 1.0) <= 1e-5;
          test(VaryingMeaning::EyePosition, point && samePoint(v, glm::dvec3(modelView * glm::dvec4(p, 1.0))));
          test(VaryingMeaning::WorldPosition, point && samePoint(v, glm::dvec3(model * glm::dvec4(p, 1.0))));
          test(VaryingMeaning::ObjectPosition, point && samePoint(v, p));
          const bool direction = n == 3 || std::abs(w) <= 1e-5;
          test(VaryingMeaning::EyeNormal, direction && sameDirection(v, eyeNormal * normal));
          test(VaryingMeaning::EyeNormalNoInverseTranspose, direction && sameDirection(v, glm::dmat3(modelView) * normal));
          test(VaryingMeaning::WorldNormal, direction && (sameDirection(v, worldNormal * normal) ||
                                                          sameDirection(v, glm::dmat3(model) * normal)));
          test(VaryingMeaning::ObjectNormal, direction && sameDirection(v, normal));
        }
      }
    }
  }
  std::vector<VaryingFact> facts;
  for (std::size_t k = 0; k < varyings.size(); ++k) {
    VaryingFact fact{varyings[k].name, varyings[k].line, VaryingMeaning::Other, false};
    // The first that still holds, the correct ones first (they coincide where no scenario tells them apart).
    for (const VaryingMeaning m : {VaryingMeaning::EyePosition, VaryingMeaning::EyeNormal, VaryingMeaning::WorldPosition,
                                   VaryingMeaning::EyeNormalNoInverseTranspose, VaryingMeaning::WorldNormal,
                                   VaryingMeaning::ObjectPosition, VaryingMeaning::ObjectNormal})
      if (tested[k] > 0 && (left[k] & bit(m))) {
        fact.meaning = m;
        break;
      }
    fact.readByFragment = std::any_of(fragment.inputs.begin(), fragment.inputs.end(), [&](const InterfaceVariable& in) {
      return in.live && in.name == varyings[k].name;
    });
    facts.push_back(std::move(fact));
  }
  return facts;
}

}  // namespace grader::raster
