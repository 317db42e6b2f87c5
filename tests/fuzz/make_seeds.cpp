// Writes the generated part of the seed corpus (run once; its output is checked in under corpus/):
//   corpus/archive/  zip, tar and tar.gz archives written with tests/intake/archive_builder.h: a student's
//                    Qt project, nested archives, and hostile entries ('..', absolute paths, links, devices,
//                    FIFOs, an entry over the 1 MiB limit, more than 200 entries, a truncated archive);
//   corpus/binding/  shader interfaces of the lab's skeleton and its variants, encoded in the binding
//                    fuzzer's layout (binding_input.h) and checked by decoding them again.
// Usage: fuzz_make_seeds CORPUS_FOLDER (tests/fuzz/corpus). Build: cmake --build <dir> --target fuzz_make_seeds
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/fuzz/binding_input.h"
#include "tests/intake/archive_builder.h"

namespace {

namespace fs = std::filesystem;
using namespace grader;
using namespace grader::intake::fixtures;

// ---- archives ----------------------------------------------------------------------------------------

const std::string kShader = "#version 330 core\nin vec3 vertex;\nout vec3 fcolor;\nvoid main() { fcolor = vertex; }\n";
const std::string kWidget = "#include \"MyGLWidget.h\"\nvoid MyGLWidget::carregaShaders() {\n"
                            "  vs.compileSourceFile(\"./shaders/basicLlumShader.vert\");\n}\n";

std::vector<TestEntry> project(const std::string& top) {
  return {folder(top + "/"), folder(top + "/shaders/"), file(top + "/shaders/basicLlumShader.vert", kShader),
          file(top + "/shaders/basicLlumShader.frag", "#version 330 core\nvoid main() {}\n"),
          file(top + "/MyGLWidget.cpp", kWidget), file(top + "/Lab3.pro", "QT += opengl\n")};
}

void writeArchives(const fs::path& out) {
  fs::create_directories(out);
  writeArchive(out / "project.zip", ArchiveFormat::Zip, project("Lab3-Illuminacio"));
  writeArchive(out / "project.tar.gz", ArchiveFormat::TarGz, project("IDI Lab 3 (entrega)"));
  writeArchive(out / "project.tar", ArchiveFormat::Tar, project("Lab3"));

  const fs::path inner = out / "inner.zip.tmp";
  writeArchive(inner, ArchiveFormat::Zip, project("Lab3"));
  std::vector<TestEntry> nested = project("outer");
  nested.push_back(file("outer/lab3.zip", readFile(inner)));
  writeArchive(out / "nested.tar.gz", ArchiveFormat::TarGz, nested);
  fs::remove(inner);

  const std::vector<TestEntry> hostile = {
      file("../evil.vert", kShader),
      file("/tmp/grader-fuzz-absolute.vert", kShader),
      file("C:\\Users\\anna\\evil.vert", kShader),
      file("Lab3\\shaders\\backslashes.vert", kShader),
      file("Lab3/./shaders/../../../climb.vert", kShader),
      symlink("Lab3/inside", "shaders/basicLlumShader.vert"),
      symlink("Lab3/outside", "../../../etc/passwd"),
      symlink("Lab3/absolute", "/etc/passwd"),
      hardlink("Lab3/hard-inside", "Lab3/shaders/basicLlumShader.vert"),
      hardlink("Lab3/hard-outside", "/etc/passwd"),
      fifo("Lab3/fifo"),
      charDevice("Lab3/null"),
      file("Lab3/shaders/basicLlumShader.vert", kShader),
      file("Lab3/shaders/basicLlumShader.vert", "// the same name again\n"),
      file("Lab3/shaders/Il·luminació àè.vert", kShader),
  };
  writeArchive(out / "hostile.tar", ArchiveFormat::Tar, hostile);
  std::vector<TestEntry> hostileZip;  // zip holds no FIFOs or devices
  for (const TestEntry& entry : hostile)
    if (entry.kind != TestEntry::Kind::Fifo && entry.kind != TestEntry::Kind::CharDevice) hostileZip.push_back(entry);
  writeArchive(out / "hostile.zip", ArchiveFormat::Zip, hostileZip);

  writeArchive(out / "over-size.zip", ArchiveFormat::Zip, {file("Lab3/a.vert", kShader), zeroFile("Lab3/big.bin", 2u << 20)});
  std::vector<TestEntry> many;
  for (int i = 0; i < 210; ++i) many.push_back(file("Lab3/f" + std::to_string(i) + ".txt", std::to_string(i)));
  writeArchive(out / "many-entries.tar.gz", ArchiveFormat::TarGz, many);

  const fs::path whole = out / "truncated.tmp";
  writeArchive(whole, ArchiveFormat::TarGz, {file("Lab3/shaders/basicLlumShader.vert", randomBytes(6000, 7))});
  const std::string bytes = readFile(whole);
  writeFile(out / "truncated.tar.gz", bytes.substr(0, bytes.size() / 2));
  fs::remove(whole);
}

// ---- binding inputs ------------------------------------------------------------------------------------

/// Writes bytes that FuzzedDataProvider reads back as the values given, in the same order: integers and
/// booleans from the end, strings from the front (a string ends with "\\ "; a backslash is doubled).
class ProviderBytes {
 public:
  void integer(std::uint64_t offsetFromMin, std::uint64_t range) {
    std::vector<std::uint8_t> bytes;  // most significant first: the provider reads the first one first
    for (std::size_t shift = 0; shift < 64 && (range >> shift) > 0; shift += 8) bytes.push_back(0);
    for (std::size_t i = bytes.size(); i-- > 0;) {
      bytes[bytes.size() - 1 - i] = static_cast<std::uint8_t>(offsetFromMin >> (8 * i));
    }
    back_.insert(back_.end(), bytes.begin(), bytes.end());
  }
  void boolean(bool value) { integer(value ? 1 : 0, 255); }
  void count(std::size_t n, std::size_t max) { integer(n, max); }
  void int16(int value) { integer(static_cast<std::uint64_t>(value + 32768), 65535); }
  void string(const std::string& text) {
    for (char c : text) {
      front_ += c;
      if (c == '\\') front_ += '\\';
    }
    if (text.size() < fuzz::kMaxNameLength) front_ += "\\ ";
  }
  std::string bytes() const { return front_ + std::string(back_.rbegin(), back_.rend()); }

