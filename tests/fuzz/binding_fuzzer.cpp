// Fuzz target: the bind stage. A shader interface, roles and uniform settings decoded from the bytes
// (binding_input.h) go to bindInterface, which must bind or explain, never crash. Names come from the
// built-in rubrics' accepted names half of the time, so the fuzzer reaches bindings and not only misses.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "grader/bind/binding.h"
#include "grader/rubric/load.h"
#include "tests/fuzz/binding_input.h"

namespace {

using namespace grader;

struct Rubrics {
  std::vector<std::vector<rubric::RoleSpec>> roles;  ///< the built-in rubrics' roles, default first
  std::vector<std::string> namePool;                 ///< every name they accept, and a few extra uniforms
};

Rubrics loadRubrics() {
  Rubrics rubrics;
  for (const std::string& id : rubric::builtInRubricIds()) {
    Result<rubric::Rubric> loaded = rubric::builtInRubric(id);
    if (!loaded.ok()) std::abort();  // the built-in rubrics always load
    rubrics.roles.push_back(loaded->roles);
    for (const rubric::RoleSpec& spec : loaded->roles)
      rubrics.namePool.insert(rubrics.namePool.end(), spec.names.begin(), spec.names.end());
    for (const rubric::UniformSetting& setting : loaded->uniforms) rubrics.namePool.push_back(setting.name);
  }
  for (const char* extra : {"stripes", "toggle", "PROJ", "Vertex"}) rubrics.namePool.emplace_back(extra);
  return rubrics;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Rubrics kRubrics = loadRubrics();
  FuzzedDataProvider provider(data, size);
  const fuzz::BindingInput input = fuzz::decodeBindingInput(provider, kRubrics.namePool);

  const std::vector<rubric::RoleSpec>& rubricRoles =
      kRubrics.roles[input.secondRubric() && kRubrics.roles.size() > 1 ? 1 : 0];
  std::vector<rubric::RoleSpec> roles;
  if (input.useMadeUpRoles()) {
    roles = input.madeUpRoles;
    if (input.appendRubricRoles()) roles.insert(roles.end(), rubricRoles.begin(), rubricRoles.end());
  } else {
    roles = rubricRoles;
  }

  const Result<bind::Binding> binding =
      bind::bindInterface(input.shader, roles, "shaders/basicLlumShader.vert", input.uniforms);
  if (!binding.ok()) {
    if (!hasErrors(binding.diagnostics())) std::abort();  // a failure always says why
    return 0;
  }
  if (binding->roles.size() != rubric::kRoleCount) std::abort();  // one binding per role, in Role order
  for (std::size_t i = 0; i < binding->roles.size(); ++i)
    if (binding->roles[i].role != static_cast<rubric::Role>(i)) std::abort();
  // What is left open names only the shader's own variables.
  const auto declared = [&](const std::string& name) {
    for (const std::vector<InterfaceVariable>* list : {&input.shader.inputs, &input.shader.uniforms, &input.shader.outputs})
      for (const InterfaceVariable& v : *list)
        if (v.name == name) return true;
    return false;
  };
  for (const std::vector<std::string>* open : {&binding->open.inputs, &binding->open.uniforms, &binding->open.outputs})
    for (const std::string& name : *open)
      if (!declared(name)) std::abort();
  bind::Binding settled = *binding;
  bind::addBindingNotes(settled, "shaders/basicLlumShader.vert", {});
  if (!settled.open.empty()) std::abort();  // the notes settle what is left
  const model::LightConstants constants = binding->lightConstants();
  (void)constants;
  return 0;
}
