#include "grader/diagnose/source_pointers.h"

#include <gtest/gtest.h>

#include "grader/rubric/load.h"

namespace grader::diagnose {
namespace {

using model::FaultId;
using Kind = SourceFact::Kind;

/// The facts of a shader in the lab's style (line numbers as if it were one), bound with the lab's names.
class SourcePointers : public testing::Test {
 protected:
  SourcePointers() {
    for (rubric::Role role : rubric::allRoles()) binding.roles.push_back({role, bind::BindingKind::Absent, "", GlslType::Other, true, {}, 0, {}, {}});
    const auto bindAs = [&](rubric::Role role, const char* name, bind::BindingKind kind) {
      binding.roles[static_cast<std::size_t>(role)].name = name;
      binding.roles[static_cast<std::size_t>(role)].kind = kind;
    };
    bindAs(rubric::Role::Position, "vertex", bind::BindingKind::Attribute);
    bindAs(rubric::Role::Normal, "N", bind::BindingKind::Attribute);
    bindAs(rubric::Role::MaterialSpecular, "matspec", bind::BindingKind::Attribute);
    bindAs(rubric::Role::LightPosition, "posFocus", bind::BindingKind::Uniform);
    bindAs(rubric::Role::AmbientLight, "llumAmbient", bind::BindingKind::Uniform);
    bindAs(rubric::Role::OutputColour, "fcolor", bind::BindingKind::Output);
    facts = {{Kind::Use, "llumAmbient", 22, "Lambert"},   {Kind::Call, "reflect", 36, "Phong"},
             {Kind::Call, "pow", 40, "Phong"},            {Kind::Assign, "NormalMatrix", 46, "main"},
             {Kind::Call, "inverse", 46, "main"},         {Kind::Use, "N", 47, "main"},
             {Kind::Use, "vertex", 48, "main"},           {Kind::Use, "posFocus", 49, "main"},
             {Kind::Assign, "LSCO", 50, "main"},          {Kind::Assign, "fcolor", 51, "main"},
             {Kind::Assign, "gl_Position", 52, "main"},   {Kind::Use, "vertex", 52, "main"}};
  }

  std::optional<int> line(FaultId fault) const { return faultLine(fault, facts, binding); }

  bind::Binding binding;
  SourceFacts facts;
};

TEST_F(SourcePointers, PointAtTheStatementBehindEachKindOfFault) {
  EXPECT_EQ(line(FaultId::NormalMatrixNoInverseTranspose), 46);
  EXPECT_EQ(line(FaultId::NormalNotNormalised), 47);
  EXPECT_EQ(line(FaultId::LightNotInEyeSpace), 49);
  EXPECT_EQ(line(FaultId::LNotNormalised), 50);
  EXPECT_EQ(line(FaultId::VertexInObjectSpace), 48);  // not the gl_Position line
  EXPECT_EQ(line(FaultId::NoAmbient), 22);
  EXPECT_EQ(line(FaultId::LambertAndPhongSummed), 51);
  EXPECT_EQ(line(FaultId::ReflectWrongSign), 36);
  EXPECT_EQ(line(FaultId::NoShininessZeroCheck), 40);
  EXPECT_EQ(line(FaultId::PositionWithoutProjection), 52);
}

TEST_F(SourcePointers, FallBackToWhereTheVariableIsUsed) {
  facts.erase(facts.begin() + 3, facts.begin() + 5);  // no NormalMatrix variable, no inverse()
  EXPECT_EQ(line(FaultId::NormalMatrixNoInverseTranspose), 47);
}

TEST_F(SourcePointers, NoLineWhenTheAstHasNone) {
  facts.clear();
  EXPECT_EQ(line(FaultId::NoSpecular), std::nullopt);
}

}  // namespace
}  // namespace grader::diagnose
