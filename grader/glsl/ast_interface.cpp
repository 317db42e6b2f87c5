#include "grader/glsl/ast_interface.h"

#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "grader/core/glsl_type.h"
#include "grader/glsl/declaration_lines.h"

namespace grader::glsl {
namespace {

using NameSet = std::set<std::string, std::less<>>;

/// "vec3", "mat4", "mat2x3", "ivec2", "sampler2D", "Light", "float[4]": the type as GLSL source spells it.
std::string glslSpelling(const glslang::TType& type) {
  std::string spelling;
  const glslang::TBasicType basic = type.getBasicType();
  if (basic == glslang::EbtSampler) {
    spelling = type.getSampler().getString().c_str();
  } else if (type.isStruct()) {
    spelling = type.getTypeName().c_str();
  } else {
    const char* scalar = "float";
    const char* prefix = "";
    switch (basic) {
      case glslang::EbtDouble:
        scalar = "double";
        prefix = "d";
        break;
      case glslang::EbtInt:
        scalar = "int";
        prefix = "i";
        break;
      case glslang::EbtUint:
        scalar = "uint";
        prefix = "u";
        break;
      case glslang::EbtBool:
        scalar = "bool";
        prefix = "b";
        break;
      default:
        break;
    }
    if (type.isMatrix()) {
      spelling =
          std::string(basic == glslang::EbtDouble ? "d" : "") + "mat" + std::to_string(type.getMatrixCols());
      if (type.getMatrixRows() != type.getMatrixCols())
        spelling += "x" + std::to_string(type.getMatrixRows());
    } else if (type.isVector()) {
      spelling = std::string(prefix) + "vec" + std::to_string(type.getVectorSize());
    } else {
      spelling = scalar;
    }
  }
  if (const glslang::TArraySizes* sizes = type.getArraySizes()) {
    for (int dimension = 0; dimension < sizes->getNumDims(); ++dimension) {
      const int size = sizes->getDimSize(dimension);
      spelling += size > 0 ? "[" + std::to_string(size) + "]" : std::string("[]");
    }
  }
  return spelling;
}

/// The grader's type: Other for arrays, structs, samplers and whatever the harness cannot drive.
GlslType graderType(const glslang::TType& type, const std::string& spelling) {
  if (type.isArray() || type.isStruct() || type.getBasicType() == glslang::EbtSampler) return GlslType::Other;
  return parseGlslType(spelling).value_or(GlslType::Other);
}

bool isBuiltIn(const glslang::TIntermSymbol& symbol) {
  const glslang::TType& type = symbol.getType();
  if (symbol.getName().compare(0, 3, "gl_") == 0) return true;
  if (type.getQualifier().builtIn != glslang::EbvNone) return true;
  // The gl_PerVertex output block appears as "anon@0"; its type keeps the built-in name.
  return type.getBasicType() == glslang::EbtBlock && type.getTypeName().compare(0, 3, "gl_") == 0;
}

/// "light.pos" -> "light", "weights[0]" -> "weights": reflection names members and elements.
std::string variableOf(const std::string& reflectedName) {
  return reflectedName.substr(0, reflectedName.find_first_of(".["));
}

struct LiveNames {
  NameSet uniforms;
  NameSet uniformMembers;  ///< as reflected: "light.position"
  NameSet inputs;
  NameSet outputs;
};

LiveNames liveNamesOf(const glslang::TProgram& program) {
  LiveNames live;
  for (int i = 0; i < program.getNumUniformVariables(); ++i) {
    live.uniforms.insert(variableOf(program.getUniform(i).name));
    live.uniformMembers.insert(program.getUniform(i).name);
  }
  for (int i = 0; i < program.getNumPipeInputs(); ++i)
    live.inputs.insert(variableOf(program.getPipeInput(i).name));
  for (int i = 0; i < program.getNumPipeOutputs(); ++i)
    live.outputs.insert(variableOf(program.getPipeOutput(i).name));
  return live;
}

std::vector<double> valuesOf(const glslang::TConstUnionArray& constants) {
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(constants.size()));
  for (int i = 0; i < constants.size(); ++i) {
    const glslang::TConstUnion& component = constants[i];
    switch (component.getType()) {
      case glslang::EbtInt:
        values.push_back(component.getIConst());
        break;
      case glslang::EbtUint:
        values.push_back(component.getUConst());
        break;
      case glslang::EbtBool:
        values.push_back(component.getBConst() ? 1.0 : 0.0);
        break;
      default:
        values.push_back(component.getDConst());
        break;
    }
  }
  return values;
}

struct ConstantInitialiser {
  std::vector<double> value;
  int line = 0;
};

/// Collects `global = <constant>` assignments: the initialisers of plain globals. Function bodies are not
/// entered, so assignments inside main() do not count.
class GlobalInitialiserFinder : public glslang::TIntermTraverser {
 public:
  std::map<std::string, ConstantInitialiser, std::less<>> initialisers;

  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    return node->getOp() != glslang::EOpFunction && node->getOp() != glslang::EOpLinkerObjects;
  }

  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* node) override {
    if (node->getOp() != glslang::EOpAssign) return true;
    const glslang::TIntermSymbol* target = node->getLeft()->getAsSymbolNode();
    const glslang::TIntermConstantUnion* value = node->getRight()->getAsConstantUnion();
    if (target && value && target->getQualifier().storage == glslang::EvqGlobal) {
      initialisers.try_emplace(target->getName().c_str(),
                               ConstantInitialiser{valuesOf(value->getConstArray()), node->getLoc().line});
    }
    return false;
  }
};

