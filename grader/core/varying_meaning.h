#pragma once
/// What a varying of the fragment path's vertex shader holds at the vertices, found by transform feedback in
/// every scenario (raster/varying_meanings.h): the vertex or the normal in one of the lab's spaces, or none of
/// them. It tells in which stage a mistake is: a vertex shader that hands on the vertex and the normal in eye
/// space leaves the fragment shader to blame for the lighting.

#include <string>

namespace grader {

enum class VaryingMeaning {
  EyePosition,     ///< view * TG * vertex
  EyeNormal,       ///< (the direction of) inverse(transpose(mat3(view * TG))) * normal
  EyeNormalNoInverseTranspose,  ///< mat3(view * TG) * normal, which differs under a non-uniform scale
  WorldPosition,   ///< TG * vertex
  WorldNormal,     ///< the normal in world space
  ObjectPosition,  ///< the vertex attribute as it is
  ObjectNormal,    ///< the normal attribute as it is
  Other,           ///< none of these (a material, a colour, L, ...)
};

/// "eye-position", ... for JSON; and in words ("the vertex in eye space (SCO)").
const char* varyingMeaningKey(VaryingMeaning meaning);
const char* varyingMeaningWords(VaryingMeaning meaning);

struct VaryingFact {
  std::string name;  ///< the vertex shader's output
  int line = 0;      ///< its declaration in the vertex shader
  VaryingMeaning meaning = VaryingMeaning::Other;
  bool readByFragment = false;  ///< the fragment shader reads it
};

}  // namespace grader