 private:
  std::string front_;
  std::vector<std::uint8_t> back_;
};

void encodeName(ProviderBytes& out, const std::string& name) {
  out.boolean(false);  // not from the pool: the name itself
  out.string(name);
}

void encodeValues(ProviderBytes& out, const std::vector<double>& values) {
  out.count(values.size(), fuzz::kMaxValues);
  for (double v : values) out.int16(static_cast<int>(v * 64.0));
}

void encodeVariables(ProviderBytes& out, const std::vector<InterfaceVariable>& variables) {
  out.count(variables.size(), fuzz::kMaxVariables);
  for (const InterfaceVariable& v : variables) {
    encodeName(out, v.name);
    out.integer(static_cast<std::uint64_t>(v.type), static_cast<std::uint64_t>(fuzz::kLastGlslType));
    out.int16(v.line);
    out.boolean(v.live);
  }
}

std::string encode(const fuzz::BindingInput& input) {
  ProviderBytes out;
  out.integer(input.flags, 255);
  encodeVariables(out, input.shader.inputs);
  encodeVariables(out, input.shader.uniforms);
  encodeVariables(out, input.shader.outputs);
  out.count(input.shader.constants.size(), fuzz::kMaxVariables);
  for (const ConstantGlobal& c : input.shader.constants) {
    encodeName(out, c.name);
    out.integer(static_cast<std::uint64_t>(c.type), static_cast<std::uint64_t>(fuzz::kLastGlslType));
    out.int16(c.line);
    out.boolean(c.isConst);
    encodeValues(out, c.value);
  }
  if (input.useMadeUpRoles()) {
    out.count(input.madeUpRoles.size(), fuzz::kMaxRoles);
    for (const rubric::RoleSpec& spec : input.madeUpRoles) {
      out.integer(static_cast<std::uint64_t>(spec.role), rubric::kRoleCount - 1);
      out.count(spec.names.size(), fuzz::kMaxNames);
      for (const std::string& name : spec.names) encodeName(out, name);
      out.boolean(spec.required);
    }
  }
  out.count(input.uniforms.size(), fuzz::kMaxSettings);
  for (const rubric::UniformSetting& setting : input.uniforms) {
    encodeName(out, setting.name);
    encodeValues(out, setting.value);
  }
  return out.bytes();
}

InterfaceVariable variable(const std::string& name, GlslType type, int line, bool live = true) {
  return {name, type, glslTypeName(type), line, live};
}

/// The lab's skeleton: basicLlumShader.vert's inputs, uniforms and output.
fuzz::BindingInput skeleton() {
  fuzz::BindingInput input;
  input.shader.inputs = {variable("vertex", GlslType::Vec3, 3),  variable("normal", GlslType::Vec3, 4),
                         variable("matamb", GlslType::Vec3, 6),  variable("matdiff", GlslType::Vec3, 7),
                         variable("matspec", GlslType::Vec3, 8), variable("matshin", GlslType::Float, 9)};
  input.shader.uniforms = {variable("proj", GlslType::Mat4, 11), variable("view", GlslType::Mat4, 12),
                           variable("TG", GlslType::Mat4, 13), variable("posFocus", GlslType::Vec3, 15),
                           variable("colFocus", GlslType::Vec3, 16), variable("llumAmbient", GlslType::Vec3, 17)};
  input.shader.outputs = {variable("fcolor", GlslType::Vec3, 19)};
  return input;
}

bool sameAfterDecoding(const fuzz::BindingInput& written, const std::string& bytes) {
  FuzzedDataProvider provider(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  const fuzz::BindingInput read = fuzz::decodeBindingInput(provider, {});
  const auto sameVariables = [](const std::vector<InterfaceVariable>& a, const std::vector<InterfaceVariable>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].name != b[i].name || a[i].type != b[i].type || a[i].line != b[i].line || a[i].live != b[i].live)
        return false;
    return true;
  };
  bool same = read.flags == written.flags && sameVariables(read.shader.inputs, written.shader.inputs) &&
              sameVariables(read.shader.uniforms, written.shader.uniforms) &&
              sameVariables(read.shader.outputs, written.shader.outputs) &&
              read.shader.constants.size() == written.shader.constants.size() &&
              read.madeUpRoles.size() == written.madeUpRoles.size() &&
              read.uniforms.size() == written.uniforms.size() && provider.remaining_bytes() == 0;
  for (std::size_t i = 0; same && i < read.shader.constants.size(); ++i)
    same = read.shader.constants[i].name == written.shader.constants[i].name &&
           read.shader.constants[i].value == written.shader.constants[i].value;
  for (std::size_t i = 0; same && i < read.madeUpRoles.size(); ++i)
    same = read.madeUpRoles[i].role == written.madeUpRoles[i].role &&
           read.madeUpRoles[i].names == written.madeUpRoles[i].names &&
           read.madeUpRoles[i].required == written.madeUpRoles[i].required;
  for (std::size_t i = 0; same && i < read.uniforms.size(); ++i)
    same = read.uniforms[i].name == written.uniforms[i].name && read.uniforms[i].value == written.uniforms[i].value;
  return same;
}

