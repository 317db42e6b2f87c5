#include "grader/glsl/ast_facts.h"

#include <set>
#include <string_view>

#include "grader/glsl/fast_gl.h"

namespace grader::glsl {
namespace {

/// "Phong(vf3;vf3;vf4;" -> "Phong".
std::string unmangled(const glslang::TString& name) {
  const std::string_view text(name.c_str(), name.size());
  return std::string(text.substr(0, text.find('(')));
}

/// The names glslang gives the built-in functions students call, by operator.
const char* builtInName(glslang::TOperator op) {
  switch (op) {
    case glslang::EOpNormalize: return "normalize";
    case glslang::EOpMatrixInverse: return "inverse";
    case glslang::EOpTranspose: return "transpose";
    case glslang::EOpReflect: return "reflect";
    case glslang::EOpPow: return "pow";
    case glslang::EOpDot: return "dot";
    case glslang::EOpMax: return "max";
    case glslang::EOpMin: return "min";
    case glslang::EOpClamp: return "clamp";
    case glslang::EOpLength: return "length";
    case glslang::EOpAbs: return "abs";
    case glslang::EOpNegative: return "negate";                       // -x
    case glslang::EOpVectorTimesMatrix: return "vector-times-matrix";  // v * M: the transpose's product
    default: return nullptr;
  }
}

/// The variable an l-value names: `L` for `L = ...`, `gl_Position` for the gl_PerVertex block member,
/// `v` for `v.xyz = ...`.
std::string assignedName(glslang::TIntermTyped* target) {
  while (target != nullptr) {
    if (glslang::TIntermSymbol* symbol = target->getAsSymbolNode()) return std::string(symbol->getName().c_str());
    glslang::TIntermBinary* binary = target->getAsBinaryNode();
    if (binary == nullptr) return "";
    if (binary->getOp() == glslang::EOpIndexDirectStruct) {
      const glslang::TTypeList* members = binary->getLeft()->getType().getStruct();
      const glslang::TIntermConstantUnion* index = binary->getRight()->getAsConstantUnion();
      if (members != nullptr && index != nullptr) {
        const int i = index->getConstArray()[0].getIConst();
        if (i >= 0 && static_cast<std::size_t>(i) < members->size())
          return std::string((*members)[static_cast<std::size_t>(i)].type->getFieldName().c_str());
      }
    }
    target = binary->getLeft();
  }
  return "";
}

bool isAssignment(glslang::TOperator op) {
  switch (op) {
    case glslang::EOpAssign:
    case glslang::EOpAddAssign:
    case glslang::EOpSubAssign:
    case glslang::EOpMulAssign:
    case glslang::EOpDivAssign:
    case glslang::EOpVectorTimesScalarAssign:
    case glslang::EOpVectorTimesMatrixAssign:
    case glslang::EOpMatrixTimesScalarAssign:
    case glslang::EOpMatrixTimesMatrixAssign: return true;
    default: return false;
  }
}

class FactCollector : public glslang::TIntermTraverser {
 public:
  explicit FactCollector(SourceFacts& facts) : facts_(facts) {}

  bool visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* node) override {
    const glslang::TOperator op = node->getOp();
    if (op == glslang::EOpFunction) {
      function_ = visit == glslang::EvPreVisit ? unmangled(node->getName()) : "";
      return true;
    }
    if (op == glslang::EOpLinkerObjects) return false;  // declarations, not code
    if (visit != glslang::EvPreVisit) return true;
    if (op == glslang::EOpFunctionCall) {
      add(SourceFact::Kind::Call, unmangled(node->getName()), node->getLoc().line);
    } else if (const char* name = builtInName(op)) {
      add(SourceFact::Kind::Call, name, node->getLoc().line);
    }
    return true;
  }

  bool visitUnary(glslang::TVisit visit, glslang::TIntermUnary* node) override {
    if (visit == glslang::EvPreVisit) {
      if (const char* name = builtInName(node->getOp())) add(SourceFact::Kind::Call, name, node->getLoc().line);
    }
    return true;
  }

