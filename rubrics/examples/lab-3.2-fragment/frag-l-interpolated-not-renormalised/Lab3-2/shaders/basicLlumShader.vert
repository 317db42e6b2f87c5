#version 330 core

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
out vec3 Lv;

out vec4 vertexSCO;
out vec3 normalSCO;
out vec3 fmatamb;
out vec3 fmatdiff;
out vec3 fmatspec;
out float fmatshin;

void main()
{
    mat3 NormalMatrix = inverse(transpose(mat3(view * TG)));
    normalSCO = NormalMatrix * normal;
    vertexSCO = view * TG * vec4(vertex, 1.0);
    fmatamb = matamb;
    fmatdiff = matdiff;
    fmatspec = matspec;
    fmatshin = matshin;
    vec4 focusSCO = view * vec4(posFocus, 1.0);
    Lv = normalize(focusSCO.xyz - vertexSCO.xyz);
    gl_Position = proj * vertexSCO;
}