/// Collects the float, vec3 and vec4 constants of the code that runs (function bodies; glslang has already
/// folded constant expressions, `const` globals and macros into them), each value once, with its first line.
class CodeConstantFinder : public glslang::TIntermTraverser {
 public:
  std::vector<CodeConstant> constants;

  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    return node->getOp() != glslang::EOpLinkerObjects;
  }

  void visitConstantUnion(glslang::TIntermConstantUnion* node) override {
    const glslang::TType& type = node->getType();
    const glslang::TBasicType basic = type.getBasicType();
    if ((basic != glslang::EbtFloat && basic != glslang::EbtDouble) || type.isArray() || type.isMatrix() ||
        type.isStruct())
      return;
    const int size = type.isVector() ? type.getVectorSize() : 1;
    if (size != 1 && size != 3 && size != 4) return;
    const GlslType grader = size == 1 ? GlslType::Float : size == 3 ? GlslType::Vec3 : GlslType::Vec4;
    std::vector<double> value = valuesOf(node->getConstArray());
    if (static_cast<int>(value.size()) != size) return;
    // 0.0 / 0.0 folds into a NaN: no light value, and not a number the worker's result can carry.
    if (std::any_of(value.begin(), value.end(), [](double v) { return !std::isfinite(v); })) return;
    for (const CodeConstant& c : constants)
      if (c.type == grader && c.value == value) return;
    constants.push_back({grader, std::move(value), node->getLoc().line, {}});
  }
};

class GlPositionFinder : public glslang::TIntermTraverser {
 public:
  GlPositionUse use;

  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    if (node->getOp() == glslang::EOpLinkerObjects) return false;
    if (node->getOp() == glslang::EOpFunction && node->getName().compare(0, 5, "main(") == 0) {
      use.mainLine = node->getLoc().line;
    }
    return true;
  }
  // gl_Position is a member of the gl_PerVertex block: an EOpIndexDirectStruct whose type is the built-in.
  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* node) override {
    note(*node);
    return true;
  }
  void visitSymbol(glslang::TIntermSymbol* node) override { note(*node); }

 private:
  void note(const glslang::TIntermTyped& node) {
    if (node.getType().getQualifier().builtIn == glslang::EbvPosition) use.used = true;
  }
};

/// A uniform struct as the GL sees it: one uniform per member, "light.position" (nested structs recursed).
void addStructMembers(const std::string& prefix, const glslang::TType& type, int line, const NameSet& liveMembers,
                      std::vector<InterfaceVariable>& into) {
  for (const glslang::TTypeLoc& member : *type.getStruct()) {
    const glslang::TType& memberType = *member.type;
    const std::string name = prefix + "." + memberType.getFieldName().c_str();
    if (memberType.isStruct() && !memberType.isArray()) {
      addStructMembers(name, memberType, line, liveMembers, into);
      continue;
    }
    const std::string spelling = glslSpelling(memberType);
    into.push_back({name, graderType(memberType, spelling), spelling, line, liveMembers.contains(name), {}});
  }
}

