#include "grader/core/varying_meaning.h"

namespace grader {

const char* varyingMeaningKey(VaryingMeaning meaning) {
  switch (meaning) {
    case VaryingMeaning::EyePosition: return "eye-position";
    case VaryingMeaning::EyeNormal: return "eye-normal";
    case VaryingMeaning::EyeNormalNoInverseTranspose: return "eye-normal-no-inverse-transpose";
    case VaryingMeaning::WorldPosition: return "world-position";
    case VaryingMeaning::WorldNormal: return "world-normal";
    case VaryingMeaning::ObjectPosition: return "object-position";
    case VaryingMeaning::ObjectNormal: return "object-normal";
    case VaryingMeaning::Other: return "other";
  }
  return "other";
}

const char* varyingMeaningWords(VaryingMeaning meaning) {
  switch (meaning) {
    case VaryingMeaning::EyePosition: return "the vertex in eye space (SCO)";
    case VaryingMeaning::EyeNormal: return "the normal in eye space (SCO)";
    case VaryingMeaning::EyeNormalNoInverseTranspose:
      return "the normal times mat3(view * TG), not its inverse transpose";
    case VaryingMeaning::WorldPosition: return "the vertex in world space (SCA)";
    case VaryingMeaning::WorldNormal: return "the normal in world space (SCA)";
    case VaryingMeaning::ObjectPosition: return "the vertex in object space";
    case VaryingMeaning::ObjectNormal: return "the normal in object space";
    case VaryingMeaning::Other: return "neither the vertex nor the normal";
  }
  return "";
}

}  // namespace grader