  bool visitBinary(glslang::TVisit visit, glslang::TIntermBinary* node) override {
    if (visit == glslang::EvPreVisit)
      if (const char* name = builtInName(node->getOp())) add(SourceFact::Kind::Call, name, node->getLoc().line);
    if (visit == glslang::EvPreVisit && isAssignment(node->getOp())) {
      const std::string target = assignedName(node->getLeft());
      if (!target.empty()) add(SourceFact::Kind::Assign, target, node->getLoc().line);
    }
    if (visit == glslang::EvPreVisit && node->getOp() == glslang::EOpIndexDirectStruct) {
      // gl_Position and other block members: one use of the member, not of the anonymous block.
      const std::string member = assignedName(node);
      if (!member.empty() && node->getLeft()->getAsSymbolNode() != nullptr) {
        add(SourceFact::Kind::Use, member, node->getLoc().line);
        return false;
      }
    }
    return true;
  }

  bool visitBranch(glslang::TVisit visit, glslang::TIntermBranch* node) override {
    // `return vec3(0.0);` (folded to a constant by glslang): an early return of black.
    if (visit == glslang::EvPreVisit && node->getFlowOp() == glslang::EOpReturn && node->getExpression() != nullptr)
      if (const glslang::TIntermConstantUnion* c = node->getExpression()->getAsConstantUnion()) {
        const glslang::TConstUnionArray& values = c->getConstArray();
        bool zero = values.size() >= 3;  // a colour, not a scalar
        for (int i = 0; i < values.size(); ++i) zero = zero && values[i].getType() == glslang::EbtDouble && values[i].getDConst() == 0.0;  // floats are held as doubles
        if (zero) add(SourceFact::Kind::Call, "return-zero", node->getLoc().line);
      }
    return true;
  }

  void visitSymbol(glslang::TIntermSymbol* node) override {
    if (function_.empty()) return;  // global initialisers: declarations, not code
    add(SourceFact::Kind::Use, std::string(node->getName().c_str()), node->getLoc().line);
  }

 private:
  void add(SourceFact::Kind kind, std::string name, int line) {
    if (line > 0) facts_.push_back({kind, std::move(name), line, function_});
  }

  SourceFacts& facts_;
  std::string function_;
};

/// Every operator of the tree, and the control flow that has none.
class OperationCollector : public glslang::TIntermTraverser {
 public:
  explicit OperationCollector(std::set<int>& operations) : operations_(operations) {}
  bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
    if (node->getOp() == glslang::EOpLinkerObjects) return false;  // declarations, not code
    operations_.insert(static_cast<int>(node->getOp()));
    return true;
  }
  bool visitUnary(glslang::TVisit, glslang::TIntermUnary* node) override {
    operations_.insert(static_cast<int>(node->getOp()));
    return true;
  }
  bool visitBinary(glslang::TVisit, glslang::TIntermBinary* node) override {
    operations_.insert(static_cast<int>(node->getOp()));
    return true;
  }
  bool visitBranch(glslang::TVisit, glslang::TIntermBranch* node) override {
    operations_.insert(static_cast<int>(node->getFlowOp()));
    return true;
  }
  bool visitSelection(glslang::TVisit, glslang::TIntermSelection*) override {
    operations_.insert(kSelectionOperation);
    return true;
  }
  bool visitLoop(glslang::TVisit, glslang::TIntermLoop*) override {
    operations_.insert(kLoopOperation);
    return true;
  }
  bool visitSwitch(glslang::TVisit, glslang::TIntermSwitch*) override {
    operations_.insert(kSwitchOperation);
    return true;
  }

 private:
  std::set<int>& operations_;
};

}  // namespace

std::vector<int> readOperations(const glslang::TIntermediate& ast) {
  std::set<int> operations;
  if (ast.getTreeRoot() != nullptr) {
    OperationCollector collector(operations);
    ast.getTreeRoot()->traverse(&collector);
  }
  return {operations.begin(), operations.end()};
}

SourceFacts readSourceFacts(const glslang::TIntermediate& ast) {
  SourceFacts facts;
  if (ast.getTreeRoot() == nullptr) return facts;
  FactCollector collector(facts);
  ast.getTreeRoot()->traverse(&collector);
  return facts;
}

}  // namespace grader::glsl