glslang::TIntermAggregate* linkerObjectsOf(const glslang::TIntermediate& ast) {
  glslang::TIntermAggregate* root = ast.getTreeRoot() ? ast.getTreeRoot()->getAsAggregate() : nullptr;
  if (!root) return nullptr;
  for (auto it = root->getSequence().rbegin(); it != root->getSequence().rend(); ++it) {
    glslang::TIntermAggregate* child = (*it)->getAsAggregate();
    if (child && child->getOp() == glslang::EOpLinkerObjects) return child;
  }
  return nullptr;
}

}  // namespace

ShaderInterface readShaderInterface(const glslang::TIntermediate& ast, const glslang::TProgram& program,
                                    std::string_view sourceText) {
  ShaderInterface interface;
  glslang::TIntermAggregate* linkerObjects = linkerObjectsOf(ast);
  if (!linkerObjects) return interface;

  const LiveNames live = liveNamesOf(program);
  const std::map<std::string, int, std::less<>> declarationLines = findGlobalDeclarationLines(sourceText);
  GlobalInitialiserFinder initialiserFinder;
  ast.getTreeRoot()->traverse(&initialiserFinder);

  const auto lineOf = [&](const std::string& name, int fallback) {
    const auto found = declarationLines.find(name);
    return found != declarationLines.end() ? found->second : fallback;
  };

  for (TIntermNode* node : linkerObjects->getSequence()) {
    const glslang::TIntermSymbol* symbol = node->getAsSymbolNode();
    if (!symbol || isBuiltIn(*symbol)) continue;
    const std::string name = symbol->getName().c_str();
    const glslang::TType& type = symbol->getType();
    const std::string spelling = glslSpelling(type);
    const GlslType harnessType = graderType(type, spelling);
    const auto variable = [&](const NameSet& liveNames) {
      return InterfaceVariable{name, harnessType, spelling, lineOf(name, 0), liveNames.contains(name), {}};
    };
    const auto constant = [&](std::vector<double> value, int fallbackLine, bool isConst) {
      if (harnessType == GlslType::Other || static_cast<int>(value.size()) != componentCount(harnessType))
        value.clear();
      return ConstantGlobal{name, harnessType, std::move(value), lineOf(name, fallbackLine), isConst, {}};
    };

    switch (type.getQualifier().storage) {
      case glslang::EvqVaryingIn:
        interface.inputs.push_back(variable(live.inputs));
        break;
      case glslang::EvqVaryingOut:
        interface.outputs.push_back(variable(live.outputs));
        break;
      case glslang::EvqUniform:
        if (type.getBasicType() == glslang::EbtBlock) break;
        if (type.isStruct() && !type.isArray()) {
          addStructMembers(name, type, lineOf(name, 0), live.uniformMembers, interface.uniforms);
        } else if (type.isArray() && !type.isStruct() && type.getArraySizes()->getNumDims() == 1) {
          // A uniform array (one light per element, a loop over them) is driven through its first element,
          // named as the GL names it: 'posFocus[0]'. The others stay 0 (a light with no colour adds nothing).
          const glslang::TType element(type, 0);
          InterfaceVariable first = variable(live.uniforms);
          first.name = name + "[0]";
          first.type = graderType(element, glslSpelling(element));
          interface.uniforms.push_back(std::move(first));
        } else {
          interface.uniforms.push_back(variable(live.uniforms));
        }
        break;
      case glslang::EvqConst:
        if (symbol->getConstArray().size() > 0) {
          interface.constants.push_back(constant(valuesOf(symbol->getConstArray()), 0, true));
        }
        break;
      case glslang::EvqGlobal:
        if (const auto found = initialiserFinder.initialisers.find(name);
            found != initialiserFinder.initialisers.end()) {
          interface.constants.push_back(constant(found->second.value, found->second.line, false));
        }
        break;
      default:
        break;
    }
  }
  CodeConstantFinder constantFinder;
  ast.getTreeRoot()->traverse(&constantFinder);
  interface.codeConstants = std::move(constantFinder.constants);
  return interface;
}

GlPositionUse findGlPositionUse(const glslang::TIntermediate& ast) {
  GlPositionFinder finder;
  if (ast.getTreeRoot()) ast.getTreeRoot()->traverse(&finder);
  return finder.use;
}

}  // namespace grader::glsl