bool writeBindingInputs(const fs::path& out) {
  fs::create_directories(out);
  std::vector<std::pair<std::string, fuzz::BindingInput>> seeds;
  seeds.emplace_back("skeleton", skeleton());

  fuzz::BindingInput constants = skeleton();  // carla-phong-constants: the light as global constants
  constants.shader.uniforms.resize(3);
  // Values are multiples of 1/64, which the layout holds exactly.
  constants.shader.constants = {{"colFocus", GlslType::Vec3, {0.75, 0.75, 0.75}, 15, false},
                                {"llumAmbient", GlslType::Vec3, {0.25, 0.25, 0.25}, 16, false},
                                {"posFocus", GlslType::Vec3, {1, 0, 1}, 17, true}};
  seeds.emplace_back("light-constants", constants);

  fuzz::BindingInput exam = skeleton();  // exam skeletons: other case, extra uniforms (one given 3 of 4 numbers)
  exam.shader.uniforms[0].name = "Proj";
  exam.shader.uniforms[1].name = "VIEW";
  exam.shader.uniforms.push_back(variable("stripes", GlslType::Int, 18));
  exam.shader.uniforms.push_back(variable("tint", GlslType::Vec4, 19));
  exam.shader.inputs[1].live = false;
  exam.uniforms = {{"stripes", {4}}, {"tint", {1, 0.5, 0}}};
  seeds.emplace_back("exam-case-and-extra-uniforms", exam);

  fuzz::BindingInput wrong = skeleton();  // types the harness cannot drive, missing output
  wrong.shader.inputs[0].type = GlslType::Vec2;
  wrong.shader.uniforms[2].type = GlslType::Mat3;
  wrong.shader.uniforms[4].type = GlslType::Other;
  wrong.shader.outputs.clear();
  seeds.emplace_back("wrong-types", wrong);

  fuzz::BindingInput world = skeleton();  // a world-space shader: made-up roles with a camera position
  world.flags = 1 | 2;
  world.shader.uniforms.push_back(variable("cameraPos", GlslType::Vec3, 20));
  world.madeUpRoles = {{rubric::Role::CameraPosition, {"cameraPos", "viewPos"}, true},
                       {rubric::Role::Model, {"model", "TG"}, true}};
  seeds.emplace_back("made-up-roles", world);

  fuzz::BindingInput lambert = skeleton();  // the Lambert exercise, no specular inputs
  lambert.flags = 4;
  lambert.shader.inputs.resize(4);
  seeds.emplace_back("lambert", lambert);

  for (const auto& [name, input] : seeds) {
    const std::string bytes = encode(input);
    if (!sameAfterDecoding(input, bytes)) {
      std::fprintf(stderr, "make_seeds: the binding seed %s does not decode to itself\n", name.c_str());
      return false;
    }
    writeFile(out / (name + ".bin"), bytes);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_FOLDER\n", argv[0]);
    return 2;
  }
  const fs::path corpus(argv[1]);
  writeArchives(corpus / "archive");
  return writeBindingInputs(corpus / "binding") ? 0 : 1;
}
