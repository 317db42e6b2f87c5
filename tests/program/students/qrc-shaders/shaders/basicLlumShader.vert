#version 330 core

// The first exercise's shader (Lambert only), left in the project: the program loads glsl/phong.shader
// from its resources instead.

in vec3 vertex;
in vec3 normal;

in vec3 matamb;
in vec3 matdiff;
in vec3 matspec;
in float matshin;

uniform mat4 proj;
uniform mat4 view;
uniform mat4 TG;

uniform vec3 posFocus;
uniform vec3 colFocus;
uniform vec3 llumAmbient;

out vec3 fcolor;

void main()
{
    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));
    vec3 NormSCO = normalize(NormalMatrix * normal);
    vec4 vertexSCO = view * TG * vec4(vertex, 1.0);
    vec3 L = normalize((view * vec4(posFocus, 1.0)).xyz - vertexSCO.xyz);
    fcolor = llumAmbient * matamb + colFocus * matdiff * max(0.0, dot(L, NormSCO));
    gl_Position = proj * view * TG * vec4(vertex, 1.0);
}
